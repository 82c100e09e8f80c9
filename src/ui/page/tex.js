// KaTeX as the typesetter of the element builder's math children (src/ui/dom.js), for the live
// figures' own formulas (table headers, the step-through's and the columns figure's matrices):
// the write-up's text comes typeset from the build (build/writeup.js). KaTeX is a chunk of its
// own, loaded when the first figure asks for a formula, so it is in neither the first bundle
// nor the write-up's chunk; until it is in, each formula shows its TeX as text.
import { useTypesetter } from '../dom.js';
import { nextTask } from '../../tasks.js';

/** Milliseconds of typesetting a task (load). */
const SLICE = 12;

/** @type {typeof import('katex').default | null} */
let katex = null;
/** @type {[HTMLElement, string, boolean][]} */
const pending = [];
/** @type {Promise<void> | null} */
let loading = null;

/**
 * Renders `tex` into `el` with KaTeX (HTML and MathML); a TeX error is reported in the console
 * and the TeX is left as text.
 * @param {HTMLElement} el
 * @param {string} tex
 * @param {boolean} display
 */
function render(el, tex, display) {
  try {
    /** @type {typeof import('katex').default} */ (katex).render(tex, el, {
      displayMode: display,
      throwOnError: true,
      output: 'htmlAndMathml',
    });
  } catch (err) {
    el.textContent = tex;
    console.error(err);
  }
}

/**
 * Loads KaTeX once and typesets every formula that waited for it, in tasks of at most about
 * SLICE ms (the figures of a section ask for a few dozen at once: one task of them was over
 * 100 ms at 4× CPU, bench/longTasks.js).
 */
function load() {
  loading ??= import('katex').then(async (m) => {
    await nextTask();
    katex = m.default;
    let slice = performance.now();
    while (pending.length) {
      if (performance.now() - slice > SLICE) {
        await nextTask();
        slice = performance.now();
      }
      const [el, tex, display] = /** @type {[HTMLElement, string, boolean]} */ (pending.shift());
      render(el, tex, display);
    }
  });
  return loading;
}

/**
 * Typesets `tex` into a new element (span inline, div display): at once when KaTeX is loaded,
 * else as soon as it is (see `ready`).
 * @param {string} tex
 * @param {boolean} [display]
 */
export function typeset(tex, display = false) {
  const el = document.createElement(display ? 'div' : 'span');
  el.className = display ? 'math-display' : 'math-inline';
  if (katex) render(el, tex, display);
  else {
    el.textContent = tex;
    pending.push([el, tex, display]);
    load();
  }
  return el;
}

/** Resolves once KaTeX is loaded and the formulas asked for so far are typeset. */
export const ready = () => load();

useTypesetter(typeset);
