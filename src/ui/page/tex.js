// KaTeX as the typesetter of the element builder's math children (src/ui/dom.js). Imported by
// the write-up's chunk only, so KaTeX is not in the bundle of the first frame.
import katex from 'katex';
import { useTypesetter } from '../dom.js';

/**
 * Typesets `tex` into a new element (span inline, div display); throws on TeX errors.
 * @param {string} tex
 * @param {boolean} [display]
 */
export function typeset(tex, display = false) {
  const el = document.createElement(display ? 'div' : 'span');
  el.className = display ? 'math-display' : 'math-inline';
  katex.render(tex, el, { displayMode: display, throwOnError: true, output: 'htmlAndMathml' });
  return el;
}

useTypesetter(typeset);
