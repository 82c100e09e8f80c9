// One saved setup edited from several tabs at the same moment. Each tab writes its whole
// setup into one localStorage key, and a tab may read that key before another tab's write
// has reached it, so "the latest write wins" would keep one tab's view and lose the other's
// edits. Instead the saved setup carries a stamp for each of its parts (the keyframe list's
// shape, each keyframe, each setting): a Lamport counter and the tab that made the change.
// Two versions are merged part by part, the later stamp winning, so
// - two tabs that edit different keyframes (or settings) at once keep both edits;
// - two tabs that edit the same part end with the same one of the two edits;
// - a change of the list's shape (a keyframe inserted or deleted, the path opened or closed,
//   a preset) replaces the whole list, and keyframe edits made on the old list are dropped.
// The merge is commutative, associative and idempotent, so tabs that keep merging what they
// read and writing back what the stored version lacks end with one setup, whatever the order
// in which their writes landed. No DOM here: the session (src/ui/sharing/session.js) drives it.
import { stateEnvelope } from './formats.js';
import { isPlainObject } from './objects.js';
import { parseSaved } from './storage.js';

/**
 * @typedef {import('./snapshot.js').Snapshot} Snapshot
 * @typedef {import('./snapshot.js').PartialSnapshot} PartialSnapshot
 * @typedef {[number, string]} Stamp a Lamport counter and the id of the tab that made the change
 * @typedef {{ structure: Stamp, keyframes: Stamp[], fields: Record<string, Stamp> }} Stamps
 * @typedef {{ snapshot: PartialSnapshot, stamps: Stamps }} Synced a setup and its stamps
 */

/** The settings merged one by one (`closed` goes with the keyframe list's shape). */
export const SETTING_FIELDS = ['scheme', 'levels', 'compare', 'view', 'speed', 'loop'];

/** The stamp of a part nobody has changed yet: earlier than every other. */
const ORIGIN = /** @type {Stamp} */ ([0, '']);

/** Largest counter read from storage: far above any count of edits, far below 2^53. */
const MAX_COUNTER = 2 ** 40;

/**
 * Whether stamp `a` is later than `b`.
 * @param {Stamp} a
 * @param {Stamp} b
 */
const later = (a, b) => (a[0] !== b[0] ? a[0] > b[0] : a[1] > b[1]);

/**
 * The later of two stamps.
 * @param {Stamp} a
 * @param {Stamp} b
 */
const latest = (a, b) => (later(b, a) ? b : a);

/**
 * Canonical text of a part of a setup (typed arrays as arrays, object keys sorted), so that
 * two equal parts compare equal whatever made them.
 * @param {unknown} value
 * @returns {string}
 */
function partText(value) {
  if (ArrayBuffer.isView(value)) {
    return JSON.stringify(Array.from(/** @type {Float64Array} */ (/** @type {unknown} */ (value))));
  }
  if (Array.isArray(value)) return `[${value.map(partText).join(',')}]`;
  if (isPlainObject(value)) {
    const keys = Object.keys(value).filter((k) => value[k] !== undefined);
    return `{${keys
      .sort()
      .map((k) => `${JSON.stringify(k)}:${partText(value[k])}`)
      .join(',')}}`;
  }
  return value === undefined ? 'undefined' : JSON.stringify(value);
}

/**
 * A keyframe's canonical text (its position and rotation only).
 * @param {import('../math/types.js').Keyframe} kf
 */
const keyframeText = (kf) => partText({ position: kf.position, rotation: kf.rotation });

/**
 * Whether two setups show the same thing, part by part.
 * @param {PartialSnapshot} a
 * @param {PartialSnapshot} b
 */
export function sameSetup(a, b) {
  const kfA = a.keyframes ?? [];
  const kfB = b.keyframes ?? [];
  return (
    kfA.length === kfB.length &&
    kfA.every((kf, i) => keyframeText(kf) === keyframeText(kfB[i])) &&
    Boolean(a.closed) === Boolean(b.closed) &&
    SETTING_FIELDS.every(
      (f) =>
        partText(a[/** @type {keyof Snapshot} */ (f)]) ===
        partText(b[/** @type {keyof Snapshot} */ (f)]),
    )
  );
}

/**
 * A setup nobody has changed yet (every stamp the origin), as a tab starts from.
 * @param {PartialSnapshot} snapshot
 * @returns {Synced}
 */
export function synced(snapshot) {
  return {
    snapshot,
    stamps: {
      structure: ORIGIN,
      keyframes: (snapshot.keyframes ?? []).map(() => ORIGIN),
      fields: Object.fromEntries(SETTING_FIELDS.map((f) => [f, ORIGIN])),
    },
  };
}

/**
 * The largest counter of a synced setup's stamps.
 * @param {Synced} doc
 */
export function lastCounter({ stamps }) {
  let max = stamps.structure[0];
  for (const s of stamps.keyframes) max = Math.max(max, s[0]);
  for (const s of Object.values(stamps.fields)) max = Math.max(max, s[0]);
  return max;
}

/**
 * `doc` brought to `snapshot`: every part that differs gets the stamp of a new change by
 * `tab`, later than every counter of `doc` and than `floor` (the largest one read elsewhere).
 * A different number of keyframes or a different `closed` is a change of the list's shape.
 * @param {Synced} doc
 * @param {PartialSnapshot} snapshot
 * @param {string} tab
 * @param {number} [floor]
 * @returns {Synced}
 */
export function recordChanges(doc, snapshot, tab, floor = 0) {
  if (sameSetup(doc.snapshot, snapshot)) return doc;
  const stamp = /** @type {Stamp} */ ([Math.max(lastCounter(doc), floor) + 1, tab]);
  const before = doc.snapshot.keyframes ?? [];
  const now = snapshot.keyframes ?? [];
  const reshaped =
    now.length !== before.length || Boolean(snapshot.closed) !== Boolean(doc.snapshot.closed);
  const keyframes = reshaped
    ? now.map(() => stamp)
    : now.map((kf, i) =>
        keyframeText(kf) === keyframeText(before[i]) ? doc.stamps.keyframes[i] : stamp,
      );
  /** @type {Record<string, Stamp>} */
  const fields = {};
  for (const f of SETTING_FIELDS) {
    const key = /** @type {keyof Snapshot} */ (f);
    const same = partText(snapshot[key]) === partText(doc.snapshot[key]);
    fields[f] = same ? (doc.stamps.fields[f] ?? ORIGIN) : stamp;
  }
  return {
    snapshot,
    stamps: { structure: reshaped ? stamp : doc.stamps.structure, keyframes, fields },
  };
}

/**
 * Two versions of the setup merged part by part, the later stamp winning (the same result
 * whichever comes first).
 * @param {Synced} a
 * @param {Synced} b
 * @returns {Synced}
 */
export function mergeSynced(a, b) {
  /** @type {PartialSnapshot} */
  const snapshot = { version: a.snapshot.version ?? b.snapshot.version };
  const kfA = a.snapshot.keyframes ?? [];
  const kfB = b.snapshot.keyframes ?? [];
  const sa = a.stamps;
  const sb = b.stamps;
  let structure;
  let keyframes;
  let stampsKf;
  if (
    sa.structure[0] === sb.structure[0] &&
    sa.structure[1] === sb.structure[1] &&
    kfA.length === kfB.length
  ) {
    // The same list: each keyframe from whichever changed it last.
    structure = sa.structure;
    const pick = kfA.map((_, i) => later(sb.keyframes[i], sa.keyframes[i]));
    keyframes = kfA.map((kf, i) => (pick[i] ? kfB[i] : kf));
    stampsKf = sa.keyframes.map((s, i) => (pick[i] ? sb.keyframes[i] : s));
    snapshot.closed = a.snapshot.closed;
  } else {
    const from = later(sb.structure, sa.structure) ? b : a;
    structure = from.stamps.structure;
    keyframes = from.snapshot.keyframes ?? [];
    stampsKf = from.stamps.keyframes;
    snapshot.closed = from.snapshot.closed;
  }
  snapshot.keyframes = keyframes;
  if (snapshot.closed === undefined) delete snapshot.closed;
  /** @type {Record<string, Stamp>} */
  const fields = {};
  for (const f of SETTING_FIELDS) {
    const key = /** @type {keyof Snapshot} */ (f);
    const stA = sa.fields[f] ?? ORIGIN;
    const stB = sb.fields[f] ?? ORIGIN;
    const from = later(stB, stA) ? b : a;
    fields[f] = latest(stA, stB);
    if (from.snapshot[key] !== undefined) {
      /** @type {Record<string, unknown>} */ (snapshot)[key] = from.snapshot[key];
    }
  }
  return { snapshot, stamps: { structure, keyframes: stampsKf, fields } };
}

/**
 * Whether `value` is a stamp as this page writes them.
 * @param {unknown} value
 * @returns {value is Stamp}
 */
function isStamp(value) {
  return (
    Array.isArray(value) &&
    value.length === 2 &&
    Number.isSafeInteger(value[0]) &&
    value[0] >= 0 &&
    value[0] <= MAX_COUNTER &&
    typeof value[1] === 'string' &&
    value[1].length <= 40
  );
}

/**
 * The stamps stored beside a setup, or null when they are missing or not stamps of this
 * setup (a save of an older page, a text written by hand).
 * @param {unknown} stamps
 * @param {PartialSnapshot} snapshot
 * @returns {Stamps | null}
 */
function readStamps(stamps, snapshot) {
  if (!isPlainObject(stamps) || !isStamp(stamps.structure)) return null;
  const kf = stamps.keyframes;
  if (!Array.isArray(kf) || kf.length !== (snapshot.keyframes ?? []).length) return null;
  if (!kf.every(isStamp) || !isPlainObject(stamps.fields)) return null;
  /** @type {Record<string, Stamp>} */
  const fields = {};
  for (const f of SETTING_FIELDS) {
    const s = stamps.fields[f];
    if (s !== undefined && !isStamp(s)) return null;
    fields[f] = s ?? ORIGIN;
  }
  return { structure: stamps.structure, keyframes: kf, fields };
}

/**
 * Reads a stored setup with its stamps; throws an InputError when the setup cannot be read.
 * A setup stored without stamps (by an older page, or by hand) is taken as a change made now
 * over `known` (the version this tab knows), by `tab`; without `known`, as nobody's change.
 * @param {string} text
 * @param {Synced | null} [known]
 * @param {string} [tab]
 * @returns {Synced}
 */
export function readSynced(text, known = null, tab = '') {
  const snapshot = parseSaved(text);
  const data = JSON.parse(text);
  const stamps = readStamps(data.stamps, snapshot);
  if (stamps) return { snapshot, stamps };
  return known ? recordChanges(known, snapshot, tab) : synced(snapshot);
}

/**
 * The stored text of a synced setup: the state file's envelope with the stamps beside it.
 * @param {Synced} doc
 */
export function writeSynced(doc) {
  return JSON.stringify({ ...stateEnvelope(doc.snapshot), stamps: doc.stamps });
}
