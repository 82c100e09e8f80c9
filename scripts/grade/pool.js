// The worker threads of `npm run grade`, one a core by default: `check(source)` resolves to the
// panel's answer for a submission's code (src/grade/runChecks.js's readCheckAnswer of the facts
// a thread sends). Each thread runs one submission at a time. The pool keeps the page's time
// limit from the moment the thread reports that the code starts (as the page's supervisor
// does from the worker's 'ready'), and then ends the thread: a loop the engine's interrupt
// did not stop, or a builtin stuck in one long step, cannot hold a core. A thread that stops
// (its heap full, say) gives a "crashed" answer. After any answer but a graded one the thread
// is replaced, so the next submission meets a fresh one, as every request on the page does.
import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import {
  CHECK_TIME_LIMIT_MS,
  crashFacts,
  readCheckAnswer,
  timeoutFacts,
} from '../../src/grade/runChecks.js';

/** How long a thread may take to load its engine before the code starts, in ms. */
const START_LIMIT_MS = 15_000;

/** A thread's limits: its own JavaScript heap (the engine's memory is a WebAssembly memory of its own) and its stack. */
const RESOURCE_LIMITS = { maxOldGenerationSizeMb: 512, stackSizeMb: 4 };

/**
 * Starts a pool of `size` threads running `script` (checkWorker.js; tests give others).
 * @param {{ size?: number, script?: URL }} [options]
 */
export function createCheckPool({
  size = availableParallelism(),
  script = new URL('./checkWorker.js', import.meta.url),
} = {}) {
  // prettier-ignore
  const queue = [];
  const slots = [];
  let nextId = 0;
  let closed = false;

  const spawn = () => new Worker(script, { resourceLimits: RESOURCE_LIMITS });

  function startSlot() {
    const slot = { worker: spawn(), job: null, timer: null, running: null };
    attach(slot);
    return slot;
  }

  function attach(slot) {
    slot.worker.on('message', (message) => {
      const job = slot.job;
      if (!job || message.id !== job.id) return;
      if (message.type === 'progress') {
        if (slot.running === null) {
          clearTimeout(slot.timer);
          slot.timer = setTimeout(() => end(slot, timeoutFacts(slot.running)), CHECK_TIME_LIMIT_MS); // prettier-ignore
        }
        slot.running = message.running;
        return;
      }
      end(slot, message.facts);
    });
    slot.worker.on('error', (error) => end(slot, crashFacts(String(error?.message ?? error))));
    slot.worker.on('exit', () => {
      if (slot.job) end(slot, crashFacts('the thread running the code stopped'));
    });
  }

  function end(slot, facts) {
    const job = slot.job;
    if (!job) return;
    clearTimeout(slot.timer);
    slot.job = null;
    slot.running = null;
    if (facts?.type !== 'checks') {
      const old = slot.worker;
      old.removeAllListeners();
      old.on('error', () => {});
      old.terminate();
      if (!closed) {
        slot.worker = spawn();
        attach(slot);
      }
    }
    job.resolve(readCheckAnswer(job.source, facts));
    pump();
  }

  function pump() {
    for (const slot of slots) {
      if (slot.job || queue.length === 0) continue;
      const job = queue.shift();
      slot.job = job;
      slot.running = null;
      slot.timer = setTimeout(() => end(slot, crashFacts('the thread did not start the code')), START_LIMIT_MS + CHECK_TIME_LIMIT_MS); // prettier-ignore
      slot.worker.postMessage({ id: job.id, source: job.source });
    }
  }

  for (let k = 0; k < Math.max(1, size); k++) slots.push(startSlot());

  return {
    size: slots.length,
    /**
     * @param {string} source
     * @returns {Promise<any>}
     */
    check(source) {
      return new Promise((resolve) => {
        queue.push({ id: nextId++, source, resolve });
        pump();
      });
    },
    async close() {
      closed = true;
      await Promise.all(slots.map((slot) => slot.worker.terminate()));
    },
  };
}
