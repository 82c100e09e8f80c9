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

/**
 * The message of any error, as a sentence: ours as written, others made into one.
 * @param {unknown} err
 */
export function messageOf(err) {
  if (err instanceof InputError) return err.message;
  const message = /** @type {{ message?: unknown } | null | undefined} */ (err)?.message;
  return asSentence(String(message ?? err));
}

/** The sentences themselves, one per kind of mistake (the math's own among them). */
export const MESSAGES = Object.freeze({
  ...MATH_MESSAGES,
  /** @type {(what: string, length: number) => string} */
  notAList: (what, length) => `${what} must be a list of ${length} numbers.`,
  /** @type {(what: string, length: number, got: number) => string} */
  wrongLength: (what, length, got) => `${what} must have ${length} numbers, not ${got}.`,
  /** @type {(what: string, entry: number) => string} */
  notANumber: (what, entry) => `${what}, entry ${entry}, is not a number.`,
  /** @type {(what: string, entry: number, value: unknown) => string} */
  notFinite: (what, entry, value) => `${what}, entry ${entry}, is not a finite number (${value}).`,
  /** @type {(what: string) => string} */
  keyframeNotObject: (what) => `${what} must be an object with a position and a rotation.`,
  /** @type {(what: string) => string} */
  keyframeNoRotation: (what) =>
    `${what} needs a rotation (9 numbers, or 3 rows of 3) or a rotation vector phi (3 numbers).`,
  /** @type {(what: string, limit: number) => string} */
  tooFar: (what, limit) =>
    `${what}: the position is too far away (beyond ±${limit} on an axis, outside the scene).`,
  /** @type {(what: string, d: number, e: number) => string} */
  notRotation: (what, d, e) =>
    `${what}: the matrix is not a rotation (det R = ${d.toPrecision(6)}, ` +
    `‖RᵀR − I‖ = ${e.toExponential(2)}; a rotation has det 1 and RᵀR = I).`,
  /** @type {(what: string) => string} */
  keyframeMissing: (what) =>
    `${what} is missing: the list has an empty place there (as in [, keyframe]).`,
  /** @type {(least: number, closed: boolean) => string} */
  cannotDelete: (least, closed) =>
    `A${closed ? ' closed' : 'n open'} path needs at least ${least} keyframes, so none was deleted.`,
  /** @type {(most: number) => string} */
  cannotInsert: (most) => `The page takes at most ${most} keyframes, so none was added.`,
  /** @type {(i: unknown, n: number) => string} */
  noKeyframe: (i, n) => `There is no keyframe ${String(i)} (there are ${n}, numbered from 0).`,
  /** @type {(after: unknown, n: number) => string} */
  noKeyframeToInsertAfter: (after, n) =>
    `There is no keyframe ${quote(after, 20)} to insert after (there are ${n}, numbered from 0).`,
  /** @type {(what: string) => string} */
  changeNotObject: (what) =>
    `The change of ${what} must be an object { position?, rotation?, phi? }.`,
  /** @type {(what: string, key: string) => string} */
  changeUnknown: (what, key) =>
    `The change of ${what} has ${quote(key, 30)}, which a keyframe does not have (it has position, and rotation or phi).`,
  /** @type {(what: string) => string} */
  rotationAndPhi: (what) => `${what} gives both a rotation and phi: give one of them, not both.`,
  /** @type {(most: number, got: number) => string} */
  overlayTooLong: (most, got) =>
    `An overlay has at most ${most} frames (the page's longest path), not ${got}.`,
  /** @type {(most: number) => string} */
  overlayLabel: (most) => `An overlay's label must be text of at most ${most} characters.`,
  /** @type {() => string} */
  cameraNotOrbit: () =>
    'A camera must be { yaw, pitch, distance, target: [x, y, z] }, each a finite number.',
  /** @type {(mode: unknown) => string} */
  dragMode: (mode) => `The drag mode must be 'move' or 'turn', not ${quote(mode, 20)}.`,
  noKeyframes: () => 'The setup has no keyframes.',
  setupNotObject: () => 'The setup must be an object of settings.',
  /** @type {(got: unknown, known: number) => string} */
  setupVersion: (got, known) =>
    `The setup has version ${quote(got, 20)}, which this page does not read (it reads version ${known}).`,
  /** @type {(name: string) => string} */
  trueOrFalse: (name) => `The setting “${name}” must be true or false.`,
  viewNotObject: () => 'The setting “view” must give each layer as true (shown) or false (hidden).',
  /** @type {(value: unknown, layers: readonly string[]) => string} */
  unknownLayer: (value, layers) =>
    `Unknown layer ${quote(value)}; the layers are ${listWords(layers)}.`,
  /** @type {(layer: string) => string} */
  layerOnOff: (layer) => `The layer “${layer}” must be shown (true) or hidden (false).`,
  speed: (/** @type {readonly number[]} */ [low, high]) =>
    `The speed must be a number from ${low} to ${high} keyframe intervals a second.`,
  axisNotNumbers: () => 'The axis must be three finite numbers.',
  axisZero: () => 'The axis must not be zero.',
  angleNotNumber: () => 'The angle must be a finite number of degrees.',
  /** @type {(text: string) => string} */
  typedNotNumber: (text) => `${quote(text)} is not a number.`,
  /** @type {(text: string) => string} */
  typedAmbiguous: (text) =>
    `${quote(text)} could mean ${text.replace(/,/g, '')} or ${text.replace(',', '.')}: type it without the comma, or with a decimal point.`,
  /** @type {(i: number, text: string) => string} */
  rowGone: (i, text) =>
    `Keyframe ${i + 1} was removed (in another tab, or by undo) while you were typing in its row: ${quote(text)} was not applied.`,
  /** @type {(text: string) => string} */
  typedTooLarge: (text) => `${quote(text)} is too large.`,
  /** @type {(what: string) => string} */
  textEmpty: (what) => `${what} is empty.`,
  /** @type {(what: string, length: number, most: number) => string} */
  textTooLong: (what, length, most) =>
    `${what} is too large (${length} characters; at most ${most}).`,
  /** @type {(name: string, bytes: number) => string} */
  fileTooLarge: (name, bytes) => `The file “${name}” is too large (${bytes} bytes).`,
  /** @type {(what: string, detail: string) => string} */
  notJson: (what, detail) => `${what} is not valid JSON (${detail}).`,
});
