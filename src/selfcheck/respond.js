/**
 * What the self-check does with one request, wherever it runs: the worker (worker.js) and the
 * grading entry point in Node (grade.js) call answerRequest, so both give the same answer to
 * the same code. The student's code is compiled in `engine` (a fresh runtime of it each time,
 * engine.js), run by the request type's handler, and freed; every outcome is a message (the
 * answer, { type: 'timeout', reason, running }, or { type: 'error', kind, fn?, message }) for
 * the page's readAnswer (protocol.js).
 */
import { clip, StudentCodeError, wrapStudentFunctions } from './bridge.js';
import { rowFacts, runChecks } from './checks.js';
import { compileStudentCode } from './compile.js';
import { packFrames } from './frames.js';
import { densifyWith, STUDENT_SCHEMES } from './studentPath.js';
import { wrapStudentSubdivides } from './subdivideBridge.js';
import { runSubdivideChecks } from './subdivideChecks.js';
import { addStudentSubdividePaths } from './subdividePaths.js';
import { Interrupted } from './thrown.js';
import { PROGRESS_INTERVAL_MS } from '../state/limits.js';

/**
 * @typedef {import('./compile.js').StudentFunction} StudentFunction
 * @typedef {import('./protocol.js').Request} Request
 */

/**
 * What each request type computes with the student's wrapped functions, `student` ({ phiToR,
 * RToPhi } on the page's layout, see bridge.js). Each returns `[message, transfer]`. A new
 * kind of check adds its handler here and its answer's validation in protocol.js.
 */
/**
 * @typedef {(request: Request, student: import('./bridge.js').StudentConversions,
 *   subdivides: ReturnType<typeof wrapStudentSubdivides>) => [object, Transferable[]]} Handler
 */
/** @type {Readonly<Record<string, Handler>>} */
const HANDLERS = Object.freeze({
  check: (request, student, subdivides) => [
    {
      type: 'checks',
      rows: runChecks(student).map(rowFacts),
      subdivideRows: runSubdivideChecks(student, subdivides),
    },
    [],
  ],
  // HANDLERS.animate is called for an 'animate' request only.
  animate: (request, student, subdivides) => {
    const animating = /** @type {import('./protocol.js').AnimateRequest} */ (request);
    return addStudentSubdividePaths(animate(animating, student), animating, subdivides);
  },
});

/**
 * The input of the call an Interrupted names, as the page's message shows it: φ, R
 * column-major (the page's layout), or the count of frames a subdivide function was given.
 * @param {Interrupted} error
 */
function runningOf(error) {
  if (!error.fn) return { stage: 'define' };
  const [first] = /** @type {unknown[]} */ (error.args ?? []);
  /** @type {unknown} */
  let input = null;
  if (error.fn === 'phiToR' && Array.isArray(first)) input = first.slice(0, 3);
  if (error.fn === 'RTophi' && Array.isArray(first)) {
    input = [0, 1, 2].flatMap((col) => [0, 1, 2].map((row) => first[row]?.[col]));
  }
  if (!input && Array.isArray(first)) input = { frames: first.length };
  if (!input && Number.isInteger(error.frames)) input = { frames: error.frames };
  return { stage: 'call', fn: error.fn, call: error.call, input };
}

/**
 * Returns the postMessage arguments [message, transfer] for one request, and whether the
 * engine is whole after it: the run ended with an answer or an error of the student's that
 * the engine reported (not a stop, a stack overflow of the worker or a failure of its own),
 * and the student's runtime was freed. `post(progress)` receives `{ type: 'progress', stage,
 * fn, calls }` at most every PROGRESS_INTERVAL_MS while their code runs.
 * @param {import('quickjs-emscripten-core').QuickJSWASMModule} engine a QuickJS module
 *   (loadEngine, engine.js)
 * @param {{ request: Request, capMs: number }} message the page's request (its type is
 *   checked here against HANDLERS)
 * @param {{ post?: (progress: object) => void, log?: (text: string) => void }} [options]
 * @returns {[object, Transferable[], boolean]}
 */
export function answerRequest(engine, message, { post = () => {}, log = () => {} } = {}) {
  /** @type {{ compiled: ReturnType<typeof compileStudentCode> | null }} */
  const made = { compiled: null };
  const [reply, transfer, whole] = respond(engine, message, made, post, log);
  try {
    made.compiled?.dispose();
    return [reply, transfer, whole];
  } catch {
    return [reply, transfer, false];
  }
}

/**
 * The answer of `answer`, before the student's runtime is freed; `made.compiled` receives
 * their compiled code.
 * @param {import('quickjs-emscripten-core').QuickJSWASMModule} engine
 * @param {{ request: Request, capMs: number }} message
 * @param {{ compiled: ReturnType<typeof compileStudentCode> | null }} made
 * @param {(progress: object) => void} post
 * @param {(text: string) => void} log
 * @returns {[object, Transferable[], boolean]}
 */
function respond(engine, { request, capMs }, made, post, log) {
  const handler = Object.hasOwn(HANDLERS, request?.type) ? HANDLERS[request.type] : null;
  if (!handler) {
    return [{ type: 'error', kind: 'internal', message: `unknown request ${request?.type}` }, [], true]; // prettier-ignore
  }
  const progress = { type: 'progress', stage: 'define', fn: '', calls: 0 };
  let reported = 0;
  // At most one report every PROGRESS_INTERVAL_MS: the supervisor needs only to hear that
  // the worker is alive, and the page a count to show.
  const report = () => {
    const now = performance.now();
    if (now - reported < PROGRESS_INTERVAL_MS) return;
    reported = now;
    post(progress);
  };
  try {
    report();
    const compiled = compileStudentCode(request.source, engine, {
      deadline: performance.now() + capMs,
      onConsole: log,
      onPoll: report,
    });
    made.compiled = compiled;
    progress.stage = 'call';
    const subdivides = wrapStudentSubdivides(compiled);
    const student = wrapStudentFunctions(
      /** @type {{ phiToR: StudentFunction, RTophi: StudentFunction }} */ (compiled),
      {
        onCall(fn, input, count = 1) {
          progress.fn = fn;
          progress.calls += count;
          report();
        },
      },
    );
    return [...handler(request, student, subdivides), true];
  } catch (error) {
    if (error instanceof Interrupted) {
      return [{ type: 'timeout', reason: error.reason, running: runningOf(error) }, [], false];
    }
    if (error instanceof StudentCodeError) {
      return [
        { type: 'error', kind: error.kind, fn: error.fn, message: clip(error.message, 600) },
        [],
        error.kind !== 'memory' && error.kind !== 'recursion',
      ];
    }
    if (error instanceof RangeError && /Maximum call stack size/.test(error.message)) {
      // The browser's stack ran out under the engine's frames before the engine's own limit.
      const message = `Your code called a function without end${progress.stage === 'define' ? ' while it was being defined' : ''}: the stack ran out. Look for a call that never reaches a case that returns.`; // prettier-ignore
      return [{ type: 'error', kind: 'recursion', message }, [], false];
    }
    return [{ type: 'error', kind: 'internal', message: clip(String(error), 300) }, [], false];
  }
}

/**
 * The page's φ-scheme paths of the request's keyframes made with the student's conversions.
 * @param {import('./protocol.js').AnimateRequest} request
 * @param {import('../math/path.js').Conversions} student
 * @returns {[import('./subdividePaths.js').PathsMessage, Transferable[]]}
 */
function animate(request, student) {
  /** @type {Record<string, ReturnType<typeof packFrames>>} */
  const paths = {};
  /** @type {Transferable[]} */
  const transfer = [];
  for (const scheme of request.schemes) {
    if (!Object.hasOwn(STUDENT_SCHEMES, scheme)) continue;
    let frames;
    try {
      frames = densifyWith(
        request.keyframes,
        { scheme, levels: request.levels, closed: request.closed },
        student,
      );
    } catch (error) {
      if (error instanceof StudentCodeError)
        error.message += ` (while computing the ${scheme} path)`;
      throw error;
    }
    const packed = packFrames(frames);
    transfer.push(packed.positions.buffer, packed.rotations.buffer);
    paths[scheme] = packed;
  }
  return [{ type: 'paths', paths }, transfer];
}
