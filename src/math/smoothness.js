/**
 * How smooth a dense path turns: its angular velocity and acceleration, by differences.
 *
 *   ω_k = log(R_kᵀ R_{k+1}) / h      (body frame, h the parameter step: one keyframe interval = 1)
 *   ω̇_k = (ω_k − ω_{k−1}) / h          at frame k, between the two intervals that meet there
 *
 * A C² path's largest |ω̇| converges as the levels grow, but bounded alone shows only a
 * Lipschitz ω (t|t| is bounded and not C²). Where a C¹ limit has no second derivative the
 * largest |ω̇| grows, more slowly than doubling: by 2^(2−α) a level where it starts like t^α
 * (1 < α < 2; ×1.64 at the 4-point rule's clamped ends), by a steady step for the 4-point rule
 * inside. A C⁰ path's doubles with each level (its corners). The angle between consecutive ω
 * shows corners too: it stays for a C⁰ path and shrinks for a C¹ one, halving with each level
 * only once ω is Lipschitz (the B-spline: ×0.50; the 4-point rule: ×0.56 on the defaults).
 */
import { angleBetween, RToPhiUnchecked } from './rotation.js';

/**
 * @typedef {{ t: Float64Array, acceleration: Float64Array, turn: Float64Array,
 *   largest: number, largestAt: number }} AngularAcceleration
 */

/**
 * Returns |ω̇| and the angle between consecutive ω at each frame where two intervals meet
 * (every frame of a closed path, the inner ones of an open path), with their parameters t
 * (in keyframe units), and the largest |ω̇| with its t.
 * @param {{ rotationData: Float64Array, count: number, step: number, closed: boolean }} frames
 * @returns {AngularAcceleration}
 */
export function angularAcceleration({ rotationData, count, step, closed }) {
  const intervals = closed ? count : count - 1;
  const omega = new Float64Array(intervals * 3);
  const rel = new Float64Array(9);
  for (let k = 0; k < intervals; k++) {
    const a = k * 9;
    const b = ((k + 1) % count) * 9;
    for (let col = 0; col < 3; col++) {
      for (let row = 0; row < 3; row++) {
        let s = 0;
        for (let i = 0; i < 3; i++)
          s += rotationData[a + row * 3 + i] * rotationData[b + col * 3 + i];
        rel[col * 3 + row] = s;
      }
    }
    RToPhiUnchecked(rel, omega, 0, k * 3);
    for (let d = 0; d < 3; d++) omega[k * 3 + d] /= step;
  }
  const first = closed ? 0 : 1;
  const m = Math.max(0, count - (closed ? 0 : 2));
  const t = new Float64Array(m);
  const acceleration = new Float64Array(m);
  const turn = new Float64Array(m);
  let largest = 0;
  let largestAt = 0;
  for (let j = 0; j < m; j++) {
    const k = first + j;
    const p = ((k - 1 + intervals) % intervals) * 3;
    const q = (k % intervals) * 3;
    const dx = omega[q] - omega[p], dy = omega[q + 1] - omega[p + 1], dz = omega[q + 2] - omega[p + 2]; // prettier-ignore
    t[j] = k * step;
    acceleration[j] = Math.hypot(dx, dy, dz) / step;
    const cross = Math.hypot(
      omega[p + 1] * omega[q + 2] - omega[p + 2] * omega[q + 1],
      omega[p + 2] * omega[q] - omega[p] * omega[q + 2],
      omega[p] * omega[q + 1] - omega[p + 1] * omega[q],
    );
    const dot = omega[p] * omega[q] + omega[p + 1] * omega[q + 1] + omega[p + 2] * omega[q + 2];
    turn[j] = Math.atan2(cross, dot);
    if (acceleration[j] > largest) {
      largest = acceleration[j];
      largestAt = t[j];
    }
  }
  return { t, acceleration, turn, largest, largestAt };
}

/** The levels the smoothness summary measures. */
export const SUMMARY_LEVELS = Object.freeze([4, 5, 6, 7, 8]);

/**
 * Returns how smooth a scheme is on these keyframes: the largest |ω̇| at each of
 * SUMMARY_LEVELS, whether it grows (by more than 10% from level 6 to 8), the largest angle
 * (radians) and distance between a keyframe and its frame k·2^levels (0 when the path passes
 * through the keyframes), and the overshoot: how far the path goes outside the keyframes'
 * bounding box. `framesAt(levels)` gives the scheme's frames after that many passes.
 * @param {import('./types.js').Keyframe[]} keyframes
 * @param {(levels: number) => { rotationData: Float64Array, positionData: Float64Array,
 *   count: number, step: number, closed: boolean }} framesAt
 * @returns {{ largest: number[], grows: boolean, keyframeAngle: number,
 *   keyframeDistance: number, overshoot: number }}
 */
export function summarizeSmoothness(keyframes, framesAt) {
  const largest = SUMMARY_LEVELS.map((levels) => angularAcceleration(framesAt(levels)).largest);
  /**
   * @param {number} L
   */
  const at = (L) => largest[SUMMARY_LEVELS.indexOf(L)];
  const finest = framesAt(SUMMARY_LEVELS[SUMMARY_LEVELS.length - 1]);
  const misses = keyframeMisses(keyframes, finest);
  const keyframeAngle = Math.max(0, ...misses.map((miss) => miss.angle));
  const keyframeDistance = Math.max(0, ...misses.map((miss) => miss.distance));
  let overshoot = 0;
  for (let d = 0; d < 3; d++) {
    const xs = keyframes.map((k) => k.position[d]);
    const lo = Math.min(...xs);
    const hi = Math.max(...xs);
    for (let f = 0; f < finest.count; f++) {
      const x = finest.positionData[f * 3 + d];
      overshoot = Math.max(overshoot, lo - x, x - hi);
    }
  }
  return { largest, grows: at(8) > 1.1 * at(6), keyframeAngle, keyframeDistance, overshoot };
}

/**
 * @typedef {{ index: number, frame: number, point: number[], distance: number, angle: number,
 *   nearest: number }} KeyframeMiss
 */

/**
 * Returns, for each keyframe k, how far the path misses it: `frame` = k·2^levels, the frame at
 * its parameter t = k (where an interpolating path passes through it), `point` that frame's
 * position, `distance` between the two positions, `angle` (radians) between their rotations,
 * and `nearest`, the distance from the keyframe to the nearest point of the path (the polyline
 * through the frames, closing when closed), never more than `distance`.
 * @param {import('./types.js').Keyframe[]} keyframes
 * @param {{ positionData: Float64Array, rotationData: Float64Array, count: number,
 *   step: number, closed: boolean }} frames
 * @returns {KeyframeMiss[]}
 */
export function keyframeMisses(keyframes, { positionData, rotationData, count, step, closed }) {
  return keyframes.map((k, index) => {
    // step = 1 / 2^levels: keyframe k's parameter is frame k·2^levels.
    const frame = Math.round(index / step);
    const point = Array.from(positionData.subarray(frame * 3, frame * 3 + 3));
    const [x, y, z] = k.position;
    const R = rotationData.subarray(frame * 9, frame * 9 + 9);
    return {
      index,
      frame,
      point,
      distance: Math.hypot(point[0] - x, point[1] - y, point[2] - z),
      angle: angleBetween(k.rotation, R),
      nearest: distanceToPolyline(x, y, z, positionData, count, closed),
    };
  });
}

/**
 * The distance from (x, y, z) to the polyline through `count` points stored flat in `data`.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {Float64Array} data
 * @param {number} count
 * @param {boolean} closed
 */
function distanceToPolyline(x, y, z, data, count, closed) {
  const segments = closed ? count : count - 1;
  if (segments <= 0) return Math.hypot(data[0] - x, data[1] - y, data[2] - z);
  // Squared distances in the loop (positions are at most 50 units: no overflow), one root.
  let best = Infinity;
  for (let s = 0; s < segments; s++) {
    const a = s * 3;
    const b = s + 1 === count ? 0 : a + 3;
    const ux = data[b] - data[a], uy = data[b + 1] - data[a + 1], uz = data[b + 2] - data[a + 2]; // prettier-ignore
    const vx = x - data[a], vy = y - data[a + 1], vz = z - data[a + 2]; // prettier-ignore
    const uu = ux * ux + uy * uy + uz * uz;
    const uv = ux * vx + uy * vy + uz * vz;
    // The foot of the perpendicular, kept on the segment (a segment of length 0 is its start).
    const f = uu > 0 ? Math.min(1, Math.max(0, uv / uu)) : 0;
    const dx = vx - f * ux, dy = vy - f * uy, dz = vz - f * uz; // prettier-ignore
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < best) best = d2;
  }
  return Math.sqrt(best);
}
