import { describe, expect, it } from 'vitest';
import { renderSectionsBeforeJumps } from '../../../src/ui/page/jumps.js';

/**
 * A write-up, its document (with elements by id) and its window, as plain event targets. The
 * page is opened at `hash`; the elements `ids` are in it from the start (those of `below` after
 * the write-up), the others come with `arrive(...)`.
 */
function fakePage(
  ids = [],
  onRenderAll = undefined,
  { hash: opened = '', scrollY = 0, below = [], inRoot = [], navigation = 'navigate' } = {},
) {
  const classes = new Set();
  const scrolled = [];
  const elements = new Map();
  const add = (id) => {
    if (!elements.has(id)) elements.set(id, { id, scrollIntoView: () => scrolled.push(id) });
  };
  for (const id of [...ids, ...below, ...inRoot]) add(id);
  const root = {
    classList: { add: (c) => classes.add(c) },
    compareDocumentPosition: (e) => (below.includes(e.id) ? 4 : 2),
    contains: (e) => inRoot.includes(e.id),
  };
  const doc = Object.assign(new EventTarget(), { getElementById: (id) => elements.get(id) ?? null }); // prettier-ignore
  const win = Object.assign(new EventTarget(), {
    location: { hash: opened },
    scrollY,
    performance: { getEntriesByType: () => [{ type: navigation }] },
  });
  const jumps = renderSectionsBeforeJumps(root, { doc, win, onRenderAll });
  /** A part of the page that holds the elements `held` arrives (they are in from now on). */
  const arrive = (...held) => {
    held.forEach(add);
    jumps.arrived({ contains: (e) => held.some((id) => elements.get(id) === e) });
  };
  /** Dispatches a click whose target has `closest` answer `link`. */
  const click = (link) => {
    const event = new Event('click');
    Object.defineProperty(event, 'target', { value: { closest: () => link } });
    doc.dispatchEvent(event);
  };
  const hash = (value) => {
    win.location.hash = value;
    win.dispatchEvent(new Event('hashchange'));
  };
  return { rendered: () => classes.has('sections-rendered'), scrolled, click, hash, arrive, win };
}

describe('renderSectionsBeforeJumps', () => {
  it('renders every section when an in-page link is followed, and not for other clicks', () => {
    const page = fakePage();
    page.click(null);
    expect(page.rendered()).toBe(false);
    page.click({ href: '#direct-r' });
    expect(page.rendered()).toBe(true);
    expect(page.scrolled).toEqual([]);
  });

  it('renders every section for a new #fragment, then scrolls to its target again', () => {
    const page = fakePage(['near-pi']);
    page.hash('#near-pi');
    expect(page.rendered()).toBe(true);
    expect(page.scrolled).toEqual(['near-pi']);
  });

  it('decodes a %-encoded fragment', () => {
    const page = fakePage(['θ-notes']);
    page.hash(`#${encodeURIComponent('θ-notes')}`);
    expect(page.scrolled).toEqual(['θ-notes']);
  });

  it('takes a fragment that is not valid %-encoding as written, and does not throw', () => {
    const page = fakePage(['%E0%A4%A']);
    expect(() => page.hash('#%E0%A4%A')).not.toThrow();
    expect(page.rendered()).toBe(true);
    expect(page.scrolled).toEqual(['%E0%A4%A']);
  });

  it('takes a #state= fragment (a shared setup) for no jump, even with an element of that id', () => {
    const page = fakePage(['state=abc']);
    page.hash('#state=abc');
    expect(page.rendered()).toBe(false);
    expect(page.scrolled).toEqual([]);
    page.hash('#near-pi');
    expect(page.rendered()).toBe(true);
  });

  it('scrolls nowhere for an empty fragment or one that names nothing', () => {
    const empty = fakePage(['']);
    empty.hash('#');
    expect(empty.rendered()).toBe(true);
    expect(empty.scrolled).toEqual([]);
    const unknown = fakePage();
    unknown.hash('#nowhere');
    expect(unknown.scrolled).toEqual([]);
  });

  it('does its work once: later jumps are left to the browser', () => {
    const page = fakePage(['problem', 'smoother']);
    page.hash('#problem');
    page.hash('#smoother');
    page.click({ href: '#smoother' });
    expect(page.scrolled).toEqual(['problem']);
  });

  it('says once that every section is rendered (the figures of skipped sections then update)', () => {
    let said = 0;
    const page = fakePage(['problem'], () => said++);
    page.click({ href: '#problem' });
    page.hash('#problem');
    expect(said).toBe(1);
  });

  it('goes to the opened address’s target once the section holding it arrives, and once only', () => {
    let said = 0;
    const page = fakePage([], () => said++, { hash: '#sigma' });
    page.arrive('problem');
    expect(page.scrolled).toEqual([]);
    expect(page.rendered()).toBe(false);
    page.arrive('smoothness', 'sigma');
    expect(page.scrolled).toEqual(['sigma']);
    expect(page.rendered()).toBe(true);
    page.arrive('smoothness', 'sigma');
    expect(page.scrolled).toEqual(['sigma']);
    expect(said).toBe(1);
  });

  it('goes to a target below the write-up once the write-up is in, not to one above it', () => {
    const page = fakePage([], undefined, { hash: '#self-check', below: ['self-check'], scrollY: 2666 }); // prettier-ignore
    page.arrive('self-check');
    expect(page.scrolled).toEqual(['self-check']);
    const above = fakePage(['app'], undefined, { hash: '#app' });
    above.arrive('app');
    expect(above.scrolled).toEqual([]);
    expect(above.rendered()).toBe(false);
  });

  it('goes to a target the write-up has already put in (the live views) when told it is in', () => {
    const page = fakePage([], undefined, { hash: '#live', inRoot: ['live'] });
    page.arrive('live');
    expect(page.scrolled).toEqual(['live']);
  });

  it('stays where a reader who scrolled before the section arrived is', () => {
    const page = fakePage([], undefined, { hash: '#smoothness' });
    page.win.scrollY = 400;
    page.arrive('smoothness');
    page.win.scrollY = 0;
    page.arrive('smoothness');
    expect(page.scrolled).toEqual([]);
    expect(page.rendered()).toBe(false);
    const before = fakePage([], undefined, { hash: '#smoothness', scrollY: 300 });
    before.arrive('smoothness');
    expect(before.scrolled).toEqual([]);
  });

  it('stays where a reader who pressed a key or turned the wheel is, wherever the target', () => {
    for (const type of ['wheel', 'keydown', 'touchstart', 'pointerdown']) {
      const page = fakePage([], undefined, { hash: '#self-check', below: ['self-check'] });
      page.win.dispatchEvent(new Event(type));
      page.arrive('self-check');
      expect(page.scrolled).toEqual([]);
    }
  });

  it('leaves a reload or a return to the browser, which puts the reader back', () => {
    for (const navigation of ['reload', 'back_forward']) {
      const page = fakePage([], undefined, { hash: '#smoothness', navigation });
      page.arrive('smoothness');
      expect(page.scrolled).toEqual([]);
    }
  });

  it('jumps nowhere on arrival when opened at no fragment or at a shared setup', () => {
    for (const hash of ['', '#state=abc']) {
      const page = fakePage([], undefined, { hash });
      page.arrive('state=abc');
      expect(page.scrolled).toEqual([]);
    }
  });
});
