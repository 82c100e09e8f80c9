/**
 * The page's check of what the worker sends back about a student's subdivide functions: the
 * rows of the subdivide checks and the paths of "Animate with my functions". The worker ran
 * student code, so nothing it sends is trusted: every field is checked (known names, bounded
 * counts and text lengths, finite numbers, links only to the write-up's own #anchors) and a
 * fresh copy of only the known fields is returned. Anything else throws an Error whose message
 * the panel shows.
 */
import { frameCount } from '../math/path.js';
import { SUBDIVIDE_ONLY } from '../math/schemes.js';
import { SUBDIVIDE_VARIANTS } from './subdivideBridge.js';
import { SUBDIVIDE_ANCHORS } from './subdivideHints.js';
import { isKnown, isPlainObject } from '../state/objects.js';

/**
 * @typedef {{ error: number | null, label: string | null, message?: string | null,
 *   frame?: number, quantity?: 'position' | 'rotation', yours?: number[] | number[][],
 *   rule?: number[] | number[][] }}
 *   CheckedWorst a checked row's worst case
 * @typedef {ReturnType<typeof validateSubdivideRow> & { worstDet?: number | null }} CheckedRow
 * @typedef {{ frames: unknown, deviation: number | null, frame: number, source?: 'subdivide',
 *   fn?: string }} CheckedPath a checked path of an 'animate' answer, its frames still packed
 *   (unpackFrames checks them)
 */

/** Most rows the subdivide checks can give (three functions, seven checks each). */
export const MAX_ROWS = 24;

const FNS = new Set(SUBDIVIDE_VARIANTS.map((v) => v.fn));
const SCHEME_OF = Object.fromEntries(SUBDIVIDE_VARIANTS.map((v) => [v.fn, v.scheme]));
const CHECK_IDS = new Set([
  'count',
  'even',
  'values',
  'ends',
  'levels',
  'inputs',
  'averages-r',
  'lines',
  'cubics',
  'missing',
]);
const STATUSES = new Set(['pass', 'fail', 'missing']);
const ANCHORS = new Set(Object.values(SUBDIVIDE_ANCHORS));
const PATH_SCHEMES = new Set(Object.values(SCHEME_OF));

/**
 * @param {string} what
 * @returns {never}
 */
function fail(what) {
  throw new Error(`The self-check sent back a malformed answer (${what}).`);
}

/**
 * @overload
 * @param {unknown} value
 * @param {string} what
 * @param {number} most
 * @returns {string}
 */
/**
 * @overload
 * @param {unknown} value
 * @param {string} what
 * @param {number} most
 * @param {{ optional?: boolean }} options null when optional and missing
 * @returns {string | null}
 */
/**
 * @param {unknown} value
 * @param {string} what
 * @param {number} most
 * @param {{ optional?: boolean }} [options]
 * @returns {string | null}
 */
function text(value, what, most, { optional = false } = {}) {
  if (optional && (value === undefined || value === null)) return null;
  if (typeof value !== 'string' || value.length > most) fail(what);
  return value;
}

/**
 * @param {unknown} value
 * @param {string} what
 * @param {number} most
 * @returns {number}
 */
function integer(value, what, most) {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < 0 || value > most) {
    fail(what);
  }
  return value;
}

/**
 * @overload
 * @param {unknown} value
 * @param {string} what
 * @returns {number}
 */
/**
 * @overload
 * @param {unknown} value
 * @param {string} what
 * @param {{ optional?: boolean }} options null when optional and missing
 * @returns {number | null}
 */
/**
 * @param {unknown} value
 * @param {string} what
 * @param {{ optional?: boolean }} [options]
 * @returns {number | null}
 */
function number(value, what, { optional = false } = {}) {
  if (optional && (value === undefined || value === null)) return null;
  if (typeof value !== 'number' || Number.isNaN(value)) fail(what);
  return value;
}

/**
 * @param {unknown} value
 * @param {string} what
 * @returns {number}
 */
function finite(value, what) {
  if (typeof value !== 'number' || !Number.isFinite(value)) fail(what);
  return value;
}

/**
 * A position [x, y, z] or a rotation as 3 rows of 3: finite numbers only.
 * @param {unknown} value
 * @param {string} what
 */
function values(value, what) {
  if (!Array.isArray(value) || value.length !== 3) fail(what);
  // Three numbers (a position) or three rows of three (a rotation), not a mix of both.
  if (value.every((entry) => !Array.isArray(entry))) {
    return value.map((/** @type {unknown} */ v) => finite(v, what));
  }
  return value.map((/** @type {unknown} */ entry) => {
    if (!Array.isArray(entry) || entry.length !== 3) fail(what);
    return entry.map((/** @type {unknown} */ v) => finite(v, what));
  });
}

/**
 * @param {unknown} worst
 * @param {string} what
 */
function worstOf(worst, what) {
  if (worst === null || worst === undefined) return null;
  if (!isPlainObject(worst)) fail(what);
  /** @type {CheckedWorst} */
  const out = {
    error: number(worst.error, `${what} error`, { optional: true }),
    label: text(worst.label, `${what} label`, 300),
  };
  if (worst.message !== undefined) out.message = text(worst.message, `${what} message`, 1000);
  if (worst.frame !== undefined) out.frame = integer(worst.frame, `${what} frame`, 1e6);
  if (worst.quantity !== undefined) {
    if (worst.quantity !== 'position' && worst.quantity !== 'rotation') fail(`${what} quantity`);
    out.quantity = worst.quantity;
  }
  if (worst.yours !== undefined) out.yours = values(worst.yours, `${what} values`);
  if (worst.rule !== undefined) out.rule = values(worst.rule, `${what} values`);
  return out;
}

/**
 * @param {unknown} hint
 * @param {string} what
 */
function hintOf(hint, what) {
  if (hint === null || hint === undefined) return null;
  if (!isPlainObject(hint) || !isKnown(ANCHORS, hint.anchor)) fail(`${what} link`);
  return {
    text: text(hint.text, `${what} text`, 2000),
    anchor: hint.anchor,
    linkText: text(hint.linkText, `${what} link text`, 200),
  };
}

/**
 * Returns a checked copy of one row of runSubdivideChecks, or throws.
 * @param {unknown} row
 */
export function validateSubdivideRow(row, index = 0) {
  const what = `row ${index + 1}`;
  if (!isPlainObject(row)) fail(what);
  if (
    !isKnown(FNS, row.fn) ||
    !isKnown(CHECK_IDS, row.check) ||
    row.id !== `${row.fn}:${row.check}`
  ) {
    fail(`${what} name`);
  }
  if (!isKnown(STATUSES, row.status) || (row.status === 'missing') !== (row.check === 'missing')) {
    fail(`${what} status`);
  }
  const count = integer(row.count, `${what} count`, 1e6);
  const failures = integer(row.failures, `${what} failures`, count);
  if ((row.status === 'fail') !== failures > 0) fail(`${what} status`);
  const out = {
    id: row.id,
    fn: row.fn,
    check: row.check,
    title: text(row.title, `${what} title`, 300),
    what: text(row.what, `${what} description`, 300),
    tolerance: number(row.tolerance, `${what} tolerance`),
    count,
    failures,
    status: row.status,
    worst: worstOf(row.worst, `${what} worst`),
    hint: hintOf(row.hint, `${what} hint`),
    note: text(row.note, `${what} note`, 600, { optional: true }),
  };
  if (row.worstDet !== undefined)
    /** @type {Record<string, unknown>} */ (out).worstDet = number(row.worstDet, `${what} det`);
  return out;
}

/**
 * Returns checked copies of the rows of runSubdivideChecks (at most MAX_ROWS), or throws.
 * @param {unknown} rows
 */
export function validateSubdivideRows(rows) {
  if (!Array.isArray(rows) || rows.length > MAX_ROWS) fail('rows');
  return rows.map((/** @type {unknown} */ row, /** @type {number} */ i) =>
    validateSubdivideRow(row, i),
  );
}

/**
 * Checks the paths of an 'animate' answer against its `request` (keyframes, levels, closed):
 * known schemes only, each with the frame count the request makes, a deviation and its frame
 * in range, and `source`/`fn` naming a subdivide function of that scheme. Returns
 * `{ paths, notes }` (the frames themselves are unpacked and checked by unpackFrames), or throws.
 * @param {{ paths?: unknown, subdivideNotes?: unknown } | null | undefined} answer as the
 *   worker sent it
 * @param {{ keyframes: readonly unknown[], levels: number, closed: boolean }} request
 */
export function validateAnimationPaths(answer, request) {
  const paths = answer?.paths;
  if (!isPlainObject(paths)) fail('paths');
  const count = frameCount(request.keyframes.length, request.levels, request.closed);
  /** @type {Record<string, CheckedPath>} */
  const out = {};
  for (const [scheme, path] of Object.entries(paths)) {
    if (!PATH_SCHEMES.has(scheme) || !isPlainObject(path)) fail(`path ${scheme}`);
    // Read only: unpackFrames checks the frames.
    const frames = /** @type {{ count?: unknown } | null | undefined} */ (path.frames);
    if (frames?.count !== count) fail(`${scheme} frame count`);
    /** @type {CheckedPath} */
    const checked = {
      frames: path.frames,
      deviation: number(path.deviation, `${scheme} deviation`),
      frame: integer(path.frame, `${scheme} frame`, count - 1),
    };
    if (path.source !== undefined || path.fn !== undefined) {
      if (path.source !== 'subdivide' || /** @type {Record<string, string>} */ (SCHEME_OF)[String(path.fn)] !== scheme) fail(`${scheme} source`); // prettier-ignore
      checked.source = 'subdivide';
      checked.fn = String(path.fn);
    } else if (SUBDIVIDE_ONLY.includes(scheme)) {
      fail(`${scheme} source`);
    }
    out[scheme] = checked;
  }
  const notes = answer?.subdivideNotes ?? [];
  if (!Array.isArray(notes) || notes.length > SUBDIVIDE_VARIANTS.length + 1) fail('notes');
  return {
    paths: out,
    notes: notes.map((/** @type {unknown} */ note, /** @type {number} */ i) =>
      text(note, `note ${i + 1}`, 1000),
    ),
  };
}
