/**
 * What went right and wrong in a dense path, frame by frame: how far each matrix is from a
 * rotation (det R, ‖RᵀR − I‖_F, singular values: direct-R shrinks and shears), its angle θ
 * and distance to π, the angular speed between consecutive frames, and the places where the
 * rotation vector φ jumps across the boundary θ = π of the ball of radius π (where φ and
 * −φ are the same rotation).
 *
 * For a frame that is not a rotation (direct-R), θ, φ and the speed are those of its
 * nearest rotation, the rotation a renderer that repairs the matrix would show.
 */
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

const sigma = new Float64Array(3);

/** Returns |a − b| for 3-vectors stored flat at offsets i and j. */
function distance3(data, i, j) {
  return Math.hypot(data[i] - data[j], data[i + 1] - data[j + 1], data[i + 2] - data[j + 2]);
}

/**
 * Returns per-frame diagnostics of `frames` ({ rotations, step } as densify returns):
 * { count, t, det, orthogonality, sigmaMin, sigmaMax, theta, distanceToPi, phi,
 *   speedT, angularSpeed, crossings, worst }. `angularSpeed[i]` is the angle from frame i to
 * i + 1 divided by the parameter step (radians per keyframe interval), at `speedT[i]`;
 * `crossings` lists { index, t } where φ jumps across θ = π between frames index and index+1.
 * @param {{ rotations: Mat3[], step?: number }} frames
 */
export function diagnose(frames) {
  const { rotations } = frames;
  const step = frames.step ?? 1;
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

  const speedT = new Float64Array(Math.max(0, n - 1));
  const angularSpeed = new Float64Array(Math.max(0, n - 1));
  const crossings = [];
  for (let i = 0; i + 1 < n; i++) {
    const angle = angleBetween(repaired[i], repaired[i + 1]);
    speedT[i] = (i + 0.5) * step;
    angularSpeed[i] = angle / step;
    // Across θ = π, φ flips to about −φ while the rotation barely moves.
    const jump = distance3(phi, i * 3, (i + 1) * 3);
    if (jump > Math.PI && jump > 4 * angle) crossings.push({ index: i, t: (i + 0.5) * step });
  }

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
    worst: {
      detDeviation: worstDet,
      orthogonality: worstOrthogonality,
      sigmaMin: smallest,
      sigmaMax: largest,
    },
  };
}

/**
 * Returns, for each pair of consecutive keyframe rotations, { index, phiDistance, angle,
 * longWay }: |φ_{i+1} − φ_i|, the true angle between them, and whether interpolating φ takes
 * the long way round (as from 170° to 190° about one axis, which φ sees as 170° to −170°).
 * @param {Mat3[]} rotations
 * @returns {{ index: number, phiDistance: number, angle: number, longWay: boolean }[]}
 */
export function keyframeDetours(rotations) {
  const phi = new Float64Array(rotations.length * 3);
  rotations.forEach((R, i) => RToPhiUnchecked(R, phi, 0, i * 3));
  const out = [];
  for (let i = 0; i + 1 < rotations.length; i++) {
    const phiDistance = distance3(phi, i * 3, (i + 1) * 3);
    const angle = angleBetween(rotations[i], rotations[i + 1]);
    out.push({ index: i, phiDistance, angle, longWay: phiDistance - angle > Math.PI / 2 });
  }
  return out;
}
