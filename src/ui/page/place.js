// The reader's place across a reload of the page or a return to it (back/forward). The
// write-up's code arrives after the first paint and its far sections hold estimated heights
// (content-visibility: auto in src/styles/page.css), and the sketch's controls are made after
// that paint too, so the scrollY the browser puts back is somewhere else, often sections away
// on a phone. When the page is left (pagehide, or the tab hidden: a phone may discard it), the
// part of the page at the top of the view, the block of it there and their offsets are kept
// in the tab's sessionStorage, and the browser is told not to restore the scroll itself
// (history.scrollRestoration, kept with the history entry); the next load of that address,
// once the part is in and what is above it laid out for good, puts the block back at its
// offset. The top of the page is left to the browser, which keeps it.
import { withoutLink } from '../../state/links.js';
import { holdInView, READER_INPUT, restoring, SETTLE } from './jumps.js';

/** The tab's sessionStorage key of the reader's place when they left the page. */
export const PLACE_KEY = 'pose-interpolation:reading-place';

/** The parts of the page a place is taken in, in the page's order (index.html, page.js). */
const PARTS = [
  '#site-header',
  '#saved-work',
  '#app',
  '#share',
  '#live',
  '#contents',
  '#writeup .writeup-section',
  '#self-check',
  '#record',
  '#site-footer',
].join(', ');

/**
 * @typedef {{ href: string, part: string, partOffset: number, child: number, offset: number }}
 *   Place the page at `href` (without a shared setup's `#state=`, whose edits change the
 *   address) had part `part` (an id) `partOffset` px from the top of the view, and its element
 *   child number `child` (-1: none) `offset` px from it
 */

/**
 * The index of the first of `boxes` (top and bottom in the view, in the page's order) that
 * reaches below the top of the view, skipping empty ones; -1 when none does.
 * @param {{ top: number, bottom: number }[]} boxes
 */
export function firstAtTop(boxes) {
  return boxes.findIndex((box) => box.bottom > 0 && box.bottom > box.top);
}

/**
 * The place stored as `text` when it is one for the address `href`, or null (none, another
 * address's, or not a place).
 * @param {string | null} text
 * @param {string} href
 * @returns {Place | null}
 */
export function placeFor(text, href) {
  let place;
  try {
    place = JSON.parse(text ?? 'null');
  } catch {
    return null;
  }
  const valid =
    place !== null &&
    typeof place === 'object' &&
    place.href === href &&
    typeof place.part === 'string' &&
    place.part !== '' &&
    Number.isInteger(place.child) &&
    place.child >= -1 &&
    Number.isFinite(place.offset) &&
    Number.isFinite(place.partOffset);
  return valid ? place : null;
}

/**
 * Where the reader is in `doc`: the part at the top of the view and its child there, or null
 * when there is none.
 * @param {Document} doc
 * @param {string} href
 * @returns {Place | null}
 */
function placeIn(doc, href) {
  const parts = Array.from(doc.querySelectorAll(PARTS));
  const part = parts[firstAtTop(parts.map((p) => p.getBoundingClientRect()))];
  if (!part?.id) return null;
  const partOffset = part.getBoundingClientRect().top;
  const children = Array.from(part.children);
  // A part that begins below the top of the view is put back by its own top.
  const child = partOffset > 0 ? -1 : firstAtTop(children.map((c) => c.getBoundingClientRect()));
  const offset = child >= 0 ? children[child].getBoundingClientRect().top : partOffset;
  return { href, part: part.id, partOffset, child, offset };
}

/**
 * The tab's sessionStorage key of the place of the page's history entry: one place an entry, so
 * that going back to an earlier visit of the same address finds that visit's place, not the
 * last one's. The entry's id is kept in its history state (a shared setup's address changes
 * keep it: src/ui/sharing/session.js replaces the address with the same state). Without
 * history states, one place a tab (PLACE_KEY).
 * @param {Window} win
 */
function placeKey(win) {
  const history = win.history;
  if (typeof history?.replaceState !== 'function') return PLACE_KEY;
  const state = history.state !== null && typeof history.state === 'object' ? history.state : {};
  let id = state.readingPlace;
  if (typeof id !== 'string' || !/^[a-z0-9]{1,32}$/.test(id)) {
    id = `${Date.now().toString(36)}${Math.random().toString(36).slice(2, 8)}`;
    try {
      history.replaceState({ ...state, readingPlace: id }, '');
    } catch {
      return PLACE_KEY;
    }
  }
  return `${PLACE_KEY}:${id}`;
}

/**
 * The address the page was loaded at, without a shared setup (the address bar may have
 * changed since: a shared setup's edits, src/ui/sharing/session.js).
 * @param {Window} win
 */
function loadedAt(win) {
  const navigation = win.performance?.getEntriesByType?.('navigation')[0];
  return withoutLink(navigation?.name || win.location.href);
}

/**
 * Keeps the reader's place when the page is left, but for the top of the page, and puts it
 * back on a reload or a return: `arrived(part)`, called once a part of `root` (the write-up)
 * is in, goes to the place when `part` holds its part or comes after it, unless the reader
 * has scrolled, pressed or focused anything meanwhile, and holds it there while the page
 * settles; `allIn()` says the write-up is all in, from when a place is kept (before, the parts
 * are not where they will be). `renderAll` renders every section for good (jumps.js), so that
 * the write-up above a place in it or below it has its real height.
 * @param {HTMLElement} root
 * @param {{ tabStorage: Storage | null, renderAll: () => void, doc?: Document, win?: Window }} options
 */
export function returnToPlace(root, { tabStorage, renderAll, doc = document, win = window }) {
  const key = placeKey(win);
  const read = () => {
    try {
      return tabStorage?.getItem(key) ?? null;
    } catch {
      return null;
    }
  };
  const kept = restoring(win) ? read() : null;
  const wanted = placeFor(kept, loadedAt(win));
  // With the browser's own restoration off, any scroll before the place is there is the reader's.
  const manual = win.history?.scrollRestoration === 'manual';
  let pending = Boolean(wanted);
  let landed = false;
  let ready = false;
  const stop = () => {
    pending = false;
    for (const type of READER_INPUT) win.removeEventListener(type, stop, true);
  };
  if (pending) for (const type of READER_INPUT) win.addEventListener(type, stop, { capture: true, passive: true }); // prettier-ignore

  // The place as of the last frame the page was scrolled in: while the page is being left,
  // before pagehide, Chromium may have scrolled it (145 px up on a phone, in the sketch's
  // controls).
  /** @type {Place | null} */
  let latest = null;
  const note = () => {
    latest = ready && win.scrollY > 0 ? placeIn(doc, withoutLink(win.location.href)) : null;
  };
  let queued = false;
  win.addEventListener(
    'scroll',
    () => {
      if (queued) return;
      queued = true;
      win.requestAnimationFrame(() => {
        queued = false;
        note();
      });
    },
    { passive: true },
  );

  const leave = () => {
    // The place is not reached yet, or the write-up around it not all in: the one kept
    // stays, for the next load.
    if (!ready && (pending || landed)) return;
    const place = latest && { ...latest, href: withoutLink(win.location.href) };
    let stored = false;
    try {
      if (place) tabStorage?.setItem(key, JSON.stringify(place));
      else tabStorage?.removeItem(key);
      stored = Boolean(place && tabStorage);
    } catch {
      // Without the tab's storage the browser restores the scroll as it can; an older place
      // kept would be taken for this one.
      try {
        tabStorage?.removeItem(key);
      } catch {
        // (Storage blocked: nothing is read either.)
      }
    }
    try {
      win.history.scrollRestoration = stored ? 'manual' : 'auto';
    } catch {
      // (A browser without the setting restores the scroll itself.)
    }
  };
  win.addEventListener('pagehide', leave);
  doc.addEventListener('visibilitychange', () => {
    if (doc.visibilityState === 'hidden') leave();
  });

  return {
    arrived(/** @type {Element} */ part) {
      if (!pending || !wanted) return;
      const held = doc.getElementById(wanted.part);
      // Node.DOCUMENT_POSITION_PRECEDING: the part is above `part`, in already.
      const above = (/** @type {Element} */ of) => Boolean(held && of.compareDocumentPosition(held) & 2); // prettier-ignore
      if (!held || !(part.contains(held) || above(part))) return;
      stop();
      const focused = doc.activeElement && doc.activeElement !== doc.body;
      if ((manual && win.scrollY > 0) || focused) return;
      landed = true;
      if (!above(root)) renderAll();
      /** How far (px) the place's block is below where it was, or null when it has no box. */
      const off = () => {
        const element = doc.getElementById(wanted.part);
        const shown = (/** @type {Element | undefined} */ e) => e && e.getClientRects().length > 0; // prettier-ignore
        if (!element || !shown(element)) return null;
        const child = wanted.child >= 0 ? element.children[wanted.child] : undefined;
        // A block without a box now (the layout changed since): the part's own top.
        if (child && shown(child)) return child.getBoundingClientRect().top - wanted.offset;
        return element.getBoundingClientRect().top - wanted.partOffset;
      };
      /** The scroll this code made last. */
      let ownScroll = win.scrollY;
      const keep = () => {
        const delta = off();
        if (delta !== null && Math.abs(delta) >= 0.5) win.scrollBy({ top: delta, behavior: 'instant' }); // prettier-ignore
        ownScroll = win.scrollY;
      };
      keep();
      const release = holdInView(keep, doc.body.children, win);
      // A scroll this code did not make that moves the block (find in page, the scroll bar,
      // a screen reader; the browser's scroll anchoring keeps it still) is the reader's.
      const moved = () => {
        const delta = off();
        if (Math.abs(win.scrollY - ownScroll) < 1 || delta === null || Math.abs(delta) < 2) return;
        release();
        win.removeEventListener('scroll', moved);
      };
      win.addEventListener('scroll', moved, { passive: true });
      setTimeout(() => win.removeEventListener('scroll', moved), SETTLE);
    },
    allIn() {
      ready = true;
      note();
    },
  };
}
