/**
 * The page's side of the self-check: start a fresh supervisor for each request (which starts
 * the worker that runs the student's code and keeps its time limit, see supervisor.js), read
 * its answer with the page's own checks (protocol.js), and always come back with an answer
 * (never a rejection), so a broken, endless or hostile implementation can only ever produce
 * a message in the panel.
 */
import { readAnswer } from './protocol.js';
import { RUN_TIME_CAP_MS } from '../state/limits.js';

/** How long the worker itself may take to start (loading its module), in ms. */
export const START_LIMIT_MS = 15000;

/**
 * How much longer than the limits the page waits for the supervisor before giving up on it,
 * in ms: the supervisor keeps the time limit; this is only for a supervisor that died.
 */
const PAGE_MARGIN_MS = 10000;

/**
 * The engine's WebAssembly.Module, compiled by the first worker and handed to every later
 * one (worker.js's startEngine): the page keeps it, never instantiates it.
 */
/** @type {WebAssembly.Module | null} */
let engineModule = null;

/** Starts the self-check's supervisor (Vite bundles it, and the worker it starts, as files). */
export function createSupervisor() {
  return new Worker(new URL('./supervisor.js', import.meta.url), { type: 'module' });
}

/**
 * Sends `request` (see protocol.js for the types) to a fresh supervisor and resolves to the
 * answer the panel may show: the validated answer, `{ type: 'timeout', message }` when a call
 * of the student's code did not return (or the run passed `capMs`), or
 * `{ type: 'error', kind, message }`; each with `elapsedMs`, the time the student's code ran.
 * `onProgress({ stage, fn, calls })` hears the worker's progress reports while it runs. The
 * workers are terminated in every case. Returns `{ result, cancel }`.
 * @param {any} request
 * @param {{ capMs?: number, startLimitMs?: number, createWorker?: () => Worker,
 *   onProgress?: (progress: { stage: string, fn: string, calls: number }) => void }} [options]
 */
export function runInWorker(
  request,
  {
    capMs = RUN_TIME_CAP_MS,
    startLimitMs = START_LIMIT_MS,
    createWorker = createSupervisor,
    onProgress = () => {},
  } = {},
) {
  /** @type {(answer: any) => void} */
  let finish = () => {};
  const result = new Promise((resolve) => {
    /** @type {Worker | undefined} */
    let worker;
    let timer = 0;
    let done = false;
    finish = (answer) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      worker?.terminate();
      resolve({ elapsedMs: 0, ...answer });
    };
    try {
      worker = createWorker();
    } catch (error) {
      finish({ type: 'error', kind: 'internal', message: `The worker could not start: ${error}` });
      return;
    }
    timer = setTimeout(
      () => finish({ type: 'error', kind: 'internal', message: 'The self-check did not answer.' }),
      startLimitMs + capMs + PAGE_MARGIN_MS,
    );
    worker.addEventListener('message', (event) => {
      if (event.data?.type === 'engine') {
        if (event.data.module instanceof WebAssembly.Module) engineModule = event.data.module;
        return;
      }
      if (event.data?.type === 'progress') {
        const { stage, fn, calls } = event.data;
        if (typeof stage === 'string' && typeof fn === 'string' && Number.isInteger(calls)) {
          onProgress({ stage, fn: fn.slice(0, 40), calls });
        }
        return;
      }
      finish(readAnswer(request, event.data, { capMs }));
    });
    worker.addEventListener('error', (event) => {
      event.preventDefault();
      finish({ type: 'error', kind: 'internal', message: event.message || 'The worker failed.' });
    });
    worker.addEventListener('messageerror', () =>
      finish({ type: 'error', kind: 'internal', message: 'The answer could not be read.' }),
    );
    worker.postMessage({ request, capMs, startLimitMs, engineModule });
  });
  return { result, cancel: () => finish({ type: 'cancelled', message: 'Cancelled.' }) };
}
