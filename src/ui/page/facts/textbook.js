// The textbook conversions, written as the assignment's equations give them with no care at
// the ends, which the write-up measures against the page's own (src/math/rotation.js).
import { hat, multiply } from '../../../math/rotation.js';

/**
 * The textbook RTophi: eq. 5.8 and 6.8 as written, with no care at the ends.
 * @param {ArrayLike<number>} R column-major
 */
export function textbookRToPhi(R) {
  const theta = Math.acos(Math.min(1, Math.max(-1, (R[0] + R[4] + R[8] - 1) / 2)));
  const s = 2 * Math.sin(theta);
  const u = [(R[5] - R[7]) / s, (R[6] - R[2]) / s, (R[1] - R[3]) / s];
  return u.map((x) => theta * x);
}

/**
 * The textbook phiToR: eq. 6.2 as written, sin θ/θ and (1 − cos θ)/θ² with no series.
 * @param {number[]} phi
 */
export function textbookPhiToR(phi) {
  const theta = Math.hypot(phi[0], phi[1], phi[2]);
  const A = Math.sin(theta) / theta;
  const B = (1 - Math.cos(theta)) / (theta * theta);
  const K = hat(phi);
  const K2 = multiply(K, K);
  return Array.from(K, (k, e) => (e % 4 === 0 ? 1 : 0) + A * k + B * K2[e]);
}

/**
 * The atan2 form of RTophi: θ = atan2(½‖vee(R − Rᵀ)‖, ½(tr R − 1)) and φ = θ·v/‖v‖ with
 * v = ½ vee(R − Rᵀ), the axis still from the skew part only.
 * @param {ArrayLike<number>} R column-major
 */
export function atan2RToPhi(R) {
  const v = [0.5 * (R[5] - R[7]), 0.5 * (R[6] - R[2]), 0.5 * (R[1] - R[3])];
  const s = Math.hypot(...v);
  const theta = Math.atan2(s, 0.5 * (R[0] + R[4] + R[8] - 1));
  return v.map((x) => (s === 0 ? 0 : (x * theta) / s));
}

/**
 * Error of φ' against φ, allowing −φ at θ = π (the same rotation).
 * @param {number[]} phi
 * @param {number[]} exact
 * @param {boolean} atPi
 */
export function phiError(phi, exact, atPi) {
  const d = (/** @type {number} */ sign) => Math.hypot(...phi.map((x, k) => x - sign * exact[k]));
  const e = atPi ? Math.min(d(1), d(-1)) : d(1);
  return Number.isNaN(e) ? NaN : e;
}
