/**
 * What a rule's step did to make one frame, for the step-through: the parents in the pass
 * before, their weights and what the rule combined of them (φ, the entries of R, or relative
 * rotations), the result, and where the stencil met an open end. Each explanation is computed
 * by the rule's own pieces (rules.js: its stencil's places and ghosts, stencilValue,
 * continuedRelative, midpointRelative), applied to the previous pass's frames, so that the
 * step-through checks the path the sketch draws. Every rule entry of schemes.js names its
 * explanation here.
 */
import { quatHalf, quatMultiply, quatNormalize, quatToR } from './quaternion.js';
import {
  multiply,
  phiToR,
  quaternionToPhiUnchecked,
  RToPhiUnchecked,
  scaledQuaternionOfR,
} from './rotation.js';
import {
  adjacentQuaternions,
  continuedRelative,
  midpointRelative,
  neighbour,
  stencilPlace,
  stencilValue,
} from './rules.js';

/**
 * @typedef {'clamp' | 'reflect'} Ends
 * @typedef {import('./schemes.js').Averages} Averages
 * @typedef {{ readonly offsets: readonly number[], readonly weights: (w: number) => readonly number[],
 *   readonly denominator: number }} Stencil the values a made frame reads, as offsets from
 *   frame i of the pass before (i the frame before the new one, or the moved one), with their
 *   weights (at tension w) and the denominator the page writes them over
 * @typedef {{ positionData: Float64Array, rotationData: Float64Array,
 *   rotations: import('./types.js').Mat3[], count: number, step: number }} Pass the frames of
 *   the pass before (densify's Frames)
 * @typedef {import('./rules.js').Place & { t: number, weight: number, phi?: number[],
 *   relative?: number[], R: number[] }} Parent a parent of the explained frame: a ghost has
 *   `through` and `of` (the reflection of frame `of` through the end frame `through`)
 * @typedef {{ parents: Parent[], base?: string | number, combined: number[],
 *   position: number[], R: number[], rule?: 'even' | 'odd', end?: boolean }} Explanation
 *   `combined` is what the rule produced (φ, the nine entries, or the combined relative log
 *   from `base`: 'M', the SLERP midpoint of the middle parents, or the index of a parent)
 */

/**
 * Returns Σ w·x over the stencil of the previous pass's positions.
 * @param {Pass} previous
 * @param {number[]} places the stencil's values, as indices of the pass (any integer)
 * @param {readonly number[]} weights
 * @param {Ends} ends
 * @param {boolean} closed
 * @returns {number[]}
 */
function positionOf(previous, places, weights, ends, closed) {
  const out = [0, 0, 0];
  const x = [0, 0, 0];
  places.forEach((j, k) => {
    stencilValue(previous.positionData, previous.count, 3, j, ends, closed, x, 0);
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
  for (let i = 0; i < n; i++) {
    scaledQuaternionOfR(previous.rotations[i], Q.subarray(i * 4, i * 4 + 4));
    quatNormalize(Q, i * 4);
  }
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
 * Σ w·v over the parents' `key` values.
 * @param {Parent[]} parents
 * @param {'phi' | 'relative' | 'R'} key
 * @param {number} dim
 * @returns {number[]}
 */
const weighted = (parents, key, dim) =>
  Array.from({ length: dim }, (_, c) =>
    parents.reduce((s, q) => s + q.weight * (q[key] ?? [])[c], 0),
  );

/**
 * Explains frame k (odd) of a pass made by an interpolating rule from `previous`, the pass
 * before: the frame between p and p + 1 (p = (k − 1)/2), from the parents p + offset of the
 * rule's stencil, under its end rule, combining `averages` of the rotations: φ = RToPhi(R), the
 * entries of R, or relative rotations, from the left parent (`relativeTo: 'left'`, SLERP) or
 * from M, the SLERP midpoint of the middle parents (the outer ones continued along the arcs).
 * @param {{ stencil: Stencil, ends: Ends, relativeTo: 'left' | 'midpoint' }} rule
 * @param {Averages} averages
 * @param {Pass} previous
 * @param {number} k
 * @param {boolean} closed
 * @param {number} w the tension
 * @returns {Explanation}
 */
export function explainInserted({ stencil, ends, relativeTo }, averages, previous, k, closed, w) {
  const n = previous.count;
  const p = (k - 1) / 2;
  const weights = stencil.weights(w);
  const places = stencil.offsets.map((o) => p + o);
  const position = positionOf(previous, places, weights, ends, closed);
  /** @type {Parent[]} */
  const parents = places.map((j, m) => {
    const place = stencilPlace(j, n, ends, closed);
    // A clamped parent is the end frame itself, at its own time; a ghost lies past the end.
    const t = (ends === 'clamp' ? place.index : j) * previous.step;
    const real = place.through === undefined;
    return { ...place, t, weight: weights[m], R: real ? Array.from(previous.rotations[place.index]) : [] }; // prettier-ignore
  });
  if (averages === 'entries') {
    parents.forEach((q, m) => {
      if (q.through !== undefined) {
        q.R = stencilValue(previous.rotationData, n, 9, places[m], ends, closed, new Array(9).fill(0), 0); // prettier-ignore
      }
    });
    const combined = weighted(parents, 'R', 9);
    return { parents, combined, position, R: combined };
  }
  if (averages === 'phi') {
    const phis = new Float64Array(n * 3);
    for (let i = 0; i < n; i++) RToPhiUnchecked(previous.rotations[i], phis, 0, i * 3);
    parents.forEach((q, m) => {
      q.phi = stencilValue(phis, n, 3, places[m], ends, closed, [0, 0, 0], 0);
      if (q.through !== undefined) q.R = Array.from(phiToR(q.phi));
    });
    const combined = weighted(parents, 'phi', 3);
    return { parents, combined, position, R: Array.from(phiToR(combined)) };
  }
  const { Q, A } = quaternionsOf(previous, closed);
  const q = new Float64Array(4);
  // The frame each parent stands for: clamped past an open end, unwrapped on a closed loop
  // (the continued relative rotations go round the loop the short way).
  const at = (/** @type {Parent} */ parent, /** @type {number} */ m) =>
    closed ? places[m] : parent.index;
  /** @type {import('./types.js').Mat3} */
  let base;
  if (relativeTo === 'left') {
    base = previous.rotations[p];
    parents.forEach((parent, m) => {
      parent.relative = qlog(continuedRelative(A, n, closed, p, at(parent, m)));
    });
  } else {
    const mq = quatMultiply(Q, p * 4, quatHalf(A, p * 4, new Float64Array(4), 0), 0, new Float64Array(4), 0); // prettier-ignore
    base = quatToR(mq, 0, new Float64Array(9), 0);
    parents.forEach((parent, m) => {
      parent.relative = qlog(midpointRelative(A, n, closed, p, at(parent, m), q, 0));
    });
  }
  for (const parent of parents) {
    if (parent.through !== undefined)
      parent.R = Array.from(multiply(base, phiToR(parent.relative ?? [])));
  }
  const combined = weighted(parents, 'relative', 3);
  return {
    parents,
    base: relativeTo === 'left' ? p : 'M',
    combined,
    position,
    R: Array.from(multiply(base, phiToR(combined))),
  };
}

/**
 * Explains frame `index` of a pass of the cubic B-spline from `previous`, the pass before. An
 * even frame 2i is old frame i moved by the `moved` stencil (1, 6, 1)/8 on i − 1, i, i + 1
 * (for rotations R_i exp(Σ w log(R_iᵀ R_j)), a geodesic average about R_i); an odd frame
 * 2i + 1 is new, the `stencil` (1, 1)/2 of frames i and i + 1 (for rotations the SLERP
 * midpoint). At an open end the ghost is the reflection of frame 1 (or n − 2), so the end
 * frame stays. Only on relative rotations (its rule's quaternion step).
 * @param {{ stencil: Stencil, moved: Stencil | null }} rule
 * @param {Averages} averages
 * @param {Pass} previous
 * @param {number} index
 * @param {boolean} closed
 * @returns {Explanation}
 */
export function explainApproximating({ stencil, moved }, averages, previous, index, closed) {
  if (averages !== 'relative') {
    throw new RangeError(`the B-spline is explained on relative rotations, not on ${averages}`);
  }
  const n = previous.count;
  const even = index % 2 === 0;
  const i = even ? index / 2 : (index - 1) / 2;
  const { offsets, weights: weightsAt } = even && moved ? moved : stencil;
  const weights = weightsAt(0);
  const places = offsets.map((o) => i + o);
  const end = even && !closed && (i === 0 || i === n - 1);
  const Ri = previous.rotations[i];
  const { A } = quaternionsOf(previous, closed);
  /** @type {Parent[]} */
  const parents = places.map((j, k) => {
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
    ? stencilValue(previous.positionData, n, 3, i, 'reflect', closed, [0, 0, 0], 0)
    : positionOf(previous, places, weights, 'reflect', closed);
  const combined = weighted(parents, 'relative', 3);
  const R = end ? Array.from(Ri) : Array.from(multiply(Ri, phiToR(combined)));
  return { rule: even ? 'even' : 'odd', parents, base: i, combined, position, R, end };
}
