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

/** log(R_bᵀ R_d) on the branch the two short arcs b → c → d predict (first order). */
const farLog = (b, c, d) =>
  nearestRepresentative(
    relLog(b, d),
    relLog(b, c).map((x, k) => x + relLog(c, d)[k]),
  );

const ORIENTATION = {
  linear: (Rs) => step(Rs.map(RToPhi), 0, fourPoint).map(phiToR),
  'four-point': (Rs) => step(Rs.map(RToPhi), 1 / 16, fourPoint).map(phiToR),
  'direct-r': (Rs) => step(Rs, 1 / 16, fourPointM),
  slerp: (Rs) => step(Rs, 0, (_a, b, c) => matMul(b, phiToR(relLog(b, c).map((x) => x / 2)))),
  'log-exp': (Rs) =>
    step(Rs, 1 / 16, (a, b, c, d, w) => {
      const far = d === c ? relLog(b, c) : farLog(b, c, d);
      const phi = fourPoint(relLog(b, a), [0, 0, 0], relLog(b, c), far, w);
      return matMul(b, phiToR(phi));
    }),
};

/** Densifies [{ position, rotation: float[3][3] }] the straightforward way. */
export function densifyBaseline(keyframes, { scheme, levels }) {
  let positions = keyframes.map((k) => [...k.position]);
  let rotations = keyframes.map((k) => k.rotation);
  const w = scheme === 'linear' || scheme === 'slerp' ? 0 : 1 / 16;
  for (let l = 0; l < levels; l++) {
    positions = step(positions, w, fourPoint);
    rotations = ORIENTATION[scheme](rotations);
  }
  return { positions, rotations };
}
