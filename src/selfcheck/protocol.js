/**
 * The page's reading of the self-check's answers. The worker that ran a student's code is
 * not trusted: what it sends is checked here, on the page, against what the page knows
 * itself (the checks, their inputs, the keyframes it asked about), and only facts are taken
 * from it. Titles, descriptions, inputs, hints and their links come from the page's own
 * tables; the deviation of a student's path is computed here from the frames; every count,
 * length, type and string is bounded. An answer that does not fit becomes an error message,
 * so nothing of it reaches the panel or the sketch.
 *
 * Answer shapes, per request type (see worker.js for the requests):
 *   check    { type: 'checks', rows: [{ id, count, failures, status, failedFns,
 *                                       worst: { index, error, fn, message? } }] }
 *            one row per entry of CHECKS, in order; `index` is the worst probe's place in
 *            the check's probes().
 *   animate  { type: 'paths', paths: { [scheme]: { count, positions, rotations } } }
 *            one packed path (frames.js) per requested scheme.
 *   any      { type: 'timeout', reason, elapsedMs, running } or { type: 'error', kind, fn?, message }.
 * A new kind of check adds its reader to ANSWERS and its handler to worker.js.
 */
import { densify } from '../math/path.js';
import { SUBDIVIDE_ONLY } from '../math/schemes.js';
import { clip } from './bridge.js';
import { CHECKS, hintForFailure, reportable, TOLERANCE } from './checks.js';
import { unpackFrames } from './frames.js';
import { largestDeviation, STUDENT_SCHEMES } from './studentPath.js';
import { validateSubdivideRows } from './subdivideAnswer.js';
import { SUBDIVIDE_VARIANTS } from './subdivideBridge.js';
import {
  LARGEST_CORRECT_TRIP_POLLS,
  MAX_RESULT_LENGTH,
  STUDENT_CALL_BUDGET,
  WORKER_SILENCE_LIMIT_MS,
} from '../state/limits.js';

/**
 * @typedef {{ type: 'check', source: string }} CheckRequest
 * @typedef {{ type: 'animate', source: string,
 *   keyframes: import('../math/types.js').Keyframe[], levels: number, closed: boolean,
 *   schemes: string[] }} AnimateRequest
 * @typedef {CheckRequest | AnimateRequest} Request what the page asks the worker (its own, trusted)
 * @typedef {Record<string, unknown>} Answer an answer as the worker sent it: nothing in it trusted
 */

/** Longest message taken from the worker, in characters. */
export const MAX_MESSAGE_LENGTH = 600;

/** The kinds of error the worker and the supervisor report. */
export const ERROR_KINDS = Object.freeze([
  'compile',
  'forbidden',
  'shape',
  'nan',
  'threw',
  'memory',
  'recursion',
  'output',
  'crashed',
  'load',
  'internal',
]);

const FUNCTION_NAMES = Object.freeze(['phiToR', 'RTophi', 'both']);

/** An answer that does not have the shape the page expects; its message says what it lacks. */
export class InvalidAnswer extends Error {}

/**
 * Throws an InvalidAnswer saying the answer did not have `what`, unless `condition` holds.
 * @param {unknown} condition
 * @param {string} what
 * @returns {asserts condition}
 */
export function assertAnswer(condition, what) {
  if (!condition) throw new InvalidAnswer(what);
}

/**
 * Returns true for a plain object (as structured cloning makes them), not null or an array.
 * @param {unknown} value
 * @returns {value is Record<string, unknown>}
 */
export function isRecord(value) {
  return typeof value === 'object' && value !== null && Object.getPrototypeOf(value) === Object.prototype; // prettier-ignore
}

/**
 * Returns true for a whole number from 0 to `max`.
 * @param {unknown} value
 * @param {number} max
 * @returns {value is number}
 */
export function isCount(value, max) {
  return typeof value === 'number' && Number.isInteger(value) && value >= 0 && value <= max;
}

/**
 * @typedef {import('./checks.js').Check} Check
 * @typedef {ReturnType<typeof readRow>} CheckRow a checked row of the conversions' checks
 * @typedef {{ frames: { count: unknown, positions: unknown, rotations: unknown },
 *   deviation: number, frame: number, source?: 'subdivide', fn?: string }} SentPath a path
 *   of an 'animate' answer, its frames still packed (checked again by validateAnimationPaths)
 * The answers readAnswer gives the panel, each with `elapsedMs`, the time the student's code ran:
 * @typedef {{ type: 'checks', rows: CheckRow[],
 *   subdivideRows: ReturnType<typeof validateSubdivideRows>, elapsedMs: number }} ChecksAnswer
 * @typedef {{ type: 'paths', paths: Record<string, SentPath>, subdivideNotes: string[],
 *   elapsedMs: number }} PathsAnswer
 * @typedef {{ type: 'timeout', message: string, elapsedMs: number }} TimeoutAnswer
 * @typedef {{ type: 'error', kind: string, fn?: 'phiToR' | 'RTophi', message: string,
 *   elapsedMs: number }} ErrorAnswer
 * @typedef {ChecksAnswer | PathsAnswer | TimeoutAnswer | ErrorAnswer} PanelAnswer
 */
/**
 * The answer readAnswer gives to a request of type `R`: the request's own kind, a time-out or
 * an error.
 * @template {{ type: string }} R
 * @typedef {(R extends { type: 'animate' } ? PathsAnswer
 *   : R extends { type: 'check' } ? ChecksAnswer : ChecksAnswer | PathsAnswer)
 *   | TimeoutAnswer | ErrorAnswer} AnswerTo
 */

/** @type {Map<string, import('./checks.js').Probe[]>} */
const probeCache = new Map();

/**
 * The probes of a check, computed once on the page (they are the same on every run).
 * @param {Check} check
 * @returns {import('./checks.js').Probe[]}
 */
function probesOf(check) {
  if (!probeCache.has(check.id)) probeCache.set(check.id, check.probes());
  return /** @type {import('./checks.js').Probe[]} */ (probeCache.get(check.id));
}

/**
 * Returns the full row of `check` from the worker's facts (see runCheck in checks.js).
 * @param {Check} check
 * @param {unknown} facts
 */
function readRow(check, facts) {
  const probes = probesOf(check);
  assertAnswer(isRecord(facts) && facts.id === check.id, `row of ${check.id}`);
  assertAnswer(facts.count === probes.length, `${probes.length} inputs in ${check.id}`);
  assertAnswer(isCount(facts.failures, probes.length), `failures of ${check.id}`);
  const pass = facts.failures === 0;
  assertAnswer(facts.status === (pass ? 'pass' : 'fail'), `status of ${check.id}`);
  const failedFns = facts.failedFns;
  assertAnswer(
    Array.isArray(failedFns) &&
      failedFns.length === new Set(failedFns).size &&
      failedFns.length <= FUNCTION_NAMES.length &&
      failedFns.every((fn) => FUNCTION_NAMES.includes(fn)) &&
      (failedFns.length === 0) === pass,
    `failed functions of ${check.id}`,
  );
  const worst = facts.worst;
  assertAnswer(
    isRecord(worst) && isCount(worst.index, probes.length - 1),
    `worst input of ${check.id}`,
  );
  assertAnswer(typeof worst.fn === 'string' && FUNCTION_NAMES.includes(worst.fn), `function of ${check.id}`); // prettier-ignore
  const probe = probes[worst.index];
  /** @type {{ label: string, fn: string, input: ReturnType<typeof reportable>, error?: number | null, message?: string }} */
  const row = { label: probe.label, fn: worst.fn, input: reportable(probe.input) };
  if (worst.message !== undefined) {
    assertAnswer(typeof worst.message === 'string' && !pass, `message of ${check.id}`);
    Object.assign(row, { error: null, message: clip(worst.message, MAX_MESSAGE_LENGTH) });
  } else {
    assertAnswer(typeof worst.error === 'number', `worst error of ${check.id}`);
    // A passing check's worst error is within the tolerance, or it would not pass.
    assertAnswer(!pass || worst.error <= TOLERANCE, `worst error of ${check.id}`);
    row.error = worst.error;
  }
  return {
    id: check.id,
    title: check.title,
    what: check.what,
    tolerance: TOLERANCE,
    count: probes.length,
    failures: facts.failures,
    status: pass ? 'pass' : 'fail',
    worst: { index: worst.index, ...row },
    failedFns: /** @type {string[]} */ ([...failedFns]),
    hint: pass ? null : hintForFailure(check.id, failedFns),
  };
}

/**
 * @param {CheckRequest} request
 * @param {Answer} answer
 * @returns {Omit<ChecksAnswer, 'elapsedMs'>}
 */
function readChecks(request, answer) {
  const rows = answer.rows;
  assertAnswer(Array.isArray(rows) && rows.length === CHECKS.length, `${CHECKS.length} rows`);
  let subdivideRows;
  try {
    subdivideRows = validateSubdivideRows(answer.subdivideRows);
  } catch (error) {
    throw new InvalidAnswer(`well-formed rows for the subdivide functions (${/** @type {Error} */ (error).message})`); // prettier-ignore
  }
  return { type: 'checks', rows: CHECKS.map((check, k) => readRow(check, rows[k])), subdivideRows };
}

/** The scheme each student subdivide function draws: subdivide → four-point, … */
const SCHEME_OF_FN = Object.freeze(
  Object.fromEntries(SUBDIVIDE_VARIANTS.map((v) => [v.fn, v.scheme])),
);

/** Longest list of notes on the student's subdivide paths (one a function, and one more). */
const MAX_NOTES = SUBDIVIDE_VARIANTS.length + 1;

/**
 * @param {AnimateRequest} request
 * @param {Answer} answer
 * @returns {Omit<PathsAnswer, 'elapsedMs'>}
 */
function readPaths(request, answer) {
  /** @type {string[]} */
  const schemes = request.schemes.filter((/** @type {string} */ scheme) =>
    Object.hasOwn(STUDENT_SCHEMES, scheme),
  );
  const sentPaths = isRecord(answer.paths) ? answer.paths : {};
  const sent = Object.keys(sentPaths);
  // Direct R is drawn only from the student's own subdivideDirect, on an open path.
  const extra = request.closed ? [] : SUBDIVIDE_ONLY.filter((s) => sent.includes(s));
  assertAnswer(
    sent.length === schemes.length + extra.length && schemes.every((s) => sent.includes(s)),
    `the paths ${schemes.join(', ')}`,
  );
  /** @type {Record<string, SentPath>} */
  const paths = {};
  for (const scheme of [...schemes, ...extra]) {
    const packed = sentPaths[scheme];
    assertAnswer(isRecord(packed), `the ${scheme} path`);
    const fromSubdivide = packed.source !== undefined || packed.fn !== undefined;
    if (fromSubdivide || SUBDIVIDE_ONLY.includes(scheme)) {
      assertAnswer(
        packed.source === 'subdivide' &&
          typeof packed.fn === 'string' &&
          /** @type {Record<string, string>} */ (SCHEME_OF_FN)[packed.fn] === scheme,
        `the function that made the ${scheme} path`,
      );
    }
    // The page's own path of the same keyframes: the count every answer must have, and what
    // the deviation is measured against.
    const reference = densify(request.keyframes, {
      scheme,
      levels: request.levels,
      closed: request.closed,
    });
    assertAnswer(packed.count === reference.rotations.length, `${reference.rotations.length} frames of the ${scheme} path`); // prettier-ignore
    let frames;
    try {
      frames = unpackFrames(packed);
    } catch (error) {
      throw new InvalidAnswer(`the ${scheme} path (${/** @type {Error} */ (error).message})`);
    }
    const { deviation, frame } = largestDeviation(frames, reference);
    const { count, positions, rotations } = packed;
    paths[scheme] = { frames: { count, positions, rotations }, deviation, frame };
    if (fromSubdivide) Object.assign(paths[scheme], { source: 'subdivide', fn: packed.fn });
  }
  const notes = answer.subdivideNotes ?? [];
  assertAnswer(
    Array.isArray(notes) &&
      notes.length <= MAX_NOTES &&
      notes.every((/** @type {unknown} */ n) => typeof n === 'string'),
    'notes on the subdivide paths',
  );
  return {
    type: 'paths',
    paths,
    subdivideNotes: notes.map((/** @type {string} */ note) => clip(note, MAX_MESSAGE_LENGTH)),
  };
}

/** How each request type's answer is read: the type it must have and its reader. */
export const ANSWERS = Object.freeze({
  check: { type: 'checks', read: readChecks },
  animate: { type: 'paths', read: readPaths },
});

/**
 * @param {number[]} input
 */
function formatInput(input) {
  if (input.length === 3) return `phi = [${input.join(', ')}]`;
  return `R = [[${input[0]}, ${input[3]}, ${input[6]}], [${input[1]}, ${input[4]}, ${input[7]}], [${input[2]}, ${input[5]}, ${input[8]}]]`; // prettier-ignore
}

/**
 * Returns how the student's call that had not returned is named: "its first call" or "call 7
 * (the 6 before it returned)", with its input.
 * @param {Record<string, unknown>} call what was running, its `call` a count from 1
 */
function unreturnedCall(call) {
  const returned = Number(call.call) - 1;
  const which = returned === 0 ? 'its first call' : `call ${call.call} (the ${returned} before it returned)`; // prettier-ignore
  const input = call.input;
  if (SUBDIVIDE_VARIANTS.some((v) => v.fn === call.fn)) {
    const frames = isRecord(input) && isCount(input.frames, MAX_RESULT_LENGTH) ? input.frames : null; // prettier-ignore
    return frames === null ? which : `${which}, given ${frames} frames`;
  }
  const numbers =
    Array.isArray(input) &&
    (input.length === 3 || input.length === 9) &&
    input.every((x) => typeof x === 'number');
  return numbers ? `${which}, with ${formatInput(input)}` : which;
}

/** The student's functions a time-out may name. */
const STUDENT_FUNCTIONS = Object.freeze(['phiToR', 'RTophi', ...SUBDIVIDE_VARIANTS.map((v) => v.fn)]); // prettier-ignore

/**
 * Returns the message of a time-out: `reason` 'stalled' (the engine stopped a call that did
 * not return within STUDENT_CALL_BUDGET), 'cap' (the run's outer cap, `capMs`) or 'silent'
 * (the worker sent nothing for WORKER_SILENCE_LIMIT_MS), and `running`, what was running.
 * @param {{ reason?: unknown, running?: unknown }} answer the worker's or the supervisor's
 *   { reason, running }
 * @param {number} capMs
 */
export function timeoutMessage({ reason, running }, capMs) {
  const loop = 'Is there a loop that never ends (a while whose condition stays true)?';
  const times = Math.floor(STUDENT_CALL_BUDGET / LARGEST_CORRECT_TRIP_POLLS);
  if (reason === 'cap') {
    return (
      `Your code was stopped after ${capMs / 1000} s, the longest a check may take: its calls ` +
      'returned, but too slowly for the run to end. Look for a loop that runs far more often than it needs.'
    );
  }
  if (reason === 'silent') {
    return (
      `Your code was stopped: the engine running it gave no sign of life for ${WORKER_SILENCE_LIMIT_MS / 1000} s, ` +
      'inside one step of the language (sorting or filling a huge array, say). Look for an array that keeps growing.'
    );
  }
  if (isRecord(running) && running.stage === 'define') {
    return (
      `Your code was stopped while it was being defined: the code outside your functions runs ` +
      `once, first, and had not finished after ${times} times the work of the largest call of a correct solution. ${loop}`
    );
  }
  const call = isRecord(running) && running.stage === 'call' ? running : null;
  if (
    call &&
    typeof call.fn === 'string' &&
    STUDENT_FUNCTIONS.includes(call.fn) &&
    isCount(call.call, Number.MAX_SAFE_INTEGER) &&
    call.call > 0
  ) {
    return (
      `Your code was stopped: ${call.fn} had not returned from ${unreturnedCall(call)}, after ` +
      `${times} times the work of the largest call of a correct solution. ${loop} If earlier ` +
      'calls returned, look for a loop whose end depends on the input, or for an array that keeps growing.'
    );
  }
  return `Your code was stopped: a call did not return. ${loop}`;
}

/**
 * @param {string} text
 */
function crashMessage(text) {
  const detail = typeof text === 'string' && text ? ` (${clip(text, 200)})` : '';
  return (
    `The worker running your code stopped without an answer${detail}. This usually means ` +
    'your code used up the memory the browser gives it: look for an array or a string that ' +
    'keeps growing.'
  );
}

/**
 * Returns the answer the panel may show for `answer` (as the supervisor sent it) to
 * `request`: the validated answer with `elapsedMs`, or `{ type: 'timeout', message }`, or
 * `{ type: 'error', kind, fn?, message }` — also when the answer does not fit, with kind
 * 'invalid' and a message saying what did not.
 * @template {{ type: string, source: string }} R
 * @param {R} request the page's own (a Request)
 * @param {unknown} answer
 * @param {{ capMs: number }} limits
 * @returns {AnswerTo<R>}
 */
export function readAnswer(request, answer, { capMs }) {
  // Read by the reader of the request's own type (ANSWERS), or a time-out or an error.
  return /** @type {AnswerTo<R>} */ (readAny(request, answer, capMs));
}

/**
 * readAnswer, for a request of any type.
 * @param {{ type: string, source: string }} request
 * @param {unknown} answer
 * @param {number} capMs
 * @returns {PanelAnswer}
 */
function readAny(request, answer, capMs) {
  const elapsedMs =
    isRecord(answer) &&
    typeof answer.elapsedMs === 'number' &&
    Number.isFinite(answer.elapsedMs) &&
    answer.elapsedMs >= 0
      ? answer.elapsedMs
      : 0;
  try {
    assertAnswer(isRecord(answer), 'an answer');
    if (answer.type === 'timeout') {
      return { type: 'timeout', message: timeoutMessage(answer, capMs), elapsedMs };
    }
    if (answer.type === 'error') {
      assertAnswer(typeof answer.kind === 'string' && ERROR_KINDS.includes(answer.kind), 'a known kind of error'); // prettier-ignore
      assertAnswer(typeof answer.message === 'string', 'an error message');
      const message =
        answer.kind === 'crashed' ? crashMessage(answer.message) : clip(answer.message, MAX_MESSAGE_LENGTH); // prettier-ignore
      const fn = answer.fn === 'phiToR' || answer.fn === 'RTophi' ? answer.fn : undefined;
      return { type: 'error', kind: answer.kind, ...(fn ? { fn } : {}), message, elapsedMs };
    }
    const answers = /** @type {Record<string, { type: string, read: (request: Request, answer: Answer) => Omit<ChecksAnswer, 'elapsedMs'> | Omit<PathsAnswer, 'elapsedMs'> }>} */ (ANSWERS); // prettier-ignore
    const expected = Object.hasOwn(answers, request.type) ? answers[request.type] : null;
    assertAnswer(expected && answer.type === expected.type, `an answer of type ${expected?.type}`);
    return { ...expected.read(/** @type {Request} */ (request), answer), elapsedMs };
  } catch (error) {
    if (!(error instanceof InvalidAnswer)) throw error;
    return {
      type: 'error',
      kind: 'invalid',
      message: `The self-check's answer was refused: it did not have ${error.message}. Nothing of it is shown.`,
      elapsedMs,
    };
  }
}
