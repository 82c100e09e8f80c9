import { describe, expect, it } from 'vitest';
import { PLACE_KEY, firstAtTop, placeFor, returnToPlace } from '../../../src/ui/page/place.js';

const HREF = 'https://example.org/page/';

/** A part of the page that has arrived holding `held` (fake elements). */
const holding = (...held) =>
  /** @type {any} */ ({
    contains: (e) => held.includes(e),
    compareDocumentPosition: (e) => (held.includes(e) ? 20 : 4),
  });
/** A part of the page that has arrived below `above` (fake elements). */
const below = (...above) =>
  /** @type {any} */ ({
    contains: () => false,
    compareDocumentPosition: (e) => (above.includes(e) ? 2 : 4),
  });

describe('firstAtTop', () => {
  it('is the first box that reaches below the top of the view', () => {
    expect(firstAtTop([{ top: -900, bottom: -100 }, { top: -100, bottom: 300 }, { top: 300, bottom: 900 }])).toBe(1); // prettier-ignore
  });
  it('is a box that begins below the top when the top falls between two boxes', () => {
    expect(
      firstAtTop([
        { top: -500, bottom: -10 },
        { top: 20, bottom: 400 },
      ]),
    ).toBe(1);
  });
  it('takes a box ending exactly at the top as above it', () => {
    expect(
      firstAtTop([
        { top: -50, bottom: 0 },
        { top: 0, bottom: 50 },
      ]),
    ).toBe(1);
  });
  it('skips empty boxes (an element not shown)', () => {
    expect(
      firstAtTop([
        { top: 40, bottom: 40 },
        { top: -10, bottom: 200 },
      ]),
    ).toBe(1);
  });
  it('is -1 when every box is above the view, or there is none', () => {
    expect(firstAtTop([{ top: -90, bottom: -10 }])).toBe(-1);
    expect(firstAtTop([])).toBe(-1);
  });
});

describe('placeFor', () => {
  const place = { href: HREF, part: 'smoothness', partOffset: -800, child: 3, offset: -12.5 };
  it('is the place kept for the same address', () => {
    expect(placeFor(JSON.stringify(place), HREF)).toEqual(place);
  });
  it('is null for a place kept for another address', () => {
    expect(placeFor(JSON.stringify(place), `${HREF}#state=abc`)).toBeNull();
  });
  it('is null for no text, text that is not JSON, or JSON that is not a place', () => {
    expect(placeFor(null, HREF)).toBeNull();
    expect(placeFor('{"href":', HREF)).toBeNull();
    expect(placeFor('null', HREF)).toBeNull();
    expect(placeFor('[1, 2]', HREF)).toBeNull();
    for (const bad of [
      { part: '' },
      { child: 1.5 },
      { child: -2 },
      { offset: null },
      { partOffset: 'x' },
    ]) {
      expect(placeFor(JSON.stringify({ ...place, ...bad }), HREF), JSON.stringify(bad)).toBeNull();
    }
  });
  it('takes child -1 (the part itself)', () => {
    expect(placeFor(JSON.stringify({ ...place, child: -1 }), HREF)?.child).toBe(-1);
  });
});

/** A fake element: `top` and `height` in the view, children (fake elements), inside the write-up or not. */
function box(id, top, height, children = [], { inRoot = true } = {}) {
  return {
    id,
    inRoot,
    top,
    children,
    getBoundingClientRect() {
      return { top: this.top, bottom: this.top + height };
    },
    // A box of height 0 is one without a box (display: none).
    getClientRects() {
      return height > 0 ? [this.getBoundingClientRect()] : [];
    },
  };
}

/** A Storage in a Map; `blocked`: every call throws, as with site data blocked. */
function fakeStorage(entries = {}, { blocked = false } = {}) {
  const map = new Map(Object.entries(entries));
  const check = () => {
    if (blocked) throw new DOMException('blocked', 'SecurityError');
  };
  return {
    map,
    getItem: (key) => (check(), map.get(key) ?? null),
    setItem: (key, value) => (check(), map.set(key, String(value))),
    removeItem: (key) => (check(), map.delete(key)),
  };
}

/**
 * The page (a header above the write-up, a section in it with two blocks, the self-check
 * below), loaded by `navigation` with the browser's restoration `restoration`, and
 * returnToPlace started on it.
 */
function fakePage({
  kept = null,
  navigation = 'reload',
  restoration = 'manual',
  scrollY = 0,
  storage = fakeStorage(kept ? { [PLACE_KEY]: JSON.stringify(kept) } : {}),
  loadedAt = HREF,
  history = { scrollRestoration: restoration },
} = {}) {
  const blocks = [box('', 0, 400), box('', 400, 300)];
  const section = box('smoothness', 0, 700, blocks);
  const header = box('site-header', 0, 60, [], { inRoot: false });
  const elements = [header, section];
  const scrolled = [];
  let rendered = 0;
  const root = {
    contains: (e) => e.inRoot,
    compareDocumentPosition: (e) => (e.inRoot ? 20 : 2),
  };
  const doc = Object.assign(new EventTarget(), {
    body: { children: [] },
    activeElement: null,
    visibilityState: 'visible',
    getElementById: (id) => elements.find((e) => e.id === id) ?? null,
    querySelectorAll: () => elements,
  });
  doc.activeElement = doc.body;
  const win = Object.assign(new EventTarget(), {
    location: { href: HREF },
    history,
    scrollY,
    performance: { getEntriesByType: () => [{ type: navigation, name: loadedAt }] },
    // The frame after a scroll: at once.
    requestAnimationFrame: (fn) => fn(),
    scrollBy: ({ top }) => {
      scrolled.push(top);
      scroll(top);
    },
  });
  const place = returnToPlace(/** @type {any} */ (root), {
    tabStorage: /** @type {any} */ (storage),
    renderAll: () => rendered++,
    doc: /** @type {any} */ (doc),
    win: /** @type {any} */ (win),
  });
  /** Scrolls the page by `dy` (the reader); `quiet`: without a scroll event. */
  function scroll(dy, { quiet = false } = {}) {
    win.scrollY += dy;
    for (const e of [header, section, ...blocks]) e.top -= dy;
    if (!quiet) win.dispatchEvent(new Event('scroll'));
  }
  return { place, header, section, blocks, scrolled, rendered: () => rendered, storage, win, doc, scroll }; // prettier-ignore
}

const kept = { href: HREF, part: 'smoothness', partOffset: -900, child: 1, offset: -25 };

describe('returnToPlace', () => {
  it('puts the block back at its offset once its part is in, the sections rendered for good', () => {
    const page = fakePage({ kept });
    page.place.arrived(holding());
    expect(page.scrolled).toEqual([]);
    page.place.arrived(holding(page.section));
    expect(page.rendered()).toBe(1);
    expect(page.blocks[1].top).toBe(-25);
    // Once: a later part does not move the reader again.
    page.scroll(500);
    page.place.arrived(holding(page.header, page.section));
    expect(page.scrolled).toHaveLength(1);
  });

  it('puts the part back by its own offset when the block is not there', () => {
    const page = fakePage({ kept: { ...kept, child: 7 } });
    page.place.arrived(holding(page.header, page.section));
    expect(page.section.top).toBe(-900);
  });

  it('puts the part back by its own offset when the block has no box now (the layout changed)', () => {
    const page = fakePage({ kept });
    page.blocks[1].getClientRects = () => [];
    page.place.arrived(holding(page.header, page.section));
    expect(page.section.top).toBe(-900);
  });

  it('keeps a place for each history entry: an earlier visit of the address finds its own', () => {
    /** A history entry whose state holds `id` (or none yet). */
    const entry = (id) => ({
      scrollRestoration: 'manual',
      state: id ? { readingPlace: id } : null,
      replaceState(state) {
        this.state = state;
      },
    });
    const later = { ...kept, child: 0, offset: -10 };
    const storage = () =>
      fakeStorage({ [`${PLACE_KEY}:first`]: JSON.stringify(kept), [`${PLACE_KEY}:second`]: JSON.stringify(later) }); // prettier-ignore
    const first = fakePage({ storage: storage(), history: entry('first') });
    first.place.arrived(holding(first.header, first.section));
    expect(first.blocks[1].top).toBe(-25);
    const second = fakePage({ storage: storage(), history: entry('second') });
    second.place.arrived(holding(second.header, second.section));
    expect(second.blocks[0].top).toBe(-10);
    // An entry without an id is given one, kept in its state with what it held.
    const fresh = entry(null);
    fresh.state = { other: 1 };
    fakePage({ storage: storage(), history: fresh });
    expect(fresh.state).toEqual({ other: 1, readingPlace: expect.stringMatching(/^[a-z0-9]+$/) });
  });

  it('drops the place kept before when the tab’s storage refuses the new one', () => {
    const storage = fakeStorage({ [PLACE_KEY]: JSON.stringify(kept) });
    storage.setItem = () => {
      throw new DOMException('full', 'QuotaExceededError');
    };
    const page = fakePage({ storage, navigation: 'navigate', restoration: 'auto' });
    page.place.allIn();
    page.scroll(300);
    page.win.dispatchEvent(new Event('pagehide'));
    expect(storage.map.has(PLACE_KEY)).toBe(false);
    expect(page.win.history.scrollRestoration).toBe('auto');
  });

  it('does nothing on a load that is not a reload or a return', () => {
    const page = fakePage({ kept, navigation: 'navigate' });
    page.place.arrived(holding(page.header, page.section));
    expect(page.scrolled).toEqual([]);
    expect(page.rendered()).toBe(0);
  });

  it('does nothing with a place kept for another address', () => {
    const page = fakePage({ kept: { ...kept, href: `${HREF}#smoother` } });
    page.place.arrived(holding(page.header, page.section));
    expect(page.scrolled).toEqual([]);
  });

  it.each(['wheel', 'touchstart', 'keydown', 'pointerdown'])(
    'leaves the reader where they are after a %s before the part is in',
    (type) => {
      const page = fakePage({ kept });
      page.win.dispatchEvent(new Event(type));
      page.place.arrived(holding(page.header, page.section));
      expect(page.scrolled).toEqual([]);
    },
  );

  it('leaves the reader where they are when they scrolled (the browser restoring nothing)', () => {
    const page = fakePage({ kept, scrollY: 40 });
    page.place.arrived(holding(page.header, page.section));
    expect(page.scrolled).toEqual([]);
  });

  it('goes to the place from where the browser put the reader when it restores the scroll itself', () => {
    const page = fakePage({ kept, scrollY: 2600, restoration: 'auto' });
    page.place.arrived(holding(page.header, page.section));
    expect(page.blocks[1].top).toBe(-25);
  });

  it('leaves the reader where they are when something of the page has the focus', () => {
    const page = fakePage({ kept });
    page.doc.activeElement = /** @type {any} */ ({ id: 'play' });
    page.place.arrived(holding(page.header, page.section));
    expect(page.scrolled).toEqual([]);
  });

  it('keeps the block at the top of the view and turns the browser’s restoration off when the page is left', () => {
    const page = fakePage({ navigation: 'navigate', restoration: 'auto' });
    page.place.allIn();
    page.scroll(500);
    page.win.dispatchEvent(new Event('pagehide'));
    expect(JSON.parse(page.storage.map.get(PLACE_KEY))).toEqual({
      href: HREF,
      part: 'smoothness',
      partOffset: -500,
      child: 1,
      offset: -100,
    });
    expect(page.win.history.scrollRestoration).toBe('manual');
  });

  it('keeps the place of the last frame scrolled, not one the page was moved to while being left', () => {
    const page = fakePage({ navigation: 'navigate' });
    page.place.allIn();
    page.scroll(500);
    page.scroll(-145, { quiet: true });
    page.win.dispatchEvent(new Event('pagehide'));
    expect(placeFor(page.storage.map.get(PLACE_KEY), HREF)).toMatchObject({ child: 1, offset: -100 }); // prettier-ignore
  });

  it('finds the place again at a shared setup’s address, edited since', () => {
    const page = fakePage({ kept, loadedAt: `${HREF}#state=v1.edited` });
    page.place.arrived(holding(page.section));
    expect(page.blocks[1].top).toBe(-25);
  });

  it('keeps the place when the tab is hidden', () => {
    const page = fakePage({ navigation: 'navigate' });
    page.place.allIn();
    page.scroll(100);
    page.doc.visibilityState = 'hidden';
    page.doc.dispatchEvent(new Event('visibilitychange'));
    expect(placeFor(page.storage.map.get(PLACE_KEY), HREF)?.child).toBe(0);
  });

  it('keeps the part itself when it begins below the top of the view', () => {
    const page = fakePage({ navigation: 'navigate' });
    page.place.allIn();
    page.scroll(100, { quiet: true });
    page.section.top = 30;
    page.win.dispatchEvent(new Event('scroll'));
    page.win.dispatchEvent(new Event('pagehide'));
    expect(placeFor(page.storage.map.get(PLACE_KEY), HREF)).toMatchObject({ child: -1, offset: 30 }); // prettier-ignore
  });

  it('leaves the top of the page to the browser', () => {
    const page = fakePage({ kept, navigation: 'navigate' });
    page.place.allIn();
    page.win.dispatchEvent(new Event('pagehide'));
    expect(page.storage.map.has(PLACE_KEY)).toBe(false);
    expect(page.win.history.scrollRestoration).toBe('auto');
  });

  it('puts a place above the write-up back once the write-up is in, its sections left as they are', () => {
    const left = fakePage({ navigation: 'navigate', restoration: 'auto' });
    left.place.allIn();
    left.scroll(20);
    left.win.dispatchEvent(new Event('pagehide'));
    const text = left.storage.map.get(PLACE_KEY);
    expect(placeFor(text, HREF)).toMatchObject({ part: 'site-header', child: -1, offset: -20 });

    const page = fakePage({ storage: fakeStorage({ [PLACE_KEY]: text }) });
    page.place.arrived(below(page.header));
    expect(page.header.top).toBe(-20);
    expect(page.rendered()).toBe(0);
  });

  it('keeps no place before the write-up is all in, and keeps the one still to be reached', () => {
    const fresh = fakePage({ kept, navigation: 'navigate' });
    fresh.scroll(300);
    fresh.win.dispatchEvent(new Event('pagehide'));
    expect(fresh.storage.map.has(PLACE_KEY)).toBe(false);
    expect(fresh.win.history.scrollRestoration).toBe('auto');

    const reloaded = fakePage({ kept });
    reloaded.win.dispatchEvent(new Event('pagehide'));
    expect(placeFor(reloaded.storage.map.get(PLACE_KEY), HREF)).toEqual(kept);
    expect(reloaded.win.history.scrollRestoration).toBe('manual');
  });

  it('never throws with the tab’s storage blocked, and leaves the scroll to the browser', () => {
    const page = fakePage({ storage: fakeStorage({}, { blocked: true }) });
    page.place.allIn();
    page.scroll(300);
    expect(() => page.win.dispatchEvent(new Event('pagehide'))).not.toThrow();
    expect(page.win.history.scrollRestoration).toBe('auto');
    expect(() => page.place.arrived(holding(page.header, page.section))).not.toThrow();
    expect(page.scrolled).toEqual([]);
  });

  it('never throws without the tab’s storage', () => {
    const page = fakePage({ storage: null });
    page.place.allIn();
    page.scroll(300);
    expect(() => page.win.dispatchEvent(new Event('pagehide'))).not.toThrow();
    expect(page.win.history.scrollRestoration).toBe('auto');
  });
});
