// Keyframes as the state holds them: { position: [x, y, z], rotation: R } with R a mat3
// (9 numbers, column-major). Validation, copying and the axis–angle form the panel shows.
import { InputError } from '../math/errors.js';
import { assertRotation, phiToR, RToPhi } from '../math/rotation.js';

/**
 * @typedef {import('../math/types.js').Keyframe} Keyframe
 * @typedef {import('../math/types.js').Mat3} Mat3
 */

/** Fewest keyframes a path needs. */
export const MIN_KEYFRAMES = 2;
/** Most keyframes accepted (at 8 levels, 32 keyframes already make 7,937 frames). */
export const MAX_KEYFRAMES = 32;
/** Positions are refused beyond this distance from the origin on any axis (world units). */
export const POSITION_LIMIT = 50;

/**
 * Copies one keyframe into plain arrays.
 * @param {Keyframe} kf
 * @returns {{ position: number[], rotation: number[] }}
 */
export function copyKeyframe(kf) {
  return { position: Array.from(kf.position), rotation: Array.from(kf.rotation) };
}

/**
 * Copies a keyframe list.
 * @param {Keyframe[]} list
 * @returns {{ position: number[], rotation: number[] }[]}
 */
export function copyKeyframes(list) {
  return list.map(copyKeyframe);
}

/**
 * True when `value` is an array or typed array of `length` finite numbers.
 * @param {any} value
 * @param {number} length
 * @returns {boolean}
 */
function finiteVector(value, length) {
  if (!isList(value)) return false;
  return (
    value.length === length &&
    Array.from(value).every((x) => typeof x === 'number' && Number.isFinite(x))
  );
}

/**
 * An array or a typed array (a plain boolean, so `value` keeps its type).
 * @param {any} value
 * @returns {boolean}
 */
export function isList(value) {
  return Array.isArray(value) || ArrayBuffer.isView(value);
}

/**
 * Checks a position and returns it as a plain array, or throws an Error naming `what`.
 * @param {ArrayLike<number>} position
 * @param {string} [what]
 * @returns {number[]}
 */
export function validatePosition(position, what = 'position') {
  if (!finiteVector(position, 3)) {
    throw new InputError(`${what} must be three finite numbers [x, y, z]`);
  }
  if (Array.from(position).some((x) => Math.abs(x) > POSITION_LIMIT)) {
    throw new InputError(`${what} must lie within ±${POSITION_LIMIT} on every axis`);
  }
  return Array.from(position);
}

/**
 * Checks one keyframe and returns a plain copy, or throws an Error naming `what`.
 * Accepts `rotation` (9 numbers, column-major) or, for console users, `phi` (3 numbers, θu).
 * @param {*} kf any value
 * @param {string} [what]
 * @returns {{ position: number[], rotation: number[] }}
 */
export function validateKeyframe(kf, what = 'keyframe') {
  if (kf === null || typeof kf !== 'object') throw new InputError(`${what} must be an object`);
  const position = validatePosition(kf.position, `${what}: position`);
  let rotation;
  if (kf.rotation !== undefined) {
    if (!finiteVector(kf.rotation, 9)) {
      throw new InputError(`${what}: rotation must be 9 finite numbers (column-major 3×3)`);
    }
    assertRotation(Array.from(kf.rotation), `${what}: rotation`);
    rotation = Array.from(kf.rotation);
  } else if (kf.phi !== undefined) {
    if (!finiteVector(kf.phi, 3)) throw new InputError(`${what}: phi must be three finite numbers`);
    rotation = Array.from(phiToR(Array.from(kf.phi)));
  } else {
    throw new InputError(`${what} needs a rotation (9 numbers) or a phi (3 numbers)`);
  }
  return { position, rotation };
}

/**
 * Checks a keyframe list (length, every keyframe) and returns a plain copy, or throws.
 * @param {*} list any value
 * @returns {{ position: number[], rotation: number[] }[]}
 */
export function validateKeyframes(list) {
  if (!Array.isArray(list)) throw new InputError('keyframes must be an array');
  if (list.length < MIN_KEYFRAMES) {
    throw new InputError(`a path needs at least ${MIN_KEYFRAMES} keyframes (got ${list.length})`);
  }
  if (list.length > MAX_KEYFRAMES) {
    throw new InputError(`at most ${MAX_KEYFRAMES} keyframes are supported (got ${list.length})`);
  }
  return list.map((kf, i) => validateKeyframe(kf, `keyframe ${i + 1}`));
}

/**
 * The axis and angle (degrees) of R, as the panel shows them: θ in [0°, 180°] and a unit
 * axis; at θ = 0 the axis is reported as [0, 0, 1].
 * @param {Mat3} R
 * @returns {{ axis: number[], angle: number }}
 */
export function toAxisAngleDegrees(R) {
  const phi = RToPhi(Array.from(R));
  const theta = Math.hypot(phi[0], phi[1], phi[2]);
  if (theta === 0) return { axis: [0, 0, 1], angle: 0 };
  return { axis: [phi[0] / theta, phi[1] / theta, phi[2] / theta], angle: (theta * 180) / Math.PI };
}

/**
 * R from an axis (any non-zero length, normalised here) and an angle in degrees.
 * Throws an Error for a zero or non-finite axis or a non-finite angle.
 * @param {ArrayLike<number>} axis
 * @param {number} angle degrees
 * @returns {number[]}
 */
export function fromAxisAngleDegrees(axis, angle) {
  if (!finiteVector(axis, 3)) throw new InputError('the axis must be three finite numbers');
  if (typeof angle !== 'number' || !Number.isFinite(angle)) {
    throw new InputError('the angle must be a finite number of degrees');
  }
  const length = Math.hypot(axis[0], axis[1], axis[2]);
  if (length < 1e-9) throw new InputError('the axis must not be zero');
  const s = (angle * Math.PI) / 180 / length;
  return Array.from(phiToR([axis[0] * s, axis[1] * s, axis[2] * s]));
}
