// The typesetter of the element builder's math children (src/ui/dom.js), for the live figures'
// own formulas (table headers, the step-through's and the columns figure's matrices): the
// write-up's text comes typeset from the build (build/writeup.js), and so do these formulas
// (build/tex-prerender.js: every fixed formula of src/ui and every template of
// texTemplates.js, whose numbers are filled in here as text). KaTeX's JavaScript is a chunk
// of its own, loaded only for a formula the build did not typeset; until it is in, such a
// formula shows its TeX as text.
import prerendered from 'virtual:prerendered-tex';
import { useTypesetter } from '../dom.js';
import { nextTask } from '../../tasks.js';
import { fillTemplate, SENTINEL } from './texTemplates.js';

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
 * SLICE ms (the figures of a section ask for a few dozen at once: one task of them was a long
 * task at 4× CPU, docs/benchmarks.json: longTasks.writeupShare.longest).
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

/** @type {Map<string, HTMLTemplateElement>} the build's HTML of a formula, parsed once */
const parsed = new Map();

/**
 * The build's typeset HTML of `tex` (display or inline) as a fresh copy, its sentinels
 * replaced by `values` (as text) and its TeX annotation by the filled TeX; null when the build
 * did not typeset it.
 * @param {string} tex
 * @param {boolean} display
 * @param {readonly string[]} values
 * @returns {DocumentFragment | null}
 */
function fromBuild(tex, display, values) {
  const key = `${display ? 'D' : 'I'}:${tex}`;
  let template = parsed.get(key);
  if (!template) {
    const html = prerendered.get(key);
    if (html === undefined) return null;
    template = document.createElement('template');
    // The build's own KaTeX output of the page's own TeX (no text of a visitor's in it).
    template.innerHTML = html;
    parsed.set(key, template);
  }
  const copy = /** @type {DocumentFragment} */ (template.content.cloneNode(true));
  if (values.length === 0) return copy;
  const annotation = copy.querySelector('annotation');
  if (annotation) annotation.textContent = fillTemplate(tex, values);
  const walker = document.createTreeWalker(copy, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    if (node.parentElement === annotation) continue;
    const text = node.nodeValue ?? '';
    if (!text.includes('777')) continue;
    // A value's hyphen as the minus sign KaTeX would set.
    node.nodeValue = text.replace(SENTINEL, (_, k) =>
      (values[Number(k)] ?? '').replace(/^-/, '\u2212'),
    );
  }
  return copy;
}

/**
 * Typesets `tex` (with `values`, a template of texTemplates.js) into a new element (span
 * inline, div display): from the build's HTML when it has the formula, otherwise with KaTeX,
 * at once when it is loaded, else as soon as it is (see `ready`).
 * @param {string} tex
 * @param {boolean} [display]
 * @param {readonly string[]} [values]
 */
export function typeset(tex, display = false, values = []) {
  const el = document.createElement(display ? 'div' : 'span');
  el.className = display ? 'math-display' : 'math-inline';
  const built = fromBuild(tex, display, values);
  if (built) {
    el.appendChild(built);
    return el;
  }
  const filled = values.length ? fillTemplate(tex, values) : tex;
  if (katex) render(el, filled, display);
  else {
    el.textContent = filled;
    pending.push([el, filled, display]);
    load();
  }
  return el;
}

/**
 * Resolves once the formulas asked for so far are typeset (KaTeX loaded, when one needed it).
 */
export const ready = () => (pending.length || loading ? load() : Promise.resolve());

useTypesetter(typeset);
