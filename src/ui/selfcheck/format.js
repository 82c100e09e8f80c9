/**
 * Words and numbers for the self-check panel: the numbers of the self-check as
 * src/selfcheck/format.js writes them (errors, φ and R as a student would type them), the
 * summary line of a run and the status line of a run under way.
 */
import { withCommas } from '../numbers.js';

export { formatError, formatInput, formatNumber } from '../../selfcheck/format.js';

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
