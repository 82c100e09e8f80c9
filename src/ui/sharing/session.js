// Whose setup the page shows, and where changes are saved. Three rules keep the user's work:
// - A shared link is shown as a shared setup: the user's own saved setup stays as it was
//   until they choose "Keep it" (the shared one, with their edits, becomes their own) or
//   "Back to my setup". Meanwhile the address bar carries the shared setup with the edits, so
//   a reload shows it again.
// - A saved setup that cannot be read is kept under a backup key of its own (a second,
//   different one under the next key), offered for download, and removed only when the user
//   discards it; while it cannot be kept aside, nothing is saved. The banner shows one at a
//   time, and its Download and Discard act on exactly the text it shows.
// - Several tabs: every tab that shows the user's own setup shows one setup, made of the
//   changes of all of them: a change is merged, part by part, into what is stored
//   (src/state/setupSync.js), at every edit and at every `storage` event, and what this tab
//   has that the stored version lacks is written back. A tab showing a shared setup keeps it.
// - One history a tab: what the page shows without the user editing it (a restored save or
//   link, another tab's change, "Back to my setup") is not an undo step and starts the undo
//   history again (store.restoreSnapshot). Following another tab clears this tab's history
//   rather than rebasing it: its steps hold whole keyframe lists from before the other tab's
//   change, so undoing one would write that change away in both tabs.
// Without storage (site data blocked) the page works and says once that saving is off.
// No DOM here: banner.js shows this state, so the rules are tested in Node.
import { parseState, serializeState } from '../../state/formats.js';
import { isLinkHash, isOldLink, linkFor, readLink, withoutLink } from '../../state/links.js';
import { messageOf } from '../../state/messages.js';
import {
  STORAGE_KEY,
  browserStorage,
  discardUnreadable,
  isBackupKey,
  keepAside,
  openSaved,
  parseSaved,
  readBackup,
  readBackups,
} from '../../state/storage.js';
import {
  lastCounter,
  mergeSynced,
  readSynced,
  recordChanges,
  sameSetup,
  synced,
  writeSynced,
} from '../../state/setupSync.js';

/**
 * @typedef {{ shared: boolean, savingOff: boolean, paused: boolean,
 *   unreadable: { reason: string, kept: boolean, more: number } | null, origin: string }}
 *   SessionState what the banners show
 */

/** Milliseconds without change before the address bar is brought up to date (shared mode). */
export const ADDRESS_DELAY = 300;

/**
 * The tab's sessionStorage key of a shared setup's edits when the tab was left (pagehide):
 * a reload asks the server for the address as it was, which may be older than the edits
 * (ADDRESS_DELAY), so the reload takes them from here when its address is that one.
 */
export const PENDING_KEY = 'pose-interpolation:shared-edits';

/**
 * @typedef {import('../../app.js').PoseApp} PoseApp
 * @typedef {{ readonly href: string }} Address the window's location, or one a test gives
 * @typedef {{ readonly state: unknown,
 *   replaceState(data: unknown, unused: string, url?: string | URL | null): void }} AddressBar
 * @typedef {import('./sharing.js').Status} Status the status line
 * @typedef {{ reason: string, text: string, key: string | null, kept: boolean }} Unreadable
 */

/**
 * Keeps the shared setup shown, for a reload of one of `addresses` (pagehide).
 * @param {Storage | null} tabStorage
 * @param {string[]} addresses
 * @param {import('../../state/snapshot.js').Snapshot} snapshot
 */
function keepPending(tabStorage, addresses, snapshot) {
  try {
    tabStorage?.setItem(PENDING_KEY, JSON.stringify({ addresses, text: serializeState(snapshot) })); // prettier-ignore
  } catch {
    // Without the tab's storage the address bar (up to ADDRESS_DELAY old) is what is kept.
  }
}

/**
 * The edits kept by keepPending for the address `href` (and forgets them), or null.
 * @param {Storage | null} tabStorage
 * @param {string} href
 */
function takePending(tabStorage, href) {
  try {
    const text = tabStorage?.getItem(PENDING_KEY);
    if (!tabStorage || !text) return null;
    tabStorage.removeItem(PENDING_KEY);
    const pending = JSON.parse(text);
    return pending.addresses.includes(href) ? parseState(pending.text) : null;
  } catch {
    return null;
  }
}

/** A new id for this tab's changes (the stamps of src/state/setupSync.js). */
const newTabId = () => Math.random().toString(36).slice(2, 12);

/** Sentence shown once when the browser keeps no data for the page. */
export const SAVING_OFF =
  'Saving is off: this browser blocks this page from keeping data, so your setup will not ' +
  'come back after a reload. Use “Copy link” or “Export setup” to keep it.';

/**
 * The save that cannot be read, as the banner shows it: why, its text (what "Download" gives
 * and "Discard" removes), and the backup key it is kept under (kept: it has one).
 * @param {{ reason: string, text: string, key: string | null }} opened
 * @returns {Unreadable}
 */
const unreadableOf = ({ reason, text, key }) => ({ reason, text, key, kept: key !== null });

/**
 * An `unreadable` answer of openSaved (storage.js), whose fields its inferred type leaves
 * optional.
 * @param {ReturnType<typeof openSaved>} opened
 */
const asUnreadable = (opened) =>
  /** @type {{ reason: string, text: string, key: string | null }} */ (opened);

/**
 * @typedef {{ shared: boolean, origin: string,
 *   unreadable: Unreadable | null,
 *   storage: Storage | null, tabStorage: Storage | null,
 *   notes: { kind: 'info' | 'error', text: string }[],
 *   fallback: object, framesVersion: number }} Restored what restoreSetup found and did (fallback:
 *   the page's starting setup; framesVersion: the app's, once restored)
 */

/**
 * Restores the setup on load, before the sketch's first frame: a link first, then this
 * browser's save. `app` needs only getSnapshot and restoreSnapshot, and framesVersion when it
 * has one (the store will do). Returns what startSavedWork continues from; the messages for
 * the person wait in `notes` until the page's status line exists. `storage` may be null (blocked); `tabStorage` is the tab's
 * sessionStorage (or null), where a shared setup's edits wait for a reload.
 * @param {Pick<PoseApp, 'getSnapshot' | 'restoreSnapshot'> & { framesVersion?: number }} app
 * @param {{ storage: Storage | null, location: Address, history: AddressBar,
 *   tabStorage?: Storage | null }} where
 * @returns {Restored}
 */
export function restoreSetup(app, { storage, location, history, tabStorage = null }) {
  const fallback = app.getSnapshot();
  let shared = false;
  /** @type {Unreadable | null} */
  let unreadable = null;
  let origin = 'none';
  /** @type {Restored['notes']} */
  const notes = [];

  function applyOwn() {
    if (!storage) return 'none';
    const opened = openSaved(storage);
    if (opened.kind === 'saved') {
      try {
        app.restoreSnapshot(opened.snapshot);
        return 'storage';
      } catch (err) {
        // The save openSaved has just read: it is there.
        const text = /** @type {string} */ (storage.getItem(STORAGE_KEY));
        unreadable = unreadableOf({ reason: messageOf(err), text, key: keepAside(storage, text) });
        return 'bad-storage';
      }
    }
    if (opened.kind === 'unreadable') {
      unreadable = unreadableOf(asUnreadable(opened));
      return 'bad-storage';
    }
    if (opened.kind === 'blocked') storage = null;
    return 'none';
  }

  let fromLink = null;
  let linkError = null;
  try {
    fromLink = readLink(location.href);
  } catch (err) {
    linkError = messageOf(err);
  }
  if (fromLink) {
    try {
      const edited = takePending(tabStorage, location.href);
      app.restoreSnapshot(edited ?? fromLink);
      shared = true;
      origin = 'link';
      // The address carries what is shown, in the fragment (an old link had it in the query).
      if (edited || isOldLink(location.href)) {
        history.replaceState(history.state, '', linkFor(app.getSnapshot(), location.href));
      }
      notes.push({
        kind: 'info',
        text: 'Opened the setup shared in the link. Your own setup is kept as it was.',
      });
    } catch (err) {
      linkError = messageOf(err);
    }
  }
  if (!shared) {
    if (linkError) history.replaceState(history.state, '', withoutLink(location.href));
    origin = applyOwn();
    if (linkError) {
      notes.push({
        kind: 'error',
        text: `This link could not be opened: ${linkError} Nothing was changed.`,
      });
      origin = 'bad-link';
    }
  } else if (storage) {
    // The user's own save is not loaded, but an unreadable one is still kept aside now.
    const opened = openSaved(storage);
    if (opened.kind === 'unreadable') unreadable = unreadableOf(asUnreadable(opened));
    if (opened.kind === 'blocked') storage = null;
  }
  const framesVersion = app.framesVersion ?? 0;
  return { shared, origin, unreadable, storage, tabStorage, notes, fallback, framesVersion };
}

/**
 * Keeps saving the setup that restoreSetup restored (`restored`; without it, restores now).
 * `storage` may be null (blocked); `win` (the window) brings the `storage`, `pagehide` and
 * `hashchange` events and the tab's sessionStorage. Returns the session: `state()` ({ shared,
 * savingOff, paused, unreadable: { reason, kept, more } | null, origin }), `keep()`,
 * `backToMine()`, `discard()`, `unreadableText()`, `onStorage(event)`, `onPageHide()`,
 * `onHashChange()` and `subscribe(fn)` for the banner.
 * @param {PoseApp} app
 * @param {{ storage: Storage | null, location: Address, history: AddressBar, status: Status,
 *   win?: Window | null, tabStorage?: Storage | null, restored?: Restored | null,
 *   tabId?: string }} where (tabId: the id this tab's changes carry)
 */
export function startSavedWork(
  app,
  {
    storage,
    location,
    history,
    status,
    win = null,
    tabStorage = win && browserStorage(win, 'sessionStorage'),
    restored = null,
    tabId = newTabId(),
  },
) {
  /** @type {Set<(state: SessionState) => void>} */
  const listeners = new Set();
  const start = restored ?? restoreSetup(app, { storage, location, history, tabStorage });
  const fallback = start.fallback;
  storage = start.storage;
  tabStorage = start.tabStorage ?? tabStorage;
  let shared = start.shared;
  let unreadable = start.unreadable;
  const origin = start.origin;
  let applyingRemote = false;
  let pending = false;
  let warned = false;
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let addressTimer;

  const changed = () => listeners.forEach((fn) => fn(session.state()));
  /** @param {string} href */
  const setAddress = (href) => history.replaceState(history.state, '', href);
  /** The current address carrying the current setup (in the fragment, so no #section). */
  const sharedAddress = () => linkFor(app.getSnapshot(), location.href);

  /** Shows the oldest backup kept aside (unless one is shown), with why it cannot be read. */
  function findBackup() {
    const backup = storage && readBackup(storage);
    if (!backup || unreadable) return;
    let reason;
    try {
      parseSaved(backup.text);
      reason = 'It was kept aside by an earlier visit.';
    } catch (err) {
      reason = messageOf(err);
    }
    unreadable = unreadableOf({ reason, text: backup.text, key: backup.key });
  }

  for (const note of start.notes) status[note.kind](note.text);
  findBackup();

  /**
   * The stored setup with its stamps (a text without them read over `over`), or null when
   * there is none or it cannot be read.
   * @param {import('../../state/setupSync.js').Synced | null} over
   */
  function storedSynced(over) {
    try {
      const text = storage?.getItem(STORAGE_KEY);
      return text ? readSynced(text, over, tabId) : null;
    } catch {
      return null;
    }
  }
  /**
   * What this tab last merged with the stored setup: the user's own setup with its stamps
   * (the page's starting setup, nobody's change, when nothing is saved).
   */
  let known = storedSynced(null) ?? synced(shared ? fallback : app.getSnapshot());
  let syncing = false;
  let again = false;

  /**
   * Shows `snapshot` (the merge of this tab's edits with another tab's) without an undo step.
   * @param {import('../../state/snapshot.js').PartialSnapshot} snapshot
   */
  function showMerged(snapshot) {
    applyingRemote = true;
    try {
      app.restoreSnapshot(snapshot);
    } catch (err) {
      // A merge this page cannot show (parts of two setups that do not fit together): this
      // tab's setup stays and is saved again at once, over the other tab's (save's loop).
      status.error(`A change made in another tab could not be shown here: ${messageOf(err)}`);
      again = true;
      return;
    } finally {
      applyingRemote = false;
    }
    status.info('Your setup was changed in another tab; this tab shows the change too.');
    changed();
  }

  /** Merges this tab's setup with the stored one, writes what the stored one lacks, shows the result. */
  function syncOnce() {
    if (!storage || shared || (unreadable && !unreadable.kept)) return;
    const shown = app.getSnapshot();
    let text = null;
    try {
      text = storage.getItem(STORAGE_KEY);
    } catch {
      // Read like an empty storage: the write below says what is wrong.
    }
    let stored = null;
    if (text !== null) {
      try {
        stored = readSynced(text, known, tabId);
      } catch (err) {
        unreadable = unreadableOf({ reason: messageOf(err), text, key: keepAside(storage, text) });
        changed();
        if (!unreadable.kept) return;
      }
    }
    const mine = recordChanges(known, shown, tabId, stored ? lastCounter(stored) : 0);
    const next = stored ? mergeSynced(mine, stored) : mine;
    const out = writeSynced(next);
    const problem = out === text ? null : writeText(out);
    known = next;
    if (problem && !warned) {
      warned = true;
      status.error(`${problem} Use “Copy link” or “Export setup” to keep it.`);
    } else if (!problem && warned) {
      // The error said saving had stopped: it must not stay once saving works again.
      warned = false;
      status.info('Your setup is saved in this browser again.');
    }
    if (!sameSetup(next.snapshot, shown)) showMerged(next.snapshot);
  }

  /**
   * @param {string} text
   * @returns {string | null} null, or why it could not be written
   */
  function writeText(text) {
    try {
      /** @type {Storage} */ (storage).setItem(STORAGE_KEY, text);
      return null;
    } catch (err) {
      return `The setup could not be saved in this browser (${/** @type {Error | undefined} */ (err)?.name || 'storage error'}).`;
    }
  }

  /** Saves this tab's changes merged with the other tabs' (again if a write of theirs came meanwhile). */
  function save() {
    pending = false;
    if (syncing) {
      again = true;
      return;
    }
    syncing = true;
    try {
      do {
        again = false;
        syncOnce();
      } while (again);
    } finally {
      syncing = false;
    }
  }

  /** Saves the change (or, for a shared setup, brings the address bar up to date). */
  function follow() {
    if (shared) {
      clearTimeout(addressTimer);
      addressTimer = setTimeout(() => setAddress(sharedAddress()), ADDRESS_DELAY);
      return;
    }
    if (pending) return;
    pending = true;
    queueMicrotask(save);
  }
  app.subscribe((_app, change) => {
    if (change?.kind !== 'playback' && !applyingRemote) follow();
  });
  // Edits made between the restore and now (the page's parts load after the first frame).
  if ((app.framesVersion ?? 0) !== start.framesVersion) follow();

  function leaveShared() {
    shared = false;
    clearTimeout(addressTimer);
    setAddress(withoutLink(location.href));
  }

  /** Shows the setup of a link given to this tab without a load (a new `#state=` fragment). */
  function openLink() {
    let snapshot;
    try {
      snapshot = readLink(location.href);
    } catch (err) {
      setAddress(shared ? sharedAddress() : withoutLink(location.href));
      status.error(`This link could not be opened: ${messageOf(err)} Nothing was changed.`);
      return;
    }
    if (!snapshot) return;
    // Back to an entry of this tab's own address (after a jump to a section): nothing new.
    if (shared && serializeState(snapshot) === serializeState(app.getSnapshot())) return;
    // Edits of the user's own setup waiting for their save are saved first.
    if (pending) save();
    clearTimeout(addressTimer);
    applyingRemote = true;
    try {
      app.restoreSnapshot(snapshot);
    } finally {
      applyingRemote = false;
    }
    shared = true;
    status.info('Opened the setup shared in the link. Your own setup is kept as it was.');
    changed();
  }

  const session = {
    /**
     * What the banners show.
     * @returns {SessionState}
     */
    state() {
      const key = unreadable?.key;
      const shown = unreadable && {
        reason: unreadable.reason,
        kept: unreadable.kept,
        // Other unreadable saves kept aside, shown once this one is discarded.
        more: storage ? readBackups(storage).filter((b) => b.key !== key).length : 0,
      };
      return {
        shared,
        savingOff: !storage,
        paused: Boolean(storage && unreadable && !unreadable.kept),
        unreadable: shown,
        origin,
      };
    },
    /**
     * Calls `fn(state)` at every change of the session; returns the unsubscribe function.
     * @param {(state: SessionState) => void} fn
     */
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
    /** "Keep it": the shared setup, as it is now, becomes the user's own. */
    keep() {
      if (!shared) return;
      leaveShared();
      if (!storage) status.info('You keep this setup here. ' + SAVING_OFF);
      else if (unreadable && !unreadable.kept) {
        status.info('You keep this setup; it is saved once the unreadable save is discarded.');
      } else {
        // The shared setup replaces every part of the stored one where they differ.
        known = storedSynced(known) ?? known;
        save();
        status.info('This setup is now your own, saved in this browser.');
      }
      changed();
    },
    /** "Back to my setup": the user's own setup (the latest saved, or the page's default). */
    backToMine() {
      if (!shared) return;
      leaveShared();
      const opened = storage ? openSaved(storage) : { kind: 'none' };
      known = storedSynced(known) ?? synced(fallback);
      applyingRemote = true;
      try {
        app.restoreSnapshot(opened.kind === 'saved' ? opened.snapshot : fallback);
      } finally {
        applyingRemote = false;
      }
      if (opened.kind === 'unreadable') unreadable = unreadableOf(asUnreadable(opened));
      status.info(
        opened.kind === 'saved'
          ? 'Back to your own setup.'
          : 'Back to the page’s starting setup (no setup of yours was saved).',
      );
      changed();
    },
    /** The text of the unreadable save the banner shows, for "Download the unreadable save". */
    unreadableText() {
      return unreadable?.text ?? null;
    },
    /**
     * "Discard": forgets the unreadable save the banner shows (and nothing else); the next
     * one kept aside, if any, is shown, and saving goes on over the user's key.
     */
    discard() {
      if (!unreadable || !storage) return;
      const problem = discardUnreadable(storage, unreadable);
      if (problem) {
        status.error(problem);
        return;
      }
      unreadable = null;
      findBackup();
      status.info(
        unreadable
          ? 'The unreadable save was discarded. Another one is kept aside: it is shown now.'
          : 'The unreadable save was discarded.',
      );
      save();
      changed();
    },
    /**
     * The tab is left (a reload, another page, closing): a shared setup's edits not yet in
     * the address go into it (for Back) and into the tab's storage (for a reload, whose
     * address is the one before this), and the user's own edits are saved now.
     */
    onPageHide() {
      if (pending) save();
      if (!shared) return;
      clearTimeout(addressTimer);
      const before = location.href;
      setAddress(sharedAddress());
      keepPending(tabStorage, [before, location.href], app.getSnapshot());
    },
    /**
     * A new #fragment without a load: a `#state=` link is opened as a link on load would be;
     * a jump to a section while a shared setup is shown puts that setup back in the address
     * (after ADDRESS_DELAY, once the jump is done), so a reload still shows it.
     */
    onHashChange() {
      if (isLinkHash(new URL(location.href).hash)) openLink();
      else if (shared) follow();
    },
    /**
     * Follows changes made in another tab of this page (window's `storage` event).
     * @param {StorageEvent} event
     */
    onStorage(event) {
      if (!storage || event.storageArea !== storage) return;
      if (event.key !== null && isBackupKey(event.key)) {
        // Another tab discarded the one shown here: show the next one kept aside, if any.
        if (event.newValue === null && unreadable?.key === event.key) unreadable = null;
        findBackup();
        changed();
        return;
      }
      if (event.key !== STORAGE_KEY || event.newValue === null || shared) return;
      // What is stored now (not the event's value: a later write may be there already).
      save();
    },
  };
  win?.addEventListener('storage', (event) => session.onStorage(event));
  win?.addEventListener('pagehide', () => session.onPageHide());
  win?.addEventListener('hashchange', () => session.onHashChange());
  return session;
}
