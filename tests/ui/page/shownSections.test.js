import { describe, expect, it } from 'vitest';
import { watchShownSections } from '../../../src/ui/page/shownSections.js';

/** A section (or any element) whose `closest` finds `section`, and whose class list is `classes`. */
const element = (section, classes = []) => ({
  closest: () => section,
  classList: { contains: (c) => classes.includes(c) },
});

/** An article (an event target) and a window whose CSS supports content-visibility or not. */
function fakeArticle({ skips = true, saysSo = true } = {}) {
  const article = new EventTarget();
  if (saysSo) article.oncontentvisibilityautostatechange = null;
  const win = { CSS: { supports: (p, v) => skips && p === 'content-visibility' && v === 'auto' } };
  const calls = [];
  const shown = watchShownSections(article, { onShown: (s) => calls.push(s), win });
  /** The browser finds `section` near (skipped false) or far. */
  const state = (section, skipped) => {
    const event = new Event('contentvisibilityautostatechange');
    Object.defineProperty(event, 'target', { value: section });
    Object.defineProperty(event, 'skipped', { value: skipped });
    article.dispatchEvent(event);
  };
  return { shown, calls, state };
}

describe('watchShownSections', () => {
  it('takes a section as skipped until the browser finds it near, then says so once', () => {
    const { shown, calls, state } = fakeArticle();
    const section = element(null, ['writeup-section']);
    const figure = element(section);
    expect(shown.isShown(figure)).toBe(false);
    state(section, false);
    expect(shown.isShown(figure)).toBe(true);
    expect(calls).toEqual([section]);
  });

  it('takes a section found far again as skipped, and says nothing for it', () => {
    const { shown, calls, state } = fakeArticle();
    const section = element(null, ['writeup-section']);
    state(section, false);
    state(section, true);
    expect(shown.isShown(element(section))).toBe(false);
    expect(calls).toEqual([section]);
  });

  it('counts an element outside every part as shown (the toolbar)', () => {
    const { shown } = fakeArticle();
    expect(shown.isShown(element(null))).toBe(true);
  });

  it('takes the live views as a part: skipped until the browser finds them near', () => {
    const { shown, calls, state } = fakeArticle();
    const live = element(null, ['live']);
    const plot = element(live);
    expect(shown.isShown(plot)).toBe(false);
    state(live, false);
    expect(shown.isShown(plot)).toBe(true);
    expect(calls).toEqual([live]);
  });

  it('ignores the events of elements that are not sections', () => {
    const { shown, calls, state } = fakeArticle();
    const section = element(null, ['writeup-section']);
    state(element(null, ['math-display']), false);
    expect(calls).toEqual([]);
    expect(shown.isShown(element(section))).toBe(false);
  });

  it('renders every section after showAll, which says so once with null', () => {
    const { shown, calls } = fakeArticle();
    const section = element(null, ['writeup-section']);
    shown.showAll();
    shown.showAll();
    expect(shown.isShown(element(section))).toBe(true);
    expect(calls).toEqual([null]);
  });

  it.each([
    ['does not support content-visibility', { skips: false }],
    ['does not say when a section is skipped', { saysSo: false }],
  ])('counts every section as shown in a browser that %s', (_, browser) => {
    const { shown, calls } = fakeArticle(browser);
    expect(shown.isShown(element(element(null, ['writeup-section'])))).toBe(true);
    expect(calls).toEqual([]);
  });
});
