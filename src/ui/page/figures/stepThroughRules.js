// The step-through's explanations of the rules of "Smoother than 4-point": the 6-point rule
// (on φ, and through relative rotations from the SLERP midpoint) and the cubic B-spline (with
// geodesic averages), with the end rule of src/math/rules.js: past an open end a stencil reads
// ghosts, reflections of real frames through the end (x₋ₖ = 2x₀ − xₖ; for rotations
// R₀ᵀR₋ₖ = (R₀ᵀRₖ)⁻¹). Each is re-derived here from the previous pass's frames with the
// page's rotation functions, so the step-through checks the path the sketch draws.
import {
  multiply,
  multiplyTransposeA,
  phiToR,
  quaternionToPhiUnchecked,
  RToPhiUnchecked,
  scaledQuaternionOfR,
} from '../../../math/rotation.js';
import { quatHalf, quatMultiply, quatNormalize } from '../../../math/quaternion.js';
import { SIX_POINT_WEIGHTS } from '../../../math/rules.js';

/** The B-spline's even rule (1, 6, 1)/8 and odd rule (1, 1)/2. */
export const B_SPLINE_EVEN = Object.freeze([1 / 8, 6 / 8, 1 / 8]);
export const B_SPLINE_ODD = Object.freeze([1 / 2, 1 / 2]);

/** log(R) as a plain array. */
const logOf = (R) => Array.from(RToPhiUnchecked(R, new Float64Array(3)));
const wrap = (j, n) => ((j % n) + n) % n;

/**
 * The place of neighbour j among n frames: { index } of a real frame (wrapped when closed), or
 * for a ghost past an open end { index: j, through: e, of: k }, the reflection of frame k
 * through the end frame e (nested when k is past the other end, which only tiny paths reach).
 */
export function neighbour(j, n, closed) {
  if (closed) return { index: wrap(j, n) };
  if (j >= 0 && j < n) return { index: j };
  const e = j < 0 ? 0 : n - 1;
  return { index: j, through: e, of: 2 * e - j };
}

/** Value j of the vectors `values` with reflected ghosts past open ends (rules.js's end rule). */
function vectorAt(values, j, closed) {
  const place = neighbour(j, values.length, closed);
  if (place.through === undefined) return Array.from(values[place.index]);
  const mirror = vectorAt(values, place.of, closed);
  return mirror.map((x, c) => 2 * values[place.through][c] - x);
}

// Unit quaternions [w, x, y, z] of relative rotations, continued along the short arcs
// (src/math/quaternion.js; a new Float64Array for each, as an explanation is built once).
const qmul = (a, b) => quatMultiply(a, 0, b, 0, new Float64Array(4), 0);
const conj = (q) => Float64Array.of(q[0], -q[1], -q[2], -q[3]);
/** The short-arc (w ≥ 0) unit quaternion of Aᵀ B. */
const arc = (A, B) => quatNormalize(scaledQuaternionOfR(multiplyTransposeA(A, B), new Float64Array(4)), 0); // prettier-ignore
/** The logarithm of a unit quaternion, |φ| < 2π (past π when w < 0: the continued branch). */
const qlog = (q) => Array.from(quaternionToPhiUnchecked(q[0], q[1], q[2], q[3], [0, 0, 0]));

/**
 * The quaternion of R_aᵀ R_j (a a real frame, j any) reached along the short arcs between
 * consecutive frames; a ghost R_j past an open end is the geodesic reflection of a real frame.
 */
function along(rotations, closed, a, j) {
  const n = rotations.length;
  const place = neighbour(j, n, closed);
  if (place.through !== undefined) {
    const e = place.through;
    return qmul(along(rotations, closed, a, e), conj(along(rotations, closed, e, place.of)));
  }
  let q = Float64Array.of(1, 0, 0, 0);
  const step = (k) => arc(rotations[wrap(k, n)], rotations[wrap(k + 1, n)]);
  if (j > a) for (let k = a; k < j; k++) q = qmul(q, step(k));
  else for (let k = a - 1; k >= j; k--) q = qmul(q, conj(step(k)));
  return q;
}

/** Σ w·v over the parents' `key` vectors. */
const weighted = (parents, key) =>
  [0, 1, 2].map((c) => parents.reduce((s, q) => s + q.weight * q[key][c], 0));

/**
 * Explains a frame inserted by the 6-point rule between frames p and p + 1 of `previous` (the
 * frames of the pass before): six parents p − 2 … p + 3 with weights (3, −25, 150, 150, −25,
 * 3)/256, ghosts past an open end. On φ (`six-point`) or on log(Mᵀ R_j), M the SLERP midpoint
 * of R_p and R_{p+1} (`log-exp-6`). Returns { parents, base?, combined, position, R }.
 */
export function explainSixPoint(scheme, previous, p, closed) {
  const n = previous.count;
  const offsets = SIX_POINT_WEIGHTS.map((_, k) => p - 2 + k);
  const position = [0, 1, 2].map(
    (c) =>
    offsets.reduce((s, j, k) => s + SIX_POINT_WEIGHTS[k] * vectorAt(previous.positions, j, closed)[c], 0), // prettier-ignore
  );
  const parents = offsets.map((j, k) => ({
    ...neighbour(j, n, closed),
    t: j * previous.step,
    weight: SIX_POINT_WEIGHTS[k],
  }));
  if (scheme === 'six-point') {
    const phis = previous.rotations.map(logOf);
    for (const [k, parent] of parents.entries()) {
      parent.phi = vectorAt(phis, offsets[k], closed);
      parent.R = Array.from(phiToR(parent.phi));
    }
    const combined = weighted(parents, 'phi');
    return { parents, combined, position, R: Array.from(phiToR(combined)) };
  }
  // log-exp-6: relative rotations from M, the outer ones continued along the arcs.
  const rotations = previous.rotations;
  const q = arc(rotations[p], rotations[wrap(p + 1, n)]);
  const half = quatHalf(q, 0, new Float64Array(4), 0); // the square root of R_pᵀ R_{p+1}
  const M = multiply(rotations[p], phiToR(qlog(half)));
  for (const [k, parent] of parents.entries()) {
    parent.relative = qlog(qmul(conj(half), along(rotations, closed, p, offsets[k])));
    parent.R = Array.from(multiply(M, phiToR(parent.relative)));
  }
  const combined = weighted(parents, 'relative');
  return { parents, base: 'M', combined, position, R: Array.from(multiply(M, phiToR(combined))) };
}

/**
 * Explains frame `index` of the B-spline's last pass from `previous`, the frames of the pass
 * before. An even frame 2i is old frame i moved by the even rule (1, 6, 1)/8 on i − 1, i, i + 1
 * (for rotations R_i exp(Σ w log(R_iᵀ R_j)), a geodesic average about R_i); an odd frame 2i + 1
 * is new, the midpoint (1, 1)/2 of frames i and i + 1 (for rotations the SLERP midpoint). At
 * an open end the ghost is the reflection of frame 1 (or n − 2), so the end frame stays.
 * Returns { rule: 'even' | 'odd', parents, base, combined, position, R, end }.
 */
export function explainBSpline(previous, index, closed) {
  const n = previous.count;
  const even = index % 2 === 0;
  const i = even ? index / 2 : (index - 1) / 2;
  const offsets = even ? [i - 1, i, i + 1] : [i, i + 1];
  const weights = even ? B_SPLINE_EVEN : B_SPLINE_ODD;
  const end = even && !closed && (i === 0 || i === n - 1);
  const Ri = previous.rotations[i];
  const parents = offsets.map((j, k) => {
    const place = neighbour(j, n, closed);
    const relative = qlog(along(previous.rotations, closed, i, j));
    return {
      ...place,
      t: j * previous.step,
      weight: weights[k],
      relative,
      R: Array.from(multiply(Ri, phiToR(relative))),
    };
  });
  // An open end is kept exactly: its ghost's (1, 6, 1)/8 average is the end itself.
  const position = end
    ? Array.from(previous.positions[i])
    : [0, 1, 2].map(
        (c) =>
        offsets.reduce((s, j, k) => s + weights[k] * vectorAt(previous.positions, j, closed)[c], 0), // prettier-ignore
      );
  const combined = weighted(parents, 'relative');
  const R = end ? Array.from(Ri) : Array.from(multiply(Ri, phiToR(combined)));
  return { rule: even ? 'even' : 'odd', parents, base: i, combined, position, R, end };
}
