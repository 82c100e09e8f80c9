import { InputError } from './errors.js';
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
 */

import { TENSION_RANGE } from './limits.js';

/** The tension of the assignment's 4-point rule: weights (−1, 9, 9, −1) / 16. */
export const FOUR_POINT_TENSION = 1 / 16;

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

/** The rules `subdivide` knows. */
export const RULES = Object.freeze(['linear', 'four-point']);

/**
 * Returns the weight w for a rule name and options, throwing a RangeError for a bad one.
 * @param {string} rule
 * @param {number} [tension]
 * @returns {number}
 */
export function tensionOf(rule, tension) {
  if (rule === 'linear') return 0;
  if (rule !== 'four-point') {
    throw new InputError(`unknown subdivision rule "${rule}"; expected one of ${RULES.join(', ')}`);
  }
  return validateTension(tension);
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
 * One subdivision step on n values of `dim` numbers stored flat in `src` (value i at
 * i·dim … i·dim + dim − 1), written to `out` (length subdividedCount(n)·dim). No checks.
 * With `lo` and `hi`, only the values made from value i for lo ≤ i ≤ hi are written (out[2i],
 * and out[2i + 1] when there is an interval after i), by the same arithmetic as a whole step:
 * densify's local updates rely on it (path.js).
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
export function subdivideFlat(src, n, dim, w, closed, out, lo = 0, hi = n - 1) {
  if (dim === 3) return subdivideFlat3(src, n, w, closed, out, lo, hi);
  const a = -w;
  const b = 0.5 + w;
  const last = Math.min(hi, closed ? n - 1 : n - 2);
  for (let i = lo; i <= hi; i++) {
    const o = 2 * i * dim;
    for (let d = 0; d < dim; d++) out[o + d] = src[i * dim + d];
  }
  if (w === 0) return linearFlat(src, n, dim, closed, out, lo, last);
  for (let i = lo; i <= last; i++) {
    let i0, i2, i3;
    if (closed) {
      i0 = (i + n - 1) % n;
      i2 = (i + 1) % n;
      i3 = (i + 2) % n;
    } else {
      i0 = i > 0 ? i - 1 : 0;
      i2 = i + 1;
      i3 = i + 2 < n ? i + 2 : n - 1;
    }
    const p0 = i0 * dim, p1 = i * dim, p2 = i2 * dim, p3 = i3 * dim; // prettier-ignore
    const o = (2 * i + 1) * dim;
    for (let d = 0; d < dim; d++) {
      out[o + d] = a * (src[p0 + d] + src[p3 + d]) + b * (src[p1 + d] + src[p2 + d]);
    }
  }
  return out;
}

/**
 * The midpoints of the linear rule (w = 0) for intervals lo … last: without the outer
 * neighbours, whose weight −0 would only pass on the sign of a zero (and turn an overflow of
 * their sum into NaN), so that a midpoint reads its two ends alone.
 * @param {Float64Array} src
 * @param {number} n
 * @param {number} dim
 * @template {Float64Array} T
 * @param {boolean} closed
 * @param {T} out
 * @param {number} lo
 * @param {number} last
 * @returns {T}
 */
function linearFlat(src, n, dim, closed, out, lo, last) {
  for (let i = lo; i <= last; i++) {
    const p1 = i * dim;
    const p2 = (i + 1 < n ? i + 1 : 0) * dim;
    const o = (2 * i + 1) * dim;
    for (let d = 0; d < dim; d++) out[o + d] = 0.5 * (src[p1 + d] + src[p2 + d]);
  }
  return out;
}

/**
 * subdivideFlat for vectors of 3 numbers (positions, φ), written out: the hot case.
 * @param {Float64Array} src
 * @param {number} n
 * @param {number} w
 * @template {Float64Array} T
 * @param {boolean} closed
 * @param {T} out
 * @param {number} lo
 * @param {number} hi
 * @returns {T}
 */
function subdivideFlat3(src, n, w, closed, out, lo, hi) {
  const a = -w;
  const b = 0.5 + w;
  const last = Math.min(hi, closed ? n - 1 : n - 2);
  for (let i = lo; i <= hi; i++) {
    out[6 * i] = src[3 * i];
    out[6 * i + 1] = src[3 * i + 1];
    out[6 * i + 2] = src[3 * i + 2];
  }
  if (w === 0) return linearFlat(src, n, 3, closed, out, lo, last);
  for (let i = lo; i <= last; i++) {
    // Neighbours i − 1 and i + 2 wrap when closed and are clamped to the ends when open.
    const p0 = 3 * (i > 0 ? i - 1 : closed ? n - 1 : 0);
    const p1 = 3 * i;
    const p2 = 3 * (i + 1 < n ? i + 1 : 0);
    const p3 = 3 * (i + 2 < n ? i + 2 : closed ? i + 2 - n : n - 1);
    const o = 6 * i + 3;
    out[o] = a * (src[p0] + src[p3]) + b * (src[p1] + src[p2]);
    out[o + 1] = a * (src[p0 + 1] + src[p3 + 1]) + b * (src[p1 + 1] + src[p2 + 1]);
    out[o + 2] = a * (src[p0 + 2] + src[p3 + 2]) + b * (src[p1 + 2] + src[p2 + 2]);
  }
  return out;
}

/**
 * Returns one subdivision step of `values` (n ≥ 2 arrays of equal length): 2n − 1 arrays
 * (2n when closed), the inputs unchanged at even indices. `rule` is 'linear' or 'four-point';
 * options: `tension` (4-point w, default 1/16) and `closed` (indices wrap around).
 * @param {ArrayLike<number>[]} values
 * @param {string} rule
 * @param {{ tension?: number, closed?: boolean }} [options]
 * @returns {number[][]}
 */
export function subdivide(values, rule, { tension, closed = false } = {}) {
  const w = tensionOf(rule, tension);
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
  const out = subdivideFlat(src, n, dim, w, closed, new Float64Array(count * dim));
  return Array.from({ length: count }, (_, k) =>
    k % 2 === 0 ? Array.from(values[k / 2]) : Array.from(out.subarray(k * dim, (k + 1) * dim)),
  );
}

/**
 * @param {unknown} values
 */
function describeCount(values) {
  return Array.isArray(values) ? `${values.length}` : `${typeof values}`;
}
