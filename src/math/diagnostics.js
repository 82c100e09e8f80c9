/**
 * What went right and wrong in a dense path, frame by frame: how far each matrix is from a
 * rotation (det R, ‖RᵀR − I‖_F, singular values: direct-R shrinks and shears), its angle θ
 * and distance to π, the angular speed between consecutive frames, and the places where the
 * rotation vector φ jumps across the boundary θ = π of the ball of radius π (where φ and
 * −φ are the same rotation).
 *
 * For a frame that is not a rotation (direct-R), θ, φ and the speed are those of its
 * nearest rotation, the rotation a renderer that repairs the matrix would show.
 *
 * A closed path is diagnosed as the loop it is: the interval from the last frame (or
 * keyframe) back to the first counts like every other, exactly as in the same loop unrolled
 * (its first frame repeated at the end of an open path).
 *
 * Where two consecutive keyframes are within NEAR_HALF_TURN of π apart, the shortest arc
 * between them is (nearly) ambiguous for every scheme, SLERP and log-exp included: a small
 * turn of either keyframe can make the path go round the other way. Both functions flag
 * such intervals (`nearHalfTurns`, `nearHalfTurn`).
 */
import { DEG2RAD } from './angles.js';
import { singularValues } from './eigen.js';
import {
  angleBetween,
  det,
  nearestRotation,
  orthogonalityError,
  RToPhiUnchecked,
} from './rotation.js';

/** @typedef {import('./types.js').Mat3} Mat3 */

/** Below this ‖RᵀR − I‖_F a frame counts as a rotation: singular values are 1 to rounding. */
const ROTATION_EPSILON = 1e-12;

/** Keyframes turned by more than π minus this (5°) are flagged as nearly a half turn apart. */
export const NEAR_HALF_TURN = 5 * DEG2RAD;

const sigma = new Float64Array(3);

/**
 * Returns |a − b| for 3-vectors stored flat at offsets i and j.
 * @param {Float64Array} data
 * @param {number} i
 * @param {number} j
 */
function distance3(data, i, j) {
  return Math.hypot(data[i] - data[j], data[i + 1] - data[j + 1], data[i + 2] - data[j + 2]);
}

/**
 * Returns per-frame diagnostics of `frames` ({ rotations, step, closed } as densify returns):
 * { count, closed, t, det, orthogonality, sigmaMin, sigmaMax, theta, distanceToPi, phi,
 *   speedT, angularSpeed, crossings, nearHalfTurns, worst }. `angularSpeed[i]` is the angle
 * from frame i to i + 1 (to frame 0 after the last one of a closed path) divided by the
 * parameter step (radians per keyframe interval), at `speedT[i]`; `crossings` lists
 * { index, t } where φ jumps across θ = π between frames index and index + 1;
 * `nearHalfTurns` lists { index, t0, t1, angle } for the keyframe intervals [t0, t1] whose
 * keyframes (the frames at whole t) are within NEAR_HALF_TURN of π apart.
 * @param {{ rotations: Mat3[], step?: number, closed?: boolean }} frames
 */
export function diagnose(frames) {
  const { rotations } = frames;
  const step = frames.step ?? 1;
  const closed = Boolean(frames.closed);
  const n = rotations.length;
  const t = new Float64Array(n);
  const detR = new Float64Array(n);
  const orthogonality = new Float64Array(n);
  const sigmaMin = new Float64Array(n);
  const sigmaMax = new Float64Array(n);
  const theta = new Float64Array(n);
  const distanceToPi = new Float64Array(n);
  const phi = new Float64Array(n * 3);
  const repaired = new Array(n);

  for (let i = 0; i < n; i++) {
    const R = rotations[i];
    t[i] = i * step;
    detR[i] = det(R);
    orthogonality[i] = orthogonalityError(R);
    if (orthogonality[i] < ROTATION_EPSILON) {
      sigmaMin[i] = 1;
      sigmaMax[i] = 1;
      repaired[i] = R;
    } else {
      const s = singularValues(R, sigma);
      sigmaMax[i] = s[0];
      sigmaMin[i] = s[2];
      repaired[i] = nearestRotation(R);
    }
    RToPhiUnchecked(repaired[i], phi, 0, i * 3);
    theta[i] = Math.hypot(phi[i * 3], phi[i * 3 + 1], phi[i * 3 + 2]);
    distanceToPi[i] = Math.PI - theta[i];
  }

  const intervals = closed && n > 1 ? n : Math.max(0, n - 1);
  const speedT = new Float64Array(intervals);
  const angularSpeed = new Float64Array(intervals);
  const crossings = [];
  for (let i = 0; i < intervals; i++) {
    const j = (i + 1) % n;
    const angle = angleBetween(repaired[i], repaired[j]);
    speedT[i] = (i + 0.5) * step;
    angularSpeed[i] = angle / step;
    // Across θ = π, φ flips to about −φ while the rotation barely moves.
    const jump = distance3(phi, i * 3, j * 3);
    if (jump > Math.PI && jump > 4 * angle) crossings.push({ index: i, t: (i + 0.5) * step });
  }
  const nearHalfTurns = findNearHalfTurns(repaired, step, closed);

  let worstDet = 0;
  let worstOrthogonality = 0;
  let smallest = Infinity;
  let largest = 0;
  for (let i = 0; i < n; i++) {
    worstDet = Math.max(worstDet, Math.abs(detR[i] - 1));
    worstOrthogonality = Math.max(worstOrthogonality, orthogonality[i]);
    smallest = Math.min(smallest, sigmaMin[i]);
    largest = Math.max(largest, sigmaMax[i]);
  }

  return {
    count: n,
    closed,
    t,
    det: detR,
    orthogonality,
    sigmaMin,
    sigmaMax,
    theta,
    distanceToPi,
    phi,
    speedT,
    angularSpeed,
    crossings,
    nearHalfTurns,
    worst: {
      detDeviation: worstDet,
      orthogonality: worstOrthogonality,
      sigmaMin: smallest,
      sigmaMax: largest,
    },
  };
}

/**
 * The keyframe intervals of a dense path whose keyframes (every 1/step-th frame) are within
 * NEAR_HALF_TURN of π apart, as { index, t0, t1, angle }; none when 1/step is not whole.
 * @param {Mat3[]} rotations
 * @param {number} step
 * @param {boolean} closed
 */
function findNearHalfTurns(rotations, step, closed) {
  const stride = Math.round(1 / step);
  if (!(stride >= 1) || Math.abs(stride * step - 1) > 1e-12) return [];
  const keyframes = [];
  for (let k = 0; k < rotations.length; k += stride) keyframes.push(rotations[k]);
  return keyframeDetours(keyframes, { closed })
    .filter((d) => d.nearHalfTurn)
    .map(({ index, angle }) => ({ index, t0: index, t1: index + 1, angle }));
}

/**
 * Returns, for each pair of consecutive keyframe rotations (and the last and first when
 * `closed`), { index, phiDistance, angle, longWay, nearHalfTurn }: |φ_{i+1} − φ_i|, the true
 * angle between them, whether interpolating φ takes the long way round (as from 170° to 190°
 * about one axis, which φ sees as 170° to −170°), and whether they are within NEAR_HALF_TURN
 * of π apart, where the shortest arc itself is nearly ambiguous.
 * @param {Mat3[]} rotations
 * @param {{ closed?: boolean }} [options]
 * @returns {{ index: number, phiDistance: number, angle: number, longWay: boolean, nearHalfTurn: boolean }[]}
 */
export function keyframeDetours(rotations, { closed = false } = {}) {
  const n = rotations.length;
  const phi = new Float64Array(n * 3);
  rotations.forEach((R, i) => RToPhiUnchecked(R, phi, 0, i * 3));
  const out = [];
  const pairs = closed && n > 1 ? n : n - 1;
  for (let i = 0; i < pairs; i++) {
    const j = (i + 1) % n;
    const phiDistance = distance3(phi, i * 3, j * 3);
    const angle = angleBetween(rotations[i], rotations[j]);
    out.push({
      index: i,
      phiDistance,
      angle,
      longWay: phiDistance - angle > Math.PI / 2,
      nearHalfTurn: angle > Math.PI - NEAR_HALF_TURN,
    });
  }
  return out;
}
