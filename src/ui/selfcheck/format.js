/**
 * Words and numbers for the self-check panel: errors in scientific notation, inputs as a
 * student would type them (φ as 3 numbers, R as 3 rows), with full precision so an input can
 * be pasted back into a console to reproduce a failure.
 */
import { withCommas } from '../numbers.js';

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

/**
 * Returns the summary line of a run: "All 8 checks pass." or "5 of 8 checks pass."
 * @param {{ status: string }[]} rows
 */
export function summarize(rows) {
  const passed = rows.filter((row) => row.status === 'pass').length;
  if (passed === rows.length) return `All ${rows.length} checks pass.`;
  return `${passed} of ${rows.length} checks pass.`;
}

/**
 * Returns the status line of a run under way: "Running the checks… 1,200 calls of your
 * functions so far (RTophi last)." from the worker's progress report.
 * @param {string} what "Running the checks", "Computing your path"
 * @param {{ stage: string, fn: string, calls: number }} progress
 */
export function progressText(what, { stage, fn, calls }) {
  if (stage === 'define') return `${what}… your code is being defined.`;
  const last = fn ? ` (${fn} last)` : '';
  return `${what}… ${withCommas(calls)} calls of your functions so far${last}.`;
}
