/**
 * Unit quaternions q = [w, x, y, z] = [cos(theta/2), sin(theta/2) u], stored flat in
 * Float64Arrays (quaternion i at 4i … 4i + 3), for the rules that average relative rotations
 * (rules.js), which densify runs on quaternions from level to level and turns into matrices
 * once at the end.
 *
 *   product (Hamilton): R(a ⊗ b) = R(a) R(b), so R_iᵀ R_j is the rotation of conj(q_i) ⊗ q_j
 *   log(q) = 2 atan2(|v|, w) v / |v|   (quaternionToPhiUnchecked in rotation.js): accurate at
 *     every angle, |phi| ≤ pi when w ≥ 0 and in (pi, 2pi] when w < 0, the representative that
 *     continues a product of short arcs past a half turn (see path.js); but q = (−1, 0), a
 *     whole turn, has no axis left and gives phi = 0, the toss-up at exactly a whole turn
 *   exp(phi) = [cos(theta/2), sin(theta/2)/theta · phi], with the Taylor series of both
 *     below SERIES_ANGLE: as accurate as sin and cos there (the quotient would lose digits
 *     for tiny theta), and cheaper, for the many small turns of dense paths
 *   SLERP midpoint of q_0 and q_1 (q_0·q_1 ≥ 0): normalize(q_0 + q_1); the half of a short-arc
 *     relative rotation q (w ≥ 0): normalize([1 + w, v]), which has no cancellation at any
 *     angle up to pi (1 + w ≥ 1)
 *
 * Two differences from gl-matrix's `quat`, on purpose:
 *   - the order is [w, x, y, z], scalar first (Shepperd's method and the assignment write
 *     q = (w, v)); gl-matrix stores [x, y, z, w], so never pass these to `quat` functions;
 *   - every function takes (array, offset) pairs, inputs first and `out, o` last, so that the
 *     rules' hot loops work inside one flat Float64Array of a whole level and allocate
 *     nothing. This is src/math's one documented exception to gl-matrix's `out`-first order:
 *     the matrix and vector functions (rotation.js) take `out` last and optional.
 * This module holds the one quaternion product (quatMultiply) and the one quaternion → matrix
 * (quatToR) of the page; rotation.js's RFromQuaternion is its allocating form.
 */
/** Below this angle quatExp takes cos(theta/2) and sin(theta/2)/theta from their series. */
export const SERIES_ANGLE = 1 / 16;

/**
 * Writes a ⊗ b (quaternions at a[ao …] and b[bo …]) into out[o … o + 3] and returns out;
 * out may alias a or b.
 * @param {Float64Array} a
 * @param {number} ao
 * @param {Float64Array} b
 * @param {number} bo
 * @param {Float64Array} out
 * @param {number} o
 * @returns {Float64Array}
 */
export function quatMultiply(a, ao, b, bo, out, o) {
  const aw = a[ao], ax = a[ao + 1], ay = a[ao + 2], az = a[ao + 3]; // prettier-ignore
  const bw = b[bo], bx = b[bo + 1], by = b[bo + 2], bz = b[bo + 3]; // prettier-ignore
  out[o] = aw * bw - ax * bx - ay * by - az * bz;
  out[o + 1] = aw * bx + ax * bw + ay * bz - az * by;
  out[o + 2] = aw * by - ax * bz + ay * bw + az * bx;
  out[o + 3] = aw * bz + ax * by - ay * bx + az * bw;
  return out;
}

/**
 * Writes conj(q) = [w, −x, −y, −z] (the inverse of a unit quaternion) into out[o … o + 3] and
 * returns out; out may alias q.
 * @param {Float64Array} q
 * @param {number} qo
 * @param {Float64Array} out
 * @param {number} o
 * @returns {Float64Array}
 */
export function quatConjugate(q, qo, out, o) {
  out[o] = q[qo];
  out[o + 1] = -q[qo + 1];
  out[o + 2] = -q[qo + 2];
  out[o + 3] = -q[qo + 3];
  return out;
}

/**
 * Writes conj(a) ⊗ b, the quaternion of R_aᵀ R_b, into out[o … o + 3], turned to w ≥ 0 (the
 * short arc), and returns out.
 * @param {Float64Array} a
 * @param {number} ao
 * @param {Float64Array} b
 * @param {number} bo
 * @param {Float64Array} out
 * @param {number} o
 * @returns {Float64Array}
 */
export function quatShortRelative(a, ao, b, bo, out, o) {
  const aw = a[ao], ax = -a[ao + 1], ay = -a[ao + 2], az = -a[ao + 3]; // prettier-ignore
  const bw = b[bo], bx = b[bo + 1], by = b[bo + 2], bz = b[bo + 3]; // prettier-ignore
  const w = aw * bw - ax * bx - ay * by - az * bz;
  const s = w < 0 ? -1 : 1;
  out[o] = s * w;
  out[o + 1] = s * (aw * bx + ax * bw + ay * bz - az * by);
  out[o + 2] = s * (aw * by - ax * bz + ay * bw + az * bx);
  out[o + 3] = s * (aw * bz + ax * by - ay * bx + az * bw);
  return out;
}

/**
 * Divides the quaternion at q[o …] by its length, in place, and returns q.
 * @param {Float64Array} q
 * @param {number} o
 * @returns {Float64Array}
 */
export function quatNormalize(q, o) {
  const s = 1 / Math.sqrt(q[o] * q[o] + q[o + 1] * q[o + 1] + q[o + 2] * q[o + 2] + q[o + 3] * q[o + 3]); // prettier-ignore
  q[o] *= s;
  q[o + 1] *= s;
  q[o + 2] *= s;
  q[o + 3] *= s;
  return q;
}

/**
 * Writes exp(phi) = [cos(theta/2), sin(theta/2)/theta · phi], a unit quaternion, into
 * out[o … o + 3] and returns out.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {Float64Array} out
 * @param {number} o
 * @returns {Float64Array}
 */
export function quatExp(x, y, z, out, o) {
  const t2 = x * x + y * y + z * z;
  let c, k;
  if (t2 < SERIES_ANGLE * SERIES_ANGLE) {
    // cos(t/2) and sin(t/2)/t from their series in u = t²/4 ≤ 1/1024, to u⁴: the next
    // terms are below 1e-21 (no cancellation: sin(t/2)/t never divides by t).
    const u = t2 / 4;
    c = 1 - (u / 2) * (1 - (u / 12) * (1 - (u / 30) * (1 - u / 56)));
    k = 0.5 * (1 - (u / 6) * (1 - (u / 20) * (1 - (u / 42) * (1 - u / 72))));
  } else {
    const t = Math.sqrt(t2);
    c = Math.cos(0.5 * t);
    k = Math.sin(0.5 * t) / t;
  }
  out[o] = c;
  out[o + 1] = k * x;
  out[o + 2] = k * y;
  out[o + 3] = k * z;
  return out;
}

/**
 * Writes the half rotation of a short-arc unit quaternion q (w ≥ 0), the square root with
 * the same axis and half the angle, into out[o … o + 3] and returns out.
 * @param {Float64Array} q
 * @param {number} qo
 * @param {Float64Array} out
 * @param {number} o
 * @returns {Float64Array}
 */
export function quatHalf(q, qo, out, o) {
  out[o] = 1 + q[qo];
  out[o + 1] = q[qo + 1];
  out[o + 2] = q[qo + 2];
  out[o + 3] = q[qo + 3];
  return quatNormalize(out, o);
}

/**
 * Writes the rotation matrix (column-major) of the unit quaternion at q[qo …] into
 * out[o … o + 8] and returns out.
 * @template {Float64Array | number[]} T
 * @param {ArrayLike<number>} q
 * @param {number} qo
 * @param {T} out
 * @param {number} o
 * @returns {T}
 */
export function quatToR(q, qo, out, o) {
  const w = q[qo], x = q[qo + 1], y = q[qo + 2], z = q[qo + 3]; // prettier-ignore
  const x2 = 2 * x, y2 = 2 * y, z2 = 2 * z; // prettier-ignore
  const xx = x * x2, yy = y * y2, zz = z * z2, xy = x * y2, xz = x * z2, yz = y * z2; // prettier-ignore
  const wx = w * x2, wy = w * y2, wz = w * z2; // prettier-ignore
  out[o] = 1 - yy - zz;
  out[o + 1] = xy + wz;
  out[o + 2] = xz - wy;
  out[o + 3] = xy - wz;
  out[o + 4] = 1 - xx - zz;
  out[o + 5] = yz + wx;
  out[o + 6] = xz + wy;
  out[o + 7] = yz - wx;
  out[o + 8] = 1 - xx - yy;
  return out;
}
