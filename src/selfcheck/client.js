/**
 * The page's side of the self-check: one supervisor for the page's life (which keeps warm the
 * workers that run the student's code and keeps their limits, see supervisor.js), a request
 * at a time per run, its answer read with the page's own checks (protocol.js), and always an
 * answer (never a rejection), so a broken, endless or hostile implementation can only ever
 * produce a message in the panel.
 */
/// <reference types="vite/client" />
// The URL of the supervisor's script (Vite bundles it, and the worker it starts, as files).
import SUPERVISOR_URL from './supervisor.js?worker&url';
import { readAnswer } from './protocol.js';
import { loadFailureMessage, LOAD_ERROR } from './loadFailure.js';
import { RUN_TIME_CAP_MS } from '../state/limits.js';

/** How long the worker itself may take to start (loading its module), in ms. */
export const START_LIMIT_MS = 15000;

/**
 * How much longer than the limits the page waits for the supervisor before giving up on it,
 * in ms: the supervisor keeps the limits; this is only for a supervisor that died.
 */
const PAGE_MARGIN_MS = 10000;

/**
 * The engine's WebAssembly.Module, compiled by the first worker and handed to a supervisor
 * started again: the page keeps it, never instantiates it.
 */
/** @type {WebAssembly.Module | null} */
let engineModule = null;

/**
 * The page's address has `?self-check=cold`: every run starts a supervisor and a worker of
 * its own, as the self-check did before it kept them warm (bench/selfcheckPage.js measures
 * both in one run).
 */
const COLD =
  typeof location !== 'undefined' && new URLSearchParams(location.search).get('self-check') === 'cold'; // prettier-ignore

/**
 * The longest the check of the kept copy may hold a run's answer, in ms (a site that accepts
 * connections and never answers); the check goes on, and its repair is used by a later run.
 */
export const REPAIR_WAIT_MS = 20_000;

/**
 * The one check of the kept copy a page makes for its self-check (see afterRepair).
 * @type {Promise<{ repaired: string[] }> | null}
 */
let checked = null;

/**
 * A run that ended because a file of the self-check's own did not load (its supervisor's or
 * worker's script, the engine's WebAssembly): where the page keeps a copy of itself (the
 * service worker's, checked by public/cache-repair.js), a damaged kept file is put back from
 * the site and the page reloads once (the promise then never settles), unless `mayReload()`
 * says that the page holds what a reload would lose (code the browser refused to keep): the
 * answer then says to copy it first. The copy is checked once in the page's life (every file
 * is fetched for it), and a check that takes longer than REPAIR_WAIT_MS leaves `answer` as it
 * is; so does a copy with nothing damaged.
 * @template {{ message: string }} T
 * @param {T} answer
 * @param {() => boolean} mayReload
 * @returns {Promise<T>}
 */
async function afterRepair(answer, mayReload) {
  const repairer = /** @type {typeof globalThis & { poseCacheRepair?: import('../ui/lazy.js').CacheRepair }} */ (globalThis).poseCacheRepair; // prettier-ignore
  if (!repairer) return answer;
  checked ??= repairer.repair().catch(() => ({ repaired: [] }));
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let timer;
  const late = new Promise((resolve) => (timer = setTimeout(() => resolve(null), REPAIR_WAIT_MS)));
  const result = /** @type {{ repaired: string[] } | null} */ (await Promise.race([checked, late]));
  clearTimeout(timer);
  if (!result?.repaired.length) return answer;
  if (mayReload()) {
    if (repairer.reloadOnce(result.repaired)) return new Promise(() => {});
    // Reloaded for these files within the minute: the repair did not help.
    return answer;
  }
  return {
    ...answer,
    message:
      'The self-check could not start (none of your code ran): a file of it kept in this ' +
      'browser was damaged, and it was fetched again from the site. Copy your code and your ' +
      'discussion (this browser could not keep them), then reload the page.',
  };
}

/** Starts the self-check's supervisor. */
export function createSupervisor() {
  return new Worker(SUPERVISOR_URL, { type: 'module' });
}

/**
 * @typedef {{ stage: string, fn: string, calls: number }} Progress
 * @typedef {import('./protocol.js').Request} Request
 * @typedef {import('./protocol.js').ErrorAnswer} ErrorAnswer
 * @typedef {{ type: 'cancelled', message: string, elapsedMs: number }} CancelledAnswer
 * @typedef {import('./protocol.js').PanelAnswer | CancelledAnswer} RunAnswer what a run
 *   resolves to
 */
/**
 * What a run of a request of type `R` resolves to.
 * @template {{ type: string }} R
 * @typedef {import('./protocol.js').AnswerTo<R> | CancelledAnswer} RunAnswerTo
 */
/**
 * A run under way (runInWorker): its answer, and how to cancel it.
 * @template {{ type: string }} R
 * @typedef {{ result: Promise<RunAnswerTo<R>>, cancel: () => void }} Run
 */
/**
 * @typedef {RunAnswer | Omit<ErrorAnswer, 'elapsedMs'> | Omit<CancelledAnswer, 'elapsedMs'>}
 *   Ending how a run ends: its answer, or the page's own error or cancel (elapsedMs 0)
 * @typedef {{ finish: (answer: Ending) => void, onProgress: (progress: Progress) => void,
 *   request: Request, capMs: number }} Pending a run waiting for its answer
 */

/** @type {{ worker: Worker, pending: Map<number, Pending> } | null} */
let connection = null;
let nextId = 1;

/**
 * The supervisor, started on the first request; started again after it failed.
 * @param {() => Worker} createWorker
 */
function connect(createWorker) {
  if (connection) return connection;
  const worker = createWorker();
  /** @type {Map<number, Pending>} */
  const pending = new Map();
  const made = { worker, pending };
  connection = made;
  worker.addEventListener('message', (event) => {
    const data = event.data;
    if (data?.type === 'engine') {
      if (data.module instanceof WebAssembly.Module) engineModule = data.module;
      return;
    }
    const run = pending.get(data?.id);
    if (!run) return;
    if (data.type === 'progress') {
      const { stage, fn, calls } = data;
      if (typeof stage === 'string' && typeof fn === 'string' && Number.isInteger(calls)) {
        run.onProgress({ stage, fn: fn.slice(0, 40), calls });
      }
      return;
    }
    run.finish(data.type === 'cancelled' ? { type: 'cancelled', message: 'Cancelled.' } : readAnswer(run.request, data, { capMs: run.capMs })); // prettier-ignore
  });
  /** Ends every run under way with `message`, and drops this supervisor. */
  const fail = (/** @type {string} */ message) => {
    if (connection === made) connection = null;
    worker.terminate();
    for (const run of [...pending.values()]) run.finish({ type: 'error', kind: LOAD_ERROR, message }); // prettier-ignore
  };
  worker.addEventListener('error', (event) => {
    event.preventDefault();
    // The supervisor runs none of the student's code: its script did not load.
    loadFailureMessage(SUPERVISOR_URL).then(fail);
  });
  worker.addEventListener('messageerror', () => fail('The self-check’s answer could not be read.')); // prettier-ignore
  worker.postMessage({ type: 'init', engineModule, warm: !COLD });
  return made;
}

/**
 * Sends `request` (see protocol.js for the types) to the supervisor and resolves to the
 * answer the panel may show: the validated answer, `{ type: 'timeout', message }` when a call
 * of the student's code did not return (or the run passed `capMs`), or
 * `{ type: 'error', kind, message }` (kind 'load' when the self-check's own files did not
 * load); each with `elapsedMs`, the time the student's code ran. `onProgress({ stage, fn,
 * calls })` hears the worker's progress reports while it runs; `mayReload()` says whether
 * the page may reload to repair its kept copy (afterRepair). Returns `{ result, cancel }`:
 * cancel() ends the run (its worker is terminated).
 * @template {Request} R
 * @param {R} request
 * @param {{ capMs?: number, startLimitMs?: number, createWorker?: () => Worker,
 *   onProgress?: (progress: Progress) => void, mayReload?: () => boolean }} [options]
 * @returns {Run<R>}
 */
export function runInWorker(
  request,
  {
    capMs = RUN_TIME_CAP_MS,
    startLimitMs = START_LIMIT_MS,
    createWorker = createSupervisor,
    onProgress = () => {},
    mayReload = () => true,
  } = {},
) {
  const id = nextId++;
  /** @type {(answer: Ending) => void} */
  let finish = () => {};
  /** @type {ReturnType<typeof connect> | null} */
  let supervisor = null;
  /** @type {Promise<RunAnswer>} */
  const result = new Promise((resolve) => {
    let timer = 0;
    let done = false;
    finish = (answer) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      supervisor?.pending.delete(id);
      if (COLD && supervisor) {
        supervisor.worker.terminate();
        if (connection === supervisor) connection = null;
      }
      if (answer.type === 'error' && answer.kind === LOAD_ERROR)
        afterRepair({ elapsedMs: 0, ...answer }, mayReload).then(resolve);
      else resolve({ elapsedMs: 0, ...answer });
    };
    try {
      supervisor = connect(createWorker);
      if (COLD) connection = null;
    } catch (error) {
      finish({ type: 'error', kind: LOAD_ERROR, message: `The self-check could not start (none of your code ran): ${error}` }); // prettier-ignore
      return;
    }
    supervisor.pending.set(id, { finish, onProgress, request, capMs });
    const started = supervisor;
    timer = setTimeout(
      () => {
        // A supervisor that gives no answer at all has died: the next run starts another.
        if (connection === started) connection = null;
        started.worker.terminate();
        finish({ type: 'error', kind: 'internal', message: 'The self-check did not answer. Try again.' }); // prettier-ignore
      },
      startLimitMs + capMs + PAGE_MARGIN_MS,
    );
    supervisor.worker.postMessage({ type: 'run', id, request, capMs, startLimitMs });
  });
  return {
    // The supervisor's answer is read by readAnswer for this request (see connect).
    result: /** @type {Promise<RunAnswerTo<R>>} */ (result),
    cancel: () => {
      supervisor?.worker.postMessage({ type: 'cancel', id });
      finish({ type: 'cancelled', message: 'Cancelled.' });
    },
  };
}
