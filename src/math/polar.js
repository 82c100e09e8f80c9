/** @typedef {import('./types.js').Mat3} Mat3 */
/**
 * The orthogonal polar factor of a 3×3 matrix, M = Q·S with Q a rotation and S symmetric
 * positive definite (for det M > 0), by Higham's scaled Newton iteration
 *   X ← ½ (γ X + X⁻ᵀ / γ),  γ = (‖X⁻¹‖_F / ‖X‖_F)^½,
 * which converges quadratically from X = M. Q is also the rotation nearest to M in the
 * Frobenius norm. About 20 times faster than the eigenvector route (eigen.js), so the page can
 * diagnose thousands of direct-R frames while a keyframe is dragged.
 */

/** Newton steps at most; from a direct-R matrix it converges in 4 to 7. */
const MAX_STEPS = 30;

/** Convergence: the step changed X by less than this (Frobenius). */
const CONVERGED = 1e-14;

/**
 * Writes the polar factor of M into out and returns true, or returns false without a
 * result when det M ≤ 0 or M is too close to singular for the iteration to be trusted.
 * @param {Mat3} M
 * @param {Mat3} out
 * @returns {boolean}
 */
export function polarFactor(M, out) {
  let a0 = M[0], a1 = M[1], a2 = M[2], a3 = M[3], a4 = M[4], a5 = M[5], a6 = M[6], a7 = M[7], a8 = M[8]; // prettier-ignore
  for (let step = 0; step < MAX_STEPS; step++) {
    // Cofactors c_k: X⁻ᵀ = C / det, with C the cofactor matrix (same layout as X).
    const c0 = a4 * a8 - a5 * a7, c1 = a5 * a6 - a3 * a8, c2 = a3 * a7 - a4 * a6; // prettier-ignore
    const c3 = a2 * a7 - a1 * a8, c4 = a0 * a8 - a2 * a6, c5 = a1 * a6 - a0 * a7; // prettier-ignore
    const c6 = a1 * a5 - a2 * a4, c7 = a2 * a3 - a0 * a5, c8 = a0 * a4 - a1 * a3; // prettier-ignore
    const d = a0 * c0 + a1 * c1 + a2 * c2;
    const normX2 = a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3 + a4 * a4 + a5 * a5 + a6 * a6 + a7 * a7 + a8 * a8; // prettier-ignore
    // det ≤ 0 has no rotation as polar factor; a tiny det makes X⁻ᵀ unreliable.
    if (!(d > 1e-10 * normX2 * Math.sqrt(normX2))) return false;
    const normC2 = c0 * c0 + c1 * c1 + c2 * c2 + c3 * c3 + c4 * c4 + c5 * c5 + c6 * c6 + c7 * c7 + c8 * c8; // prettier-ignore
    const gamma = Math.sqrt(Math.sqrt(normC2) / d / Math.sqrt(normX2));
    const g = 0.5 * gamma;
    const h = 0.5 / (gamma * d);
    const b0 = g * a0 + h * c0, b1 = g * a1 + h * c1, b2 = g * a2 + h * c2; // prettier-ignore
    const b3 = g * a3 + h * c3, b4 = g * a4 + h * c4, b5 = g * a5 + h * c5; // prettier-ignore
    const b6 = g * a6 + h * c6, b7 = g * a7 + h * c7, b8 = g * a8 + h * c8; // prettier-ignore
    const change = (b0 - a0) ** 2 + (b1 - a1) ** 2 + (b2 - a2) ** 2 + (b3 - a3) ** 2 + (b4 - a4) ** 2 + (b5 - a5) ** 2 + (b6 - a6) ** 2 + (b7 - a7) ** 2 + (b8 - a8) ** 2; // prettier-ignore
    a0 = b0;
    a1 = b1;
    a2 = b2;
    a3 = b3;
    a4 = b4;
    a5 = b5;
    a6 = b6;
    a7 = b7;
    a8 = b8; // prettier-ignore
    if (change < CONVERGED * CONVERGED) {
      out[0] = a0;
      out[1] = a1;
      out[2] = a2;
      out[3] = a3;
      out[4] = a4;
      out[5] = a5;
      out[6] = a6;
      out[7] = a7;
      out[8] = a8; // prettier-ignore
      return true;
    }
  }
  return false;
}
