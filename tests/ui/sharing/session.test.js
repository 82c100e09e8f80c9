import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { serializeState } from '../../../src/state/formats.js';
import { linkFor, toBase64Url } from '../../../src/state/links.js';
import { BACKUP_KEY, MAX_BACKUPS, STORAGE_KEY, backupKey } from '../../../src/state/storage.js';
import { createStore } from '../../../src/state/store.js';
import {
  ADDRESS_DELAY,
  SAVING_OFF,
  restoreSetup,
  startSavedWork,
} from '../../../src/ui/sharing/session.js';
import { memoryStorage, sharedTabs } from '../../helpers/memoryStorage.js';
import { keyframes, rotZ } from '../../state/fixtures.js';

const PAGE = 'https://example.org/pose/';
const DAMAGED = '{"format":"pose-interpolation/state","version":1,"state":{"keyf';

/** A status line that remembers what it was told. */
const fakeStatus = () => ({
  messages: [],
  info(m) {
    this.messages.push(['info', m]);
  },
  error(m) {
    this.messages.push(['error', m]);
  },
});

/** The address bar: `location.href` follows history.replaceState, as in a browser. */
function addressBar(href) {
  const location = { href };
  const history = {
    state: null,
    replaceState(_s, _t, url) {
      location.href = new URL(url, location.href).href;
    },
  };
  return { location, history };
}

/** A setup unlike the store's default. */
function mySetup() {
  const app = createStore({ preset: 'closed-loop' });
  app.setScheme('slerp');
  app.updateKeyframe(0, { position: [1 / 3, 0.1 + 0.2, -2] });
  return app.getSnapshot();
}

function sharedSetup() {
  const app = createStore();
  app.setLevels(2);
  app.updateKeyframe(1, { position: [1.234567, -0.004, 3] });
  return app.getSnapshot();
}

/** Opens the page: a fresh store, the session, its status line. */
function openPage({ href = PAGE, storage = memoryStorage(), win = null, tabStorage = null } = {}) {
  const app = createStore();
  const status = fakeStatus();
  const bar = addressBar(href);
  const session = startSavedWork(app, { storage, status, win, tabStorage, ...bar });
  return { app, status, session, storage, ...bar };
}

const settle = () => new Promise((resolve) => queueMicrotask(resolve));
const saved = (storage) => JSON.parse(storage.items.get(STORAGE_KEY)).state;

describe('startSavedWork on load', () => {
  it('restores the saved setup when there is no link, silently and to the last digit', () => {
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(mySetup()) });
    const { app, status, session } = openPage({ storage });
    expect(app.getSnapshot()).toEqual(mySetup());
    expect(status.messages).toEqual([]);
    expect(session.state()).toMatchObject({ shared: false, origin: 'storage', unreadable: null });
  });

  it('saves after every change but playback, once per burst', async () => {
    const { app, storage } = openPage();
    app.setLevels(3);
    app.setScheme('linear');
    await settle();
    expect(saved(storage)).toMatchObject({ levels: 3, scheme: 'linear' });
    storage.items.clear();
    app.setTime(0.5);
    await settle();
    expect(storage.items.size).toBe(0);
  });

  it('restores the saved setup as a new start: Undo has nothing to take back', async () => {
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(mySetup()) });
    const { app } = openPage({ storage });
    expect(app.canUndo).toBe(false);
    expect(app.undo()).toBe(false);
    await settle();
    expect(saved(storage)).toEqual(mySetup());
  });

  it('opens a link as a new start too', () => {
    const { app } = openPage({ href: linkFor(sharedSetup(), PAGE) });
    expect(app.canUndo).toBe(false);
  });

  it('refuses a bad link, says why in one sentence, and opens the saved setup', () => {
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(mySetup()) });
    const { app, status, location, session } = openPage({ href: `${PAGE}?state=abc$`, storage });
    expect(app.getSnapshot()).toEqual(mySetup());
    expect(status.messages).toEqual([
      [
        'error',
        'This link could not be opened: The link is damaged: its state part has characters ' +
          'or a length base64 cannot have. Nothing was changed.',
      ],
    ]);
    expect(location.href).toBe(PAGE);
    expect(session.state().origin).toBe('bad-link');
  });
});

describe('every kind of bad link', () => {
  const good = { keyframes: keyframes().slice(0, 2), scheme: 'linear', levels: 2 };
  const stateText = (state, version = 1) =>
    JSON.stringify({ format: 'pose-interpolation/state', version, state });
  const code = (text) => toBase64Url(text);
  const tooMany = Array.from({ length: 101 }, (_, i) => ({
    position: [i, 0, 0],
    rotation: rotZ(0),
  }));
  const withKeyframe = (first) => ({ ...good, keyframes: [first, good.keyframes[1]] });
  it.each([
    ['not base64', 'abc$def', /damaged/],
    ['cut short', code(stateText(good)).slice(0, 57), /not valid JSON|damaged/],
    ['not JSON', code('hello'), /not valid JSON/],
    [
      'a tampered matrix',
      code(stateText(withKeyframe({ position: [0, 0, 0], rotation: rotZ(0).map((x) => 2 * x) }))),
      /Keyframe 1: the matrix is not a rotation/,
    ],
    ['NaN', code(stateText(good).replace('"levels":2', '"levels":NaN')), /not valid JSON/],
    [
      'a wrong shape',
      code(stateText(withKeyframe({ position: [1, 2], rotation: rotZ(0) }))),
      /Keyframe 1: the position must have 3 numbers, not 2/,
    ],
    [
      'too many keyframes',
      code(stateText({ ...good, keyframes: tooMany })),
      /Too many keyframes: 101/,
    ],
    ['an old format', code(stateText(good, 0)), /version 0, an old format/],
    ['a newer format', code(stateText(good, 2)), /version 2, newer than this page/],
    [
      'an unknown scheme',
      code(stateText({ ...good, scheme: 'bezier' })),
      /Unknown scheme “bezier”/,
    ],
  ])('refuses %s with one error that says why, and keeps the saved setup', (_, state, why) => {
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(mySetup()) });
    const { app, status, location } = openPage({ href: `${PAGE}?state=${state}`, storage });
    expect(app.getSnapshot()).toEqual(mySetup());
    expect(status.messages).toHaveLength(1);
    const [kind, text] = status.messages[0];
    expect(kind).toBe('error');
    expect(text).toMatch(why);
    expect(text).toMatch(/^This link could not be opened: .* Nothing was changed\.$/);
    expect(location.href).toBe(PAGE);
  });
});

describe('restoreSetup before the first frame, startSavedWork once the page has loaded', () => {
  it('restores a link at once and holds its message until the status line exists', () => {
    const app = createStore();
    const bar = addressBar(linkFor(sharedSetup(), PAGE));
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(mySetup()) });
    const restored = restoreSetup(app, { storage, ...bar });
    expect(app.getSnapshot()).toEqual(sharedSetup());
    expect(restored).toMatchObject({ shared: true, origin: 'link', unreadable: null });
    const status = fakeStatus();
    const session = startSavedWork(app, { storage, status, restored, ...bar });
    expect(status.messages).toEqual([
      ['info', 'Opened the setup shared in the link. Your own setup is kept as it was.'],
    ]);
    expect(session.state()).toMatchObject({ shared: true, origin: 'link' });
    // "Back to my setup" finds the user's save; the page's default is the one before the link.
    session.backToMine();
    expect(app.getSnapshot()).toEqual(mySetup());
  });

  it('saves an edit made between the restore and the start of saving', async () => {
    const app = createStore();
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(mySetup()) });
    const bar = addressBar(PAGE);
    const restored = restoreSetup(app, { storage, ...bar });
    app.setLevels(2);
    startSavedWork(app, { storage, status: fakeStatus(), restored, ...bar });
    await settle();
    expect(saved(storage)).toMatchObject({ ...mySetup(), levels: 2 });
  });

  it('goes back to the page’s starting setup, not the restored one, when nothing was saved', () => {
    const app = createStore();
    const start = app.getSnapshot();
    const storage = memoryStorage();
    const bar = addressBar(linkFor(sharedSetup(), PAGE));
    const restored = restoreSetup(app, { storage, ...bar });
    const session = startSavedWork(app, { storage, status: fakeStatus(), restored, ...bar });
    session.backToMine();
    expect(app.getSnapshot()).toEqual(start);
  });
});

describe('a shared link', () => {
  const linkTo = (snapshot) => linkFor(snapshot, PAGE);

  it('is shown, and the user’s own save is left as it was, whatever they change', async () => {
    const mine = serializeState(mySetup());
    const storage = memoryStorage({ [STORAGE_KEY]: mine });
    const { app, status, session } = openPage({ href: linkTo(sharedSetup()), storage });
    expect(app.getSnapshot()).toEqual(sharedSetup());
    expect(session.state()).toMatchObject({ shared: true, origin: 'link' });
    expect(status.messages[0][1]).toMatch(/^Opened the setup shared in the link\./);
    app.setScheme('log-exp');
    app.updateKeyframe(0, { position: [2, 2, 2] });
    await settle();
    expect(storage.items.get(STORAGE_KEY)).toBe(mine);
  });

  it('keeps the edited shared setup in the address, so a reload shows it again', () => {
    vi.useFakeTimers();
    try {
      const { app, location } = openPage({ href: linkTo(sharedSetup()) });
      app.setScheme('log-exp');
      vi.advanceTimersByTime(ADDRESS_DELAY + 1);
      expect(location.href).toMatch(/^[^?]*#state=[A-Za-z0-9_-]+$/);
      const reload = openPage({ href: location.href });
      expect(reload.app.scheme).toBe('log-exp');
      expect(reload.app.keyframes).toEqual(sharedSetup().keyframes);
      expect(reload.session.state().shared).toBe(true);
    } finally {
      vi.useRealTimers();
    }
  });

  it('keeps an edit made just before the tab is left, for a reload of the older address', () => {
    vi.useFakeTimers();
    try {
      const tabStorage = memoryStorage();
      const win = { addEventListener() {} };
      const first = openPage({ href: linkTo(sharedSetup()), tabStorage, win });
      const loaded = first.location.href;
      first.app.setScheme('log-exp');
      // Left within ADDRESS_DELAY: the reload asks for the address as it was at load.
      first.session.onPageHide();
      expect(first.location.href).not.toBe(loaded);
      const reload = openPage({ href: loaded, tabStorage, win });
      expect(reload.app.scheme).toBe('log-exp');
      expect(reload.session.state().shared).toBe(true);
      expect(reload.location.href).toBe(first.location.href);
      // Kept for that one reload only, and never for another link.
      expect(openPage({ href: loaded, tabStorage, win }).app.scheme).toBe(sharedSetup().scheme);
      first.session.onPageHide();
      const other = { ...sharedSetup(), levels: 1 };
      expect(openPage({ href: linkTo(other), tabStorage, win }).app.getSnapshot()).toEqual(other);
    } finally {
      vi.useRealTimers();
    }
  });

  it('opens an old ?state= link and writes the address in the fragment form', () => {
    const code = toBase64Url(serializeState(sharedSetup()));
    const { app, location, session } = openPage({ href: `${PAGE}?state=${code}&lang=en` });
    expect(app.getSnapshot()).toEqual(sharedSetup());
    expect(session.state().shared).toBe(true);
    expect(location.href).toBe(linkFor(sharedSetup(), `${PAGE}?lang=en`));
    expect(new URL(location.href).searchParams.has('state')).toBe(false);
  });

  it('opens a #state= fragment given to the open page as a link, keeping the user’s save', () => {
    const mine = serializeState(mySetup());
    const storage = memoryStorage({ [STORAGE_KEY]: mine });
    const { app, session, location, status } = openPage({ href: `${PAGE}#near-pi`, storage });
    location.href = linkTo(sharedSetup());
    session.onHashChange();
    expect(app.getSnapshot()).toEqual(sharedSetup());
    expect(app.canUndo).toBe(false);
    expect(session.state().shared).toBe(true);
    expect(status.messages.at(-1)[1]).toMatch(/^Opened the setup shared in the link\./);
    expect(storage.items.get(STORAGE_KEY)).toBe(mine);
    // A bad one is refused and leaves the address.
    location.href = `${PAGE}#state=abc$`;
    session.onHashChange();
    expect(status.messages.at(-1)).toEqual([
      'error',
      'This link could not be opened: The link is damaged: its state part has characters or a length base64 cannot have. Nothing was changed.', // prettier-ignore
    ]);
    expect(app.getSnapshot()).toEqual(sharedSetup());
    expect(location.href).toBe(linkTo(sharedSetup()));
  });

  it('puts the shared setup back in the address after a jump to a section', () => {
    vi.useFakeTimers();
    try {
      const { app, session, location, status } = openPage({ href: linkTo(sharedSetup()) });
      app.updateKeyframe(0, { position: [0.25, 0, 0] });
      vi.advanceTimersByTime(ADDRESS_DELAY + 1);
      const edited = location.href;
      location.href = `${PAGE}#near-pi`;
      session.onHashChange();
      vi.advanceTimersByTime(ADDRESS_DELAY + 1);
      expect(location.href).toBe(edited);
      // Back to that address: the setup shown already, so nothing happens (its undo stays).
      const said = status.messages.length;
      session.onHashChange();
      expect(status.messages).toHaveLength(said);
      expect(app.canUndo).toBe(true);
    } finally {
      vi.useRealTimers();
    }
  });

  it('becomes the user’s own with “Keep it”, edits included, and is saved from then on', async () => {
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(mySetup()) });
    const { app, session, location } = openPage({ href: linkTo(sharedSetup()), storage });
    app.setScheme('log-exp');
    session.keep();
    expect(session.state().shared).toBe(false);
    expect(location.href).toBe(PAGE);
    expect(saved(storage)).toEqual({ ...sharedSetup(), scheme: 'log-exp' });
    app.setLevels(5);
    await settle();
    expect(saved(storage).levels).toBe(5);
  });

  it('goes back to the user’s own setup with “Back to my setup”', () => {
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(mySetup()) });
    const { app, session, location, status } = openPage({ href: linkTo(sharedSetup()), storage });
    session.backToMine();
    expect(app.getSnapshot()).toEqual(mySetup());
    expect(location.href).toBe(PAGE);
    expect(session.state().shared).toBe(false);
    expect(status.messages.at(-1)).toEqual(['info', 'Back to your own setup.']);
  });

  it('goes back to the page’s starting setup when the user had saved none', () => {
    const { app, session, storage } = openPage({ href: linkTo(sharedSetup()) });
    session.backToMine();
    expect(app.getSnapshot()).toEqual(createStore().getSnapshot());
    expect(storage.items.has(STORAGE_KEY)).toBe(false);
  });
});

describe('an unreadable save', () => {
  it('is kept under the backup key and never overwritten by later changes', async () => {
    const storage = memoryStorage({ [STORAGE_KEY]: DAMAGED });
    const { app, session } = openPage({ storage });
    expect(app.getSnapshot()).toEqual(createStore().getSnapshot());
    const { unreadable } = session.state();
    expect(unreadable.kept).toBe(true);
    expect(unreadable.reason).toMatch(/^The setup saved in this browser is not valid JSON/);
    app.setLevels(2);
    await settle();
    expect(storage.items.get(BACKUP_KEY)).toBe(DAMAGED);
    expect(saved(storage).levels).toBe(2);
    expect(session.unreadableText()).toBe(DAMAGED);
  });

  it('is offered again on the next visit, until the user discards it', () => {
    const storage = memoryStorage({ [STORAGE_KEY]: DAMAGED });
    openPage({ storage });
    const again = openPage({ storage });
    expect(again.session.state().unreadable).not.toBe(null);
    again.session.discard();
    expect(storage.items.has(BACKUP_KEY)).toBe(false);
    expect(openPage({ storage }).session.state().unreadable).toBe(null);
  });

  it('keeps a second, different unreadable save too, and shows, downloads and discards only it', async () => {
    const storage = memoryStorage({ [STORAGE_KEY]: DAMAGED, [BACKUP_KEY]: 'an older one' });
    const { app, session } = openPage({ storage });
    expect(session.state()).toMatchObject({ paused: false, unreadable: { kept: true, more: 1 } });
    expect(session.state().unreadable.reason).toMatch(/is not valid JSON/);
    expect(session.unreadableText()).toBe(DAMAGED);
    expect(storage.items.get(backupKey(2))).toBe(DAMAGED);
    app.setLevels(2);
    await settle();
    expect(saved(storage).levels).toBe(2);
    // Discard takes away the one shown; the older one is shown next, and stays.
    session.discard();
    expect(storage.items.has(backupKey(2))).toBe(false);
    expect(storage.items.get(BACKUP_KEY)).toBe('an older one');
    expect(session.unreadableText()).toBe('an older one');
    expect(session.state().unreadable).toMatchObject({ kept: true, more: 0 });
    expect(session.state().unreadable.reason).toMatch(/is not valid JSON/);
    session.discard();
    expect(session.state().unreadable).toBe(null);
    expect(storage.items.has(BACKUP_KEY)).toBe(false);
    expect(saved(storage).levels).toBe(2);
  });

  it('pauses saving while it cannot be kept aside, and then Discard removes only it', async () => {
    const full = Object.fromEntries(
      Array.from({ length: MAX_BACKUPS }, (_, i) => [backupKey(i + 1), `old ${i + 1}`]),
    );
    const storage = memoryStorage({ [STORAGE_KEY]: DAMAGED, ...full });
    const { app, session } = openPage({ storage });
    expect(session.state()).toMatchObject({ paused: true, unreadable: { kept: false } });
    expect(session.unreadableText()).toBe(DAMAGED);
    app.setLevels(2);
    await settle();
    expect(storage.items.get(STORAGE_KEY)).toBe(DAMAGED);
    session.discard();
    expect(saved(storage).levels).toBe(2);
    for (const [key, text] of Object.entries(full)) expect(storage.items.get(key)).toBe(text);
    expect(session.unreadableText()).toBe('old 1');
  });
});

describe('storage that refuses to save for a while', () => {
  it('says so once, and takes the error back once saving works again', async () => {
    const storage = memoryStorage();
    const setItem = storage.setItem;
    storage.setItem = () => {
      throw Object.assign(new Error('full'), { name: 'QuotaExceededError' });
    };
    const { app, status } = openPage({ storage });
    app.setLevels(2);
    await settle();
    app.setLevels(3);
    await settle();
    expect(status.messages).toEqual([
      [
        'error',
        'The setup could not be saved in this browser (QuotaExceededError). ' +
          'Use “Copy link” or “Export setup” to keep it.',
      ],
    ]);
    storage.setItem = setItem;
    app.setLevels(5);
    await settle();
    expect(saved(storage).levels).toBe(5);
    expect(status.messages.at(-1)).toEqual(['info', 'Your setup is saved in this browser again.']);
  });
});

describe('storage blocked', () => {
  it('lets the page work without saving, and the page’s note says so', async () => {
    const { app, session, status } = openPage({ storage: null });
    expect(session.state()).toMatchObject({ savingOff: true, shared: false });
    app.setLevels(2);
    await settle();
    expect(status.messages).toEqual([]);
    expect(SAVING_OFF).toMatch(/^Saving is off: .*\.$/);
  });

  it('treats storage whose reads throw as blocked', () => {
    const { session } = openPage({ storage: memoryStorage({}, { failOn: ['getItem'] }) });
    expect(session.state().savingOff).toBe(true);
  });

  it('still opens a shared link, and “Keep it” says that saving is off', () => {
    const { app, session, status } = openPage({ href: linkFor(sharedSetup(), PAGE), storage: null }); // prettier-ignore
    expect(app.getSnapshot()).toEqual(sharedSetup());
    session.keep();
    expect(status.messages.at(-1)[1]).toContain(SAVING_OFF);
  });
});

describe('two tabs', () => {
  let tabs;
  let storage;
  beforeEach(() => {
    storage = memoryStorage();
    tabs = sharedTabs(storage);
  });
  afterEach(() => vi.useRealTimers());

  const openTab = (href = PAGE) => {
    const win = tabs.open();
    return openPage({ href, storage: win.storage, win });
  };

  it('follow each other: a change in one shows in the other, and is not saved back', async () => {
    const a = openTab();
    const b = openTab();
    a.app.setScheme('linear');
    await settle();
    expect(b.app.scheme).toBe('linear');
    expect(b.status.messages.at(-1)[1]).toMatch(/changed in another tab/);
    b.app.updateKeyframe(0, { position: [1.5, 0, 0] });
    await settle();
    expect(a.app.keyframes[0].position).toEqual([1.5, 0, 0]);
    expect(saved(storage).keyframes[0].position).toEqual([1.5, 0, 0]);
  });

  it('keep undo within a tab: following another tab’s change is no step and clears the history', async () => {
    const a = openTab();
    const b = openTab();
    b.app.setLevels(2);
    b.app.updateKeyframe(1, { position: [0.5, 0.5, 0.5] });
    await settle();
    a.app.updateKeyframe(0, { position: [1.5, 0, 0] });
    await settle();
    expect(b.app.keyframes[0].position).toEqual([1.5, 0, 0]);
    expect(b.app.canUndo).toBe(false);
    expect(b.app.undo()).toBe(false);
    await settle();
    expect(a.app.keyframes[0].position).toEqual([1.5, 0, 0]);
    expect(saved(storage).keyframes[0].position).toEqual([1.5, 0, 0]);
    // The tab that made the edit can still take it back, and the other follows.
    expect(a.app.undo()).toBe(true);
    await settle();
    expect(b.app.keyframes[0].position).toEqual(createStore().keyframes[0].position);
  });

  it('end a drag whose keyframe another tab deleted, without a step', async () => {
    const a = openTab();
    const b = openTab();
    const last = a.app.keyframeCount - 1;
    a.app.beginGesture();
    a.app.updateKeyframe(last, { position: [1, 1, 1] });
    await settle();
    b.app.deleteKeyframe(last);
    await settle();
    expect(a.app.keyframeCount).toBe(last);
    expect(a.app.inGesture).toBe(false);
    a.app.endGesture();
    expect(a.app.canUndo).toBe(false);
  });

  it('leave a tab showing a shared setup alone, and “Back to my setup” takes the latest', async () => {
    const a = openTab();
    const shared = openTab(linkFor(sharedSetup(), PAGE));
    a.app.setScheme('linear');
    await settle();
    expect(shared.app.scheme).toBe(sharedSetup().scheme);
    shared.session.backToMine();
    expect(shared.app.scheme).toBe('linear');
  });

  it('hide the unreadable-save banner in every tab once one discards it', () => {
    storage.items.set(STORAGE_KEY, DAMAGED);
    const a = openTab();
    const b = openTab();
    expect(b.session.state().unreadable).not.toBe(null);
    a.session.discard();
    expect(b.session.state().unreadable).toBe(null);
  });

  it('keep an unreadable text written by another tab aside instead of applying it', () => {
    const a = openTab();
    const before = a.app.getSnapshot();
    const other = tabs.open();
    other.storage.setItem(STORAGE_KEY, DAMAGED);
    expect(a.app.getSnapshot()).toEqual(before);
    expect(a.session.state().unreadable.kept).toBe(true);
    expect(storage.items.get(BACKUP_KEY)).toBe(DAMAGED);
  });
});

describe('what held', () => {
  it('refuses a tampered link and keeps the saved setup', () => {
    const bad = sharedSetup();
    bad.keyframes[0].rotation[0] = 2;
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(mySetup()) });
    const href = `${PAGE}?state=${toBase64Url(serializeState(bad))}`;
    const { app, status } = openPage({ href, storage });
    expect(app.getSnapshot()).toEqual(mySetup());
    expect(status.messages[0][1]).toMatch(
      /^This link could not be opened: Keyframe 1: the matrix is not a rotation .*\. Nothing was changed\.$/,
    );
  });
});
