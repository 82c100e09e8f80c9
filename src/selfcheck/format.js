/**
 * Numbers of the self-check as words, with no page around them (the panel and the grader both
 * show them): errors in scientific notation, inputs as a student would type them (φ as 3
 * numbers, R as 3 rows), with full precision so an input can be pasted back into a console to
 * reproduce a failure.
 */

/**
 * Returns an error for display: "2.2e-16", "0", "NaN", or "—" when there is none.
 * @param {number | null | undefined} error
 */
export function formatError(error) {
  if (error === null || error === undefined) return '—';
  if (Number.isNaN(error)) return 'NaN';
  if (error === 0) return '0';
  if (!Number.isFinite(error)) return String(error);
  return error.toExponential(1).replace('e+', 'e');
}

/**
 * Returns a number as the shortest text that reads back to the same double.
 * @param {number} x
 */
export function formatNumber(x) {
  return Object.is(x, -0) ? '-0' : String(x);
}

/**
 * Returns an input `{ phi }` or `{ R }` as code text: "phi = [a, b, c]" or "R = [[…], …]".
 * @param {{ phi?: number[], R?: number[][] } | null | undefined} input
 */
export function formatInput(input) {
  if (!input) return '';
  if (input.phi) return `phi = [${input.phi.map(formatNumber).join(', ')}]`;
  if (input.R)
    return `R = [${input.R.map((row) => `[${row.map(formatNumber).join(', ')}]`).join(', ')}]`;
  return '';
}
