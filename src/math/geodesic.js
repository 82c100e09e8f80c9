/**
 * Geodesics and angular velocity on the rotations, for the write-up's figures.
 *
 *   exp(phi) = phiToR(phi) (eq. 6.2);  log(R) = RToPhi(R), the principal value, |phi| ≤ pi
 *   slerp(R0, R1, t) = R0 exp(t log(R0ᵀ R1)): constant angular velocity along the shortest arc
 *   world angular velocity between frames i and i + 1:  omega_i = log(R_{i+1} R_iᵀ) / step
 *     (radians per keyframe interval; its length is the angular speed that diagnose plots)
 *
 * Layout as in rotation.js: matrices column-major, 9 numbers; vectors 3 numbers.
 */
import {
  multiply,
  multiplyTransposeA,
  phiToRUnchecked,
  RToPhiUnchecked,
  transpose,
} from './rotation.js';

const rel = new Float64Array(9);
const relPhi = new Float64Array(3);
const E = new Float64Array(9);
const Rt = new Float64Array(9);

/** @typedef {import('./types.js').Mat3} Mat3 */

/**
 * Returns R0 exp(t log(R0ᵀ R1)), the point at t ∈ [0, 1] of the shortest arc from R0 to R1.
 * @param {Mat3} R0
 * @param {Mat3} R1
 * @param {number} t
 */
export function slerp(R0, R1, t, out = new Float64Array(9)) {
  RToPhiUnchecked(multiplyTransposeA(R0, R1, rel), relPhi);
  phiToRUnchecked(t * relPhi[0], t * relPhi[1], t * relPhi[2], E);
  return multiply(R0, E, out);
}

/**
 * Returns log(B Aᵀ): the turn from A to B as a world-frame rotation vector (radians).
 * @param {Mat3} A
 * @param {Mat3} B
 */
export function worldTurn(A, B, out = new Float64Array(3)) {
  multiply(B, transpose(A, Rt), rel);
  return RToPhiUnchecked(rel, out);
}

/**
 * Returns the world angular velocities of consecutive frames, flat (3 numbers per interval,
 * n − 1 intervals): omega_i = log(R_{i+1} R_iᵀ) / step, in radians per keyframe interval.
 * @param {Mat3[]} rotations
 */
export function angularVelocities(rotations, step = 1) {
  const n = rotations.length;
  const out = new Float64Array(Math.max(0, n - 1) * 3);
  const w = new Float64Array(3);
  for (let i = 0; i + 1 < n; i++) {
    worldTurn(rotations[i], rotations[i + 1], w);
    out[i * 3] = w[0] / step;
    out[i * 3 + 1] = w[1] / step;
    out[i * 3 + 2] = w[2] / step;
  }
  return out;
}

/**
 * Returns the angle (radians, in [0, pi]) between each two consecutive angular velocities of
 * `omega` (flat, as angularVelocities returns): how much the axis of turning changes. An
 * interval that does not turn (|omega| = 0) has no axis; its angles count as 0.
 * @param {ArrayLike<number>} omega
 */
export function turningAngles(omega) {
  const n = omega.length / 3;
  const out = new Float64Array(Math.max(0, n - 1));
  for (let i = 0; i + 1 < n; i++) {
    const a = i * 3;
    const b = a + 3;
    const dot = omega[a] * omega[b] + omega[a + 1] * omega[b + 1] + omega[a + 2] * omega[b + 2];
    const cx = omega[a + 1] * omega[b + 2] - omega[a + 2] * omega[b + 1];
    const cy = omega[a + 2] * omega[b] - omega[a] * omega[b + 2];
    const cz = omega[a] * omega[b + 1] - omega[a + 1] * omega[b];
    // atan2 of |a × b| and a·b keeps small angles that acos of a normalised dot would lose.
    const cross = Math.hypot(cx, cy, cz);
    out[i] = cross === 0 && dot === 0 ? 0 : Math.atan2(cross, dot);
  }
  return out;
}
