/** @typedef {import('./types.js').Mat3} Mat3 */
/**
 * Eigen-decomposition of small symmetric matrices by cyclic Jacobi rotations, and what it
 * gives for 3×3 matrices: singular values and the nearest rotation.
 *
 * Jacobi's method is slow for large n but, for n ≤ 4, short, unconditionally convergent and
 * accurate to rounding in the eigenvalues relative to the matrix norm.
 */

/** Sweeps after which Jacobi gives up (it converges quadratically, in ~5 sweeps for n ≤ 4). */
const MAX_SWEEPS = 60;

/**
 * Returns { values, vectors } of the symmetric n×n matrix A (row-major, length n²): values in
 * descending order and the unit eigenvectors as the rows of `vectors` (vectors[k] for values[k]).
 * A is not modified.
 * @param {ArrayLike<number>} A row-major, n × n
 * @param {number} n
 * @returns {{ values: number[], vectors: number[][] }}
 */
export function symmetricEigen(A, n) {
  const a = Float64Array.from(A);
  const v = new Float64Array(n * n);
  for (let i = 0; i < n; i++) v[i * n + i] = 1;
  for (let sweep = 0; sweep < MAX_SWEEPS; sweep++) {
    let off = 0;
    let diag = 0;
    for (let i = 0; i < n; i++) {
      diag += a[i * n + i] * a[i * n + i];
      for (let j = i + 1; j < n; j++) off += a[i * n + j] * a[i * n + j];
    }
    if (off <= 1e-32 * diag || off === 0) break;
    for (let p = 0; p < n; p++) {
      for (let q = p + 1; q < n; q++) {
        const apq = a[p * n + q];
        if (apq === 0) continue;
        // The rotation that zeroes a[p][q]: t = tan(angle), chosen as the smaller root.
        const tau = (a[q * n + q] - a[p * n + p]) / (2 * apq);
        const t = Math.sign(tau || 1) / (Math.abs(tau) + Math.sqrt(1 + tau * tau));
        const c = 1 / Math.sqrt(1 + t * t);
        const s = t * c;
        for (let k = 0; k < n; k++) {
          const akp = a[k * n + p];
          const akq = a[k * n + q];
          a[k * n + p] = c * akp - s * akq;
          a[k * n + q] = s * akp + c * akq;
        }
        for (let k = 0; k < n; k++) {
          const apk = a[p * n + k];
          const aqk = a[q * n + k];
          a[p * n + k] = c * apk - s * aqk;
          a[q * n + k] = s * apk + c * aqk;
        }
        for (let k = 0; k < n; k++) {
          const vkp = v[k * n + p];
          const vkq = v[k * n + q];
          v[k * n + p] = c * vkp - s * vkq;
          v[k * n + q] = s * vkp + c * vkq;
        }
      }
    }
  }
  const order = [...Array(n).keys()].sort((i, j) => a[j * n + j] - a[i * n + i]);
  return {
    values: order.map((i) => a[i * n + i]),
    vectors: order.map((i) => Array.from({ length: n }, (_, k) => v[k * n + i])),
  };
}

const G = new Float64Array(9);
const PAIRS = [0, 1, 0, 2, 1, 2];

/**
 * Returns the singular values of a 3×3 column-major matrix M, largest first (into `out`
 * when given): the square roots of the eigenvalues of MᵀM, by cyclic Jacobi on a scratch
 * matrix with no allocation (the page diagnoses thousands of frames per change).
 * @param {Mat3} M
 * @param {number[] | Float64Array} [out]
 * @returns {number[] | Float64Array}
 */
export function singularValues(M, out = new Array(3)) {
  // MᵀM; it is symmetric, so row- or column-major does not matter.
  for (let i = 0; i < 3; i++) {
    for (let j = i; j < 3; j++) {
      G[i * 3 + j] = G[j * 3 + i] =
        M[i * 3] * M[j * 3] + M[i * 3 + 1] * M[j * 3 + 1] + M[i * 3 + 2] * M[j * 3 + 2];
    }
  }
  for (let sweep = 0; sweep < MAX_SWEEPS; sweep++) {
    const off = G[1] * G[1] + G[2] * G[2] + G[5] * G[5];
    const diag = G[0] * G[0] + G[4] * G[4] + G[8] * G[8];
    if (off <= 1e-32 * diag || off === 0) break;
    for (let k = 0; k < 6; k += 2) {
      const p = PAIRS[k];
      const q = PAIRS[k + 1];
      const apq = G[p * 3 + q];
      if (apq === 0) continue;
      const tau = (G[q * 4] - G[p * 4]) / (2 * apq);
      const t = Math.sign(tau || 1) / (Math.abs(tau) + Math.sqrt(1 + tau * tau));
      const c = 1 / Math.sqrt(1 + t * t);
      const s = t * c;
      const r = 3 - p - q;
      const arp = G[r * 3 + p];
      const arq = G[r * 3 + q];
      G[p * 4] -= t * apq;
      G[q * 4] += t * apq;
      G[p * 3 + q] = G[q * 3 + p] = 0;
      G[r * 3 + p] = G[p * 3 + r] = c * arp - s * arq;
      G[r * 3 + q] = G[q * 3 + r] = s * arp + c * arq;
    }
  }
  let a = Math.sqrt(Math.max(0, G[0]));
  let b = Math.sqrt(Math.max(0, G[4]));
  let c = Math.sqrt(Math.max(0, G[8]));
  if (a < b) [a, b] = [b, a];
  if (b < c) [b, c] = [c, b];
  if (a < b) [a, b] = [b, a];
  out[0] = a;
  out[1] = b;
  out[2] = c;
  return out;
}

/**
 * Returns the rotation closest to the 3×3 matrix M in the Frobenius norm: the R maximising
 * trace(RᵀM). For det M > 0 it is the orthogonal polar factor of M. Written as Horn's
 * quaternion problem: trace(R(q)ᵀM) = qᵀNq with N symmetric 4×4, so q is N's top eigenvector.
 * This holds for every M, including singular ones and those with det M < 0.
 * @param {Mat3} M
 * @returns {number[]} [w, x, y, z], w ≥ 0
 */
export function nearestRotationQuaternion(M) {
  const m00 = M[0], m10 = M[1], m20 = M[2], m01 = M[3], m11 = M[4], m21 = M[5], m02 = M[6], m12 = M[7], m22 = M[8]; // prettier-ignore
  // prettier-ignore
  const N = [
    m00 + m11 + m22, m21 - m12, m02 - m20, m10 - m01,
    m21 - m12, m00 - m11 - m22, m01 + m10, m02 + m20,
    m02 - m20, m01 + m10, -m00 + m11 - m22, m12 + m21,
    m10 - m01, m02 + m20, m12 + m21, -m00 - m11 + m22,
  ];
  const q = symmetricEigen(N, 4).vectors[0];
  return q[0] < 0 ? q.map((c) => -c) : q;
}
