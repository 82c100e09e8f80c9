// What the facts share: the oblique axis of the write-up's numerical examples, turns, keyframes,
// the presets, sweeps of angles. Pure functions, run in Node when the page is built.
import { DEG2RAD } from '../../../math/angles.js';
import { phiToR } from '../../../math/rotation.js';
import { PRESETS } from '../../../state/presets.js';

/** @typedef {import('../../../math/types.js').Keyframe} Keyframe */

/** The oblique axis of the write-up's numerical examples, as in the Rodrigues table. */
export const AXIS = [2, -3, 6].map((x) => x / 7);
/** φ of a turn by `theta` about AXIS. @param {number} theta */
export const along = (theta) => AXIS.map((x) => x * theta);
/** R of a turn by `degrees` about `axis`. @param {number[]} axis @param {number} degrees */
export const about = (axis, degrees) => Array.from(phiToR(axis.map((x) => x * degrees * DEG2RAD)));
/** @param {number[]} position @param {number[]} rotation @returns {Keyframe} */
export const pose = (position, rotation) => /** @type {Keyframe} */ ({ position, rotation });
/** @param {string} id */
export const presetOf = (id) => {
  const preset = PRESETS.find((p) => p.id === id);
  if (!preset) throw new Error(`facts: no preset "${id}"`);
  return preset;
};
/** @param {string} id @returns {Keyframe[]} */
export const presetKeyframes = (id) => /** @type {Keyframe[]} */ (presetOf(id).keyframes());

/**
 * The principal φ itself, as unwrapPhi's choice (RTophi's φ, as the seed takes it).
 * @param {ArrayLike<number>} phi
 * @param {ArrayLike<number>} _reference
 * @param {Float64Array<ArrayBuffer>} [out]
 */
export const keepPrincipal = (phi, _reference, out = new Float64Array(3)) => {
  out.set(phi);
  return out;
};

/**
 * Angles from 10^from down to 10^to, `perDecade` a decade.
 * @param {number} from
 * @param {number} to
 * @param {number} perDecade
 */
export function logSweep(from, to, perDecade) {
  const out = [];
  for (let k = 0; k <= (from - to) * perDecade; k++) out.push(10 ** (from - k / perDecade));
  return out;
}
