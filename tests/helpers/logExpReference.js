// An independent log-exp 4-point step for the tests, written the slow, plain way, anchored
// at M, the SLERP midpoint of R_i and R_{i+1}: every relative rotation is a matrix product
// and a principal logarithm (RToPhi), and the logarithms of Mᵀ R_{i−1} and Mᵀ R_{i+2} are
// followed along the arcs Mᵀ R_j exp(s L) from the inner parent R_j,
// s = 0 … 1 in small steps, keeping at each step the representative ψ + 2πk ψ/|ψ| nearest
// to the one before: the branch that continues the adjacent relative rotations, found by
// continuation rather than by the quaternion product src/math/path.js uses.
import { multiply, multiplyTransposeA, phiToR, RToPhi } from '../../src/math/rotation.js';

const TRACKING_STEPS = 64;

/** The representative of log(R) (any multiple of 2π added along its axis) nearest to `near`. */
export function nearestLog(R, near) {
  const phi = RToPhi(R);
  const theta = Math.hypot(...phi);
  if (theta === 0) return phi;
  const u = phi.map((c) => c / theta);
  const along = near[0] * u[0] + near[1] * u[1] + near[2] * u[2];
  const k = Math.round((along - theta) / (2 * Math.PI));
  return u.map((c) => c * (theta + 2 * Math.PI * k));
}

/** log(R_iᵀ R_{i+2}) continued along the two short arcs from R_i. */
function continuedLog(Ri, Rj, Rk) {
  const first = RToPhi(multiplyTransposeA(Ri, Rj));
  const second = RToPhi(multiplyTransposeA(Rj, Rk));
  const Mij = multiplyTransposeA(Ri, Rj);
  let psi = Array.from(first);
  for (let s = 1; s <= TRACKING_STEPS; s++) {
    const step = phiToR(second.map((c) => (c * s) / TRACKING_STEPS));
    psi = nearestLog(multiply(Mij, step), psi);
  }
  return psi;
}

/** One log-exp level of rotations (arrays of 9), open (clamped ends) or closed. */
function logExpLevel(rotations, w, closed) {
  const n = rotations.length;
  const m = closed ? n : n - 1;
  const out = [];
  for (let i = 0; i < n; i++) {
    out.push(rotations[i]);
    if (i >= m) continue;
    const Ri = rotations[i];
    const next = rotations[(i + 1) % n];
    // The anchor: M, the SLERP midpoint of R_i and R_{i+1}.
    const M = multiply(Ri, phiToR(RToPhi(multiplyTransposeA(Ri, next)).map((c) => c / 2)));
    const fromM = (R) => RToPhi(multiplyTransposeA(M, R));
    const hasPrev = closed || i > 0;
    const hasFar = closed || i + 2 < n;
    const logs = [
      [-w, hasPrev ? continuedLog(M, Ri, rotations[(i + n - 1) % n]) : fromM(Ri)],
      [0.5 + w, fromM(Ri)],
      [0.5 + w, fromM(next)],
      [-w, hasFar ? continuedLog(M, next, rotations[(i + 2) % n]) : fromM(next)],
    ];
    const sum = [0, 1, 2].map((d) => logs.reduce((acc, [c, phi]) => acc + c * phi[d], 0));
    out.push(multiply(M, phiToR(sum)));
  }
  return out;
}

/** The rotations of `levels` log-exp levels of `rotations`, with the 4-point tension 1/16. */
export function logExpReference(rotations, levels, closed = false) {
  let list = rotations.map((R) => Float64Array.from(R));
  for (let l = 0; l < levels; l++) list = logExpLevel(list, 1 / 16, closed);
  return list;
}
