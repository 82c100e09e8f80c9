// Saving and sharing the user's setup: the file and link formats, their validation, the URL
// encoding and localStorage. Everything read from outside (a link, a file, the storage of an
// earlier visit) goes through `parseState` or `parseKeyframesFile`, which either return a clean
// object or throw a `PersistError` whose message says what is wrong; the caller applies the
// result only when it is clean, so bad input never changes what the user has.
//
// Formats (version 1). Rotations are 9 numbers in gl-matrix mat3 layout, column-major,
// R[col * 3 + row], as everywhere in src/math:
//   state file / link / storage: { format: 'pose-interpolation/state', version: 1, state }
//     where `state` is what app.getSnapshot() returns (docs/ARCHITECTURE.md).
//   keyframes file: { format: 'pose-interpolation/keyframes', version: 1,
//                     rotationLayout: 'column-major', keyframes: [{ position, rotation }] }
import { MAX_KEYFRAMES, MAX_LEVELS, SCHEMES } from '../math/path.js';
import { det, orthogonalityError } from '../math/rotation.js';

export const FORMAT_VERSION = 1;
export const STATE_FORMAT = 'pose-interpolation/state';
export const KEYFRAMES_FORMAT = 'pose-interpolation/keyframes';
export const STORAGE_KEY = 'pose-interpolation:state';
/** The URL query parameter that carries a shared setup. */
export const LINK_PARAM = 'state';
/** More keyframes than this is refused (the limit of densify). */
export { MAX_KEYFRAMES };
/** Longest link or file accepted; a setup of MAX_KEYFRAMES keyframes is about 40 kB. */
export const MAX_TEXT_LENGTH = 200_000;
/** ‖RᵀR − I‖_F and |det R − 1| allowed in imported rotations (typed or rounded numbers). */
export const ROTATION_TOLERANCE = 1e-6;
/** Largest |coordinate| of an imported position. */
export const MAX_COORDINATE = 1e6;

const SCHEME_IDS = new Set(SCHEMES.map((s) => s.id));

/** An error about input read from a link, a file or storage; `message` is for the user. */
export class PersistError extends Error {
  constructor(message) {
    super(message);
    this.name = 'PersistError';
  }
}

const fail = (message) => {
  throw new PersistError(message);
};

const isPlainObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

/** Checks an array of `length` finite numbers; `what` names it in the message. */
function checkNumbers(value, length, what) {
  if (!Array.isArray(value)) fail(`${what} must be a list of ${length} numbers.`);
  if (value.length !== length) {
    fail(`${what} must have ${length} numbers, not ${value.length}.`);
  }
  value.forEach((x, i) => {
    if (typeof x !== 'number') fail(`${what}, entry ${i + 1}, is not a number.`);
    if (!Number.isFinite(x)) fail(`${what}, entry ${i + 1}, is not a finite number (${x}).`);
  });
}

/** Returns a clean copy of one keyframe `{ position, rotation }`, or throws. */
export function checkKeyframe(keyframe, index) {
  const what = `Keyframe ${index + 1}`;
  if (!isPlainObject(keyframe)) fail(`${what} must be an object with a position and a rotation.`);
  checkNumbers(keyframe.position, 3, `${what}: the position`);
  if (keyframe.position.some((x) => Math.abs(x) > MAX_COORDINATE)) {
    fail(`${what}: the position is too far away (beyond ±${MAX_COORDINATE}).`);
  }
  let rotation = keyframe.rotation;
  // Rows [[r00, r01, r02], …] are accepted too: that is how people type a matrix.
  if (Array.isArray(rotation) && rotation.length === 3 && rotation.every(Array.isArray)) {
    rotation.forEach((row, r) => checkNumbers(row, 3, `${what}: row ${r + 1} of the rotation`));
    rotation = [0, 1, 2].flatMap((c) => [0, 1, 2].map((r) => keyframe.rotation[r][c]));
  }
  checkNumbers(rotation, 9, `${what}: the rotation`);
  const d = det(rotation);
  const e = orthogonalityError(rotation);
  if (Math.abs(d - 1) > ROTATION_TOLERANCE || e > ROTATION_TOLERANCE) {
    fail(
      `${what}: the matrix is not a rotation (det R = ${d.toPrecision(6)}, ` +
        `‖RᵀR − I‖ = ${e.toExponential(2)}; a rotation has det 1 and RᵀR = I).`,
    );
  }
  return { position: keyframe.position.slice(), rotation: rotation.slice() };
}

/** Returns clean copies of a list of keyframes, or throws. */
export function checkKeyframes(list) {
  if (!Array.isArray(list)) fail('The keyframes must be a list.');
  if (list.length < 2) fail(`At least 2 keyframes are needed, not ${list.length}.`);
  if (list.length > MAX_KEYFRAMES) {
    fail(`Too many keyframes: ${list.length}; the page takes at most ${MAX_KEYFRAMES}.`);
  }
  return list.map(checkKeyframe);
}

/** Checks the envelope's format name and version. */
function checkEnvelope(data, format, what) {
  if (!isPlainObject(data)) fail(`${what} is not a ${format} object.`);
  if (data.format !== format) {
    const got = typeof data.format === 'string' ? `“${data.format.slice(0, 60)}”` : 'none';
    fail(`${what} is not of the format ${format} (its format is ${got}).`);
  }
  const v = data.version;
  if (!Number.isInteger(v)) fail(`${what} has no format version.`);
  if (v < FORMAT_VERSION) {
    fail(`${what} uses format version ${v}, an old format this page no longer reads.`);
  }
  if (v > FORMAT_VERSION) {
    fail(
      `${what} uses format version ${v}, newer than this page (version ${FORMAT_VERSION}); ` +
        'open it with a newer copy of the page.',
    );
  }
}

/** Returns a clean copy of a snapshot (the `state` of app.getSnapshot()), or throws. */
export function checkSnapshot(state) {
  if (!isPlainObject(state)) fail('The state must be an object.');
  const clean = {};
  for (const [key, value] of Object.entries(state)) {
    if (key === 'keyframes') clean.keyframes = checkKeyframes(value);
    else if (key === 'scheme' || key === 'compare') {
      if (key === 'compare' && value === null) clean[key] = null;
      else if (!SCHEME_IDS.has(value)) {
        fail(
          `Unknown ${key === 'scheme' ? 'scheme' : 'comparison scheme'} ` +
            `“${String(value).slice(0, 40)}”; known: ${[...SCHEME_IDS].join(', ')}.`,
        );
      } else clean[key] = value;
    } else if (key === 'levels') {
      if (!Number.isInteger(value) || value < 0 || value > MAX_LEVELS) {
        fail(`The subdivision levels must be a whole number from 0 to ${MAX_LEVELS}.`);
      }
      clean.levels = value;
    } else if (key === 'closed') {
      if (typeof value !== 'boolean') fail('“closed” must be true or false.');
      clean.closed = value;
    } else clean[key] = checkPlainValue(value, key, 0);
  }
  if (!clean.keyframes) fail('The state has no keyframes.');
  if (clean.closed && clean.keyframes.length < 3) fail('A closed path needs at least 3 keyframes.');
  return clean;
}

/** Other settings (view toggles, speed, …): plain JSON values, checked by app.loadSnapshot. */
function checkPlainValue(value, key, depth) {
  if (depth > 3) fail(`The setting “${key}” is nested too deeply.`);
  if (value === null || typeof value === 'boolean') return value;
  if (typeof value === 'number') {
    if (!Number.isFinite(value)) fail(`The setting “${key}” is not a finite number.`);
    return value;
  }
  if (typeof value === 'string') {
    if (value.length > 200) fail(`The setting “${key}” is too long.`);
    return value;
  }
  if (Array.isArray(value)) {
    if (value.length > 100) fail(`The setting “${key}” has too many entries.`);
    return value.map((v) => checkPlainValue(v, key, depth + 1));
  }
  if (isPlainObject(value)) {
    if (Object.keys(value).length > 100) fail(`The setting “${key}” has too many entries.`);
    return Object.fromEntries(
      Object.entries(value).map(([k, v]) => [k, checkPlainValue(v, `${key}.${k}`, depth + 1)]),
    );
  }
  return fail(`The setting “${key}” has an unreadable value.`);
}

/** Parses JSON text, with a message naming `what` when it is not JSON. */
function parseJson(text, what) {
  if (typeof text !== 'string' || text.trim() === '') fail(`${what} is empty.`);
  if (text.length > MAX_TEXT_LENGTH) {
    fail(`${what} is too large (${text.length} characters; at most ${MAX_TEXT_LENGTH}).`);
  }
  try {
    return JSON.parse(text);
  } catch (err) {
    return fail(`${what} is not valid JSON (${err.message}).`);
  }
}

/** The JSON-able state envelope of a snapshot. */
export function stateEnvelope(snapshot) {
  return { format: STATE_FORMAT, version: FORMAT_VERSION, state: plainCopy(snapshot) };
}

/** Deep copy turning typed arrays into plain arrays, so JSON keeps every digit. */
function plainCopy(value) {
  if (ArrayBuffer.isView(value)) return Array.from(value);
  if (Array.isArray(value)) return value.map(plainCopy);
  if (isPlainObject(value)) {
    return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, plainCopy(v)]));
  }
  return value;
}

/** JSON text of the state file for a snapshot. */
export function serializeState(snapshot) {
  return JSON.stringify(stateEnvelope(snapshot));
}

/** Parses a state file's text (or an already parsed object): the clean snapshot, or throws. */
export function parseState(input, what = 'The file') {
  const data = typeof input === 'string' ? parseJson(input, what) : input;
  checkEnvelope(data, STATE_FORMAT, what);
  return checkSnapshot(data.state);
}

/** JSON text of a keyframes file. */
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
 * `{ state }`. Throws a PersistError on anything else.
 */
export function parseImport(text, what = 'The file') {
  const data = parseJson(text, what);
  if (isPlainObject(data) && data.format === STATE_FORMAT) {
    return { state: parseState(data, what) };
  }
  checkEnvelope(data, KEYFRAMES_FORMAT, what);
  if (data.rotationLayout !== undefined && data.rotationLayout !== 'column-major') {
    fail(
      `${what} has rotationLayout “${String(data.rotationLayout).slice(0, 30)}”; expected column-major.`,
    );
  }
  return { keyframes: checkKeyframes(data.keyframes) };
}

/** UTF-8 text → base64url (no padding). */
export function toBase64Url(text) {
  const bytes = new TextEncoder().encode(text);
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) {
    binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  }
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** base64url → UTF-8 text, or throws a PersistError. */
export function fromBase64Url(code, what = 'The link') {
  if (!/^[A-Za-z0-9_-]*$/.test(code) || code.length % 4 === 1) {
    fail(`${what} is damaged: its state part has characters or a length base64 cannot have.`);
  }
  const binary = atob(code.replace(/-/g, '+').replace(/_/g, '/'));
  const bytes = Uint8Array.from(binary, (c) => c.charCodeAt(0));
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return fail(`${what} is damaged: its state part is not text.`);
  }
}

/** The shareable address of `snapshot` on the page at `pageUrl` (other parameters kept). */
export function linkFor(snapshot, pageUrl) {
  const url = new URL(pageUrl);
  url.hash = '';
  url.searchParams.set(LINK_PARAM, toBase64Url(serializeState(snapshot)));
  return url.href;
}

/**
 * Reads the setup carried by a page address. Returns null when there is none, the clean
 * snapshot when it is good, and throws a PersistError saying what is wrong otherwise.
 */
export function readLink(pageUrl) {
  const code = new URL(pageUrl).searchParams.get(LINK_PARAM);
  if (code === null) return null;
  if (code.length > MAX_TEXT_LENGTH) fail('The link is too long to be a setup of this page.');
  return parseState(fromBase64Url(code), 'The link');
}

/** The address without the setup parameter (what the address bar shows once it is applied). */
export function withoutLink(pageUrl) {
  const url = new URL(pageUrl);
  url.searchParams.delete(LINK_PARAM);
  return url.href;
}

/** Saves a snapshot in `storage`; returns null, or the reason it could not be saved. */
export function saveToStorage(storage, snapshot) {
  try {
    storage.setItem(STORAGE_KEY, serializeState(snapshot));
    return null;
  } catch (err) {
    return `The setup could not be saved in this browser (${err.name || 'storage error'}).`;
  }
}

/**
 * The snapshot saved by an earlier visit: null when there is none, the clean snapshot, or a
 * thrown PersistError when what is stored cannot be used.
 */
export function loadFromStorage(storage) {
  let text;
  try {
    text = storage.getItem(STORAGE_KEY);
  } catch {
    fail('The setup saved in this browser cannot be read (storage is blocked).');
  }
  if (text === null) return null;
  return parseState(text, 'The setup saved in this browser');
}
