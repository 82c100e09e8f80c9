// The straightforward way, for comparison: the seed's float[][] style, with arrays of arrays,
// a new matrix for every operation, and the textbook formulas (acos of the trace, division
// by sin theta). It is what a first implementation looks like, not a strawman: every step is
// the one the assignment describes.

const I3 = () => [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];
const matMul = (A, B) =>
  A.map((row) => [0, 1, 2].map((j) => row[0] * B[0][j] + row[1] * B[1][j] + row[2] * B[2][j]));
const matAdd = (A, B) => A.map((row, i) => row.map((a, j) => a + B[i][j]));
const matScale = (A, k) => A.map((row) => row.map((a) => a * k));
const transpose = (A) => [0, 1, 2].map((i) => [A[0][i], A[1][i], A[2][i]]);

/** R = I + sin(theta) K + (1 − cos(theta)) K², K = [u]x (the seed's eq. 6.2). */
export function phiToR(phi) {
  const theta = Math.hypot(phi[0], phi[1], phi[2]);
  if (theta === 0) return I3();
  const u = phi.map((c) => c / theta);
  const K = [
    [0, -u[2], u[1]],
    [u[2], 0, -u[0]],
    [-u[1], u[0], 0],
  ];
  return matAdd(
    matAdd(I3(), matScale(K, Math.sin(theta))),
    matScale(matMul(K, K), 1 - Math.cos(theta)),
  );
}

/** theta = acos((trace − 1)/2), u = vee(R − Rᵀ) / (2 sin theta) (eq. 5.8, 6.8). */
export function RToPhi(R) {
  const c = Math.min(1, Math.max(-1, (R[0][0] + R[1][1] + R[2][2] - 1) / 2));
  const theta = Math.acos(c);
  if (theta === 0) return [0, 0, 0];
  const s = 2 * Math.sin(theta);
  return [(R[2][1] - R[1][2]) / s, (R[0][2] - R[2][0]) / s, (R[1][0] - R[0][1]) / s].map(
    (x) => x * theta,
  );
}

const fourPoint = (a, b, c, d, w) =>
  a.map((_, k) => -w * a[k] + (0.5 + w) * (b[k] + c[k]) - w * d[k]);
const fourPointM = (A, B, C, D, w) => A.map((row, i) => fourPoint(row, B[i], C[i], D[i], w));

function step(list, w, combine) {
  const n = list.length;
  const out = [];
  for (let i = 0; i < n - 1; i++) {
    out.push(list[i]);
    out.push(
      combine(list[Math.max(0, i - 1)], list[i], list[i + 1], list[Math.min(n - 1, i + 2)], w),
    );
  }
  out.push(list[n - 1]);
  return out;
}

const relLog = (A, B) => RToPhi(matMul(transpose(A), B));

/** Of the logarithms phi + 2πk·phi/|phi| of one rotation, the one nearest to `near`. */
function nearestRepresentative(phi, near) {
  const theta = Math.hypot(phi[0], phi[1], phi[2]);
  if (theta === 0) return phi;
  const u = phi.map((c) => c / theta);
  const along = u[0] * near[0] + u[1] * near[1] + u[2] * near[2];
  const k = Math.round((along - theta) / (2 * Math.PI));
  return u.map((c) => c * (theta + 2 * Math.PI * k));
}

const ORIENTATION = {
  linear: (Rs) => step(Rs.map(RToPhi), 0, fourPoint).map(phiToR),
  'four-point': (Rs) => step(Rs.map(RToPhi), 1 / 16, fourPoint).map(phiToR),
  'direct-r': (Rs) => step(Rs, 1 / 16, fourPointM),
  slerp: (Rs) => step(Rs, 0, (_a, b, c) => matMul(b, phiToR(relLog(b, c).map((x) => x / 2)))),
  'log-exp': (Rs) => relativeStep(Rs, [-1 / 16, 9 / 16, 9 / 16, -1 / 16], -1, clampAt),
  'six-point': (Rs) => step6(Rs.map(RToPhi), reflectAt).map(phiToR),
  'log-exp-6': (Rs) => relativeStep(Rs, SIX, -2, reflectRotationAt),
  'b-spline': (Rs) => {
    const n = Rs.length;
    const out = [];
    for (let i = 0; i < n; i++) {
      const R = Rs[i];
      const a = relLog(R, reflectRotationAt(Rs, i - 1));
      const c = relLog(R, reflectRotationAt(Rs, i + 1));
      out.push(i === 0 || i === n - 1 ? R : matMul(R, phiToR(a.map((x, k) => (x + c[k]) / 8))));
      if (i < n - 1) out.push(matMul(R, phiToR(c.map((x) => x / 2))));
    }
    return out;
  },
};

const SIX = [3, -25, 150, 150, -25, 3].map((x) => x / 256);
const clampAt = (list, j) => list[Math.min(list.length - 1, Math.max(0, j))];
/** Value j of a list past its ends: the point reflection 2x_e − x_{2e−j} through the end e. */
function reflectAt(list, j) {
  const e = j < 0 ? 0 : list.length - 1;
  if (j >= 0 && j < list.length) return list[j];
  return list[e].map((x, k) => 2 * x - reflectAt(list, 2 * e - j)[k]);
}
/** Rotation j past the ends: the geodesic reflection R_e R_{2e−j}ᵀ R_e through the end e. */
function reflectRotationAt(list, j) {
  const e = j < 0 ? 0 : list.length - 1;
  if (j >= 0 && j < list.length) return list[j];
  return matMul(matMul(list[e], transpose(reflectRotationAt(list, 2 * e - j))), list[e]);
}

function step6(list, at) {
  const out = [];
  for (let i = 0; i < list.length - 1; i++) {
    out.push(list[i]);
    const stencil = SIX.map((_, k) => at(list, i - 2 + k));
    out.push(list[i].map((_, d) => stencil.reduce((s, x, k) => s + SIX[k] * x[d], 0)));
  }
  out.push(list.at(-1));
  return out;
}

/** Inserted frames M exp(Σ w log(Mᵀ R_j)), M the SLERP midpoint, logs followed outwards. */
function relativeStep(Rs, weights, first, at) {
  const out = [];
  for (let i = 0; i < Rs.length - 1; i++) {
    out.push(Rs[i]);
    const M = matMul(Rs[i], phiToR(relLog(Rs[i], Rs[i + 1]).map((x) => x / 2)));
    const logs = new Map([
      [i, relLog(M, Rs[i])],
      [i + 1, relLog(M, Rs[i + 1])],
    ]);
    for (let j = i + 2; j < i + first + weights.length; j++) {
      const predicted = logs.get(j - 1).map((x, k) => x + relLog(at(Rs, j - 1), at(Rs, j))[k]);
      logs.set(j, nearestRepresentative(relLog(M, at(Rs, j)), predicted));
    }
    for (let j = i - 1; j >= i + first; j--) {
      const predicted = logs.get(j + 1).map((x, k) => x + relLog(at(Rs, j + 1), at(Rs, j))[k]);
      logs.set(j, nearestRepresentative(relLog(M, at(Rs, j)), predicted));
    }
    const phi = [0, 1, 2].map((d) => weights.reduce((s, w, k) => s + w * logs.get(i + first + k)[d], 0)); // prettier-ignore
    out.push(matMul(M, phiToR(phi)));
  }
  out.push(Rs.at(-1));
  return out;
}

/** Positions of the schemes whose rule is not the 4-point family's. */
const POSITION = {
  'six-point': (xs) => step6(xs, reflectAt),
  'log-exp-6': (xs) => step6(xs, reflectAt),
  'b-spline': (xs) => {
    const out = [];
    for (let i = 0; i < xs.length; i++) {
      const a = reflectAt(xs, i - 1);
      const c = reflectAt(xs, i + 1);
      const end = i === 0 || i === xs.length - 1;
      out.push(end ? xs[i] : xs[i].map((x, k) => (a[k] + 6 * x + c[k]) / 8));
      if (i < xs.length - 1) out.push(xs[i].map((x, k) => (x + c[k]) / 2));
    }
    return out;
  },
};

/** The schemes the baseline knows, each written out the straightforward way. */
export const BASELINE_SCHEMES = Object.keys(ORIENTATION);

/** Densifies [{ position, rotation: float[3][3] }] the straightforward way. */
export function densifyBaseline(keyframes, { scheme, levels }) {
  let positions = keyframes.map((k) => [...k.position]);
  let rotations = keyframes.map((k) => k.rotation);
  const w = scheme === 'linear' || scheme === 'slerp' ? 0 : 1 / 16;
  for (let l = 0; l < levels; l++) {
    positions = POSITION[scheme] ? POSITION[scheme](positions) : step(positions, w, fourPoint);
    rotations = ORIENTATION[scheme](rotations);
  }
  return { positions, rotations };
}
