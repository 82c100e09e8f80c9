/**
 * How far a student's result is from the reference, one number per comparison. Matrices are
 * column-major mat3, vectors 3 numbers; NaN never compares as small (it propagates to NaN,
 * which the checks treat as a failure).
 */
import { mat3 } from 'gl-matrix';

/**
 * Returns max |A_k − B_k| over the nine entries.
 * @param {ArrayLike<number>} A
 * @param {ArrayLike<number>} B
 */
export function matrixDistance(A, B) {
  let worst = 0;
  for (let k = 0; k < 9; k++) worst = maxOrNaN(worst, Math.abs(A[k] - B[k]));
  return worst;
}

/**
 * Returns max |a_k − b_k| over the three components.
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 */
export function vectorDistance(a, b) {
  let worst = 0;
  for (let k = 0; k < 3; k++) worst = maxOrNaN(worst, Math.abs(a[k] - b[k]));
  return worst;
}

/**
 * Returns the error of a matrix near the identity relative to its angle θ: the difference of
 * the skew parts vee(A − Aᵀ)/2 (which carry the rotation, of size θ) divided by θ, or the
 * absolute difference of the entries, whichever is larger. Entries near 1 cannot be closer
 * than rounding (2e-16) however small θ is, so only the skew part is measured relatively.
 * @param {ArrayLike<number>} A
 * @param {ArrayLike<number>} B
 * @param {number} theta
 */
export function smallRotationError(A, B, theta) {
  const sx = 0.5 * (A[5] - A[7] - (B[5] - B[7]));
  const sy = 0.5 * (A[6] - A[2] - (B[6] - B[2]));
  const sz = 0.5 * (A[1] - A[3] - (B[1] - B[3]));
  const skew = Math.max(Math.abs(sx), Math.abs(sy), Math.abs(sz)) / theta;
  return maxOrNaN(skew, matrixDistance(A, B));
}

/**
 * Returns the distance from φ to the nearest rotation vector of the same rotation as φRef:
 * φRef itself, or, for angles within `window` of π, its antipode φRef − 2π·u (for θ = π
 * exactly, −φRef), since both name the same rotation there.
 * @param {ArrayLike<number>} phi
 * @param {ArrayLike<number>} phiRef
 */
export function phiDistanceModHalfTurn(phi, phiRef, window = 1e-6) {
  const direct = vectorDistance(phi, phiRef);
  const theta = Math.hypot(phiRef[0], phiRef[1], phiRef[2]);
  if (!(theta > Math.PI - window)) return direct;
  const k = (theta - 2 * Math.PI) / theta;
  const antipode = [k * phiRef[0], k * phiRef[1], k * phiRef[2]];
  return minOrNaN(direct, vectorDistance(phi, antipode));
}

/**
 * Returns ‖RᵀR − I‖ (largest entry) and |det R − 1|, whichever is larger.
 * @param {ArrayLike<number>} R
 */
export function rotationDefect(R) {
  let worst = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const g = R[i * 3] * R[j * 3] + R[i * 3 + 1] * R[j * 3 + 1] + R[i * 3 + 2] * R[j * 3 + 2];
      worst = maxOrNaN(worst, Math.abs(g - (i === j ? 1 : 0)));
    }
  }
  return maxOrNaN(
    worst,
    Math.abs(mat3.determinant(/** @type {import('gl-matrix').ReadonlyMat3} */ (R)) - 1),
  );
}

/**
 * @param {number} a
 * @param {number} b
 */
function maxOrNaN(a, b) {
  return Number.isNaN(a) || Number.isNaN(b) ? NaN : Math.max(a, b);
}

/**
 * @param {number} a
 * @param {number} b
 */
function minOrNaN(a, b) {
  return Number.isNaN(a) || Number.isNaN(b) ? NaN : Math.min(a, b);
}
