// Arrow-key editing of the selected keyframe: arrows move it in the view plane, Shift+arrows
// turn it (left/right about the camera's up axis, up/down about its right axis).
import { multiply } from '../math/rotation.js';
import { fromAxisAngleDegrees } from '../state/keyframes.js';

/** World units one arrow press moves a keyframe. */
export const NUDGE_STEP = 0.1;
/** Degrees one Shift+arrow press turns a keyframe. */
export const NUDGE_DEGREES = 5;

/** @type {Record<string, [number, number]>} */
const ARROWS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

/**
 * The change { position } or { rotation } that key `key` (with `shift`) makes to keyframe
 * `kf` seen through the view matrix `view`, or null when the key is not an arrow.
 * @param {import('../math/types.js').Keyframe} kf
 * @param {string} key
 * @param {boolean} shift
 * @param {import('./picking.js').Mat4} view
 * @returns {{ position: number[] } | { rotation: number[] } | null}
 */
export function nudge(kf, key, shift, view) {
  const step = ARROWS[key];
  if (!step) return null;
  const right = [view[0], view[4], view[8]];
  const up = [view[1], view[5], view[9]];
  if (shift) {
    const axis = step[0] !== 0 ? up : right;
    const Q = fromAxisAngleDegrees(axis, NUDGE_DEGREES * (step[0] || -step[1]));
    return { rotation: Array.from(multiply(Q, kf.rotation)) };
  }
  return {
    position: Array.from(
      kf.position,
      (x, k) => x + NUDGE_STEP * (step[0] * right[k] + step[1] * up[k]),
    ),
  };
}
