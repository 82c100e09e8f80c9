/**
 * The wider and the approximating subdivision rules, on vectors and on rotations.
 *
 *   6-point (interpolating): x(i + 1/2) = (3 x(i−2) − 25 x(i−1) + 150 x(i) + 150 x(i+1)
 *     − 25 x(i+2) + 3 x(i+3)) / 256; the inputs stay. It reproduces polynomials up to degree 5
 *     (the weights are the values at 1/2 of the quintic through the six points), and its limit
 *     is C²: its refinement mask a(z) = (1 + z)⁶ b(z) / z⁵ has the factor (1 + z)⁶, and the
 *     difference scheme of b(z)·2³ contracts, so third divided differences stay bounded
 *     (Dyn, Gregory & Levin 1987; Weissman 1989).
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
 * limit) with the 4-point rule and below 2π / 2.5 = 144° a turn with the 6-point rule; past
 * 144° the 6-point rule's outermost logarithms wrap by 2π, and a small change of keyframes
 * near there can jump the path. Uniform rotation is still exact below π a turn with both
 * rules (the two outermost logarithms wrap by opposite multiples of 2π, which cancel under
 * the equal weights), everywhere on a closed loop and, with the 6-point rule's reflected
 * ghosts (which continue uniform rotation), up to the open ends too.
 * The B-spline needs only adjacent arcs: below π a turn.
 */
import { quaternionToPhiUnchecked, scaledQuaternionOfR } from './rotation.js';

/** The 6-point weights on x(i−2) … x(i+3). */
export const SIX_POINT_WEIGHTS = Object.freeze([3 / 256, -25 / 256, 150 / 256, 150 / 256, -25 / 256, 3 / 256]); // prettier-ignore

/** Returns the 4-point weights (−w, ½ + w, ½ + w, −w) on x(i−1) … x(i+2). */
export function fourPointWeights(w) {
  return [-w, 0.5 + w, 0.5 + w, -w];
}

/** The index a stencil reads for neighbour j of n values: wrapped, or −1 past an open end. */
function wrap(j, n) {
  return ((j % n) + n) % n;
}

/**
 * Writes value j (any integer) of n vectors of `dim` numbers in src into out[o …], with the
 * reflected ghosts of the end rule when open, wrapped when closed.
 */
function valueAt(src, n, dim, j, closed, out, o) {
  if (closed || (j >= 0 && j < n)) {
    const p = (closed ? wrap(j, n) : j) * dim;
    for (let d = 0; d < dim; d++) out[o + d] = src[p + d];
    return;
  }
  const e = j < 0 ? 0 : n - 1;
  valueAt(src, n, dim, 2 * e - j, closed, out, o);
  for (let d = 0; d < dim; d++) out[o + d] = 2 * src[e * dim + d] - out[o + d];
}

const ghost = new Float64Array(16);

/**
 * One step of the 6-point rule on n vectors of `dim` numbers (dim ≤ 16), flat in src, into
 * out (2n − 1 values, 2n closed). No checks.
 * @template {Float64Array} T
 * @param {Float64Array} src
 * @param {number} n
 * @param {number} dim
 * @param {boolean} closed
 * @param {T} out
 * @returns {T}
 */
export function sixPointFlat(src, n, dim, closed, out) {
  const m = closed ? n : n - 1;
  for (let i = 0; i < n; i++) for (let d = 0; d < dim; d++) out[2 * i * dim + d] = src[i * dim + d];
  for (let i = 0; i < m; i++) {
    const o = (2 * i + 1) * dim;
    for (let d = 0; d < dim; d++) out[o + d] = 0;
    for (let k = 0; k < 6; k++) {
      const j = i - 2 + k;
      const w = SIX_POINT_WEIGHTS[k];
      if (!closed && j >= 0 && j < n) {
        for (let d = 0; d < dim; d++) out[o + d] += w * src[j * dim + d];
      } else {
        valueAt(src, n, dim, j, closed, ghost, 0);
        for (let d = 0; d < dim; d++) out[o + d] += w * ghost[d];
      }
    }
  }
  return out;
}

/**
 * One step of the cubic B-spline rule on n vectors of `dim` numbers (dim ≤ 16), flat in src,
 * into out (2n − 1 values, 2n closed). No checks.
 * @template {Float64Array} T
 * @param {Float64Array} src
 * @param {number} n
 * @param {number} dim
 * @param {boolean} closed
 * @param {T} out
 * @returns {T}
 */
export function bSplineFlat(src, n, dim, closed, out) {
  const before = new Float64Array(dim);
  const after = new Float64Array(dim);
  for (let i = 0; i < n; i++) {
    valueAt(src, n, dim, i - 1, closed, before, 0);
    valueAt(src, n, dim, i + 1, closed, after, 0);
    const o = 2 * i * dim;
    // An open end stays exactly (its reflected ghosts average to it, up to rounding).
    const end = !closed && (i === 0 || i === n - 1);
    for (let d = 0; d < dim; d++) {
      out[o + d] = end ? src[i * dim + d] : (before[d] + 6 * src[i * dim + d] + after[d]) / 8;
    }
    if (closed || i < n - 1) {
      for (let d = 0; d < dim; d++) out[o + dim + d] = (src[i * dim + d] + after[d]) / 2;
    }
  }
  return out;
}

// Quaternions [w, x, y, z] as plain arrays: the rotation rules build short products of them.

function qmul(a, b) {
  return [
    a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
    a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
    a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
    a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
  ];
}

function conj(q) {
  return [q[0], -q[1], -q[2], -q[3]];
}

function normalize(q) {
  const s = Math.hypot(q[0], q[1], q[2], q[3]);
  return [q[0] / s, q[1] / s, q[2] / s, q[3] / s];
}

/** The square root (half the angle, same axis) of a unit quaternion with w ≥ 0. */
function halfOf(q) {
  return normalize([1 + q[0], q[1], q[2], q[3]]);
}

const logOut = new Float64Array(3);

/** The logarithm phi of a unit quaternion, |phi| < 2π (above π when w < 0). */
function qlog(q) {
  quaternionToPhiUnchecked(q[0], q[1], q[2], q[3], logOut, 0);
  return [logOut[0], logOut[1], logOut[2]];
}

/** The unit quaternion of the rotation vector phi. */
function qexp(x, y, z) {
  const theta = Math.hypot(x, y, z);
  // sin(θ/2)/θ → 1/2 − θ²/48 below 1e-4, where the quotient loses digits.
  const k = theta < 1e-4 ? 0.5 - (theta * theta) / 48 : Math.sin(theta / 2) / theta;
  return [Math.cos(theta / 2), k * x, k * y, k * z];
}

/** The unit quaternions (w ≥ 0) of R_iᵀ R_{i+1}, one an interval (n − 1 open, n closed). */
function adjacentQuaternions(rot, n, closed) {
  const m = closed ? n : n - 1;
  const Q = new Array(m);
  const rel = new Float64Array(9);
  const q = new Float64Array(4);
  for (let i = 0; i < m; i++) {
    const a = i * 9;
    const b = ((i + 1) % n) * 9;
    for (let col = 0; col < 3; col++) {
      for (let row = 0; row < 3; row++) {
        let s = 0;
        for (let k = 0; k < 3; k++) s += rot[a + row * 3 + k] * rot[b + col * 3 + k];
        rel[col * 3 + row] = s;
      }
    }
    scaledQuaternionOfR(rel, q);
    Q[i] = normalize(Array.from(q));
  }
  return Q;
}

/**
 * The quaternion of R_aᵀ R_j (a a real index, j any), continued along the short arcs between
 * them; past an open end, R_j is the geodesic reflection of a real rotation through the end.
 */
function relative(Q, n, closed, a, j) {
  if (!closed && j < 0) return qmul(relative(Q, n, closed, a, 0), conj(relative(Q, n, closed, 0, -j))); // prettier-ignore
  if (!closed && j > n - 1) {
    const e = n - 1;
    return qmul(relative(Q, n, closed, a, e), conj(relative(Q, n, closed, e, 2 * e - j)));
  }
  let q = [1, 0, 0, 0];
  if (j > a) for (let k = a; k < j; k++) q = qmul(q, Q[wrap(k, n)]);
  else for (let k = a - 1; k >= j; k--) q = qmul(q, conj(Q[wrap(k, n)]));
  return q;
}

/** Writes R_i · R(q) (q a unit quaternion) into out at frame k. */
function turnByQuaternion(rot, i, q, out, k) {
  const [w, x, y, z] = q;
  const E = [
    1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y),
  ]; // prettier-ignore
  const a = i * 9;
  const o = k * 9;
  for (let col = 0; col < 3; col++) {
    for (let row = 0; row < 3; row++) {
      out[o + col * 3 + row] =
        rot[a + row] * E[col * 3] + rot[a + 3 + row] * E[col * 3 + 1] + rot[a + 6 + row] * E[col * 3 + 2]; // prettier-ignore
    }
  }
}

/**
 * One interpolating step on n rotations (flat mat3s in rot) into out: inputs at even frames,
 * the frame between R_i and R_{i+1} from the weights on R_{i+first} … (anchored at the SLERP
 * midpoint, see the top of this module). `ends`: 'reflect' (geodesic ghosts) or 'clamp'
 * (the end rotation itself, the assignment's eq. 3). No checks.
 * @param {Float64Array} rot
 * @param {number} n
 * @param {boolean} closed
 * @param {readonly number[]} weights summing to 1, symmetric
 * @param {number} first offset of the first weight from i (−1 for 4-point, −2 for 6-point)
 * @param {'reflect' | 'clamp'} ends
 * @param {Float64Array} out
 * @returns {Float64Array}
 */
export function relativeRotationStep(rot, n, closed, weights, first, ends, out) {
  const Q = adjacentQuaternions(rot, n, closed);
  const m = Q.length;
  for (let i = 0; i < n; i++) out.set(rot.subarray(i * 9, i * 9 + 9), 2 * i * 9);
  for (let i = 0; i < m; i++) {
    const h = halfOf(Q[i]);
    const toMidpoint = conj(h); // Mᵀ R_i
    let x = 0, y = 0, z = 0; // prettier-ignore
    for (let k = 0; k < weights.length; k++) {
      let j = i + first + k;
      if (!closed && ends === 'clamp') j = Math.min(n - 1, Math.max(0, j));
      const L = qlog(qmul(toMidpoint, relative(Q, n, closed, i, j)));
      x += weights[k] * L[0];
      y += weights[k] * L[1];
      z += weights[k] * L[2];
    }
    turnByQuaternion(rot, i, qmul(h, qexp(x, y, z)), out, 2 * i + 1);
  }
  return out;
}

/**
 * One cubic B-spline step on n rotations (flat mat3s in rot) into out, with geodesic
 * averages (see the top of this module); open ends stay. No checks.
 * @param {Float64Array} rot
 * @param {number} n
 * @param {boolean} closed
 * @param {Float64Array} out
 * @returns {Float64Array}
 */
export function bSplineRotationStep(rot, n, closed, out) {
  const Q = adjacentQuaternions(rot, n, closed);
  const m = Q.length;
  for (let i = 0; i < n; i++) {
    const before = relative(Q, n, closed, i, i - 1);
    const after = relative(Q, n, closed, i, i + 1);
    const a = qlog(before);
    const b = qlog(after);
    turnByQuaternion(rot, i, qexp((a[0] + b[0]) / 8, (a[1] + b[1]) / 8, (a[2] + b[2]) / 8), out, 2 * i); // prettier-ignore
    if (i < m) turnByQuaternion(rot, i, halfOf(Q[i]), out, 2 * i + 1);
  }
  return out;
}
