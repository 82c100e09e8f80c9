/**
 * The grader's one way to run the self-check: the same checks, in the same engine, under the
 * same limits as "Run checks" on the page, and the page's own reading of every answer.
 *
 * - In the page, `checkInPageWorker(source)` sends the page's own 'check' request to the
 *   self-check's supervisor and worker (client.js's runInWorker): the very path of the panel.
 * - In Node, a worker thread calls `checkInEngine(source, { capMs, onProgress })`, which is
 *   checkSource.js's checkSource: a fresh engine, the work budget of each call into it
 *   (STUDENT_CALL_BUDGET), its memory and stack limits and the outer cap, and the page's
 *   readAnswer. The thread that started it keeps the clocks the page's supervisor keeps and
 *   the engine cannot (scripts/grade/pool.js): silence for WORKER_SILENCE_LIMIT_MS, and the
 *   cap; it reads its own stops with `readStop`.
 * Either way the answer is the panel's: `{ type: 'checks', rows, subdivideRows, elapsedMs }`,
 * or `{ type: 'timeout' | 'error', message, elapsedMs }`.
 */
import { readAnswer, timeoutMessage } from '../selfcheck/protocol.js';
import { RUN_TIME_CAP_MS, WORKER_SILENCE_LIMIT_MS } from '../state/limits.js';

/** The outer cap of a submission's run, as for "Run checks" on the page, in ms. */
export const CHECK_CAP_MS = RUN_TIME_CAP_MS;

/** How long a thread running a submission may stay silent, as the page's worker, in ms. */
export const CHECK_SILENCE_LIMIT_MS = WORKER_SILENCE_LIMIT_MS;

/**
 * The panel's answer for a run the thread's keeper stopped, as the page's supervisor reports
 * its own stops: `facts` is `{ type: 'timeout', reason: 'silent' | 'cap' }` or
 * `{ type: 'error', kind: 'crashed' | 'internal', message }`.
 * @param {string} source
 * @param {object} facts
 * @param {number} [capMs]
 */
export function readStop(source, facts, capMs = CHECK_CAP_MS) {
  return readAnswer({ type: 'check', source }, facts, { capMs });
}

/**
 * Whether `answer` is a run stopped by a clock (the cap, or a silent worker), which a loaded
 * machine can cause, rather than by the engine's count of work, which gives the same answer
 * on any machine: the page's sentences for those two stops.
 * @param {import('./grade.js').CheckAnswer} answer
 * @param {number} [capMs]
 */
export function stoppedByClock(answer, capMs = CHECK_CAP_MS) {
  if (answer?.type !== 'timeout') return false;
  const clocks = ['cap', 'silent'].map((reason) => timeoutMessage({ reason, running: null }, capMs)); // prettier-ignore
  return clocks.includes(answer.message);
}

/** Imports the self-check's client, a chunk of its own in the page. */
export const importClient = () => import('../selfcheck/client.js');

/**
 * Checks `source` in the page's self-check worker and resolves to the panel's answer;
 * `load` imports the client (the page passes importClient through its check of a chunk that
 * fails to load, src/ui/lazy.js's importChunk).
 * @param {string} source
 * @param {typeof importClient} [load]
 */
export async function checkInPageWorker(source, load = importClient) {
  const { runInWorker } = await load();
  return runInWorker({ type: 'check', source }, { capMs: CHECK_CAP_MS }).result;
}

/**
 * Checks `source` in a fresh engine, as the page's worker serves a 'check' request, and
 * resolves to the panel's answer; `onProgress` hears the worker's progress reports.
 * @param {string} source
 * @param {{ capMs?: number, onProgress?: (progress: object) => void }} [options]
 */
export async function checkInEngine(source, { capMs = CHECK_CAP_MS, onProgress } = {}) {
  const { checkSource } = await import('../selfcheck/checkSource.js');
  return checkSource(source, { capMs, onProgress });
}
