// Which parts of the write-up the browser renders: its sections and the live views above
// them. A part far from the viewport is skipped (content-visibility: auto in
// src/styles/page.css), and a figure in it is brought up to date when the part nears the
// viewport, not before: drawing it while skipped has the browser compute the style of the
// whole part at once (a canvas's font, a plot's size), a long task a section on a phone-class
// CPU (docs/benchmarks.json: longTasks.page.longest), for a figure no one sees yet. The live
// views are two screens below a phone's first one: made at load, their plots and φ-ball were
// three of the page's long tasks after its first paint in Lighthouse's mobile audit
// (bench/lighthouse.js).

/** The classes of the parts (and PART_SELECTOR, a selector of any of them): the write-up's sections (build/writeup.js), the live views (page.js). */
const PARTS = ['writeup-section', 'live'];
export const PART_SELECTOR = PARTS.map((c) => `.${c}`).join(', ');

/**
 * @typedef {object} ShownSections
 * @property {(element: Element) => boolean} isShown whether `element` is rendered: outside
 *   every part, in a part near the viewport, or once every part is rendered
 * @property {() => void} showAll every part is rendered from now on (an in-page jump, the
 *   browser without the skipping); calls onShown(null)
 */

/**
 * Follows the parts in `root` (the sections, the live views) as the browser finds them near
 * or far (`contentvisibilityautostatechange`, heard from before the parts go in). A part is
 * taken as skipped until the browser says otherwise, and `onShown(part)` is called when it
 * is found near. A browser that does not skip parts, or does not say so, renders them all.
 * @param {HTMLElement} root
 * @param {{ onShown: (section: Element | null) => void,
 *   win?: { CSS?: { supports?: (property: string, value: string) => boolean } } }} options
 * @returns {ShownSections}
 */
export function watchShownSections(root, { onShown, win = globalThis }) {
  /** @type {WeakSet<Element>} */
  const shown = new WeakSet();
  const skips =
    win.CSS?.supports?.('content-visibility', 'auto') === true &&
    'oncontentvisibilityautostatechange' in root;
  let all = !skips;
  root.addEventListener(
    'contentvisibilityautostatechange',
    (event) => {
      const section = /** @type {Element} */ (event.target);
      if (!PARTS.some((c) => section.classList?.contains(c))) return;
      // A ContentVisibilityAutoStateChangeEvent: `skipped` says whether the browser skips it.
      if (/** @type {Event & { skipped?: boolean }} */ (event).skipped) {
        shown.delete(section);
        return;
      }
      shown.add(section);
      if (!all) onShown(section);
    },
    true,
  );
  return {
    isShown(element) {
      const part = element.closest(PART_SELECTOR);
      return all || !part || shown.has(part);
    },
    showAll() {
      if (all) return;
      all = true;
      onShown(null);
    },
  };
}
