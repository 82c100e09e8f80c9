// Keyframes as the state holds them: { position: [x, y, z], rotation: R } with R a mat3
// (9 numbers, column-major). Validation, copying and the axis–angle form the panel shows.
import { DEG2RAD, RAD2DEG } from '../math/angles.js';
import { ROTATION_TOLERANCE } from '../math/limits.js';
import { validateKeyframeList } from '../math/path.js';
import { det, fromRows, orthogonalityError, phiToR, RToPhi } from '../math/rotation.js';
import { POSITION_LIMIT } from './limits.js';
import { MESSAGES, refuse } from './messages.js';

/**
 * @typedef {import('../math/types.js').Keyframe} Keyframe
 * @typedef {import('../math/types.js').Mat3} Mat3
 */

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
 * An array or a typed array.
 * @param {unknown} value any value
 * @returns {value is ArrayLike<unknown>}
 */
export function isList(value) {
  return Array.isArray(value) || ArrayBuffer.isView(value);
}

/**
 * Checks `length` finite numbers and returns them as a plain array; `what` names them.
 * @param {unknown} value any value (checked here)
 * @param {number} length
 * @param {string} what
 */
export function checkNumbers(value, length, what) {
  if (!isList(value)) refuse(MESSAGES.notAList(what, length));
  if (value.length !== length) refuse(MESSAGES.wrongLength(what, length, value.length));
  const out = Array.from(value);
  out.forEach((x, i) => {
    if (typeof x !== 'number') refuse(MESSAGES.notANumber(what, i + 1));
    if (!Number.isFinite(x)) refuse(MESSAGES.notFinite(what, i + 1, x));
  });
  return /** @type {number[]} */ (out); // each checked above
}

/**
 * Checks a position and returns it as a plain array, or throws an InputError naming `what`
 * ("Keyframe 2").
 * @param {unknown} position any value (checked here)
 * @param {string} [what]
 * @returns {number[]}
 */
export function validatePosition(position, what = 'The keyframe') {
  const out = checkNumbers(position, 3, `${what}: the position`);
  if (out.some((x) => Math.abs(x) > POSITION_LIMIT)) refuse(MESSAGES.tooFar(what, POSITION_LIMIT));
  return out;
}

/**
 * The point one step beyond `b` along a → b (2b − a), each coordinate kept within
 * ±POSITION_LIMIT, so a keyframe added past the end of a path is always one the page accepts.
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {number[]}
 */
export function stepBeyond(a, b) {
  return Array.from(b, (x, d) => Math.max(-POSITION_LIMIT, Math.min(POSITION_LIMIT, 2 * x - a[d])));
}

/**
 * Checks 9 numbers (or 3 rows of 3, as people type a matrix) are a rotation; column-major.
 * @param {unknown} rotation any value (checked here)
 * @param {string} what
 */
function validateRotation(rotation, what) {
  let input = rotation;
  if (Array.isArray(input) && input.length === 3 && input.every(isList)) {
    const rows = input.map((row, r) => checkNumbers(row, 3, `${what}: row ${r + 1} of the rotation`)); // prettier-ignore
    input = fromRows(rows);
  }
  const R = checkNumbers(input, 9, `${what}: the rotation`);
  const d = det(R);
  const e = orthogonalityError(R);
  if (Math.abs(d - 1) > ROTATION_TOLERANCE || e > ROTATION_TOLERANCE) {
    refuse(MESSAGES.notRotation(what, d, e));
  }
  return R;
}

/**
 * Checks one keyframe and returns a plain copy, or throws an InputError naming `what`.
 * Accepts `rotation` (9 numbers column-major, or 3 rows) or, for console users, `phi`
 * (3 numbers, θu).
 * @param {unknown} kf any value (checked here)
 */
export function validateKeyframe(kf, what = 'The keyframe') {
  if (kf === null || typeof kf !== 'object' || Array.isArray(kf)) {
    refuse(MESSAGES.keyframeNotObject(what));
  }
  const k = /** @type {{ position?: unknown, rotation?: unknown, phi?: unknown }} */ (kf);
  const position = validatePosition(k.position, what);
  if (k.rotation !== undefined && k.phi !== undefined) refuse(MESSAGES.rotationAndPhi(what));
  let rotation;
  if (k.rotation !== undefined) rotation = validateRotation(k.rotation, what);
  else if (k.phi !== undefined) {
    rotation = Array.from(phiToR(checkNumbers(k.phi, 3, `${what}: the rotation vector phi`)));
  } else refuse(MESSAGES.keyframeNoRotation(what));
  return { position, rotation };
}

/**
 * Checks a keyframe list (length, every keyframe) and returns a plain copy, or throws an
 * InputError. `closed` asks for the closed path's minimum. The list and its length are the
 * math's check (validateKeyframeList of src/math/path.js); every keyframe is checked only here,
 * and densify trusts what this returns.
 * @param {unknown} list any value (checked here)
 */
export function validateKeyframes(list, { closed = false } = {}) {
  // An array of an allowed length (validateKeyframeList), its items checked below.
  const items = /** @type {unknown[]} */ (validateKeyframeList(list, { closed }));
  // A sparse list (`[, kf]`, `new Array(3)`): map would skip its holes and keep them.
  for (let i = 0; i < items.length; i++) {
    if (!(i in items)) refuse(MESSAGES.keyframeMissing(`Keyframe ${i + 1}`));
  }
  return items.map((kf, i) => validateKeyframe(kf, `Keyframe ${i + 1}`));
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
  return { axis: [phi[0] / theta, phi[1] / theta, phi[2] / theta], angle: theta * RAD2DEG };
}

/**
 * R from an axis (any non-zero length, normalised here) and an angle in degrees.
 * Throws an InputError for a zero or non-finite axis or a non-finite angle.
 * @param {ArrayLike<number>} axis
 * @param {number} angle
 */
export function fromAxisAngleDegrees(axis, angle) {
  if (!isList(axis) || axis.length !== 3 || !Array.from(axis).every(Number.isFinite)) {
    refuse(MESSAGES.axisNotNumbers());
  }
  if (typeof angle !== 'number' || !Number.isFinite(angle)) refuse(MESSAGES.angleNotNumber());
  const length = Math.hypot(axis[0], axis[1], axis[2]);
  if (length < 1e-9) refuse(MESSAGES.axisZero());
  const s = (angle * DEG2RAD) / length;
  return Array.from(phiToR([axis[0] * s, axis[1] * s, axis[2] * s]));
}
