/**
 * How smooth a dense path turns: its angular velocity and acceleration, by differences.
 *
 *   ω_k = log(R_kᵀ R_{k+1}) / h      (body frame, h the parameter step: one keyframe interval = 1)
 *   ω̇_k = (ω_k − ω_{k−1}) / h          at frame k, between the two intervals that meet there
 *
 * A C² path has a bounded |ω̇| as the levels grow; a C¹ path's largest |ω̇| grows slowly with
 * the level (at the points where the limit's second derivative does not exist), a C⁰ path's
 * doubles with each level (its corners). The angle between consecutive ω shows corners too:
 * it shrinks like h for a C¹ path and stays for a C⁰ path.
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
  const at = (L) => largest[SUMMARY_LEVELS.indexOf(L)];
  const finest = framesAt(SUMMARY_LEVELS.at(-1));
  const per = 2 ** SUMMARY_LEVELS.at(-1);
  let keyframeAngle = 0;
  let keyframeDistance = 0;
  keyframes.forEach((k, i) => {
    const o = i * per;
    const R = finest.rotationData.subarray(o * 9, o * 9 + 9);
    keyframeAngle = Math.max(keyframeAngle, angleBetween(k.rotation, R));
    const p = finest.positionData;
    keyframeDistance = Math.max(
      keyframeDistance,
      Math.hypot(
        p[o * 3] - k.position[0],
        p[o * 3 + 1] - k.position[1],
        p[o * 3 + 2] - k.position[2],
      ),
    );
  });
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
