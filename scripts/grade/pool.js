// The worker threads of `npm run grade`, one a core by default: `check(source)` resolves to the
// panel's answer for a submission's code. Each thread runs one submission at a time, in a fresh
// engine (src/grade/runChecks.js's checkInEngine), whose work budget stops a call that does not
// return, as on the page. The pool keeps the clocks the page's supervisor keeps and the engine
// cannot: a thread that sends no progress for CHECK_SILENCE_LIMIT_MS (a builtin stuck in one
// long step: the engine reports every 100 ms while it runs) and a run past the outer cap are
// ended, with the page's sentences. A thread that stops (its heap full, say) gives a "crashed"
// answer. After any answer but a graded one the thread is replaced, so the next submission
// meets a fresh one.
import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import { CHECK_CAP_MS, CHECK_SILENCE_LIMIT_MS, readStop } from '../../src/grade/runChecks.js';

/** How long a thread may take to load its engine before the code starts, in ms. */
const START_LIMIT_MS = 15_000;

/** How much longer than the cap a run may take, in ms: the engine stops itself at the cap (as the page's supervisor allows). */
const CAP_MARGIN_MS = 2000;

/** A thread's limits: its own JavaScript heap (the engine's memory is a WebAssembly memory of its own) and its stack. */
const RESOURCE_LIMITS = { maxOldGenerationSizeMb: 512, stackSizeMb: 4 };

/** @param {string} message */
const crashFacts = (message) => ({ type: 'error', kind: 'crashed', message });

/**
 * Starts a pool of `size` threads running `script` (checkWorker.js; tests give others), each
 * run capped at `capMs` as "Run checks" on the page.
 * @param {{ size?: number, script?: URL, capMs?: number }} [options]
 */
export function createCheckPool({
  size = availableParallelism(),
  script = new URL('./checkWorker.js', import.meta.url),
  capMs = CHECK_CAP_MS,
} = {}) {
  const queue = [];
  const slots = [];
  let nextId = 0;
  let closed = false;

  const spawn = () => new Worker(script, { resourceLimits: RESOURCE_LIMITS });

  function startSlot() {
    const slot = { worker: spawn(), job: null, silence: null, cap: null };
    attach(slot);
    return slot;
  }

  /** Stops the slot's run when it stays silent, from now. */
  function listen(slot) {
    clearTimeout(slot.silence);
    slot.silence = setTimeout(() => end(slot, { stop: { type: 'timeout', reason: 'silent' } }), CHECK_SILENCE_LIMIT_MS); // prettier-ignore
  }

  function attach(slot) {
    slot.worker.on('message', (message) => {
      const job = slot.job;
      if (!job || message?.id !== job.id) return;
      if (message.type === 'progress') {
        if (slot.cap === null) {
          // The code starts: the cap runs from here, as the page's from the worker's start.
          clearTimeout(slot.silence);
          slot.cap = setTimeout(() => end(slot, { stop: { type: 'timeout', reason: 'cap' } }), capMs + CAP_MARGIN_MS); // prettier-ignore
        }
        listen(slot);
        return;
      }
      end(slot, { answer: message.answer });
    });
    slot.worker.on('error', (error) => end(slot, { stop: crashFacts(String(error?.message ?? error)) })); // prettier-ignore
    slot.worker.on('exit', () => {
      if (slot.job) end(slot, { stop: crashFacts('the thread running the code stopped') });
    });
  }

  /**
   * Ends the slot's run with the thread's `answer`, or with the pool's own `stop` (facts read
   * as the page reads its supervisor's).
   */
  function end(slot, { answer, stop }) {
    const job = slot.job;
    if (!job) return;
    clearTimeout(slot.silence);
    clearTimeout(slot.cap);
    slot.job = null;
    slot.cap = null;
    const result = stop ? readStop(job.source, stop, capMs) : answer;
    if (result?.type !== 'checks') {
      const old = slot.worker;
      old.removeAllListeners();
      old.on('error', () => {});
      old.terminate();
      if (!closed) {
        slot.worker = spawn();
        attach(slot);
      }
    }
    job.resolve(result);
    pump();
  }

  function pump() {
    for (const slot of slots) {
      if (slot.job || queue.length === 0) continue;
      const job = queue.shift();
      slot.job = job;
      slot.cap = null;
      clearTimeout(slot.silence);
      slot.silence = setTimeout(() => end(slot, { stop: { type: 'error', kind: 'internal', message: 'The thread that checks the code did not start it in time (none of it ran). Grade this submission again.' } }), START_LIMIT_MS); // prettier-ignore
      slot.worker.postMessage({ id: job.id, source: job.source, capMs });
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
