// The orientation steps of densify written the straightforward way, one level at a time on
// rotation matrices (as src/math/path.js did before it carried φ and unit quaternions from
// level to level): at every level each R is turned into φ or into the relative rotations
// R_iᵀ R_j by matrix products, and every new frame is built back as a matrix. The tests
// check the fast paths of densify against it.
import {
  phiToRUnchecked,
  quaternionToPhiUnchecked,
  RToPhiUnchecked,
  scaledQuaternionOfR,
} from '../../src/math/rotation.js';
import { FOUR_POINT_TENSION } from '../../src/math/rules.js';
import { ruleOf, schemeOf } from '../../src/math/schemes.js';

const wrap = (j, n) => ((j % n) + n) % n;

const qmul = (a, b) => [
  a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
  a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
  a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
  a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
];
const conj = (q) => [q[0], -q[1], -q[2], -q[3]];
const normalize = (q) => q.map((c) => c / Math.hypot(...q));
const halfOf = (q) => normalize([1 + q[0], q[1], q[2], q[3]]);
const qlog = (q) => Array.from(quaternionToPhiUnchecked(q[0], q[1], q[2], q[3], new Float64Array(3))); // prettier-ignore
function qexp(x, y, z) {
  const theta = Math.hypot(x, y, z);
  const k = theta < 1e-4 ? 0.5 - (theta * theta) / 48 : Math.sin(theta / 2) / theta;
  return [Math.cos(theta / 2), k * x, k * y, k * z];
}

/** R_aᵀ R_b of the matrices at frames a and b of rot (column-major). */
function relativeMatrix(rot, a, b) {
  const out = new Float64Array(9);
  for (let col = 0; col < 3; col++)
    for (let row = 0; row < 3; row++)
      for (let k = 0; k < 3; k++) out[col * 3 + row] += rot[a * 9 + row * 3 + k] * rot[b * 9 + col * 3 + k]; // prettier-ignore
  return out;
}

function adjacentQuaternions(rot, n, closed) {
  const m = closed ? n : n - 1;
  return Array.from(
    { length: m },
    (_, i) =>
    normalize(Array.from(scaledQuaternionOfR(relativeMatrix(rot, i, (i + 1) % n), new Float64Array(4)))), // prettier-ignore
  );
}

/** The quaternion of R_aᵀ R_j continued along the short arcs; geodesic ghosts past open ends. */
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

/** R_i · R(q) into out at frame k. */
function turnByQuaternion(rot, i, q, out, k) {
  const [w, x, y, z] = q;
  const E = [
    1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y),
  ]; // prettier-ignore
  for (let col = 0; col < 3; col++)
    for (let row = 0; row < 3; row++)
      out[k * 9 + col * 3 + row] = rot[i * 9 + row] * E[col * 3] + rot[i * 9 + 3 + row] * E[col * 3 + 1] + rot[i * 9 + 6 + row] * E[col * 3 + 2]; // prettier-ignore
}

function copyEven(rot, n, out) {
  for (let i = 0; i < n; i++) out.set(rot.subarray(i * 9, i * 9 + 9), 2 * i * 9);
}

function phiStep(rot, n, closed, out, rule) {
  const phi = new Float64Array(n * 3);
  for (let i = 0; i < n; i++) RToPhiUnchecked(rot, phi, i * 9, i * 3);
  const dense = rule(phi, n, closed, new Float64Array((closed ? 2 * n : 2 * n - 1) * 3));
  copyEven(rot, n, out);
  for (let k = 1; k < dense.length / 3; k += 2) phiToRUnchecked(dense[k * 3], dense[k * 3 + 1], dense[k * 3 + 2], out, k * 9); // prettier-ignore
}

function relativeStep(rot, n, closed, weights, first, ends, out) {
  const Q = adjacentQuaternions(rot, n, closed);
  copyEven(rot, n, out);
  Q.forEach((q, i) => {
    const h = halfOf(q);
    const sum = [0, 0, 0];
    weights.forEach((w, k) => {
      let j = i + first + k;
      if (!closed && ends === 'clamp') j = Math.min(n - 1, Math.max(0, j));
      qlog(qmul(conj(h), relative(Q, n, closed, i, j))).forEach((c, d) => (sum[d] += w * c));
    });
    turnByQuaternion(rot, i, qmul(h, qexp(...sum)), out, 2 * i + 1);
  });
}

function bSplineStep(rot, n, closed, out) {
  const Q = adjacentQuaternions(rot, n, closed);
  for (let i = 0; i < n; i++) {
    const a = qlog(relative(Q, n, closed, i, i - 1));
    const b = qlog(relative(Q, n, closed, i, i + 1));
    turnByQuaternion(rot, i, qexp(...a.map((c, d) => (c + b[d]) / 8)), out, 2 * i);
    if (i < Q.length) turnByQuaternion(rot, i, halfOf(Q[i]), out, 2 * i + 1);
  }
}

const w = FOUR_POINT_TENSION;

/**
 * One matrix step of `scheme`, from its rule and what it averages (schemes.js): the rule's
 * vector step on φ (R → φ, the rule, φ → R) or on the entries, or its stencil's weights on
 * relative rotations, worked out with matrices and quaternions of their own here.
 */
function stepOf(scheme) {
  const { averages } = schemeOf(scheme);
  const rule = ruleOf(scheme);
  if (averages === 'phi') return (rot, n, closed, out) => phiStep(rot, n, closed, out, (p, m, c, o) => rule.vectorStep(p, m, 3, w, c, o)); // prettier-ignore
  if (averages === 'entries') return (rot, n, closed, out) => rule.vectorStep(rot, n, 9, w, closed, out); // prettier-ignore
  if (!rule.interpolating) return bSplineStep;
  const { offsets, weights } = rule.stencil;
  return (rot, n, closed, out) => relativeStep(rot, n, closed, weights(w), offsets[0], rule.ends, out); // prettier-ignore
}

/** The rotations (flat, 9 numbers a frame) of `levels` matrix steps of `scheme` on `rotations`. */
export function matrixLevels(rotations, scheme, levels, closed = false) {
  const step = stepOf(scheme);
  let n = rotations.length;
  let rot = new Float64Array(n * 9);
  rotations.forEach((R, i) => rot.set(R, i * 9));
  for (let l = 0; l < levels; l++) {
    const count = closed ? 2 * n : 2 * n - 1;
    const out = new Float64Array(count * 9);
    step(rot, n, closed, out);
    rot = out;
    n = count;
  }
  return rot;
}
