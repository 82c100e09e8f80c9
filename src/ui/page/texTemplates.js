// The live figures' formulas whose numbers follow the page's data, as TeX templates: `#k`
// stands for the k-th value, which the page fills in as text. The build typesets each template
// once, as it does every fixed formula of the figures (build/tex-prerender.js), so the page
// shows them without KaTeX's JavaScript. Pure: the build imports this module in Node.

/** A slot of a template: `#` and the index of its value. */
export const SLOT = /#(\d+)/g;

/** A 3×3 matrix; slot k is entry k of a column-major matrix (row k % 3, column ⌊k / 3⌋). */
export const MATRIX =
  '\\begin{pmatrix}#0 & #3 & #6 \\\\ #1 & #4 & #7 \\\\ #2 & #5 & #8\\end{pmatrix}';

/** The matrices the figures name: R, G·R (turned in the world) and R·G (in its own frame). */
export const NAMED_MATRIX = Object.freeze({
  R: `\\mathbf{R} = ${MATRIX}`,
  GR: `\\mathbf{G}\\mathbf{R} = ${MATRIX}`,
  RG: `\\mathbf{R}\\mathbf{G} = ${MATRIX}`,
});

/** The turn from keyframe #0 to keyframe #1 in #0's own frame. */
export const RELATIVE_TURN = '\\mathbf{R}_{#0}^\\mathsf{T}\\mathbf{R}_{#1}';

/** π less a small number in scientific notation: #0 · 10^#1 (scientific). */
export const PI_MINUS = '\\pi - #0 \\cdot 10^{#1}';

/** Every template, as the build typesets them (inline). */
export const TEMPLATES = Object.freeze([
  MATRIX,
  ...Object.values(NAMED_MATRIX),
  RELATIVE_TURN,
  PI_MINUS,
]);

/**
 * The mantissa (`digits` significant digits) and the exponent of x in scientific notation, as
 * the slots #0 and #1 of PI_MINUS take them.
 * @param {number} x
 * @param {number} [digits]
 * @returns {string[]}
 */
export function scientific(x, digits = 2) {
  const [mantissa, exponent] = x.toExponential(digits - 1).split('e');
  return [mantissa, String(Number(exponent))];
}

/**
 * The values of MATRIX's slots for the column-major matrix R, each written by `entry`.
 * @param {ArrayLike<number>} R
 * @param {(x: number) => string} entry
 * @returns {string[]}
 */
export function matrixValues(R, entry) {
  return Array.from({ length: 9 }, (_, k) => entry(R[k]));
}

/**
 * The TeX of `template` with its slots filled by `values` (a slot with no value is an error).
 * @param {string} template
 * @param {readonly string[]} values
 * @returns {string}
 */
export function fillTemplate(template, values) {
  return template.replace(SLOT, (_, k) => {
    const value = values[Number(k)];
    if (value === undefined) throw new RangeError(`the TeX template has no value for #${k}`);
    return value;
  });
}

/**
 * A number the build typesets in slot k's place and the page then finds in the typeset HTML
 * (KaTeX writes a run of digits as one text): 7770000 + k, braced so that it is one group.
 * @param {number} k
 */
export const sentinel = (k) => String(7_770_000 + k);

/** Every sentinel in a text, with its slot index as the group. */
export const SENTINEL = /777(\d{4})/g;
