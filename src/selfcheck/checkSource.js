/**
 * The full self-check of a source text outside the page (Node: a grading script), with the
 * page's limits and the page's reading of the answer: the same answer "Run checks" shows for
 * the same code. The code runs in a fresh instance of the engine (QuickJS in WebAssembly,
 * engine.js), with the same work budget per call (STUDENT_CALL_BUDGET), memory and stack
 * limits and outer cap; the request is answered by the worker's own answerRequest
 * (respond.js) and read by the page's readAnswer (protocol.js).
 *
 * What a page's supervisor adds and this does not: a clock on a worker that falls silent
 * inside one builtin step (sorting a huge array, say). A grader that must bound those too runs
 * this in a worker thread or a child process that hears `onProgress` and ends the thread when
 * it falls silent for WORKER_SILENCE_LIMIT_MS (scripts/grade/pool.js).
 */
import { loadEngine } from './engine.js';
import { readAnswer } from './protocol.js';
import { answerRequest } from './respond.js';
import { RUN_TIME_CAP_MS } from '../state/limits.js';

/**
 * Runs the conversion checks and the checks of the three subdivide functions on `source` and
 * resolves to the answer the panel shows: `{ type: 'checks', rows, subdivideRows, elapsedMs }`
 * (rows as protocol.js's readRow builds them, subdivideRows as subdivideAnswer.js's
 * validateSubdivideRows), `{ type: 'timeout', message, elapsedMs }`, or `{ type: 'error',
 * kind, fn?, message, elapsedMs }`. Never rejects for anything the code does.
 * `onConsole(text)` receives each console message of the code that is passed on;
 * `onProgress(progress)` the progress reports the page's worker sends, `{ type: 'progress',
 * stage, fn, calls }`, at most every PROGRESS_INTERVAL_MS while the code runs (the first as
 * it starts): a sign of life for a thread that runs this.
 * @param {string} source the student's code (student.js), as text
 * @param {{ capMs?: number, onConsole?: (text: string) => void,
 *   onProgress?: (progress: object) => void }} [options]
 */
export async function checkSource(
  source,
  { capMs = RUN_TIME_CAP_MS, onConsole = () => {}, onProgress = () => {} } = {},
) {
  /** @type {import('./protocol.js').CheckRequest} */
  const request = { type: 'check', source };
  const engine = await loadEngine();
  const startedAt = performance.now();
  const [message] = answerRequest(engine, { request, capMs }, { log: onConsole, post: onProgress });
  return readAnswer(request, { ...message, elapsedMs: performance.now() - startedAt }, { capMs });
}
