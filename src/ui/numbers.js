// Numbers as the page writes them: a comma every three digits (4,865), and plot ticks with
// as many decimals as their spacing needs. Not the browser's number formatting
// (toLocaleString, Intl.NumberFormat): the first use of it in a page sets up its locale data,
// a long task at 4× CPU (docs/benchmarks.json: longTasks.page.longest), for what a regular
// expression does.

/**
 * A decimal numeral with a comma every three digits of its integer part ('-12345.5' →
 * '-12,345.5'); anything else (NaN, Infinity, 1e+21) as it is.
 * @param {string} text
 */
function group(text) {
  const [int, frac] = text.split('.');
  if (!/^-?\d+$/.test(int)) return text;
  const grouped = int.replace(/\B(?=(\d{3})+$)/g, ',');
  return frac === undefined ? grouped : `${grouped}.${frac}`;
}

/**
 * `n` with a comma every three digits of its integer part: 4865 → '4,865'.
 * @param {number} n
 */
export const withCommas = (n) => group(String(n));

/**
 * The decimals of `step` written shortly, at most 12: 0.25 → 2, 0.1 → 1, 2e-7 → 7, 5 → 0.
 * @param {number} step
 */
function decimalsOf(step) {
  const [mantissa, exponent] = Number(step.toPrecision(12)).toExponential().split('e');
  const digits = mantissa.split('.')[1]?.length ?? 0;
  return Math.min(12, Math.max(0, digits - Number(exponent)));
}

/**
 * The label of a plot tick at `v` when ticks are `step` apart: as many decimals as `step`
 * has, commas in the integer part, and 0 never written '-0'.
 * @param {number} v
 * @param {number} step
 */
export function tickLabel(v, step) {
  const decimals = Number.isFinite(step) && step > 0 ? decimalsOf(step) : 0;
  const text = v.toFixed(decimals);
  return group(Number(text) === 0 ? (0).toFixed(decimals) : text);
}
