// Which of the write-up's sections the browser renders. A section far from the viewport is
// skipped (content-visibility: auto in src/styles/page.css), and a figure in it is brought up
// to date when the section nears the viewport, not before: drawing it while skipped has the
// browser compute the style of the whole section at once (a canvas's font, a plot's size),
// a long task a section on a phone-class CPU (docs/benchmarks.json: longTasks.page.longest),
// for a figure no one sees yet.

/** The class of the write-up's sections (build/writeup.js). */
const SECTION = 'writeup-section';

/**
 * @typedef {object} ShownSections
 * @property {(element: Element) => boolean} isShown whether `element` is rendered: outside
 *   every section, in a section near the viewport, or once every section is rendered
 * @property {() => void} showAll every section is rendered from now on (an in-page jump, the
 *   browser without the skipping); calls onShown(null)
 */

/**
 * Follows the sections of `article` as the browser finds them near or far
 * (`contentvisibilityautostatechange`, heard from before the sections go in). A section is
 * taken as skipped until the browser says otherwise, and `onShown(section)` is called when it
 * is found near. A browser that does not skip sections, or does not say so, renders them all.
 * @param {HTMLElement} article
 * @param {{ onShown: (section: Element | null) => void,
 *   win?: { CSS?: { supports?: (property: string, value: string) => boolean } } }} options
 * @returns {ShownSections}
 */
export function watchShownSections(article, { onShown, win = globalThis }) {
  /** @type {WeakSet<Element>} */
  const shown = new WeakSet();
  const skips =
    win.CSS?.supports?.('content-visibility', 'auto') === true &&
    'oncontentvisibilityautostatechange' in article;
  let all = !skips;
  article.addEventListener(
    'contentvisibilityautostatechange',
    (event) => {
      const section = /** @type {Element} */ (event.target);
      if (!section.classList?.contains(SECTION)) return;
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
      const section = element.closest(`.${SECTION}`);
      return all || !section || shown.has(section);
    },
    showAll() {
      if (all) return;
      all = true;
      onShown(null);
    },
  };
}
