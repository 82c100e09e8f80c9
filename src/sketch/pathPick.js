// Picking a point of the path on screen, for adding a keyframe by double-clicking the path.
import { projectToScreen } from './picking.js';

/**
 * Index of the dense frame whose position is drawn nearest to CSS pixel (mx, my), if within
 * `radius` pixels; −1 otherwise.
 * @param {import('./picking.js').Point3[]} positions
 * @param {import('./picking.js').Mat4} viewProj
 * @param {number} width
 * @param {number} height
 * @param {number} mx
 * @param {number} my
 * @param {number} radius
 * @returns {number}
 */
export function nearestFrameOnScreen(positions, viewProj, width, height, mx, my, radius) {
  const s = new Float64Array(3);
  let best = -1;
  let bestDistance = radius;
  for (let k = 0; k < positions.length; k++) {
    if (!projectToScreen(viewProj, positions[k], width, height, s)) continue;
    const d = Math.hypot(s[0] - mx, s[1] - my);
    if (d <= bestDistance) {
      best = k;
      bestDistance = d;
    }
  }
  return best;
}

/**
 * The keyframe interval that dense frame k lies in (the index of the keyframe before it),
 * with 2^levels frames per interval.
 * @param {number} k
 * @param {number} levels
 * @returns {number}
 */
export function intervalOfFrame(k, levels) {
  return Math.floor(k / 2 ** levels);
}
