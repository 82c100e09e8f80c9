// Student implementations, as the source text a student would paste into the panel. Shared
// by the unit tests and the browser tests.

/** A careful implementation: Taylor series for small θ, atan2 for θ, symmetric part near π. */
export const CORRECT = `
function phiToR(phi) {
  const x = phi[0], y = phi[1], z = phi[2];
  const t2 = x * x + y * y + z * z;
  let A, B;
  if (t2 < 1e-8) {
    A = 1 - t2 / 6;
    B = 0.5 - t2 / 24;
  } else {
    const t = Math.sqrt(t2);
    const h = Math.sin(t / 2);
    A = Math.sin(t) / t;
    B = (2 * h * h) / t2;
  }
  const K = [[0, -z, y], [z, 0, -x], [-y, x, 0]];
  const R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let K2 = 0;
      for (let k = 0; k < 3; k++) K2 += K[i][k] * K[k][j];
      R[i][j] += A * K[i][j] + B * K2;
    }
  }
  return R;
}

function RTophi(R) {
  const c = (R[0][0] + R[1][1] + R[2][2] - 1) / 2;
  const v = [R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]];
  const s = Math.hypot(v[0], v[1], v[2]) / 2;
  const theta = Math.atan2(s, c);
  if (c > 0) {
    const k = s === 0 ? 0.5 : theta / (2 * s);
    return [k * v[0], k * v[1], k * v[2]];
  }
  // Near pi: u u^T = (R + R^T - 2 c I) / (2 (1 - c)); take the largest column.
  const S = [0, 1, 2].map((i) => [0, 1, 2].map((j) => (R[i][j] + R[j][i]) / 2 - (i === j ? c : 0)));
  let m = 0;
  if (S[1][1] > S[m][m]) m = 1;
  if (S[2][2] > S[m][m]) m = 2;
  const n = Math.sqrt(S[m][m] * (1 - c));
  let u = [S[0][m] / n, S[1][m] / n, S[2][m] / n];
  if (u[0] * v[0] + u[1] * v[1] + u[2] * v[2] < 0) u = [-u[0], -u[1], -u[2]];
  return [theta * u[0], theta * u[1], theta * u[2]];
}
`;

/** The textbook version: acos of the trace and division by sin θ, with a guard at θ = 0. */
export const NAIVE = `
function phiToR(phi) {
  const theta = Math.sqrt(phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2]);
  if (theta === 0) return [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const x = phi[0] / theta, y = phi[1] / theta, z = phi[2] / theta;
  const c = Math.cos(theta), s = Math.sin(theta), C = 1 - c;
  return [
    [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
    [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
    [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
  ];
}

function RTophi(R) {
  const theta = Math.acos((R[0][0] + R[1][1] + R[2][2] - 1) / 2);
  if (theta === 0) return [0, 0, 0];
  const k = theta / (2 * Math.sin(theta));
  return [k * (R[2][1] - R[1][2]), k * (R[0][2] - R[2][0]), k * (R[1][0] - R[0][1])];
}
`;

/** The naive version without the guard: 0/0 at θ = 0. */
export const NAIVE_UNGUARDED = NAIVE.replace(
  'if (theta === 0) return [[1, 0, 0], [0, 1, 0], [0, 0, 1]];',
  '',
).replace('if (theta === 0) return [0, 0, 0];', '');

/** The correct phiToR with the sign of [phi]x flipped: it returns the transpose. */
export const TRANSPOSED = CORRECT.replace(
  'const K = [[0, -z, y], [z, 0, -x], [-y, x, 0]];',
  'const K = [[0, z, -y], [-z, 0, x], [y, -x, 0]];',
);

/** phiToR forgets to return. */
export const NO_RETURN = CORRECT.replace('  return R;\n}', '}');

/** An endless loop at the first call. */
export const ENDLESS = `
function phiToR(phi) { while (true) {} }
function RTophi(R) { while (true) {} }
`;
