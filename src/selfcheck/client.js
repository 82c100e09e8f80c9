/**
 * The page's side of the self-check worker: start a fresh worker for each request, give the
 * student's code a time limit, and always come back with an answer (never a rejection), so a
 * broken or endless implementation can only ever produce a message in the panel.
 */
import { TIME_LIMIT_MS } from '../math/limits.js';

/** How long a student's code may run, in ms (the reason is in src/math/limits.js). */
export { TIME_LIMIT_MS };

/** How long the worker itself may take to start (loading its module), in ms. */
export const START_LIMIT_MS = 15000;

/** Starts the self-check worker (Vite bundles it as its own module file). */
export function createSelfCheckWorker() {
  return new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
}

/**
 * Sends `request` to a fresh worker and resolves to its answer, or to
 * `{ type: 'timeout', message }` after `timeLimitMs`, or `{ type: 'error', kind, message }` if
 * the worker fails. The worker is terminated in every case. Returns `{ result, cancel }`.
 */
export function runInWorker(
  request,
  {
    timeLimitMs = TIME_LIMIT_MS,
    startLimitMs = START_LIMIT_MS,
    createWorker = createSelfCheckWorker,
  } = {},
) {
  let finish;
  const result = new Promise((resolve) => {
    let worker;
    let timer;
    let done = false;
    let startedAt = 0;
    finish = (answer) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      worker?.terminate();
      resolve({ ...answer, elapsedMs: startedAt ? performance.now() - startedAt : 0 });
    };
    try {
      worker = createWorker();
    } catch (error) {
      finish({ type: 'error', kind: 'internal', message: `The worker could not start: ${error}` });
      return;
    }
    timer = setTimeout(
      () => finish({ type: 'error', kind: 'internal', message: 'The worker did not start.' }),
      startLimitMs,
    );
    worker.addEventListener('message', (event) => {
      if (event.data?.type === 'ready') {
        clearTimeout(timer);
        startedAt = performance.now();
        worker.postMessage(request);
        timer = setTimeout(
          () =>
            finish({
              type: 'timeout',
              message:
                `Your code ran for more than ${timeLimitMs / 1000} s and was stopped. ` +
                'Is there a loop that never ends (a while whose condition stays true)?',
            }),
          timeLimitMs,
        );
        return;
      }
      finish(event.data ?? { type: 'error', kind: 'internal', message: 'empty answer' });
    });
    worker.addEventListener('error', (event) => {
      event.preventDefault();
      finish({ type: 'error', kind: 'threw', message: event.message || 'The worker failed.' });
    });
    worker.addEventListener('messageerror', () =>
      finish({ type: 'error', kind: 'internal', message: 'The answer could not be read.' }),
    );
  });
  return { result, cancel: () => finish({ type: 'cancelled', message: 'Cancelled.' }) };
}
