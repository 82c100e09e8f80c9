/**
 * The self-check's supervisor: a worker of the page's own, kept for the page's life, that
 * keeps workers running the student's code (worker.js) warm, hands each request to one, and
 * terminates it when it falls silent, at the run's outer cap, or when the page cancels. The
 * engine in the worker stops a call of the student's that does not return by a count of its
 * work (engine.js), so this thread's clock only bounds what the engine cannot see: a worker
 * that sends nothing for WORKER_SILENCE_LIMIT_MS (it reports progress every
 * PROGRESS_INTERVAL_MS while it runs), and a run longer than the cap. It is kept here rather
 * than on the page's main thread because the main thread can be busy for seconds (drawing
 * while playback runs, a long write-up refresh, a loaded machine).
 *
 * A worker serves request after request (each in a fresh runtime of its engine) while it says
 * it is whole (`reusable` in its answer); one that was stopped, crashed, or is not whole is
 * terminated and replaced. Two are kept ready (warmWorkers): the next run starts at once, and
 * one that must be replaced leaves a ready one, started while the page was online, so the
 * self-check keeps working offline from the first visit, before the service worker has the
 * files.
 *
 * page → supervisor   { type: 'init', engineModule, warm } once (warm: false, no worker kept); { type: 'run', id, request, capMs,
 *                     startLimitMs }; { type: 'cancel', id }
 * supervisor → page   { type: 'engine', module } when a worker compiled the engine's module;
 *                     { id, type: 'progress', stage, fn, calls } as the worker reports it;
 *                     { id, ...answer, elapsedMs } the worker's answer (elapsedMs: from
 *                     handing over the request to the answer), or
 *                     { id, type: 'timeout', reason: 'silent' | 'cap', elapsedMs, running },
 *                     { id, type: 'error', kind: 'crashed' | 'load' | 'internal', message },
 *                     { id, type: 'cancelled' }.
 */
/// <reference types="vite/client" />
// The URL of the worker's script, bundled by Vite as a file of its own.
import WORKER_URL from './worker.js?worker&url';
import { loadFailureMessage, LOAD_ERROR } from './loadFailure.js';
import { WORKER_SILENCE_LIMIT_MS } from '../state/limits.js';

/** @type {(message: unknown, transfer?: Transferable[]) => void} */
const post = /** @type {{ postMessage: (message: unknown, transfer?: Transferable[]) => void }} */ (
  /** @type {unknown} */ (self)
).postMessage.bind(self); // a worker's postMessage

/** How much longer than the cap the worker may take, in ms: the engine stops itself at the cap. */
const CAP_MARGIN_MS = 2000;

/** Workers kept ready between runs (none when the page asks for cold runs). */
let warmWorkers = 2;

/**
 * @typedef {{ worker: Worker, ready: Promise<string | null>, busy: boolean }} Entry a worker,
 *   and its start: null once its engine is loaded, or the message of why it did not start
 */

/** @type {WebAssembly.Module | null} The engine's compiled module, handed to every new worker. */
let engineModule = null;
/** @type {Entry[]} Workers started or ready, and not running a request. */
const idle = [];
/** @type {Map<number, () => void>} How to cancel each run under way, by its id. */
const cancels = new Map();
let startLimitMs = 15000;

self.addEventListener('message', (event) => {
  const data = event.data ?? {};
  if (data.type === 'init') {
    if (data.engineModule instanceof WebAssembly.Module) engineModule = data.engineModule;
    if (data.warm === false) warmWorkers = 0;
    return;
  }
  if (data.type === 'cancel') {
    cancels.get(data.id)?.();
    return;
  }
  if (data.type === 'run') run(data);
});

/**
 * Starts a worker and loads its engine; its entry's `ready` resolves to null, or to the
 * message of why it did not start (its script did not load, its engine did not, or it took
 * longer than startLimitMs).
 * @returns {Entry}
 */
function startWorker() {
  /** @type {Worker} */
  let worker;
  try {
    worker = new Worker(WORKER_URL, { type: 'module' });
  } catch (error) {
    const message = `The self-check could not start its worker: ${error}`;
    return { worker: /** @type {Worker} */ (/** @type {unknown} */ ({ terminate() {} })), ready: Promise.resolve(message), busy: false }; // prettier-ignore
  }
  /** @type {Promise<string | null>} */
  const ready = new Promise((resolve) => {
    const timer = setTimeout(() => resolve('The self-check’s worker did not start in time. Reload the page.'), startLimitMs); // prettier-ignore
    /** @param {string | null} outcome */
    const settle = (outcome) => {
      clearTimeout(timer);
      worker.removeEventListener('message', onMessage);
      worker.removeEventListener('error', onError);
      resolve(outcome);
    };
    /** @param {MessageEvent} message */
    const onMessage = (message) => {
      const data = message.data;
      if (data?.type === 'engine') {
        // A module the worker compiled: kept for the next workers and the page.
        if (data.module instanceof WebAssembly.Module) engineModule = data.module;
        post(data);
      } else if (data?.type === 'ready') settle(null);
      else if (data?.type === 'error') settle(String(data.message));
    };
    /** @param {ErrorEvent} error */
    const onError = (error) => {
      // Before it is ready, none of the student's code has run: its script did not load.
      error.preventDefault();
      loadFailureMessage(WORKER_URL).then(settle);
    };
    worker.addEventListener('message', onMessage);
    worker.addEventListener('error', onError);
  });
  worker.postMessage({ type: 'engine', module: engineModule });
  return { worker, ready, busy: false };
}

/** Starts workers until warmWorkers are ready or starting. */
function keepWarm() {
  while (idle.length < warmWorkers) {
    const entry = startWorker();
    idle.push(entry);
    // One that could not start is dropped (offline, say): the others still serve.
    entry.ready.then((failure) => {
      if (failure === null || entry.busy) return;
      const at = idle.indexOf(entry);
      if (at >= 0) idle.splice(at, 1);
      entry.worker.terminate();
    });
  }
}

/**
 * Takes a worker for a run: the first ready one, or else the first to start.
 * @returns {Promise<{ entry: Entry, failure: string | null }>}
 */
async function takeWorker() {
  if (idle.length === 0) idle.push(startWorker());
  const outcomes = idle.map((entry) => entry.ready.then((failure) => ({ entry, failure })));
  // The first ready one; if every one failed, the first failure.
  const first = await Promise.any(
    outcomes.map((outcome) => outcome.then((o) => (o.failure === null ? o : Promise.reject(o)))),
  ).catch(() => outcomes[0]);
  const at = idle.indexOf(first.entry);
  if (at >= 0) idle.splice(at, 1);
  first.entry.busy = true;
  return first;
}

/**
 * Runs one request on a warm worker and posts its answer, tagged with its id.
 * @param {{ id: number, request: unknown, capMs: number, startLimitMs?: number }} start
 */
async function run({ id, request, capMs, startLimitMs: limit }) {
  if (Number.isFinite(limit)) startLimitMs = Number(limit);
  let cancelled = false;
  cancels.set(id, () => (cancelled = true));
  const { entry, failure } = await takeWorker();
  if (failure !== null || cancelled) {
    cancels.delete(id);
    entry.busy = false;
    if (failure === null) idle.unshift(entry);
    else entry.worker.terminate();
    post(cancelled ? { id, type: 'cancelled' } : { id, type: 'error', kind: LOAD_ERROR, message: failure }); // prettier-ignore
    keepWarm();
    return;
  }
  keepWarm();
  const { worker } = entry;
  const startedAt = performance.now();
  /** @type {unknown} */
  let running = null;
  /** @type {ReturnType<typeof setTimeout> | 0} */
  let silence = 0;
  const listen = () => {
    clearTimeout(silence);
    silence = setTimeout(() => finish({ type: 'timeout', reason: 'silent', running }), WORKER_SILENCE_LIMIT_MS); // prettier-ignore
  };
  const cap = setTimeout(() => finish({ type: 'timeout', reason: 'cap', running }), capMs + CAP_MARGIN_MS); // prettier-ignore
  /** @param {MessageEvent} message */
  const onMessage = (message) => {
    const data = message.data;
    if (data?.type === 'progress') {
      running = data;
      listen();
      post({ ...data, id });
      return;
    }
    const { reusable = false, ...answer } = data ?? { type: 'error', kind: 'internal', message: 'empty answer' }; // prettier-ignore
    finish(answer, reusable === true, buffersOf(answer));
  };
  /** @param {ErrorEvent} error */
  const onError = (error) => {
    error.preventDefault();
    finish({
      type: 'error',
      kind: 'crashed',
      message: error.message || 'The worker running your code stopped without an answer.',
      running,
    });
  };
  const onMessageError = () =>
    finish({ type: 'error', kind: 'internal', message: 'The answer could not be read.' });
  let done = false;
  /**
   * @param {object} answer
   * @param {boolean} [reusable] whether the worker said it is whole after the request
   * @param {Transferable[]} [transfer]
   */
  const finish = (answer, reusable = false, transfer = []) => {
    if (done) return;
    done = true;
    clearTimeout(silence);
    clearTimeout(cap);
    cancels.delete(id);
    worker.removeEventListener('message', onMessage);
    worker.removeEventListener('error', onError);
    worker.removeEventListener('messageerror', onMessageError);
    post({ ...answer, id, elapsedMs: performance.now() - startedAt }, transfer);
    entry.busy = false;
    if (reusable && idle.length < warmWorkers) idle.unshift(entry);
    else {
      worker.terminate();
      keepWarm();
    }
  };
  cancels.set(id, () => finish({ type: 'cancelled' }));
  worker.addEventListener('message', onMessage);
  worker.addEventListener('error', onError);
  worker.addEventListener('messageerror', onMessageError);
  listen();
  worker.postMessage({ request, capMs });
}

/**
 * The frame buffers of a 'paths' answer, handed on to the page without a copy.
 * @param {{ type?: unknown, paths?: unknown } | null | undefined} data the worker's answer
 * @returns {ArrayBufferLike[]}
 */
function buffersOf(data) {
  if (data?.type !== 'paths' || typeof data.paths !== 'object' || data.paths === null) return [];
  /** @type {ArrayBufferLike[]} */
  const buffers = [];
  for (const path of Object.values(
    /** @type {Record<string, { positions?: unknown, rotations?: unknown } | null>} */ (data.paths),
  )) {
    // prettier-ignore
    for (const array of [path?.positions, path?.rotations]) {
      if (ArrayBuffer.isView(array) && !buffers.includes(array.buffer)) buffers.push(array.buffer);
    }
  }
  return buffers;
}
