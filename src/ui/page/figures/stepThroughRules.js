// The step-through's explanations of the rules of "Smoother than 4-point": the 6-point rule
// (on φ, and through relative rotations from the SLERP midpoint) and the cubic B-spline (with
// geodesic averages). The stencils are src/math/rules.js's own: its weights, its places of the
// parents (neighbour: ghosts past an open end are reflections of real frames through the end,
// x₋ₖ = 2x₀ − xₖ, R₀ᵀR₋ₖ = (R₀ᵀRₖ)⁻¹), its values with ghosts (valueAt) and its continued
// relative rotations (continuedRelative, midpointRelative), applied to the previous pass's
// frames, so the step-through checks the path the sketch draws.
import { quatMultiply, quatNormalize, quatHalf, quatToR } from '../../../math/quaternion.js';
import {
  multiply,
  phiToR,
  quaternionToPhiUnchecked,
  RToPhiUnchecked,
  scaledQuaternionOfR,
} from '../../../math/rotation.js';
import {
  adjacentQuaternions,
  B_SPLINE_EVEN,
  B_SPLINE_ODD,
  continuedRelative,
  midpointRelative,
  neighbour,
  SIX_POINT_WEIGHTS,
  valueAt,
} from '../../../math/rules.js';

/**
 * @typedef {{ positionData: Float64Array, rotations: Float64Array[], count: number,
 *   step: number }} Pass the frames of the pass before (densify's Frames)
 * @typedef {import('../../../math/rules.js').Place & { t: number, weight: number,
 *   phi?: number[], relative?: number[], R: number[] }} Parent a parent of the explained frame
 */

/**
 * Returns value j of n vectors of 3 numbers, flat in `data`, with the ghosts of rules.js.
 * @param {ArrayLike<number>} data
 * @param {number} n
 * @param {number} j
 * @param {boolean} closed
 * @returns {number[]}
 */
const vectorAt = (data, n, j, closed) => valueAt(data, n, 3, j, closed, [0, 0, 0], 0);

/**
 * Returns Σ w·x over the stencil (offsets with weights) of the previous pass's positions.
 * @param {Pass} previous
 * @param {number[]} offsets
 * @param {readonly number[]} weights
 * @param {boolean} closed
 * @returns {number[]}
 */
function positionOf(previous, offsets, weights, closed) {
  const out = [0, 0, 0];
  offsets.forEach((j, k) => {
    const x = vectorAt(previous.positionData, previous.count, j, closed);
    for (let c = 0; c < 3; c++) out[c] += weights[k] * x[c];
  });
  return out;
}

/**
 * Returns the unit quaternions of the previous pass's frames and their short arcs (the form
 * densify's relative-rotation rules run on).
 * @param {Pass} previous
 * @param {boolean} closed
 * @returns {{ Q: Float64Array, A: Float64Array }}
 */
function quaternionsOf(previous, closed) {
  const n = previous.count;
  const Q = new Float64Array(n * 4);
  previous.rotations.forEach((R, i) => {
    scaledQuaternionOfR(R, Q.subarray(i * 4, i * 4 + 4));
    quatNormalize(Q, i * 4);
  });
  const A = new Float64Array(n * 4);
  adjacentQuaternions(Q, n, closed, A);
  return { Q, A };
}

/**
 * The logarithm of the unit quaternion at q[o …], |φ| < 2π (past π when w < 0: the continued branch).
 * @param {Float64Array} q
 * @param {number} [o]
 * @returns {number[]}
 */
const qlog = (q, o = 0) =>
  /** @type {number[]} */ (quaternionToPhiUnchecked(q[o], q[o + 1], q[o + 2], q[o + 3], [0, 0, 0]));

/**
 * Σ w·v over the parents' `key` vectors.
 * @param {Parent[]} parents
 * @param {'phi' | 'relative'} key
 * @returns {number[]}
 */
const weighted = (parents, key) =>
  [0, 1, 2].map((c) => parents.reduce((s, q) => s + q.weight * (q[key] ?? [0, 0, 0])[c], 0));

/**
 * Explains a frame inserted by the 6-point rule between frames p and p + 1 of `previous` (the
 * frames of the pass before): six parents p − 2 … p + 3 with weights (3, −25, 150, 150, −25,
 * 3)/256, ghosts past an open end. On φ (`six-point`) or on log(Mᵀ R_j), M the SLERP midpoint
 * of R_p and R_{p+1} (`log-exp-6`). Returns { parents, base?, combined, position, R }.
 * @param {string} scheme 'six-point' or 'log-exp-6'
 * @param {Pass} previous
 * @param {number} p
 * @param {boolean} closed
 */
export function explainSixPoint(scheme, previous, p, closed) {
  const n = previous.count;
  const offsets = SIX_POINT_WEIGHTS.map((_, k) => p - 2 + k);
  const position = positionOf(previous, offsets, SIX_POINT_WEIGHTS, closed);
  /** @type {Parent[]} */
  const parents = offsets.map((j, k) => ({
    ...neighbour(j, n, closed),
    t: j * previous.step,
    weight: SIX_POINT_WEIGHTS[k],
    R: [],
  }));
  if (scheme === 'six-point') {
    const phis = new Float64Array(n * 3);
    previous.rotations.forEach((R, i) => RToPhiUnchecked(R, phis, 0, i * 3));
    for (const [k, parent] of parents.entries()) {
      parent.phi = vectorAt(phis, n, offsets[k], closed);
      parent.R = Array.from(phiToR(parent.phi));
    }
    const combined = weighted(parents, 'phi');
    return { parents, combined, position, R: Array.from(phiToR(combined)) };
  }
  // log-exp-6: relative rotations from M, the outer ones continued along the arcs.
  const { Q, A } = quaternionsOf(previous, closed);
  const mq = quatMultiply(Q, p * 4, quatHalf(A, p * 4, new Float64Array(4), 0), 0, new Float64Array(4), 0); // prettier-ignore
  const M = quatToR(mq, 0, new Float64Array(9), 0);
  const q = new Float64Array(4);
  for (const [k, parent] of parents.entries()) {
    parent.relative = qlog(midpointRelative(A, n, closed, p, offsets[k], q, 0));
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
 * @param {Pass} previous
 * @param {number} index
 * @param {boolean} closed
 */
export function explainBSpline(previous, index, closed) {
  const n = previous.count;
  const even = index % 2 === 0;
  const i = even ? index / 2 : (index - 1) / 2;
  const offsets = even ? [i - 1, i, i + 1] : [i, i + 1];
  const weights = even ? B_SPLINE_EVEN : B_SPLINE_ODD;
  const end = even && !closed && (i === 0 || i === n - 1);
  const Ri = previous.rotations[i];
  const { A } = quaternionsOf(previous, closed);
  /** @type {Parent[]} */
  const parents = offsets.map((j, k) => {
    const relative = qlog(continuedRelative(A, n, closed, i, j));
    return {
      ...neighbour(j, n, closed),
      t: j * previous.step,
      weight: weights[k],
      relative,
      R: Array.from(multiply(Ri, phiToR(relative))),
    };
  });
  // An open end is kept exactly: its ghost's (1, 6, 1)/8 average is the end itself.
  const position = end
    ? vectorAt(previous.positionData, n, i, closed)
    : positionOf(previous, offsets, weights, closed);
  const combined = weighted(parents, 'relative');
  const R = end ? Array.from(Ri) : Array.from(multiply(Ri, phiToR(combined)));
  return { rule: even ? 'even' : 'odd', parents, base: i, combined, position, R, end };
}
