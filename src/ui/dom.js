// The page's one element builder: text always goes in as text nodes (never innerHTML), and
// formulas are typeset from the page's own TeX strings by the typesetter the write-up installs
// (src/ui/page/tex.js, KaTeX), so the sketch's controls use this module without loading KaTeX.
import { cssProperty, DARK, LIGHT } from '../styles/palette.js';

/**
 * @typedef {{ tex: string, display: boolean, values?: readonly string[] }} MathMarker a formula:
 *   its TeX, or with `values` a template of src/ui/page/texTemplates.js and its slots' values
 * @typedef {string | number | boolean | null | undefined | Node | MathMarker | unknown[]} Child
 *   what `h` and `append` take as children (null, undefined and false are skipped)
 * @typedef {Record<string, unknown>} Props attributes, `on*` listeners, `dataset`, `text`
 */

/**
 * A marker for inline math inside `h` children.
 * @param {string} tex
 * @returns {MathMarker}
 */
export const m = (tex) => ({ tex, display: false });
/**
 * A marker for a display formula inside `h` children.
 * @param {string} tex
 * @returns {MathMarker}
 */
export const M = (tex) => ({ tex, display: true });

/**
 * A marker for inline math made from a TeX template (src/ui/page/texTemplates.js: `#k` is
 * values[k], put in as text).
 * @param {string} template
 * @param {readonly string[]} values
 * @returns {MathMarker}
 */
export const mt = (template, values) => ({ tex: template, display: false, values });

/** @typedef {(tex: string, display: boolean, values?: readonly string[]) => Node} Typesetter */
/** @type {Typesetter} */
let typesetter = () => {
  throw new TypeError('h: a math child needs the typesetter of src/ui/page/tex.js');
};

/**
 * Installs `fn(tex, display, values)`, which returns an element, as the typesetter of math
 * children.
 * @param {Typesetter} fn
 */
export function useTypesetter(fn) {
  typesetter = fn;
}

/**
 * Creates an element. `props`: attributes (`class`, `id`, `aria-*`, …; `on*` functions become
 * listeners; `dataset` an object). Children: strings (text), numbers, math markers, nodes,
 * arrays of those, or null/false (skipped).
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {Props | null} [props]
 * @param {...Child} children
 * @returns {HTMLElementTagNameMap[K]}
 */
export function h(tag, props = {}, ...children) {
  const el = document.createElement(tag);
  for (const [key, value] of Object.entries(props ?? {})) {
    if (value === undefined || value === null || value === false) continue;
    if (key.startsWith('on') && typeof value === 'function') {
      el.addEventListener(key.slice(2).toLowerCase(), /** @type {EventListener} */ (value));
    } else if (key === 'dataset') Object.assign(el.dataset, value);
    else if (key === 'text') el.textContent = String(value);
    else el.setAttribute(key, value === true ? '' : String(value));
  }
  append(el, children);
  return el;
}

/**
 * Whether `child` is a math marker (m, M).
 * @param {unknown} child
 * @returns {child is MathMarker}
 */
const isMath = (child) =>
  typeof child === 'object' && child !== null && typeof Reflect.get(child, 'tex') === 'string';

/**
 * Appends `children` (as in `h`) to `el`.
 * @template {Element} E
 * @param {E} el
 * @param {Child[]} children
 * @returns {E}
 */
export function append(el, children) {
  for (const child of /** @type {unknown[]} */ (children.flat(Infinity))) {
    if (child === null || child === undefined || child === false) continue;
    if (typeof child === 'string' || typeof child === 'number') {
      el.appendChild(document.createTextNode(String(child)));
    } else if (child instanceof Node) el.appendChild(child);
    else if (isMath(child)) el.appendChild(typesetter(child.tex, child.display, child.values));
    else throw new TypeError('h: unsupported child');
  }
  return el;
}

/**
 * Returns a figure's row of controls: the label `text` of the control with id `forId`, then
 * `controls` (the control itself and what follows it).
 * @param {string} text
 * @param {string} forId
 * @param {...Child} controls
 */
export function controlRow(text, forId, ...controls) {
  return h('div', { class: 'control-row' }, h('label', { for: forId }, text), ...controls);
}

/**
 * Returns a table head with one row of column headers (strings or math markers).
 * @param {...Child} labels
 */
export function tableHead(...labels) {
  return h(
    'thead',
    {},
    h(
      'tr',
      {},
      labels.map((label) => h('th', { scope: 'col' }, label)),
    ),
  );
}

/**
 * Sets the text of `el` when it differs: writing the same text again still replaces its text
 * node, which the browser lays out and paints again.
 * @param {Node} el
 * @param {string} text
 */
export function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

/**
 * Replaces the children of `el`.
 * @template {Element} E
 * @param {E} el
 * @param {...Child} children
 * @returns {E}
 */
export function replace(el, ...children) {
  el.replaceChildren();
  return append(el, children);
}

/**
 * Formats a number for the page: fixed digits for moderate values, exponent otherwise.
 * @param {number} x
 * @param {number} [digits]
 * @returns {string}
 */
export function fmt(x, digits = 4) {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  // Fixed digits only where they keep a significant digit (0.001 with 2 digits is 1.0 × 10⁻³).
  if (a >= Math.max(1e-3, 10 ** -digits) && a < 1e5) {
    // Trailing zeros go only after a decimal point: 340 stays 340.
    const fixed = x.toFixed(digits);
    return fixed.includes('.') ? fixed.replace(/\.?0+$/, '') : fixed;
  }
  const [mantissa, exponent] = x.toExponential(Math.max(1, digits - 2)).split('e');
  const sup = String(Number(exponent)).replace(/[-0-9]/g, (c) => SUPERSCRIPT[c]);
  return `${mantissa} × 10${sup}`;
}

/** @type {Record<string, string>} */
const SUPERSCRIPT = {
  '-': '⁻', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹',
}; // prettier-ignore

let nextId = 0;
/**
 * A unique id for label/input pairs.
 * @param {string} prefix
 * @returns {string}
 */
export function uid(prefix) {
  nextId += 1;
  return `${prefix}-${nextId}`;
}

/**
 * Returns the element with `id`, creating a `<section id>` at the end of `<body>` if missing.
 * @param {string} id
 * @param {string} label
 * @returns {HTMLElement}
 */
export function sectionById(id, label) {
  return (
    document.getElementById(id) ??
    document.body.appendChild(h('section', { id, 'aria-label': label }))
  );
}

/** @param {Readonly<Record<string, string>>} colors */
const byProperty = (colors) =>
  new Map(Object.entries(colors).map(([role, c]) => [cssProperty(role), c]));
const LIGHT_BY_PROPERTY = byProperty(LIGHT);
const DARK_BY_PROPERTY = byProperty({ ...LIGHT, ...DARK });

/**
 * The colour a canvas draws for the palette's custom property `name` ('--compare') in the
 * page's current scheme. The page's CSS takes these properties from src/styles/palette.js
 * alone (build/palette-css.js), light or dark as the system asks, so they are read from the
 * palette: a getComputedStyle here would have the browser compute the style of every element
 * waiting for it, the write-up's skipped sections included (bench/longTasks.js).
 * @param {string} name
 * @returns {string}
 */
export function cssColor(name) {
  const dark = globalThis.matchMedia?.('(prefers-color-scheme: dark)').matches;
  const color = (dark ? DARK_BY_PROPERTY : LIGHT_BY_PROPERTY).get(name);
  if (color === undefined) throw new Error(`${name} is not a colour of the palette`);
  return color;
}
