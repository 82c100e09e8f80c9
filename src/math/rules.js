/**
 * The steps of the subdivision rules, on vectors and on rotations (schemes.js's RULES names
 * them with their stencils): one step for every interpolating rule on vectors
 * (interpolatingFlat: linear, 4-point, 6-point), the B-spline's, and on unit quaternions
 * SLERP, the relative-rotation step of the 4-point and 6-point rules and the B-spline's.
 *
 *   6-point (interpolating): x(i + 1/2) = (3 x(i−2) − 25 x(i−1) + 150 x(i) + 150 x(i+1)
 *     − 25 x(i+2) + 3 x(i+3)) / 256; the inputs stay. It reproduces polynomials up to degree 5
 *     (the weights are the values at 1/2 of the quintic through the six points) away from
 *     open ends: a quintic comes out exact from 4 intervals from an open end on, since the
 *     reflected ghosts continue only straight lines (tests/writeup/claims-07-smoother.test.js
 *     measures it), and its limit
 *     is C²: its refinement mask a(z) = (1 + z)⁶ b(z) / z⁵ has the factor (1 + z)⁶, and the
 *     scheme of the second divided differences converges (Dyn, Gregory & Levin 1987; Weissman
 *     1989), which is what C² needs. The third divided differences do not stay bounded: they
 *     grow by about 1.125 a level (tests/math/rules.test.js measures it).
 *   cubic B-spline (approximating, Lane–Riesenfeld): new even x'(2i) = (x(i−1) + 6 x(i) +
 *     x(i+1)) / 8, new odd x'(2i+1) = (x(i) + x(i+1)) / 2. Mask (1 + z)⁴ / 8: C², every new
 *     point a convex combination of old ones (no overshoot), but the keyframes move.
 *
 * End rule of an open path: a missing neighbour is the point reflection of a real one
 * through the end, x(−k) = 2 x(0) − x(k) and x(n − 1 + k) = 2 x(n − 1) − x(n − 1 − k)
 * (applied again when k reaches past the other end). Reflected ghosts continue a straight
 * line, so lines stay lines up to the ends, and the B-spline keeps the end points
 * ((2x0 − x1) + 6 x0 + x1) / 8 = x0, so an open B-spline path starts and ends at its end
 * keyframes. Closed paths wrap.
 *
 * On rotations the rules work on relative rotations, anchored so that reversing the
 * keyframes gives the reversed path:
 *   - an inserted frame between R_i and R_{i+1} is M exp(Σ_j w_j log(Mᵀ R_j)) with M =
 *     R_i exp(½ log(R_iᵀ R_{i+1})), the SLERP midpoint, which is the same point seen from
 *     R_{i+1}; the weights are symmetric about it, so the reversed keyframes give the same
 *     frame. Uniform rotation about a fixed axis puts the R_j at ±½α, ±1½α, ±2½α from M, the
 *     weighted sum is 0, and the frame is M, exactly the uniform rotation.
 *   - a moved B-spline frame is R_i exp((log(R_iᵀ R_{i−1}) + log(R_iᵀ R_{i+1})) / 8), the
 *     geodesic form of (1, 6, 1) / 8 about its own centre (symmetric), and a new odd frame
 *     is the SLERP midpoint.
 * A left G (G R_j) leaves every Mᵀ R_j unchanged and a right G conjugates them, so every
 * rule here is bi-invariant. Ghost rotations reflect along the geodesic: R_0ᵀ R_{−k} =
 * (R_0ᵀ R_k)⁻¹.
 *
 * Where the guarantees end. Relative rotations are products of the adjacent short-arc
 * quaternions (each w ≥ 0), continued along the arcs; their logarithm 2 atan2(|v|, w) is
 * the continued one while the continued angle is below 2π. From the midpoint the farthest
 * keyframe of the 4-point stencil is 1½ intervals away, of the 6-point 2½: the outer
 * logarithms are on the continued branch for turns below π a turn (the adjacent arcs' own
 * limit) with the 4-point rule and below 2π / 2.5 = 144° a turn with the 6-point rule. Past
 * a whole turn the quaternion logarithm wraps by 4π (q and −q are told apart: a continued
 * 361° comes out as −359°), so once one of the 6-point rule's outermost parents is more than
 * a whole turn from M and the opposite one is not, the inserted frame moves by 3/256 · 4π ≈
 * 8.4°, and a small change of keyframes near there can jump the path. Uniform rotation is
 * still exact below π a turn with both rules (the two outermost logarithms wrap together, by
 * opposite multiples of 4π, which cancel under the equal weights), except at exactly 144° a
 * turn, where the branch of both is a toss-up; everywhere on a closed loop and, with the
 * 6-point rule's reflected ghosts (which continue uniform rotation), up to the open ends too.
 * The B-spline needs only adjacent arcs: below π a turn.
 */
import {
  quatConjugate,
  quatExp,
  quatHalf,
  quatMultiply,
  quatNormalize,
  quatShortRelative,
} from './quaternion.js';
import { logScale, quaternionToPhiUnchecked } from './rotation.js';

/** The 6-point weights on x(i−2) … x(i+3). */
export const SIX_POINT_WEIGHTS = Object.freeze([3 / 256, -25 / 256, 150 / 256, 150 / 256, -25 / 256, 3 / 256]); // prettier-ignore

/** The cubic B-spline's weights: (1, 6, 1)/8 on x(i−1) … x(i+1) for its moved even frame 2i. */
export const B_SPLINE_EVEN = Object.freeze([1 / 8, 6 / 8, 1 / 8]);

/** The cubic B-spline's weights (1, 1)/2 on x(i), x(i+1) for its new odd frame 2i + 1. */
export const B_SPLINE_ODD = Object.freeze([1 / 2, 1 / 2]);

/** The tension of the assignment's 4-point rule: weights (−1, 9, 9, −1) / 16. */
export const FOUR_POINT_TENSION = 1 / 16;

/**
 * Returns the 4-point weights (−w, ½ + w, ½ + w, −w) on x(i−1) … x(i+2).
 * @param {number} w
 * @returns {number[]}
 */
export function fourPointWeights(w) {
  return [-w, 0.5 + w, 0.5 + w, -w];
}

/**
 * @typedef {{ index: number, through?: number, of?: number }} Place where value j of a stencil
 *   comes from: a real frame `index` (wrapped when closed), or a ghost past an open end
 *   (`index` = j), the point reflection of frame `of` through the end frame `through`
 */

/**
 * Returns the place of value j (any integer) among n frames: a real frame, wrapped when
 * closed, or a ghost past an open end, the reflection of frame 2e − j through the end e (which
 * is itself a ghost, reflected again through the other end, only on tiny paths).
 * @param {number} j
 * @param {number} n
 * @param {boolean} closed
 * @returns {Place}
 */
export function neighbour(j, n, closed) {
  if (closed) return { index: wrap(j, n) };
  if (j >= 0 && j < n) return { index: j };
  const e = j < 0 ? 0 : n - 1;
  return { index: j, through: e, of: 2 * e - j };
}

/**
 * The index j (any integer) of a closed loop of n values, wrapped into 0 … n − 1.
 * @param {number} j
 * @param {number} n
 */
function wrap(j, n) {
  return ((j % n) + n) % n;
}

/**
 * wrap for −n ≤ j < 2n, the stencils' reach, without the slow integer divisions.
 * @param {number} j
 * @param {number} n
 */
function wrapNear(j, n) {
  return j < 0 ? j + n : j >= n ? j - n : j;
}

/**
 * Writes value j (any integer) of n vectors of `dim` numbers in src into out[o …], with the
 * reflected ghosts of the end rule when open (neighbour), wrapped when closed; returns out.
 * @template {Float64Array | number[]} T
 * @param {ArrayLike<number>} src
 * @param {number} n
 * @param {number} dim
 * @param {number} j
 * @param {boolean} closed
 * @param {T} out
 * @param {number} o
 * @returns {T}
 */
export function valueAt(src, n, dim, j, closed, out, o) {
  const { index, through, of } = neighbour(j, n, closed);
  if (through === undefined || of === undefined) {
    for (let d = 0; d < dim; d++) out[o + d] = src[index * dim + d];
    return out;
  }
  valueAt(src, n, dim, of, closed, out, o);
  for (let d = 0; d < dim; d++) out[o + d] = 2 * src[through * dim + d] - out[o + d];
  return out;
}

/**
 * Writes value j (any integer) of n vectors of `dim` numbers in src into out[o …] under the
 * end rule `ends` of an open path: 'clamp', the end value itself (the assignment's eq. 3);
 * 'reflect', the reflected ghosts of valueAt. Wrapped when closed. Returns out.
 * @template {Float64Array | number[]} T
 * @param {ArrayLike<number>} src
 * @param {number} n
 * @param {number} dim
 * @param {number} j
 * @param {'clamp' | 'reflect'} ends
 * @param {boolean} closed
 * @param {T} out
 * @param {number} o
 * @returns {T}
 */
export function stencilValue(src, n, dim, j, ends, closed, out, o) {
  if (closed || ends === 'reflect') return valueAt(src, n, dim, j, closed, out, o);
  const index = j < 0 ? 0 : j >= n ? n - 1 : j;
  for (let d = 0; d < dim; d++) out[o + d] = src[index * dim + d];
  return out;
}

/**
 * Returns the place of value j (any integer) among n frames under the end rule `ends`: for
 * 'clamp' the end frame itself past an open end, for 'reflect' a ghost (neighbour).
 * @param {number} j
 * @param {number} n
 * @param {'clamp' | 'reflect'} ends
 * @param {boolean} closed
 * @returns {Place}
 */
export function stencilPlace(j, n, ends, closed) {
  if (closed || ends === 'reflect') return neighbour(j, n, closed);
  return { index: j < 0 ? 0 : j >= n ? n - 1 : j };
}

const left = new Float64Array(16);
const right = new Float64Array(16);

/**
 * One step of an interpolating rule on n vectors of `dim` numbers (dim ≤ 16), flat in src,
 * into out (2n − 1 values, 2n closed): the inputs stay at even indices, and the value between
 * i and i + 1 is Σ_k weights[k] x(i − r + 1 + k), r = weights.length / 2, with the symmetric
 * `weights` (linear (1, 1)/2, 4-point (−w, ½ + w, ½ + w, −w), 6-point (3, −25, 150, 150,
 * −25, 3)/256) and the end rule `ends` past an open end (stencilValue). No checks.
 * Outer rings of weight 0 are not read (the 4-point rule at w = 0 is the linear rule: a
 * midpoint reads its two ends alone, and an overflow of the outer sum cannot turn into NaN).
 * With `lo` and `hi`, only the values made from frame i for lo ≤ i ≤ hi are written (out[2i]
 * and, where an interval follows i, out[2i + 1]), by the same arithmetic as a whole step
 * (densify's local updates, path.js).
 * @template {Float64Array} T
 * @param {Float64Array} src
 * @param {number} n
 * @param {number} dim
 * @param {readonly number[]} weights
 * @param {'clamp' | 'reflect'} ends
 * @param {boolean} closed
 * @param {T} out
 * @param {number} [lo]
 * @param {number} [hi]
 * @returns {T}
 */
export function interpolatingFlat(src, n, dim, weights, ends, closed, out, lo = 0, hi = n - 1) {
  const rings = weights.length / 2;
  let skip = 0;
  while (skip < rings - 1 && weights[skip] === 0) skip++;
  // The rings read, outermost first: ring r pairs x(i − r) and x(i + 1 + r) with weights[rings − 1 − r].
  const outer = rings - 1 - skip;
  const last = Math.min(hi, closed ? n - 1 : n - 2);
  for (let i = lo; i <= hi; i++) {
    for (let d = 0; d < dim; d++) out[2 * i * dim + d] = src[i * dim + d];
  }
  // The interior, where every neighbour is real (open or closed), and the frames near the
  // ends or the seam of a closed loop, where the end rule or the wrap supplies them.
  const from = Math.max(lo, outer);
  const to = Math.min(last, n - 2 - outer);
  for (let i = lo; i <= last; i++) {
    if (i >= from && i <= to) {
      i = to;
      continue;
    }
    const o = (2 * i + 1) * dim;
    for (let r = outer; r >= 0; r--) {
      stencilValue(src, n, dim, i - r, ends, closed, left, 0);
      stencilValue(src, n, dim, i + 1 + r, ends, closed, right, 0);
      const w = weights[rings - 1 - r];
      for (let d = 0; d < dim; d++) {
        const s = w * (left[d] + right[d]);
        out[o + d] = r === outer ? s : out[o + d] + s;
      }
    }
  }
  if (from > to) return out;
  // Written out for up to three rings, and for vectors of 3 numbers (positions, φ) component
  // by component, which V8 runs about twice as fast as the loop over the rings and d.
  const a = weights[rings - 1];
  const b = outer > 0 ? weights[rings - 2] : 0;
  const c = outer > 1 ? weights[rings - 3] : 0;
  if (dim === 3 && outer === 0) {
    for (let i = from; i <= to; i++) {
      const p = 3 * i;
      const o = 6 * i + 3;
      out[o] = a * (src[p] + src[p + 3]);
      out[o + 1] = a * (src[p + 1] + src[p + 4]);
      out[o + 2] = a * (src[p + 2] + src[p + 5]);
    }
  } else if (dim === 3 && outer === 1) {
    for (let i = from; i <= to; i++) {
      const p = 3 * i;
      const o = 6 * i + 3;
      out[o] = b * (src[p - 3] + src[p + 6]) + a * (src[p] + src[p + 3]);
      out[o + 1] = b * (src[p - 2] + src[p + 7]) + a * (src[p + 1] + src[p + 4]);
      out[o + 2] = b * (src[p - 1] + src[p + 8]) + a * (src[p + 2] + src[p + 5]);
    }
  } else if (dim === 3 && outer === 2) {
    for (let i = from; i <= to; i++) {
      const p = 3 * i;
      const o = 6 * i + 3;
      out[o] = c * (src[p - 6] + src[p + 9]) + b * (src[p - 3] + src[p + 6]) + a * (src[p] + src[p + 3]); // prettier-ignore
      out[o + 1] = c * (src[p - 5] + src[p + 10]) + b * (src[p - 2] + src[p + 7]) + a * (src[p + 1] + src[p + 4]); // prettier-ignore
      out[o + 2] = c * (src[p - 4] + src[p + 11]) + b * (src[p - 1] + src[p + 8]) + a * (src[p + 2] + src[p + 5]); // prettier-ignore
    }
  } else if (outer <= 1) {
    const d2 = 2 * dim;
    for (let i = from; i <= to; i++) {
      const o = (2 * i + 1) * dim;
      for (let d = 0, q = i * dim; d < dim; d++, q++) {
        const inner = a * (src[q] + src[q + dim]);
        out[o + d] = outer === 0 ? inner : b * (src[q - dim] + src[q + d2]) + inner;
      }
    }
  } else {
    for (let i = from; i <= to; i++) {
      const o = (2 * i + 1) * dim;
      for (let d = 0; d < dim; d++) {
        const q = i * dim + d;
        let s = weights[skip] * (src[q - outer * dim] + src[q + (outer + 1) * dim]);
        for (let r = outer - 1; r >= 0; r--) {
          s += weights[rings - 1 - r] * (src[q - r * dim] + src[q + (r + 1) * dim]);
        }
        out[o + d] = s;
      }
    }
  }
  return out;
}

/**
 * One step of the cubic B-spline rule on n vectors of `dim` numbers (dim ≤ 16), flat in src,
 * into out (2n − 1 values, 2n closed). No checks.
 * With `lo` and `hi`, only the values made from frame i for lo ≤ i ≤ hi are written (out[2i]
 * and, where an interval follows i, out[2i + 1]), by the same arithmetic as a whole step
 * (densify's local updates, path.js).
 * @template {Float64Array} T
 * @param {Float64Array} src
 * @param {number} n
 * @param {number} dim
 * @param {boolean} closed
 * @param {T} out
 * @param {number} [lo]
 * @param {number} [hi]
 * @returns {T}
 */
export function bSplineFlat(src, n, dim, closed, out, lo = 0, hi = n - 1) {
  for (let i = lo; i <= hi; i++) {
    const o = 2 * i * dim;
    const p = i * dim;
    if (closed || (i > 0 && i < n - 1)) {
      const before = wrapNear(i - 1, n) * dim;
      const after = wrapNear(i + 1, n) * dim;
      for (let d = 0; d < dim; d++) {
        out[o + d] = (src[before + d] + 6 * src[p + d] + src[after + d]) / 8;
      }
    } else {
      // An open end stays exactly (its reflected ghosts average to it, up to rounding).
      for (let d = 0; d < dim; d++) out[o + d] = src[p + d];
    }
    if (closed || i < n - 1) {
      const after = wrapNear(i + 1, n) * dim;
      for (let d = 0; d < dim; d++) out[o + dim + d] = (src[p + d] + src[after + d]) / 2;
    }
  }
  return out;
}

// The rotation rules, on unit quaternions (quaternion.js): frame i of a level at Q[4i …], the
// short-arc relative rotation of interval i, R_iᵀ R_{i+1}, at A[4i …] (adjacentQuaternions).
// Each step writes the next level's quaternions; densify turns them into matrices at the end.

/**
 * Writes the short-arc quaternions (w ≥ 0) of R_iᵀ R_{i+1} of n frames into A, one an
 * interval (n − 1 open, n closed), and returns the number of intervals. With `lo` and `hi`,
 * only the intervals i with lo ≤ i ≤ hi.
 * @param {Float64Array} Q
 * @param {number} n
 * @param {boolean} closed
 * @param {Float64Array} A
 * @param {number} [lo]
 * @param {number} [hi]
 * @returns {number}
 */
export function adjacentQuaternions(Q, n, closed, A, lo = 0, hi = n - 1) {
  const m = closed ? n : n - 1;
  const last = Math.min(hi, m - 1);
  for (let i = lo; i <= last; i++) quatShortRelative(Q, i * 4, Q, wrapNear(i + 1, n) * 4, A, i * 4);
  return m;
}

/**
 * Returns the unit quaternion of R_aᵀ R_j (a a real frame, j any; A the adjacentQuaternions of
 * the frames), continued along the short arcs between them; past an open end, R_j is the
 * geodesic reflection of a real frame through the end, R_eᵀ R_{e−k} = (R_eᵀ R_{e+k})⁻¹. The
 * general case, for the intervals near open ends and for the step-through's explanations.
 * @param {Float64Array} A
 * @param {number} n
 * @param {boolean} closed
 * @param {number} a
 * @param {number} j
 * @returns {Float64Array}
 */
export function continuedRelative(A, n, closed, a, j) {
  const back = new Float64Array(4);
  const { through, of } = neighbour(j, n, closed);
  if (through !== undefined && of !== undefined) {
    const q = continuedRelative(A, n, closed, a, through);
    const mirror = continuedRelative(A, n, closed, through, of);
    return quatMultiply(q, 0, quatConjugate(mirror, 0, mirror, 0), 0, q, 0);
  }
  const q = Float64Array.of(1, 0, 0, 0);
  if (j > a) for (let k = a; k < j; k++) quatMultiply(q, 0, A, wrap(k, n) * 4, q, 0);
  else for (let k = a - 1; k >= j; k--) quatMultiply(q, 0, quatConjugate(A, wrap(k, n) * 4, back, 0), 0, q, 0); // prettier-ignore
  return q;
}

/**
 * Writes the unit quaternion of Mᵀ R_j into out[o …] and returns out: M is the SLERP midpoint
 * of frames i and i + 1 (M = R_i h, h the half of the short arc A_i), R_j any frame of the
 * stencil, ghosts included, continued along the arcs (continuedRelative): h A_{i+1} … for
 * j > i, conj(h) conj(A_{i−1}) … for j ≤ i. Its logarithm (quaternionToPhiUnchecked, on the
 * continued branch) is what the relative-rotation rules weight.
 * @param {Float64Array} A
 * @param {number} n
 * @param {boolean} closed
 * @param {number} i
 * @param {number} j
 * @param {Float64Array} out
 * @param {number} o
 * @returns {Float64Array}
 */
export function midpointRelative(A, n, closed, i, j, out, o) {
  const half = quatHalf(A, i * 4, new Float64Array(4), 0);
  if (j > i) return quatMultiply(half, 0, continuedRelative(A, n, closed, i + 1, j), 0, out, o);
  quatConjugate(half, 0, half, 0);
  return quatMultiply(half, 0, continuedRelative(A, n, closed, i, j), 0, out, o);
}

const h = new Float64Array(4);
const hConj = new Float64Array(4);
const arm = new Float64Array(8);
const sum = new Float64Array(3);
const e = new Float64Array(4);

/**
 * Adds weight · log(q) (q at q[o …], |log| < 2π on the continued branch) to sum.
 * @param {Float64Array} q
 * @param {number} o
 * @param {number} weight
 */
function addLog(q, o, weight) {
  const k = weight * logScale(q[o], q[o + 1], q[o + 2], q[o + 3]);
  sum[0] += k * q[o + 1];
  sum[1] += k * q[o + 2];
  sum[2] += k * q[o + 3];
}

/**
 * Writes the SLERP midpoint of frames i and i + 1 (wrapped) of Q, normalize(q_i ± q_{i+1})
 * with the sign of the short arc, into out at frame k.
 * @param {Float64Array} Q
 * @param {number} n
 * @param {number} i
 * @param {Float64Array} out
 * @param {number} k
 */
function midpoint(Q, n, i, out, k) {
  const a = i * 4;
  const b = wrapNear(i + 1, n) * 4;
  const o = k * 4;
  const dot = Q[a] * Q[b] + Q[a + 1] * Q[b + 1] + Q[a + 2] * Q[b + 2] + Q[a + 3] * Q[b + 3];
  const s = dot < 0 ? -1 : 1;
  for (let c = 0; c < 4; c++) out[o + c] = Q[a + c] + s * Q[b + c];
  quatNormalize(out, o);
}

/**
 * Copies quaternions lo … hi of Q to the even frames of out.
 * @param {Float64Array} Q
 * @param {number} lo
 * @param {number} hi
 * @param {Float64Array} out
 */
function copyEven(Q, lo, hi, out) {
  for (let i = lo; i <= hi; i++) {
    const a = i * 4;
    const b = 2 * a;
    out[b] = Q[a];
    out[b + 1] = Q[a + 1];
    out[b + 2] = Q[a + 2];
    out[b + 3] = Q[a + 3];
  }
}

/**
 * One SLERP step on n unit quaternions: inputs at even frames, the midpoint of the short arc
 * between consecutive ones at odd frames (n − 1 open, n closed). No checks.
 * @param {Float64Array} Q
 * @param {number} n
 * @param {boolean} closed
 * @param {Float64Array} out
 * @param {number} [lo] with hi: only the frames made from frames lo … hi (see interpolatingFlat)
 * @param {number} [hi]
 * @returns {Float64Array}
 */
export function slerpQuaternionStep(Q, n, closed, out, lo = 0, hi = n - 1) {
  copyEven(Q, lo, hi, out);
  const last = Math.min(hi, closed ? n - 1 : n - 2);
  for (let i = lo; i <= last; i++) midpoint(Q, n, i, out, 2 * i + 1);
  return out;
}

/**
 * One interpolating step on n unit quaternions Q (A their adjacentQuaternions) into out:
 * inputs at even frames, the frame between R_i and R_{i+1} is M exp(Σ_j w_j log(Mᵀ R_j)) over
 * R_{i+first} …, M the SLERP midpoint (see the top of this module). `ends`: 'reflect'
 * (geodesic ghosts) or 'clamp' (the end rotation itself, the assignment's eq. 3). No checks.
 *
 * With M = R_i h (h the half of A_i), Mᵀ R_{i+1} = h and Mᵀ R_i = conj(h): their logarithms
 * are opposite, so under symmetric weights the two inner terms cancel exactly and are not
 * formed. Ring r ≥ 1 reaches Mᵀ R_{i+1+r} = h A_{i+1} … A_{i+r} and Mᵀ R_{i−r} =
 * conj(h) conj(A_{i−1}) … conj(A_{i−r}), products of short arcs taken on their continued
 * branch by the logarithm.
 * @param {Float64Array} Q
 * @param {Float64Array} A
 * @param {number} n
 * @param {boolean} closed
 * @param {readonly number[]} weights summing to 1, symmetric
 * @param {number} first offset of the first weight from i (−1 for 4-point, −2 for 6-point)
 * @param {'reflect' | 'clamp'} ends
 * @param {Float64Array} out
 * @param {number} [lo] with hi: only the frames made from frames lo … hi (see interpolatingFlat)
 * @param {number} [hi]
 * @returns {Float64Array}
 */
export function relativeQuaternionStep(
  Q,
  A,
  n,
  closed,
  weights,
  first,
  ends,
  out,
  lo = 0,
  hi = n - 1,
) {
  copyEven(Q, lo, hi, out);
  const last = Math.min(hi, closed ? n - 1 : n - 2);
  const rings = -first;
  for (let i = lo; i <= last; i++) {
    quatHalf(A, i * 4, h, 0);
    if (closed || (i - rings >= 0 && i + 1 + rings <= n - 1)) {
      // Away from open ends: extend both arms by one adjacent arc a ring.
      let sx = 0, sy = 0, sz = 0; // prettier-ignore
      arm.set(h, 0);
      quatConjugate(h, 0, arm, 4);
      for (let r = 1; r <= rings; r++) {
        quatMultiply(arm, 0, A, wrapNear(i + r, n) * 4, arm, 0);
        quatMultiply(arm, 4, quatConjugate(A, wrapNear(i - r, n) * 4, hConj, 0), 0, arm, 4);
        const kr = weights[1 - first + r] * logScale(arm[0], arm[1], arm[2], arm[3]);
        const kl = weights[-first - r] * logScale(arm[4], arm[5], arm[6], arm[7]);
        sx += kr * arm[1] + kl * arm[5];
        sy += kr * arm[2] + kl * arm[6];
        sz += kr * arm[3] + kl * arm[7];
      }
      sum[0] = sx;
      sum[1] = sy;
      sum[2] = sz;
    } else {
      sum[0] = 0;
      sum[1] = 0;
      sum[2] = 0;
      for (let r = 1; r <= rings; r++) {
        let right = i + 1 + r;
        let left = i - r;
        if (ends === 'clamp') {
          right = Math.min(n - 1, right);
          left = Math.max(0, left);
        }
        midpointRelative(A, n, closed, i, right, arm, 0);
        midpointRelative(A, n, closed, i, left, arm, 4);
        addLog(arm, 0, weights[1 - first + r]);
        addLog(arm, 4, weights[-first - r]);
      }
    }
    quatExp(sum[0], sum[1], sum[2], e, 0);
    const o = (2 * i + 1) * 4;
    quatMultiply(Q, i * 4, h, 0, out, o);
    quatMultiply(out, o, e, 0, out, o);
    quatNormalize(out, o);
  }
  return out;
}

let adjacentLogs = new Float64Array(0);

/**
 * One cubic B-spline step on n unit quaternions Q (A their adjacentQuaternions) into out,
 * with geodesic averages (see the top of this module): frame i moves to
 * R_i exp((log(R_iᵀ R_{i+1}) + log(R_iᵀ R_{i−1})) / 8) = R_i exp((L_i − L_{i−1}) / 8), the new
 * odd frames are SLERP midpoints; open ends stay (their reflected ghosts give L_{−1} = L_0).
 * No checks.
 * @param {Float64Array} Q
 * @param {Float64Array} A
 * @param {number} n
 * @param {boolean} closed
 * @param {Float64Array} out
 * @param {number} [lo] with hi: only the frames made from frames lo … hi (see interpolatingFlat)
 * @param {number} [hi]
 * @returns {Float64Array}
 */
export function bSplineQuaternionStep(Q, A, n, closed, out, lo = 0, hi = n - 1) {
  const m = closed ? n : n - 1;
  if (adjacentLogs.length < m * 3) adjacentLogs = new Float64Array(m * 3);
  const L = adjacentLogs;
  // The logarithms frames lo … hi read: those of intervals lo − 1 … hi.
  for (let j = lo - 1; j <= hi; j++) {
    const i = closed ? wrapNear(j, n) : j;
    if (i < 0 || i >= m) continue;
    quaternionToPhiUnchecked(A[i * 4], A[i * 4 + 1], A[i * 4 + 2], A[i * 4 + 3], L, i * 3);
  }
  for (let i = lo; i <= hi; i++) {
    const o = 2 * i * 4;
    if (!closed && (i === 0 || i === n - 1)) {
      for (let c = 0; c < 4; c++) out[o + c] = Q[i * 4 + c];
    } else {
      const a = i * 3;
      const b = wrapNear(i - 1, n) * 3;
      quatExp((L[a] - L[b]) / 8, (L[a + 1] - L[b + 1]) / 8, (L[a + 2] - L[b + 2]) / 8, e, 0);
      quatMultiply(Q, i * 4, e, 0, out, o);
      quatNormalize(out, o);
    }
    if (i < m) midpoint(Q, n, i, out, 2 * i + 1);
  }
  return out;
}
