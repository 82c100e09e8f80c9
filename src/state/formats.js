// The file formats of a setup and of a keyframe list: their envelopes, writing them as JSON
// and reading them back. Everything read goes through `parseState` or `parseImport`, which
// return a clean object or throw an InputError saying what is wrong (the values are checked
// by the same code as every other change: keyframes.js, settings.js, snapshot.js).
//
// Formats (version 1). Rotations are 9 numbers in gl-matrix mat3 layout, column-major,
// R[col * 3 + row], as everywhere in src/math:
//   state file / link / storage: { format: 'pose-interpolation/state', version: 1, state }
//     where `state` is what app.getSnapshot() returns (docs/ARCHITECTURE.md).
//   keyframes file: { format: 'pose-interpolation/keyframes', version: 1,
//                     rotationLayout: 'column-major', keyframes: [{ position, rotation }] }
import { MAX_TEXT_LENGTH } from './limits.js';
import { validateKeyframes } from './keyframes.js';
import { MESSAGES, quote, refuse } from './messages.js';
import { validateSnapshot } from './snapshot.js';
import { isPlainObject } from './objects.js';

export const FORMAT_VERSION = 1;
export const STATE_FORMAT = 'pose-interpolation/state';
export const KEYFRAMES_FORMAT = 'pose-interpolation/keyframes';

/**
 * Checks the envelope's format name and version; `what` names the input ("The link").
 * @param {unknown} data any value (checked here)
 * @param {string} format
 * @param {string} what
 * @returns {asserts data is Record<string, unknown>}
 */
function checkEnvelope(data, format, what) {
  if (!isPlainObject(data)) refuse(`${what} is not a ${format} object.`);
  if (data.format !== format) {
    const got = typeof data.format === 'string' ? quote(data.format, 60) : 'none';
    refuse(`${what} is not of the format ${format} (its format is ${got}).`);
  }
  const v = data.version;
  if (v === undefined) refuse(`${what} has no format version.`);
  if (typeof v !== 'number') {
    refuse(`${what} has the format version ${quote(v, 20)}, which is not a number: this page reads version ${FORMAT_VERSION}.`); // prettier-ignore
  }
  if (!Number.isInteger(v)) {
    refuse(`${what} has the format version ${v}, which is not a whole number: this page reads version ${FORMAT_VERSION}.`); // prettier-ignore
  }
  if (v < FORMAT_VERSION) {
    refuse(`${what} uses format version ${v}, an old format this page no longer reads.`);
  }
  if (v > FORMAT_VERSION) {
    refuse(
      `${what} uses format version ${v}, newer than this page (version ${FORMAT_VERSION}); ` +
        'open it with a newer copy of the page.',
    );
  }
}

/**
 * Parses JSON text, with a message naming `what` when it is not JSON.
 * @param {string} text
 * @param {string} what
 * @returns {unknown} the parsed value, for the caller to check
 */
export function parseJson(text, what) {
  if (typeof text !== 'string' || text.trim() === '') refuse(MESSAGES.textEmpty(what));
  if (text.length > MAX_TEXT_LENGTH) {
    refuse(MESSAGES.textTooLong(what, text.length, MAX_TEXT_LENGTH));
  }
  try {
    return JSON.parse(text);
  } catch (err) {
    return refuse(MESSAGES.notJson(what, /** @type {Error} */ (err).message));
  }
}

/**
 * Deep copy turning typed arrays into plain arrays, so JSON keeps every digit.
 * @param {unknown} value
 * @returns {unknown}
 */
function plainCopy(value) {
  if (ArrayBuffer.isView(value))
    return Array.from(/** @type {Float64Array} */ (/** @type {unknown} */ (value)));
  if (Array.isArray(value)) return value.map(plainCopy);
  if (isPlainObject(value)) {
    return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, plainCopy(v)]));
  }
  return value;
}

/**
 * The JSON-able state envelope of a snapshot.
 * @param {import('./snapshot.js').PartialSnapshot} snapshot
 */
export function stateEnvelope(snapshot) {
  return { format: STATE_FORMAT, version: FORMAT_VERSION, state: plainCopy(snapshot) };
}

/**
 * JSON text of the state file for a snapshot.
 * @param {import('./snapshot.js').PartialSnapshot} snapshot
 */
export function serializeState(snapshot) {
  return JSON.stringify(stateEnvelope(snapshot));
}

/**
 * Parses a state file's text (or an already parsed object): the clean snapshot, or throws.
 * @param {unknown} input any value (checked here)
 */
export function parseState(input, what = 'The file') {
  const data = typeof input === 'string' ? parseJson(input, what) : input;
  checkEnvelope(data, STATE_FORMAT, what);
  return validateSnapshot(data.state);
}

/**
 * JSON text of a keyframes file.
 * @param {import('../math/types.js').Keyframe[]} keyframes
 */
export function serializeKeyframes(keyframes) {
  return JSON.stringify(
    {
      format: KEYFRAMES_FORMAT,
      version: FORMAT_VERSION,
      rotationLayout: 'column-major',
      keyframes: plainCopy(keyframes.map(({ position, rotation }) => ({ position, rotation }))),
    },
    null,
    2,
  );
}

/**
 * Parses an imported file: a keyframes file gives `{ keyframes }`, a state file gives
 * `{ state }`. Throws an InputError on anything else.
 * @param {string} text
 */
export function parseImport(text, what = 'The file') {
  const data = parseJson(text, what);
  if (isPlainObject(data) && data.format === STATE_FORMAT) {
    return { state: parseState(data, what) };
  }
  checkEnvelope(data, KEYFRAMES_FORMAT, what);
  if (data.rotationLayout !== undefined && data.rotationLayout !== 'column-major') {
    refuse(`${what} has rotationLayout ${quote(data.rotationLayout, 30)}; expected column-major.`);
  }
  return { keyframes: validateKeyframes(data.keyframes) };
}
