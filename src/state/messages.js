// What people read when the page refuses something they gave it (a typed value, a link, a
// file, a saved setup, a console call), and the one error class that carries it. Every
// message is a whole sentence, in words a person uses (never an internal name), and the same
// mistake gets the same sentence wherever it is caught, because every layer builds it here.

import { asSentence, InputError, listWords, MATH_MESSAGES, quote } from '../math/errors.js';

export { asSentence, InputError, listWords, quote };

/**
 * Throws an InputError with `message`.
 * @param {string} message
 * @returns {never}
 */
export function refuse(message) {
  throw new InputError(message);
}

/** The message of any error, as a sentence: ours as written, others made into one. */
export function messageOf(err) {
  if (err instanceof InputError) return err.message;
  return asSentence(err?.message ?? String(err));
}

/** The sentences themselves, one per kind of mistake (the math's own among them). */
export const MESSAGES = Object.freeze({
  ...MATH_MESSAGES,
  notAList: (what, length) => `${what} must be a list of ${length} numbers.`,
  wrongLength: (what, length, got) => `${what} must have ${length} numbers, not ${got}.`,
  notANumber: (what, entry) => `${what}, entry ${entry}, is not a number.`,
  notFinite: (what, entry, value) => `${what}, entry ${entry}, is not a finite number (${value}).`,
  keyframeNotObject: (what) => `${what} must be an object with a position and a rotation.`,
  keyframeNoRotation: (what) =>
    `${what} needs a rotation (9 numbers, or 3 rows of 3) or a rotation vector phi (3 numbers).`,
  tooFar: (what, limit) =>
    `${what}: the position is too far away (beyond ±${limit} on an axis, outside the scene).`,
  notRotation: (what, d, e) =>
    `${what}: the matrix is not a rotation (det R = ${d.toPrecision(6)}, ` +
    `‖RᵀR − I‖ = ${e.toExponential(2)}; a rotation has det 1 and RᵀR = I).`,
  keyframeMissing: (what) =>
    `${what} is missing: the list has an empty place there (as in [, keyframe]).`,
  cannotDelete: (least, closed) =>
    `A${closed ? ' closed' : 'n open'} path needs at least ${least} keyframes, so none was deleted.`,
  cannotInsert: (most) => `The page takes at most ${most} keyframes, so none was added.`,
  noKeyframes: () => 'The setup has no keyframes.',
  setupNotObject: () => 'The setup must be an object of settings.',
  setupVersion: (got, known) =>
    `The setup has version ${quote(got, 20)}, which this page does not read (it reads version ${known}).`,
  trueOrFalse: (name) => `The setting “${name}” must be true or false.`,
  viewNotObject: () => 'The setting “view” must give each layer as true (shown) or false (hidden).',
  unknownLayer: (value, layers) =>
    `Unknown layer ${quote(value)}; the layers are ${listWords(layers)}.`,
  layerOnOff: (layer) => `The layer “${layer}” must be shown (true) or hidden (false).`,
  speed: (/** @type {readonly number[]} */ [low, high]) =>
    `The speed must be a number from ${low} to ${high} keyframe intervals a second.`,
  axisNotNumbers: () => 'The axis must be three finite numbers.',
  axisZero: () => 'The axis must not be zero.',
  angleNotNumber: () => 'The angle must be a finite number of degrees.',
  typedNotNumber: (text) => `${quote(text)} is not a number.`,
  typedAmbiguous: (text) =>
    `${quote(text)} could mean ${text.replace(/,/g, '')} or ${text.replace(',', '.')}: type it without the comma, or with a decimal point.`,
  typedTooLarge: (text) => `${quote(text)} is too large.`,
  textEmpty: (what) => `${what} is empty.`,
  textTooLong: (what, length, most) =>
    `${what} is too large (${length} characters; at most ${most}).`,
  fileTooLarge: (name, bytes) => `The file “${name}” is too large (${bytes} bytes).`,
  notJson: (what, detail) => `${what} is not valid JSON (${detail}).`,
});
