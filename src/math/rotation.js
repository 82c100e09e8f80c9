import { InputError } from './errors.js';
import { mat3, vec3 } from 'gl-matrix';
import { nearestRotationQuaternion } from './eigen.js';
import { ROTATION_TOLERANCE } from './limits.js';
import { polarFactor } from './polar.js';
import { quatMultiply, quatToR } from './quaternion.js';

/** @typedef {import('./types.js').Mat3} Mat3 @typedef {import('./types.js').Vec3} Vec3 */

/**
 * Rotation matrices and rotation vectors.
 *
 * Layout: a matrix is 9 numbers in gl-matrix's mat3 order, column-major, R[col * 3 + row];
 * a vector is 3 numbers. Results are Float64Array unless an `out` is passed: unlike
 * gl-matrix, `out` comes last and is optional (a new Float64Array when left out), and the
 * *Unchecked kernels take (array, offset) pairs as quaternion.js does. A matrix as people
 * write it, 3 rows of 3, converts with fromRows and toRows (the one pair of the page).
 *
 * Notation of the assignment: phi = theta * u, theta = |phi| the angle, u the unit axis.
 *
 *   hat(phi) = [phi]x = |  0   -z    y |        vee([phi]x) = phi
 *                      |  z    0   -x |
 *                      | -y    x    0 |
 *
 *   phiToR (Rodrigues, eq. 6.2):  R = I + A [phi]x + B [phi]x^2,
 *                                 A = sin(theta) / theta,  B = (1 - cos(theta)) / theta^2
 *     with 1 - cos(theta) written 2 sin^2(theta / 2), and Taylor series of A, B and cos(theta)
 *     below SMALL_ANGLE, where sin(theta) / theta and the division by theta^2 lose digits.
 *
 *   RToPhi (eq. 5.8 and 6.8):     cos(theta) = (trace R - 1) / 2,  u = vee(R - R^T) / (2 sin theta)
 *     Both formulas fail where they matter: acos of the trace loses every digit of a small
 *     theta (theta = 1e-8 gives trace = 3 exactly), and dividing by sin(theta) fails near pi.
 *     So RToPhi goes through the unit quaternion q = (w, v) = (cos(theta/2), sin(theta/2) u),
 *     extracted by Shepperd's method (the largest of w, |x|, |y|, |z| is found from the
 *     diagonal, the others from sums and differences of off-diagonal entries), then
 *     theta = 2 atan2(|v|, w), accurate to rounding at every angle including 0 and pi.
 *
 *   The extremes of double precision: |phi|^2 overflows beyond |phi| ≈ 1.3e154 and |v|^2
 *   underflows below |v| ≈ 1.5e-154, so there both functions take the norm scaled by the
 *   largest component. phiToR accepts every finite phi: exp is defined for every phi, and
 *   sin and cos reduce a huge angle mod 2pi exactly (JavaScript's Math.sin does for every
 *   finite double); beyond 1e154 one unit in the last place of theta exceeds 2pi, so the
 *   angle then carries no information, but the result is still a rotation.
 */

/** Angles below this use Taylor series in phiToR (error of the truncated series < 1e-17). */
export const SMALL_ANGLE = 1e-4;

/**
 * Below this tan(theta/2) (theta ≈ 3.6°) quaternionToPhiUnchecked takes atan from its series:
 * as accurate as atan2 and several times cheaper, for the many small turns of dense paths.
 */
export const SERIES_HALF_TAN = 1 / 32;

/** Below this, x² + y² + z² may have underflowed: the norm is then scaled (see norm3). */
const TINY_SQUARE = 1e-290;

/** Largest ‖RᵀR − I‖_F and |det R − 1| accepted for a rotation (reason in limits.js). */
export const ORTHOGONALITY_TOLERANCE = ROTATION_TOLERANCE;
export const DETERMINANT_TOLERANCE = ROTATION_TOLERANCE;

// gl-matrix's mat3 and vec3 do the generic products here (into our Float64Array outs).
// phiToR and RToPhi are written out because they need our numerics: Taylor series near
// theta = 0 and Shepperd's method (gl-matrix's quat.getAxisAngle takes acos, which loses
// every digit of a small theta).

/**
 * Returns a new 3×3 identity matrix.
 * @param {Mat3} [out]
 * @returns {Mat3}
 */
export function identity(out = new Float64Array(9)) {
  mat3.identity(out);
  return out;
}

/**
 * Returns the skew-symmetric matrix [phi]x, so that hat(phi)·v = phi × v.
 * @param {Vec3} phi
 * @param {Mat3} [out]
 * @returns {Mat3}
 */
export function hat(phi, out = new Float64Array(9)) {
  const [x, y, z] = phi;
  out[0] = 0;
  out[1] = z;
  out[2] = -y;
  out[3] = -z;
  out[4] = 0;
  out[5] = x;
  out[6] = y;
  out[7] = -x;
  out[8] = 0;
  return out;
}

/**
 * Returns the vector of the skew-symmetric part of K, the inverse of hat on skew matrices.
 * @param {Mat3} K
 * @param {Vec3} [out]
 * @returns {Vec3}
 */
export function vee(K, out = new Float64Array(3)) {
  out[0] = 0.5 * (K[5] - K[7]);
  out[1] = 0.5 * (K[6] - K[2]);
  out[2] = 0.5 * (K[1] - K[3]);
  return out;
}

/**
 * Returns the product A·B of two 3×3 matrices (out may alias A or B).
 * @param {Mat3} A
 * @param {Mat3} B
 * @param {Mat3} [out]
 * @returns {Mat3}
 */
export function multiply(A, B, out = new Float64Array(9)) {
  mat3.multiply(out, A, B);
  return out;
}

/**
 * Returns Aᵀ·B without forming the transpose (out may alias A or B); hand-written because
 * gl-matrix has no fused transpose-multiply and the step-through calls it per frame.
 * @param {Mat3} A
 * @param {Mat3} B
 * @param {Mat3} [out]
 * @returns {Mat3}
 */
export function multiplyTransposeA(A, B, out = new Float64Array(9)) {
  const a0 = A[0], a1 = A[1], a2 = A[2], a3 = A[3], a4 = A[4], a5 = A[5], a6 = A[6], a7 = A[7], a8 = A[8]; // prettier-ignore
  const b0 = B[0], b1 = B[1], b2 = B[2], b3 = B[3], b4 = B[4], b5 = B[5], b6 = B[6], b7 = B[7], b8 = B[8]; // prettier-ignore
  out[0] = a0 * b0 + a1 * b1 + a2 * b2;
  out[1] = a3 * b0 + a4 * b1 + a5 * b2;
  out[2] = a6 * b0 + a7 * b1 + a8 * b2;
  out[3] = a0 * b3 + a1 * b4 + a2 * b5;
  out[4] = a3 * b3 + a4 * b4 + a5 * b5;
  out[5] = a6 * b3 + a7 * b4 + a8 * b5;
  out[6] = a0 * b6 + a1 * b7 + a2 * b8;
  out[7] = a3 * b6 + a4 * b7 + a5 * b8;
  out[8] = a6 * b6 + a7 * b7 + a8 * b8;
  return out;
}

/**
 * Returns the transpose of a 3×3 matrix (out may alias M).
 * @param {Mat3} M
 * @param {Mat3} [out]
 * @returns {Mat3}
 */
export function transpose(M, out = new Float64Array(9)) {
  mat3.transpose(out, M);
  return out;
}

/**
 * Returns M·v for a 3×3 matrix and a 3-vector.
 * @param {Mat3} M
 * @param {Vec3} v
 * @param {Vec3} [out]
 * @returns {Vec3}
 */
export function apply(M, v, out = new Float64Array(3)) {
  vec3.transformMat3(out, v, M);
  return out;
}

/**
 * Returns the determinant of a 3×3 matrix.
 * @param {Mat3} M
 * @returns {number}
 */
export function det(M) {
  return mat3.determinant(M);
}

/**
 * Returns ‖MᵀM − I‖_F, zero for a rotation (or a reflection).
 * @param {Mat3} M
 * @returns {number}
 */
export function orthogonalityError(M) {
  let sum = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = i; j < 3; j++) {
      const g = M[i * 3] * M[j * 3] + M[i * 3 + 1] * M[j * 3 + 1] + M[i * 3 + 2] * M[j * 3 + 2];
      const e = i === j ? g - 1 : g;
      sum += i === j ? e * e : 2 * e * e;
    }
  }
  return Math.sqrt(sum);
}

/**
 * Returns the column-major matrix of a 3×3 array of rows, rows[i][j] = R(i, j).
 * @param {number[][]} rows
 * @param {Mat3} [out]
 * @returns {Mat3}
 */
export function fromRows(rows, out = new Float64Array(9)) {
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) out[j * 3 + i] = rows[i][j];
  return out;
}

/**
 * Returns the 3×3 array of rows, rows[i][j] = R(i, j), of a column-major matrix.
 * @param {ArrayLike<number>} R
 * @returns {number[][]}
 */
export function toRows(R) {
  return [0, 1, 2].map((i) => [R[i], R[3 + i], R[6 + i]]);
}

/**
 * Returns why M is not a rotation matrix, or null when it is one (within the tolerances).
 * @param {unknown} M any value (checked here)
 * @returns {string | null}
 */
export function rotationProblem(M) {
  const m = /** @type {{ length?: unknown, [k: number]: unknown } | null | undefined} */ (M);
  if (m == null || typeof m.length !== 'number') return 'is not an array of 9 numbers';
  if (m.length !== 9) return `has ${m.length} entries instead of 9`;
  for (let k = 0; k < 9; k++) {
    const x = m[k];
    if (typeof x !== 'number' || !Number.isFinite(x)) {
      return `has a non-finite entry at row ${(k % 3) + 1}, column ${Math.floor(k / 3) + 1}`;
    }
  }
  // 9 finite numbers, checked above.
  const R = /** @type {Mat3} */ (m);
  const d = det(R);
  if (d <= 0) return `has determinant ${d.toPrecision(4)} ≤ 0 (a reflection or singular)`;
  const e = orthogonalityError(R);
  if (e > ORTHOGONALITY_TOLERANCE) {
    return `is not orthogonal: ‖RᵀR − I‖ = ${e.toExponential(2)} > ${ORTHOGONALITY_TOLERANCE}`;
  }
  if (Math.abs(d - 1) > DETERMINANT_TOLERANCE) return `has determinant ${d} instead of 1`;
  return null;
}

/**
 * Throws a RangeError naming `what` when M is not a rotation matrix; returns M otherwise.
 * @param {unknown} M any value (checked here)
 * @param {string} [what]
 * @returns {Mat3}
 */
export function assertRotation(M, what = 'R') {
  const problem = rotationProblem(M);
  if (problem) throw new InputError(`${what} is not a rotation matrix: it ${problem}`);
  return /** @type {Mat3} */ (M);
}

/**
 * Throws a RangeError naming `what` unless v is 3 finite numbers.
 * @param {unknown} value any value (checked here)
 * @param {string} [what]
 * @returns {Vec3}
 */
export function assertVector3(value, what = 'phi') {
  const v = /** @type {{ length?: unknown, [k: number]: unknown } | null | undefined} */ (value);
  if (v == null || typeof v.length !== 'number' || v.length !== 3) {
    throw new InputError(`${what} must be 3 numbers, got ${describe(v)}`);
  }
  for (let k = 0; k < 3; k++) {
    if (typeof v[k] !== 'number' || !Number.isFinite(v[k])) {
      throw new InputError(`${what} must be 3 finite numbers; entry ${k + 1} is ${v[k]}`);
    }
  }
  return /** @type {Vec3} */ (value);
}

/**
 * @param {{ length?: unknown } | null | undefined} v
 */
function describe(v) {
  if (v == null) return String(v);
  if (typeof v.length === 'number') return `${v.length} entries`;
  return typeof v;
}

/**
 * Returns |(x, y, z)| with no overflow or underflow of the squares: the components are
 * divided by the largest before squaring. Infinity only when the norm itself overflows.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 */
export function norm3(x, y, z) {
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (m === 0 || m === Infinity) return m;
  const a = x / m, b = y / m, c = z / m; // prettier-ignore
  return m * Math.sqrt(a * a + b * b + c * c);
}

/**
 * Writes R = exp([phi]x) into out[o … o + 8] without checking phi (for hot loops over
 * trusted data) and returns out.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {Mat3} out
 * @param {number} [o]
 * @returns {Mat3}
 */
export function phiToRUnchecked(x, y, z, out, o = 0) {
  const t2 = x * x + y * y + z * z;
  // |phi| beyond ≈ 1.3e154: theta² overflows to Infinity (and Infinity / Infinity is NaN).
  if (t2 === Infinity) return phiToRHuge(x, y, z, out, o);
  let A, B, c;
  if (t2 < SMALL_ANGLE * SMALL_ANGLE) {
    // Taylor series: sin(t)/t and (1 - cos t)/t^2 cancel catastrophically as t -> 0.
    A = 1 - (t2 / 6) * (1 - t2 / 20);
    B = 0.5 - (t2 / 24) * (1 - t2 / 30);
    c = 1 - (t2 / 2) * (1 - t2 / 12);
  } else {
    const t = Math.sqrt(t2);
    const s = Math.sin(0.5 * t);
    A = Math.sin(t) / t;
    B = (2 * s * s) / t2;
    c = Math.cos(t);
  }
  const Bxy = B * x * y, Bxz = B * x * z, Byz = B * y * z; // prettier-ignore
  const Ax = A * x, Ay = A * y, Az = A * z; // prettier-ignore
  out[o] = c + B * x * x;
  out[o + 1] = Bxy + Az;
  out[o + 2] = Bxz - Ay;
  out[o + 3] = Bxy - Az;
  out[o + 4] = c + B * y * y;
  out[o + 5] = Byz + Ax;
  out[o + 6] = Bxz + Ay;
  out[o + 7] = Byz - Ax;
  out[o + 8] = c + B * z * z;
  return out;
}

/**
 * phiToR for a finite phi whose theta² overflows: R = cos(theta) I + sin(theta) [u]x +
 * (1 − cos(theta)) u uᵀ with the unit axis u and the half angle theta / 2 formed from the
 * components divided by the largest, so neither overflows (theta itself may, above 1.8e308).
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {Mat3} out
 * @param {number} o
 */
function phiToRHuge(x, y, z, out, o) {
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  const a = x / m, b = y / m, d = z / m; // prettier-ignore
  const r = Math.sqrt(a * a + b * b + d * d);
  const half = 0.5 * m * r;
  const sh = Math.sin(half);
  const ch = Math.cos(half);
  const s = 2 * sh * ch;
  const B = 2 * sh * sh;
  const c = 1 - B;
  const ux = a / r, uy = b / r, uz = d / r; // prettier-ignore
  out[o] = c + B * ux * ux;
  out[o + 1] = B * ux * uy + s * uz;
  out[o + 2] = B * ux * uz - s * uy;
  out[o + 3] = B * ux * uy - s * uz;
  out[o + 4] = c + B * uy * uy;
  out[o + 5] = B * uy * uz + s * ux;
  out[o + 6] = B * ux * uz + s * uy;
  out[o + 7] = B * uy * uz - s * ux;
  out[o + 8] = c + B * uz * uz;
  return out;
}

/**
 * Returns the rotation matrix R = exp([phi]x) of the rotation vector phi (eq. 6.2), for
 * every finite phi (a huge angle is reduced mod 2pi, see the top of this module).
 * @param {Vec3} phi
 * @param {Mat3} [out]
 * @returns {Mat3}
 */
export function phiToR(phi, out = new Float64Array(9)) {
  assertVector3(phi);
  return phiToRUnchecked(phi[0], phi[1], phi[2], out);
}

/**
 * Fills q = [w, x, y, z] with a positive multiple of the quaternion of R, w ≥ 0, without
 * checking R; the scale does not matter to RToPhi or angleBetween, which only take ratios.
 * Shepperd's method: the largest of 4w², 4x², 4y², 4z² comes from the diagonal, and the
 * three other components from off-diagonal sums or differences divided by it, so no
 * division is by a small number.
 * @param {ArrayLike<number>} R
 * @param {Float64Array} q
 */
export function scaledQuaternionOfR(R, q, o = 0) {
  const m00 = R[o], m10 = R[o + 1], m20 = R[o + 2], m01 = R[o + 3], m11 = R[o + 4], m21 = R[o + 5], m02 = R[o + 6], m12 = R[o + 7], m22 = R[o + 8]; // prettier-ignore
  const trace = m00 + m11 + m22;
  let w, x, y, z;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const r = Math.sqrt(1 + trace);
    const s = 0.5 / r;
    w = 0.5 * r;
    x = (m21 - m12) * s;
    y = (m02 - m20) * s;
    z = (m10 - m01) * s;
  } else if (m00 >= m11 && m00 >= m22) {
    const r = Math.sqrt(1 + m00 - m11 - m22);
    const s = 0.5 / r;
    x = 0.5 * r;
    w = (m21 - m12) * s;
    y = (m01 + m10) * s;
    z = (m02 + m20) * s;
  } else if (m11 >= m22) {
    const r = Math.sqrt(1 - m00 + m11 - m22);
    const s = 0.5 / r;
    y = 0.5 * r;
    w = (m02 - m20) * s;
    x = (m01 + m10) * s;
    z = (m12 + m21) * s;
  } else {
    const r = Math.sqrt(1 - m00 - m11 + m22);
    const s = 0.5 / r;
    z = 0.5 * r;
    w = (m10 - m01) * s;
    x = (m02 + m20) * s;
    y = (m12 + m21) * s;
  }
  // q and -q are the same rotation; w >= 0 picks theta in [0, pi].
  if (w < 0) {
    w = -w;
    x = -x;
    y = -y;
    z = -z;
  }
  q[0] = w;
  q[1] = x;
  q[2] = y;
  q[3] = z;
  return q;
}

const scratchQ = new Float64Array(4);

/**
 * Writes phi = log(R), |phi| ∈ [0, pi], of the matrix at R[ro … ro + 8] into out[o … o + 2]
 * without checking R (for trusted data) and returns out.
 * @param {Mat3} R
 * @param {Vec3} out
 * @param {number} [ro]
 * @param {number} [o]
 * @returns {Vec3}
 */
export function RToPhiUnchecked(R, out, ro = 0, o = 0) {
  const q = scaledQuaternionOfR(R, scratchQ, ro);
  return quaternionToPhiUnchecked(q[0], q[1], q[2], q[3], out, o);
}

/**
 * Writes phi = 2 atan2(|v|, w) v / |v| of a positive multiple of the quaternion (w, v) into
 * out[o … o + 2] and returns out. With w ≥ 0, |phi| ∈ [0, pi] (the principal logarithm);
 * with w < 0, |phi| ∈ (pi, 2pi): the representative phi − 2pi phi/|phi| of the same rotation.
 * @param {number} w
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {Vec3} out
 */
export function quaternionToPhiUnchecked(w, x, y, z, out, o = 0) {
  const k = logScale(w, x, y, z);
  out[o] = k * x;
  out[o + 1] = k * y;
  out[o + 2] = k * z;
  return out;
}

/**
 * Returns k = 2 atan2(|v|, w) / |v| (0 when v = 0), so that phi = k v is the logarithm of a
 * positive multiple of the quaternion (w, v), as quaternionToPhiUnchecked writes it.
 * @param {number} w
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @returns {number}
 */
export function logScale(w, x, y, z) {
  const s2 = x * x + y * y + z * z;
  if (w > 0 && s2 < SERIES_HALF_TAN * SERIES_HALF_TAN * (w * w)) {
    // A small turn, t = tan(theta/2) = |v|/w below SERIES_HALF_TAN: theta/2 = atan(t) =
    // t (1 − t²/3 + t⁴/5 − …) to t¹⁰ (the rest is below 1e-19 relative), so k =
    // 2 atan(t) / (t w), with no atan2 and no division by |v|; the squares may underflow
    // here (t² = 0 then), v itself does not.
    const inverse = 1 / w;
    const t2 = s2 * inverse * inverse;
    return 2 * inverse * (1 - t2 * (1 / 3 - t2 * (1 / 5 - t2 * (1 / 7 - t2 * (1 / 9 - t2 / 11)))));
  }
  // Below TINY_SQUARE the squares may have underflowed (theta = 1e-200 gives s2 = 0).
  const s = s2 < TINY_SQUARE ? norm3(x, y, z) : Math.sqrt(s2);
  if (s === 0) return 0;
  // theta = 2 atan2(s, w) is accurate for every theta; for tiny s, atan2(s, w) / s -> 1 / w
  // with no loss, since atan2 returns s / w to full relative precision there.
  return (2 * Math.atan2(s, w)) / s;
}

const scratchQA = new Float64Array(4);
const scratchQB = new Float64Array(4);

/**
 * Returns log(Aᵀ C) on the branch that continues the short arcs A → B → C: the logarithm of
 * the quaternion product of Aᵀ B and Bᵀ C (each with w ≥ 0), |phi| < 2pi. This is how
 * log-exp takes the logarithm of R_iᵀ R_{i+2} (see path.js); no checks.
 * @param {Mat3} A
 * @param {Mat3} B
 * @param {Mat3} C
 */
export function continuedRelativeLog(A, B, C, out = new Float64Array(3)) {
  const a = scaledQuaternionOfR(multiplyTransposeA(A, B, scratchM), scratchQA);
  const c = scaledQuaternionOfR(multiplyTransposeA(B, C, scratchM), scratchQB);
  return logOfQuaternionProduct(a, 0, c, 0, out);
}

/**
 * Writes the logarithm of the product q_a·q_c of the quaternions stored at a[ao … ao + 3] and
 * c[co … co + 3] ([w, x, y, z], any positive scale) into out[o … o + 2] and returns out; by
 * quaternionToPhiUnchecked, |phi| < 2pi and above pi when the product has w < 0.
 * @param {Float64Array} a
 * @param {number} ao
 * @param {Float64Array} c
 * @param {number} co
 * @param {Float64Array} out
 */
export function logOfQuaternionProduct(a, ao, c, co, out, o = 0) {
  const q = quatMultiply(a, ao, c, co, scratchQ, 0);
  return quaternionToPhiUnchecked(q[0], q[1], q[2], q[3], out, o);
}

/**
 * Returns the rotation vector phi = theta·u of the rotation matrix R, with theta ∈ [0, pi].
 * At theta = pi exactly, phi and −phi are the same rotation; the result is the one whose
 * component of largest magnitude is positive (the quaternion component Shepperd's method
 * takes from the diagonal is positive). Throws a RangeError if R is not a rotation.
 * @param {Mat3} R
 * @param {Vec3} [out]
 * @returns {Vec3}
 */
export function RToPhi(R, out = new Float64Array(3)) {
  assertRotation(R);
  return RToPhiUnchecked(R, out);
}

/**
 * Returns the rotation angle in [0, pi] between two rotations, |log(Aᵀ·B)|.
 * @param {Mat3} A
 * @param {Mat3} B
 * @returns {number}
 */
export function angleBetween(A, B) {
  const M = multiplyTransposeA(A, B, scratchM);
  const q = scaledQuaternionOfR(M, scratchQ);
  return 2 * Math.atan2(Math.hypot(q[1], q[2], q[3]), q[0]);
}

const scratchM = new Float64Array(9);

/**
 * Returns the rotation matrix of the unit quaternion q = [w, x, y, z].
 * @param {ArrayLike<number>} q
 * @param {Mat3} [out]
 * @returns {Mat3}
 */
export function RFromQuaternion(q, out = new Float64Array(9)) {
  return quatToR(q, 0, out, 0);
}

/**
 * Returns the rotation nearest to the 3×3 matrix M (Frobenius norm), its orthogonal polar
 * factor when det M > 0. This is how a direct-R matrix can be repaired after the fact.
 * @param {Mat3} M
 * @param {Mat3} [out]
 * @returns {Mat3}
 */
export function nearestRotation(M, out = new Float64Array(9)) {
  for (let k = 0; k < 9; k++) {
    if (!Number.isFinite(M[k])) throw new InputError('nearestRotation: M has a non-finite entry');
  }
  // Newton's polar iteration is fast; for det M ≤ 0 or nearly singular M, Horn's
  // eigenvector method gives the nearest rotation for every M.
  if (polarFactor(M, out)) return out;
  return RFromQuaternion(nearestRotationQuaternion(M), out);
}
