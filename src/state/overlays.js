// Overlays: extra paths and objects drawn in their own colour (compare mode, the invariance
// view, the self-check). Checked here so the sketch can draw them without further tests.
import { isList } from './keyframes.js';
import { MAX_KEYFRAMES, MAX_LEVELS } from '../math/limits.js';
import { frameCount } from '../math/path.js';
import { MESSAGES, quote, refuse } from './messages.js';

/** Most frames an overlay holds: the page's own longest path (a closed one at the limits). */
export const MAX_OVERLAY_FRAMES = frameCount(MAX_KEYFRAMES, MAX_LEVELS, true);

/** Longest label of an overlay (the legend shows it). */
export const MAX_OVERLAY_LABEL = 80;

/**
 * Parses '#rrggbb', '#rgb' or [r, g, b] (0–255) into [r, g, b] in 0..1, or throws.
 * @param {unknown} color any value (checked here)
 * @returns {number[]} [r, g, b] in 0..1
 */
export function parseColor(color) {
  if (typeof color === 'string') {
    const hex = color.trim().replace(/^#/, '');
    const full = hex.length === 3 ? [...hex].map((c) => c + c).join('') : hex;
    if (/^[0-9a-fA-F]{6}$/.test(full)) {
      return [0, 2, 4].map((k) => parseInt(full.slice(k, k + 2), 16) / 255);
    }
  } else if (
    Array.isArray(color) &&
    color.length === 3 &&
    color.every((c) => typeof c === 'number' && c >= 0 && c <= 255)
  ) {
    return color.map((c) => c / 255);
  }
  return refuse(`The colour ${quote(color)} is not '#rrggbb' or [r, g, b] from 0 to 255.`);
}

/**
 * Whether `value` is a list of `length` finite numbers.
 * @param {unknown} value any value
 * @param {number} length
 * @returns {value is ArrayLike<number>}
 */
function isFiniteArray(value, length) {
  if (!isList(value) || value.length !== length) return false;
  for (let k = 0; k < length; k++) if (!Number.isFinite(value[k])) return false;
  return true;
}

/**
 * Checks overlay frames `{ positions, rotations }` (equal lengths ≥ 1; 3 and 9 finite numbers
 * each; rotations need not be rotations, so direct-R can be overlaid). Throws an Error.
 * @param {unknown} frames any value (checked here)
 * @param {string} [what]
 * @returns {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }}
 */
export function validateFrames(frames, what = 'The overlay') {
  const given = /** @type {{ positions?: unknown, rotations?: unknown } | null | undefined} */ (frames); // prettier-ignore
  if (!given || !Array.isArray(given.positions) || !Array.isArray(given.rotations)) {
    refuse(`${what} must be frames: { positions: [...], rotations: [...] }.`);
  }
  const { positions, rotations } = given;
  if (positions.length > MAX_OVERLAY_FRAMES) {
    refuse(`${what}: ${MESSAGES.overlayTooLong(MAX_OVERLAY_FRAMES, positions.length)}`);
  }
  if (positions.length === 0 || positions.length !== rotations.length) {
    refuse(`${what}: the positions and rotations must be non-empty lists of equal length.`);
  }
  positions.forEach((/** @type {unknown} */ p, /** @type {number} */ i) => {
    if (!isFiniteArray(p, 3)) refuse(`${what}: position ${i + 1} must be 3 finite numbers.`);
  });
  rotations.forEach((/** @type {unknown} */ R, /** @type {number} */ i) => {
    if (!isFiniteArray(R, 9)) refuse(`${what}: rotation ${i + 1} must be 9 finite numbers.`);
  });
  // Every position and rotation checked above.
  return /** @type {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }} */ (given);
}
