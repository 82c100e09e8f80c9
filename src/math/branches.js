/**
 * The branches of the rotation vector. A rotation by theta about u is also the rotation by
 * theta + 2πk about u for every integer k: the vectors (theta + 2πk)u are all "its" phi, and
 * RToPhi returns the one with |phi| ≤ pi. Averaging phi of keyframes that turn on past pi
 * needs, for each keyframe, the representative nearest to the one chosen for the keyframe
 * before it, and those choices must be kept between passes (re-deriving phi with RToPhi at
 * every pass throws them away again).
 */
import { phiToRUnchecked, RToPhiUnchecked } from './rotation.js';
import { subdividedCount, subdivideFlat } from './subdivision.js';

const TWO_PI = 2 * Math.PI;

/** @typedef {import('./types.js').Mat3} Mat3 */

/**
 * Returns, of the vectors (theta + 2πk)u equal as rotations to phi = theta·u, the one nearest to `reference`.
 * @param {ArrayLike<number>} phi
 * @param {ArrayLike<number>} reference
 */
export function nearestBranch(phi, reference, out = new Float64Array(3)) {
  const theta = Math.hypot(phi[0], phi[1], phi[2]);
  if (theta === 0) {
    // The identity: its other representatives 2πk·u have every axis; 0 is kept.
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
    return out;
  }
  const ux = phi[0] / theta, uy = phi[1] / theta, uz = phi[2] / theta; // prettier-ignore
  // |(theta + 2πk)u − r|² = (theta + 2πk − r·u)² + const: the best k rounds (r·u − theta) / 2π.
  const along = reference[0] * ux + reference[1] * uy + reference[2] * uz;
  const length = theta + TWO_PI * Math.round((along - theta) / TWO_PI);
  out[0] = length * ux;
  out[1] = length * uy;
  out[2] = length * uz;
  return out;
}

/**
 * Returns, of phi and its one alternative phi − 2π phi/|phi|, the one nearer to `reference`.
 * @param {ArrayLike<number>} phi
 * @param {ArrayLike<number>} reference
 */
export function nearerOfTwo(phi, reference, out = new Float64Array(3)) {
  const theta = Math.hypot(phi[0], phi[1], phi[2]);
  const k = theta === 0 ? 0 : 1 - TWO_PI / theta;
  /**
   * @param {number} s
   */
  const d = (s) => Math.hypot(s * phi[0] - reference[0], s * phi[1] - reference[1], s * phi[2] - reference[2]); // prettier-ignore
  const s = d(k) < d(1) ? k : 1;
  out[0] = s * phi[0];
  out[1] = s * phi[1];
  out[2] = s * phi[2];
  return out;
}

/**
 * Returns the rotation vectors of `rotations` (flat, 3 numbers each) with each one chosen by
 * `choose(phi, previous, out)` against the one before it (default nearestBranch); the first
 * is RToPhi's.
 * @param {Mat3[]} rotations
 */
export function unwrapPhi(rotations, choose = nearestBranch) {
  const n = rotations.length;
  const out = new Float64Array(n * 3);
  const phi = new Float64Array(3);
  for (let i = 0; i < n; i++) {
    RToPhiUnchecked(rotations[i], phi);
    if (i === 0) out.set(phi, 0);
    else choose(phi, out.subarray((i - 1) * 3, i * 3), out.subarray(i * 3, i * 3 + 3));
  }
  return out;
}

/**
 * Returns `levels` passes of subdivision with tension w (0: linear, 1/16: 4-point) applied to
 * the rotation vectors `phi` (flat, n keyframes) kept from pass to pass, never re-derived:
 * { phi (flat), rotations (flat, 9 numbers a frame), count }.
 * @param {Float64Array} phi
 * @param {number} n
 * @param {number} levels
 * @param {number} w
 */
export function subdividePhiKept(phi, n, levels, w, closed = false) {
  let values = phi;
  let count = n;
  for (let level = 0; level < levels; level++) {
    const next = subdividedCount(count, closed);
    values = subdivideFlat(values, count, 3, w, closed, new Float64Array(next * 3));
    count = next;
  }
  const rotations = new Float64Array(count * 9);
  for (let k = 0; k < count; k++) {
    phiToRUnchecked(values[k * 3], values[k * 3 + 1], values[k * 3 + 2], rotations, k * 9);
  }
  return { phi: values, rotations, count };
}
