/**
 * The grader's one way into the self-check: the same checks, in the same engine, under the
 * same limits as "Run checks" on the page. Nothing else of src/grade imports src/selfcheck.
 *
 * - In the page, `checkInPageWorker(source)` sends the page's own 'check' request to the
 *   self-check's supervisor and worker (client.js's runInWorker): the very path of the panel.
 * - In Node, a worker thread calls `checkInEngine(source, onProgress)`: a fresh engine
 *   (engine.js's loadEngine: QuickJS in WebAssembly, its memory, stack and interrupt limits),
 *   the student's code compiled and run through the conversion and subdivide checks as the
 *   page's worker does, and the same facts it sends (rowFacts, the subdivide rows). The
 *   thread that started it keeps the time limit (as the page's supervisor does: it ends the
 *   thread at CHECK_TIME_LIMIT_MS) and reads the facts with `readCheckAnswer`, the page's own
 *   reading (protocol.js's readAnswer: every field checked, the hints taken from the page's
 *   tables).
 * Either way the answer is the panel's: `{ type: 'checks', rows, subdivideRows }`, or
 * `{ type: 'timeout' | 'error', message }`.
 */
import { readAnswer } from '../selfcheck/protocol.js';
import { TIME_LIMIT_MS } from '../state/limits.js';

/** The time a submission's code may run, as for "Run checks" on the page, in ms. */
export const CHECK_TIME_LIMIT_MS = TIME_LIMIT_MS;

/**
 * The page's request of a check of `source`.
 * @param {string} source
 */
const checkRequest = (source) => ({ type: 'check', source });

/**
 * The answer the panel would show for the facts `answer` a check of `source` sent back.
 * @param {string} source
 * @param {any} answer
 */
export function readCheckAnswer(source, answer) {
  return readAnswer(checkRequest(source), answer, { timeLimitMs: CHECK_TIME_LIMIT_MS });
}

/**
 * The facts of a run stopped by its time limit, `running` the last progress reported.
 * @param {unknown} running
 */
export const timeoutFacts = (running) => ({ type: 'timeout', running });

/**
 * The facts of a run whose thread stopped without an answer.
 * @param {string} message
 */
export const crashFacts = (message) => ({ type: 'error', kind: 'crashed', message });

/**
 * Checks `source` in the page's self-check worker and resolves to the panel's answer.
 * @param {string} source
 */
export async function checkInPageWorker(source) {
  const { runInWorker } = await import('../selfcheck/client.js');
  return runInWorker(checkRequest(source), { timeLimitMs: CHECK_TIME_LIMIT_MS }).result;
}

/**
 * Runs the checks of `source` in a fresh engine, as the page's worker serves a 'check'
 * request, and returns the facts it would send (read them with readCheckAnswer).
 * `onProgress(running)` is told what runs ({ stage: 'define' } or { stage: 'call', fn, call,
 * input }), for the message of a run its thread stops.
 * @param {string} source
 * @param {(running: object) => void} [onProgress]
 */
export async function checkInEngine(source, onProgress = () => {}) {
  const [{ clip, StudentCodeError, wrapStudentFunctions }, { rowFacts, runChecks }, { compileStudentCode }, { loadEngine }, { wrapStudentSubdivides }, { runSubdivideChecks }, { Interrupted }] = await Promise.all([
    import('../selfcheck/bridge.js'),
    import('../selfcheck/checks.js'),
    import('../selfcheck/compile.js'),
    import('../selfcheck/engine.js'),
    import('../selfcheck/subdivideBridge.js'),
    import('../selfcheck/subdivideChecks.js'),
    import('../selfcheck/thrown.js'),
  ]); // prettier-ignore
  const engine = await loadEngine();
  /** @type {Record<string, any>} */
  let running = { type: 'progress', stage: 'define' };
  onProgress(running);
  /** @type {Record<string, number>} */
  const calls = { phiToR: 0, RTophi: 0 };
  /** @type {any} */
  let compiled = null;
  try {
    compiled = compileStudentCode(source, engine, {
      deadline: performance.now() + CHECK_TIME_LIMIT_MS,
    });
    const student = wrapStudentFunctions(compiled, {
      onCall(fn, input, count = 1) {
        calls[fn]++;
        running = { type: 'progress', stage: 'call', fn, call: calls[fn], input: Array.from(/** @type {ArrayLike<number>} */ (input)) }; // prettier-ignore
        onProgress(running);
        calls[fn] += count - 1;
      },
    });
    return {
      type: 'checks',
      rows: runChecks(student).map(rowFacts),
      subdivideRows: runSubdivideChecks(student, wrapStudentSubdivides(compiled)),
    };
  } catch (error) {
    if (error instanceof Interrupted) return timeoutFacts(running);
    if (error instanceof StudentCodeError) {
      return { type: 'error', kind: error.kind, fn: error.fn, message: clip(error.message, 600) };
    }
    if (error instanceof RangeError && /Maximum call stack size/.test(error.message)) {
      return { type: 'error', kind: 'recursion', message: 'Your code called a function without end: the stack ran out. Look for a call that never reaches a case that returns.' }; // prettier-ignore
    }
    return { type: 'error', kind: 'internal', message: clip(String(error), 300) };
  } finally {
    try {
      compiled?.dispose();
    } catch {
      // An engine stopped by a limit may refuse to be disposed; it is dropped with the thread.
    }
  }
}
