// The dense frames as a trajectory for other tools, and keyframes read back from one:
//   TUM (the TUM RGB-D benchmark's format, read by evo and most robotics tools): one pose a
//     line, `t tx ty tz qx qy qz qw`, separated by spaces, `#` starting a comment line;
//   CSV: the same eight columns under the header `t,tx,ty,tz,qx,qy,qz,qw`.
// t is in seconds at the page's playback speed (frame i at i · step / speed, step the
// fraction of a keyframe interval between frames); the quaternion is written x, y, z, w, as
// both formats have it, while src/math stores [w, x, y, z]: the two orders meet only here.
// Numbers keep all their digits (JavaScript's shortest round-trip form).
//
// Reading never changes anything: it returns rows or throws an InputError that names the
// line and what is wrong (a wrong number of columns, a value that is not a finite number, a
// quaternion whose length is not 1 within what its written digits allow, normTolerance).
// A quaternion within that is renormalised, and the trajectory says by how much at most.
// Files with more rows than MAX_KEYFRAMES are read in full and `readTrajectoryKeyframes` says
// so, with the every-k-th-row import that fits. `trajectorySteps` reads in slices of
// SLICE_ROWS lines, so that a page can read a large file without one long task.
import { MAX_KEYFRAMES, MIN_KEYFRAMES } from '../math/limits.js';
import { RFromQuaternion, scaledQuaternionOfR } from '../math/rotation.js';
import { validateKeyframeCount } from '../math/path.js';
import { validatePosition } from './keyframes.js';
import { POSITION_LIMIT } from './limits.js';
import { MESSAGES, quote, refuse } from './messages.js';
import { DECIMAL_NUMBER } from './numberText.js';

/** The eight columns of both formats, in their order. */
export const TRAJECTORY_COLUMNS = Object.freeze(['t', 'tx', 'ty', 'tz', 'qx', 'qy', 'qz', 'qw']);

/**
 * How far from 1 the length of a read quaternion may always be (what 7 written significant
 * digits leave); one written with fewer decimals may be as far off as they allow
 * (normTolerance). A file further off is refused rather than silently renormalised.
 */
export const QUATERNION_NORM_TOLERANCE = 1e-6;

/**
 * The most a quaternion's length may be off 1 whatever its decimals: what two written decimals
 * allow. Few decimals, or an exponent that moves the point (0.0e1 has none), would otherwise
 * let any length through, a zero one (no rotation at all) too.
 */
export const MAX_QUATERNION_NORM_TOLERANCE = 1e-2;

/** Lines read between two pauses of trajectorySteps. */
export const SLICE_ROWS = 2000;

/** Room for the float64 rounding of a length computed at the edge of normTolerance. */
const NORM_SLACK = 1e-12;

/**
 * The decimals a number is written with, when it has a decimal point: digits after the
 * point, less its exponent (0.1234 and 1.234e-1 have 4); null for a whole number (0, 1, 1e3),
 * which is taken as exact, as this page's own export writes 0 and 1.
 * @param {string} token a decimal number (DECIMAL_NUMBER)
 * @returns {number | null}
 */
function decimalsOf(token) {
  const [mantissa, exponent = '0'] = token.toLowerCase().split('e');
  const point = mantissa.indexOf('.');
  return point < 0 ? null : mantissa.length - point - 1 - Number(exponent);
}

/**
 * How far from 1 the length of a unit quaternion can be once its four numbers are written
 * with `decimals` decimals (null: exact): each rounding error e_i is at most ½·10^−d_i, and
 * they move the length by at most ‖e‖ ≤ ½·√(Σ 10^−2d_i) (10^−4 for four numbers with 4
 * decimals, as TUM RGB-D's ground truth has them); never below QUATERNION_NORM_TOLERANCE nor
 * above MAX_QUATERNION_NORM_TOLERANCE.
 * @param {(number | null)[]} decimals
 */
export function normTolerance(decimals) {
  let sum = 0;
  for (const d of decimals) if (d !== null) sum += 10 ** (-2 * d);
  return Math.min(MAX_QUATERNION_NORM_TOLERANCE, Math.max(QUATERNION_NORM_TOLERANCE, 0.5 * Math.sqrt(sum))); // prettier-ignore
}

/** The comment our TUM export writes to say every how many rows a keyframe is. */
const STRIDE_COMMENT = /^#\s*keyframe every (\d+) rows?\b/i;

/**
 * Longest trajectory text read, in characters: the page's own export at MAX_KEYFRAMES and
 * MAX_LEVELS (7,937 frames of about 170 characters) is 1.4 MB; a file ten times the page's
 * largest can only be a mistake.
 */
export const MAX_TRAJECTORY_LENGTH = 4_000_000;

/**
 * @typedef {{ positions: ArrayLike<ArrayLike<number>>, rotations: ArrayLike<ArrayLike<number>>,
 *   step: number }} DenseFrames the page's dense frames (app.frames), rotations column-major
 * @typedef {{ line: number, t: number, position: number[], quaternion: number[], off: number,
 *   decimals: number }} TrajectoryRow one pose read from a file; `quaternion` is [x, y, z, w],
 *   unit length, renormalised from a length `off` away from 1, its numbers written with at
 *   least `decimals` decimals (Infinity: all whole numbers)
 * @typedef {{ format: 'tum' | 'csv', rows: TrajectoryRow[], keyframeStride: number | null,
 *   renormalised: { most: number, decimals: number } | null }} Trajectory `renormalised`: the
 *   largest distance of a quaternion's length from 1 when over QUATERNION_NORM_TOLERANCE, and
 *   the fewest decimals written
 */

/**
 * The unit quaternion [x, y, z, w] (w ≥ 0) of a rotation matrix (column-major).
 * @param {ArrayLike<number>} R
 * @returns {number[]}
 */
export function quaternionXYZW(R) {
  const q = scaledQuaternionOfR(R, new Float64Array(4));
  const s = 1 / Math.hypot(q[0], q[1], q[2], q[3]);
  return [q[1] * s, q[2] * s, q[3] * s, q[0] * s];
}

/**
 * The rotation matrix (column-major) of a unit quaternion given as [x, y, z, w].
 * @param {ArrayLike<number>} q
 * @returns {import('../math/types.js').Mat3}
 */
export function rotationOfXYZW(q) {
  return RFromQuaternion([q[3], q[0], q[1], q[2]]);
}

/**
 * The time of each dense frame in seconds at `speed` keyframe intervals a second.
 * @param {DenseFrames} frames
 * @param {number} speed
 * @returns {number[]}
 */
export function frameTimes(frames, speed) {
  return Array.from(frames.positions, (_, i) => (i * frames.step) / speed);
}

/**
 * The eight values of each frame: t, position, quaternion x y z w.
 * @param {DenseFrames} frames
 * @param {number} speed
 * @returns {number[][]}
 */
function poseValues(frames, speed) {
  const times = frameTimes(frames, speed);
  return times.map((t, i) => {
    const p = frames.positions[i];
    return [t, p[0], p[1], p[2], ...quaternionXYZW(frames.rotations[i])];
  });
}

/**
 * TUM text of the dense frames: a comment header (what made them, and every how many rows a
 * keyframe is, which the import offers back), then `t tx ty tz qx qy qz qw` a line.
 * @param {DenseFrames} frames
 * @param {{ speed: number, levels: number, scheme?: string, closed?: boolean }} options
 * @returns {string}
 */
export function framesToTum(frames, { speed, levels, scheme = '', closed = false }) {
  const head = [
    `# pose-interpolation dense frames${scheme ? `, scheme ${scheme}` : ''}, ${levels} levels${closed ? ', closed path' : ''}`, // prettier-ignore
    `# t in seconds at ${speed} keyframe intervals a second; quaternion x y z w`,
    `# keyframe every ${2 ** levels} rows`,
    `# ${TRAJECTORY_COLUMNS.join(' ')}`,
  ];
  const rows = poseValues(frames, speed).map((v) => v.join(' '));
  return `${[...head, ...rows].join('\n')}\n`;
}

/**
 * CSV text of the dense frames: the header `t,tx,ty,tz,qx,qy,qz,qw`, then a frame a line.
 * @param {DenseFrames} frames
 * @param {{ speed: number }} options
 * @returns {string}
 */
export function framesToTrajectoryCsv(frames, { speed }) {
  const rows = poseValues(frames, speed).map((v) => v.join(','));
  return `${[TRAJECTORY_COLUMNS.join(','), ...rows].join('\n')}\n`;
}

/** `what, line n`: where a message points. */
const at = (/** @type {string} */ what, /** @type {number} */ line) => `${what}, line ${line}`;

/**
 * Reads one value; `name` is its column, `where` the line.
 * @param {string} token
 * @param {string} name
 * @param {string} where
 * @returns {number}
 */
function readNumber(token, name, where) {
  if (!DECIMAL_NUMBER.test(token)) {
    refuse(`${where}: the ${name} value ${quote(token, 30)} is not a number.`);
  }
  const value = Number(token);
  if (!Number.isFinite(value)) refuse(`${where}: the ${name} value ${quote(token, 30)} is too large.`); // prettier-ignore
  return value;
}

/**
 * Reads the eight values of one line into a row, renormalising a nearly unit quaternion.
 * @param {string[]} tokens
 * @param {number} line
 * @param {string} what
 * @param {string} separator
 * @returns {TrajectoryRow}
 */
function readRow(tokens, line, what, separator) {
  const where = at(what, line);
  if (tokens.length !== TRAJECTORY_COLUMNS.length) {
    refuse(
      `${where} has ${tokens.length} ${tokens.length === 1 ? 'value' : 'values'}, not ${TRAJECTORY_COLUMNS.length} ` +
        `(${TRAJECTORY_COLUMNS.join(separator)}).`,
    );
  }
  const v = tokens.map((token, k) => readNumber(token, TRAJECTORY_COLUMNS[k], where));
  const position = validatePosition(v.slice(1, 4), where);
  const q = v.slice(4, 8);
  const norm = Math.hypot(q[0], q[1], q[2], q[3]);
  const written = tokens.slice(4, 8).map(decimalsOf);
  const tolerance = normTolerance(written);
  const off = Math.abs(norm - 1);
  const decimals = Math.min(...written.map((d) => d ?? Infinity));
  if (!(off <= tolerance + NORM_SLACK)) {
    const allows = tolerance > QUATERNION_NORM_TOLERANCE ? ', what its written decimals allow' : '';
    refuse(
      `${where}: the quaternion (qx, qy, qz, qw) has length ${norm.toPrecision(8)}, not 1 ` +
        `(within ${Number(tolerance.toPrecision(2))}${allows}); a rotation is a unit quaternion.`,
    );
  }
  return { line, t: v[0], position, quaternion: q.map((c) => c / norm), off, decimals };
}

/**
 * Reads a TUM or CSV trajectory (CSV when its first line that is not a comment or blank has
 * a comma), pausing (yield) after every SLICE_ROWS lines; returns the trajectory. Throws an
 * InputError naming the line for anything it cannot read; `what` names the input
 * ("The file “run.txt”").
 * @param {string} text
 * @param {string} [what]
 * @returns {Generator<number, Trajectory>} yields the lines read so far
 */
export function* trajectorySteps(text, what = 'The file') {
  if (typeof text !== 'string' || text.trim() === '') refuse(MESSAGES.textEmpty(what));
  if (text.length > MAX_TRAJECTORY_LENGTH) {
    refuse(MESSAGES.textTooLong(what, text.length, MAX_TRAJECTORY_LENGTH));
  }
  if (text.includes('\u0000')) {
    refuse(`${what} is not a text file (it holds binary data): a trajectory is text, a pose a line.`); // prettier-ignore
  }
  /** @type {TrajectoryRow[]} */
  const rows = [];
  let keyframeStride = null;
  /** @type {'tum' | 'csv' | null} */
  let format = null;
  let most = 0;
  let decimals = Infinity;
  // Line by line, without splitting the whole text at once (one long task for a large file).
  const breaks = /\r\n|\r|\n/g;
  for (let i = 0, start = 0; start <= text.length; i++) {
    if (i > 0 && i % SLICE_ROWS === 0) yield i;
    const found = breaks.exec(text);
    const end = found ? found.index : text.length;
    const line = text.slice(start, end).trim();
    start = found ? breaks.lastIndex : text.length + 1;
    const stride = STRIDE_COMMENT.exec(line);
    if (stride) keyframeStride = Number(stride[1]);
    if (line === '' || line.startsWith('#')) continue;
    if (format === null) {
      format = line.includes(',') ? 'csv' : 'tum';
      if (format === 'csv') {
        const names = line.split(',').map((name) => name.trim().toLowerCase());
        if (names.join(',') !== TRAJECTORY_COLUMNS.join(',')) {
          refuse(
            `${at(what, i + 1)}: a CSV trajectory starts with the header ` +
              `${TRAJECTORY_COLUMNS.join(',')}, not ${quote(line, 60)}.`,
          );
        }
        continue;
      }
    }
    const tokens = format === 'csv' ? line.split(',').map((s) => s.trim()) : line.split(/\s+/);
    const row = readRow(tokens, i + 1, what, format === 'csv' ? ',' : ' ');
    rows.push(row);
    most = Math.max(most, row.off);
    decimals = Math.min(decimals, row.decimals);
  }
  if (rows.length === 0) refuse(`${what} has no poses (only comments, blank lines or a header).`);
  const renormalised = most > QUATERNION_NORM_TOLERANCE ? { most, decimals } : null;
  return { format: /** @type {'tum' | 'csv'} */ (format), rows, keyframeStride, renormalised };
}

/**
 * Reads a TUM or CSV trajectory at once (trajectorySteps without its pauses).
 * @param {string} text
 * @param {string} [what]
 * @returns {Trajectory}
 */
export function parseTrajectory(text, what = 'The file') {
  const steps = trajectorySteps(text, what);
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
  }
}

/**
 * The smallest k for which every k-th row (rows 0, k, 2k, …) is at most `most` rows; the
 * file's own keyframe stride when it names one that fits and leaves at least `least` rows.
 * @param {number} count more than `most`
 * @param {number | null} preferred
 * @param {number} [most]
 * @param {number} [least]
 * @returns {number}
 */
export function strideToFit(count, preferred, most = MAX_KEYFRAMES, least = MIN_KEYFRAMES) {
  const fits = (/** @type {number} */ k) =>
    Math.ceil(count / k) <= most && Math.ceil(count / k) >= least;
  if (preferred !== null && Number.isSafeInteger(preferred) && preferred >= 1 && fits(preferred)) {
    return preferred;
  }
  return Math.ceil(count / most);
}

/**
 * Keyframes from every `stride`-th row of a trajectory (all rows with stride 1), checked as
 * every keyframe list is (at least MIN_KEYFRAMES, at most MAX_KEYFRAMES).
 * @param {Trajectory} trajectory
 * @param {number} [stride]
 * @returns {{ position: number[], rotation: number[] }[]}
 */
export function keyframesFromTrajectory(trajectory, stride = 1) {
  const rows = trajectory.rows.filter((_, i) => i % stride === 0);
  validateKeyframeCount(rows.length);
  return rows.map((row) => ({
    position: row.position.slice(),
    rotation: Array.from(rotationOfXYZW(row.quaternion)),
  }));
}

/**
 * Keyframes from a read trajectory: `{ keyframes }`, or, for more rows than the page takes,
 * `{ tooMany: { rows, stride, count, message } }`, the every-`stride`-th-row import to offer
 * (`count` keyframes, at least `least`).
 * @param {Trajectory} trajectory
 * @param {string} [what]
 * @param {number} [least] the fewest keyframes the page takes now (3 on a closed path)
 * @returns {{ keyframes: { position: number[], rotation: number[] }[], trajectory: Trajectory }
 *   | { tooMany: { rows: number, stride: number, count: number, message: string }, trajectory: Trajectory }}
 */
export function keyframesOrOffer(trajectory, what = 'The file', least = MIN_KEYFRAMES) {
  const rows = trajectory.rows.length;
  if (rows <= MAX_KEYFRAMES) return { keyframes: keyframesFromTrajectory(trajectory), trajectory };
  const stride = strideToFit(rows, trajectory.keyframeStride, MAX_KEYFRAMES, least);
  const count = Math.ceil(rows / stride);
  const own = stride === trajectory.keyframeStride ? ' (the file marks its keyframes so)' : '';
  return {
    trajectory,
    tooMany: {
      rows,
      stride,
      count,
      message:
        `${what} has ${rows} poses, more than the ${MAX_KEYFRAMES} keyframes the page takes. ` +
        `Every ${ordinal(stride)} row${own} gives ${count} keyframes. Nothing was changed.`,
    },
  };
}

/**
 * Reads keyframes from a TUM or CSV text at once, as keyframesOrOffer gives them. Throws an
 * InputError, naming the line, for a file it cannot read.
 * @param {string} text
 * @param {string} [what]
 * @param {number} [least]
 */
export function readTrajectoryKeyframes(text, what = 'The file', least = MIN_KEYFRAMES) {
  return keyframesOrOffer(parseTrajectory(text, what), what, least);
}

/**
 * Paths less than this many units across (about three of the plane's lengths) are scaled up
 * on import: their keyframes' planes would cover each other and the path.
 */
export const SMALL_PATH_SPAN = 4;

/** How many units across a small path is made: about the page's presets' size (6–9). */
export const SCENE_SPAN = 8;

/**
 * The smallest of 1, 2, 2.5 and 5 times a power of ten that is at least `x` (a factor a
 * person can undo in their head).
 * @param {number} x positive
 */
function roundFactor(x) {
  const power = 10 ** Math.floor(Math.log10(x));
  const step = [1, 2, 2.5, 5, 10].find((m) => m * power >= x * (1 - 1e-12)) ?? 10;
  return step * power;
}

/**
 * Keyframes of a path less than SMALL_PATH_SPAN across (the diagonal of their bounding box)
 * scaled about its centre by a round factor, so that it is about SCENE_SPAN across; others as
 * they are. Returns `{ keyframes, scale, span }` (scale 1: unchanged; span: the diagonal
 * before). A path that would leave the scene (POSITION_LIMIT), or a single point, is kept.
 * @param {{ position: number[], rotation: number[] }[]} keyframes
 */
export function fitToScene(keyframes) {
  const axes = [0, 1, 2];
  const low = axes.map((a) => Math.min(...keyframes.map((kf) => kf.position[a])));
  const high = axes.map((a) => Math.max(...keyframes.map((kf) => kf.position[a])));
  const span = Math.hypot(...axes.map((a) => high[a] - low[a]));
  if (!(span > 0) || span >= SMALL_PATH_SPAN) return { keyframes, scale: 1, span };
  const scale = roundFactor(SCENE_SPAN / span);
  const centre = axes.map((a) => (low[a] + high[a]) / 2);
  const scaled = keyframes.map((kf) => ({
    position: kf.position.map((x, a) => centre[a] + scale * (x - centre[a])),
    rotation: kf.rotation,
  }));
  const inside = scaled.every((kf) => kf.position.every((x) => Math.abs(x) <= POSITION_LIMIT));
  return inside ? { keyframes: scaled, scale, span } : { keyframes, scale: 1, span };
}

/**
 * `1st`, `2nd`, `16th`: how the offer names every k-th row.
 * @param {number} k
 * @returns {string}
 */
export function ordinal(k) {
  const tens = k % 100;
  if (tens >= 11 && tens <= 13) return `${k}th`;
  return `${k}${['th', 'st', 'nd', 'rd'][k % 10] ?? 'th'}`;
}
