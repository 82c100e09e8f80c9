/**
 * One step of interpolating subdivision: a new value between every two consecutive values.
 *
 *   linear (eq. 1, 2):     x(i + 1/2) = (x(i) + x(i+1)) / 2
 *   4-point (eq. 3, 4, 6): x(i + 1/2) = −w x(i−1) + (1/2 + w) x(i) + (1/2 + w) x(i+1) − w x(i+2)
 *     with the tension w = 1/16 of the assignment: (−1, 9, 9, −1) / 16. w = 0 is linear.
 *
 * Open ends: a missing neighbour is the end value itself (the index is clamped), as in the
 * first and last lines of eq. 3 (its x(n+1) is a misprint for x(n); compare eq. 6).
 * Closed paths: indices wrap around, and a value is inserted after the last one too.
 * Repeating the step (eq. 5) uses the new values as they are: the inputs stay at even indices.
 * The steps themselves are the rules' (schemes.js, rules.js); this module holds the tension
 * and the checked step on lists of values.
 */
import { InputError } from './errors.js';

import { TENSION_RANGE } from './limits.js';
import { FOUR_POINT_TENSION } from './rules.js';
import { ruleById } from './schemes.js';

/** The tension of the assignment's 4-point rule: weights (−1, 9, 9, −1) / 16. */
export { FOUR_POINT_TENSION };

/** The largest tension accepted, not included (the reason is in limits.js). */
export const MAX_TENSION = TENSION_RANGE[1];

/**
 * Returns the tension (default FOUR_POINT_TENSION), throwing an InputError unless 0 ≤ w < MAX_TENSION.
 * @param {unknown} tension
 */
export function validateTension(tension) {
  const w = tension ?? FOUR_POINT_TENSION;
  if (typeof w !== 'number' || !Number.isFinite(w)) {
    throw new InputError(`tension must be a finite number, got ${w}`);
  }
  if (!(w >= TENSION_RANGE[0] && w < MAX_TENSION)) {
    throw new InputError(
      `tension must be from 0 (linear) up to, not including, ${MAX_TENSION.toFixed(4)} ` +
        `(the assignment's 4-point rule uses 1/16 = 0.0625), got ${w}`,
    );
  }
  return w;
}

/**
 * Returns how many values one step makes of n: 2n − 1 (open) or 2n (closed).
 * @param {number} n
 * @param {boolean} [closed]
 * @returns {number}
 */
export function subdividedCount(n, closed = false) {
  return closed ? 2 * n : 2 * n - 1;
}

/**
 * One step of the 4-point rule at tension w (w = 0: the linear rule) on n values of `dim`
 * numbers stored flat in `src` (value i at i·dim … i·dim + dim − 1), written to `out` (length
 * subdividedCount(n)·dim), ends clamped: the 4-point rule's own step (RULES of schemes.js).
 * No checks. With `lo` and `hi`, only the values made from value i for lo ≤ i ≤ hi.
 * @template {Float64Array} T
 * @param {Float64Array} src
 * @param {number} n
 * @param {number} dim
 * @param {number} w
 * @param {boolean} closed
 * @param {T} out
 * @param {number} [lo]
 * @param {number} [hi]
 * @returns {T}
 */
export function subdivideFlat(src, n, dim, w, closed, out, lo, hi) {
  return /** @type {T} */ (ruleById('four-point').vectorStep(src, n, dim, w, closed, out, lo, hi));
}

/**
 * Returns one subdivision step of `values` (n ≥ 2 arrays of equal length): 2n − 1 arrays
 * (2n when closed), the inputs unchanged at even indices (moved by an approximating rule).
 * `rule` is a rule id of schemes.js ('linear', 'four-point', …); options: `tension` (4-point
 * w, default 1/16) and `closed` (indices wrap around).
 * @param {ArrayLike<number>[]} values
 * @param {string} rule
 * @param {{ tension?: number, closed?: boolean }} [options]
 * @returns {number[][]}
 */
export function subdivide(values, rule, { tension, closed = false } = {}) {
  const { vectorStep, interpolating } = ruleById(rule);
  const w = validateTension(tension);
  if (!Array.isArray(values) || values.length < 2) {
    throw new InputError(`subdivide needs at least 2 values, got ${describeCount(values)}`);
  }
  const n = values.length;
  const dim = values[0]?.length;
  if (!Number.isInteger(dim) || dim < 1) {
    throw new InputError('subdivide: each value must be a non-empty array of numbers');
  }
  const src = new Float64Array(n * dim);
  values.forEach((v, i) => {
    if (v?.length !== dim) {
      throw new InputError(`subdivide: value ${i} has ${v?.length} numbers, value 0 has ${dim}`);
    }
    for (let d = 0; d < dim; d++) {
      if (typeof v[d] !== 'number' || !Number.isFinite(v[d])) {
        throw new InputError(`subdivide: value ${i} has a non-finite number at ${d}: ${v[d]}`);
      }
      src[i * dim + d] = v[d];
    }
  });
  const count = subdividedCount(n, closed);
  const out = vectorStep(src, n, dim, w, closed, new Float64Array(count * dim));
  return Array.from({ length: count }, (_, k) =>
    k % 2 === 0 && interpolating
      ? Array.from(values[k / 2])
      : Array.from(out.subarray(k * dim, (k + 1) * dim)),
  );
}

/**
 * @param {unknown} values
 */
function describeCount(values) {
  return Array.isArray(values) ? `${values.length}` : `${typeof values}`;
}
