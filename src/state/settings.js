// The settings a user picks, with their allowed values and defaults.
import { InputError } from '../math/errors.js';

/** Scheme ids, in the order the controls list them (see src/math/path.js). */
export const SCHEME_IDS = [
  'linear',
  'four-point',
  'direct-r',
  'slerp',
  'log-exp',
  'six-point',
  'log-exp-6',
  'b-spline',
];
/** Subdivision levels accepted: 0 (keyframes only) to this many passes. */
export const MAX_LEVELS = 8;
/** The layers a user can show or hide. */
export const VIEW_LAYERS = ['keyframes', 'ghosts', 'path', 'object'];
/** Playback speeds accepted, in keyframe intervals per second. */
export const SPEED_RANGE = [0.05, 8];

/**
 * Throws an Error unless `id` is a scheme id.
 * @param {*} id any value
 * @param {string} [what]
 * @returns {string}
 */
export function validateScheme(id, what = 'scheme') {
  if (!SCHEME_IDS.includes(id)) {
    throw new InputError(
      `${what} must be one of ${SCHEME_IDS.join(', ')} (got ${JSON.stringify(id)})`,
    );
  }
  return id;
}

/**
 * Throws a RangeError unless `n` is an integer from 0 to MAX_LEVELS; returns it.
 * @param {*} n any value
 * @returns {number}
 */
export function validateLevels(n) {
  if (typeof n !== 'number' || !Number.isInteger(n) || n < 0 || n > MAX_LEVELS) {
    throw new InputError(
      `subdivision levels must be a whole number from 0 to ${MAX_LEVELS} (got ${String(n)}); ` +
        `each level doubles the frames, and more than ${MAX_LEVELS} would freeze the page`,
    );
  }
  return n;
}

/**
 * Throws an Error unless `speed` is a number within SPEED_RANGE; returns it.
 * @param {*} speed any value
 * @returns {number}
 */
export function validateSpeed(speed) {
  if (
    typeof speed !== 'number' ||
    !Number.isFinite(speed) ||
    speed < SPEED_RANGE[0] ||
    speed > SPEED_RANGE[1]
  ) {
    throw new InputError(
      `speed must be from ${SPEED_RANGE[0]} to ${SPEED_RANGE[1]} (got ${speed})`,
    );
  }
  return speed;
}
