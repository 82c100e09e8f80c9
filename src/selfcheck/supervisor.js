/**
 * The self-check's supervisor: a worker of the page's own that starts the worker running the
 * student's code (worker.js), hands it the request, and terminates it when it falls silent
 * or at the run's outer cap. The engine in the worker stops a call of the student's that does
 * not return by a count of its work (engine.js), so this thread's clock only bounds what the
 * engine cannot see: a worker that sends nothing for WORKER_SILENCE_LIMIT_MS (it reports
 * progress every PROGRESS_INTERVAL_MS while it runs), and a run longer than the cap. It is
 * kept here rather than on the page's main thread because the main thread can be busy for
 * seconds (drawing while playback runs, a long write-up refresh, a loaded machine).
 *
 * page → supervisor   { request, capMs, startLimitMs, engineModule }
 * supervisor → page   { type: 'progress', stage, fn, calls } as the worker reports it;
 *                     the worker's answer with `elapsedMs` added (time from handing over the
 *                     request to the answer), or
 *                     { type: 'timeout', reason: 'silent' | 'cap', elapsedMs, running } when
 *                     this thread ended it (`running` the worker's last progress report), or
 *                     { type: 'error', kind: 'crashed' | 'internal', message }.
 */
import { WORKER_SILENCE_LIMIT_MS } from '../state/limits.js';

/** @type {(message: unknown, transfer?: Transferable[]) => void} */
const post = /** @type {any} */ (self).postMessage.bind(self); // a worker's postMessage

self.addEventListener('message', (event) => supervise(event.data ?? {}), { once: true });

/** How much longer than the cap the worker may take, in ms: the engine stops itself at the cap. */
const CAP_MARGIN_MS = 2000;

/**
 * @param {{ request: unknown, capMs: number, startLimitMs: number,
 *   engineModule?: WebAssembly.Module | null }} start what the page sent
 */
function supervise({ request, capMs, startLimitMs, engineModule = null }) {
  /** @type {Worker | undefined} */
  let worker;
  /** @type {ReturnType<typeof setTimeout> | 0} */
  let timer = 0;
  /** @type {ReturnType<typeof setTimeout> | 0} */
  let silence = 0;
  let startedAt = 0;
  /** @type {unknown} */
  let running = null;
  let done = false;
  /**
   * @param {object} message
   * @param {Transferable[]} [transfer]
   */
  const finish = (message, transfer = []) => {
    if (done) return;
    done = true;
    clearTimeout(timer);
    clearTimeout(silence);
    worker?.terminate();
    post({ ...message, elapsedMs: startedAt ? performance.now() - startedAt : 0 }, transfer);
  };
  try {
    worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  } catch (error) {
    finish({ type: 'error', kind: 'internal', message: `The worker could not start: ${error}` });
    return;
  }
  timer = setTimeout(
    () => finish({ type: 'error', kind: 'internal', message: 'The worker did not start.' }),
    startLimitMs,
  );
  // The engine's compiled module, when the page has one from an earlier request.
  const started = worker;
  const listen = () => {
    clearTimeout(silence);
    silence = setTimeout(
      () => finish({ type: 'timeout', reason: 'silent', running }),
      WORKER_SILENCE_LIMIT_MS,
    );
  };
  started.postMessage({ type: 'engine', module: engineModule });
  started.addEventListener('message', (message) => {
    const data = message.data;
    if (data?.type === 'engine') {
      // A module the worker compiled: the page keeps it for the next requests.
      post(data);
      return;
    }
    if (data?.type === 'ready') {
      clearTimeout(timer);
      startedAt = performance.now();
      started.postMessage({ request, capMs });
      timer = setTimeout(() => finish({ type: 'timeout', reason: 'cap', running }), capMs + CAP_MARGIN_MS); // prettier-ignore
      listen();
      return;
    }
    if (data?.type === 'progress') {
      running = data;
      listen();
      post(data);
      return;
    }
    finish(data ?? { type: 'error', kind: 'internal', message: 'empty answer' }, buffersOf(data));
  });
  started.addEventListener('error', (error) => {
    error.preventDefault();
    finish({
      type: 'error',
      kind: 'crashed',
      message: error.message || 'The worker running your code stopped without an answer.',
      running,
    });
  });
  started.addEventListener('messageerror', () =>
    finish({ type: 'error', kind: 'internal', message: 'The answer could not be read.' }),
  );
}

/**
 * The frame buffers of a 'paths' answer, handed on to the page without a copy.
 * @param {any} data the worker's answer
 * @returns {ArrayBufferLike[]}
 */
function buffersOf(data) {
  if (data?.type !== 'paths' || typeof data.paths !== 'object' || data.paths === null) return [];
  /** @type {ArrayBufferLike[]} */
  const buffers = [];
  for (const path of Object.values(data.paths)) {
    for (const array of [path?.positions, path?.rotations]) {
      if (ArrayBuffer.isView(array) && !buffers.includes(array.buffer)) buffers.push(array.buffer);
    }
  }
  return buffers;
}
