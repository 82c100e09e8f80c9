/**
 * The self-check worker: the only place a student's code runs, in the engine of engine.js
 * (QuickJS in WebAssembly: no browser in it, its own memory and stack limits, an interrupt
 * that stops a call that does not return). It is started by the supervisor
 * (src/selfcheck/supervisor.js) and serves request after request, each in a fresh runtime of
 * its engine, for as long as it says it is whole (`reusable`); the supervisor terminates it
 * when it falls silent, which bounds what the interrupt cannot (a builtin filling a large
 * array in one step), and after a stop. Messages (docs/ARCHITECTURE.md, "The self-check worker
 * protocol"):
 *   worker → supervisor  { type: 'ready' } once the engine is loaded;
 *                        { type: 'progress', stage, fn?, calls } at most every
 *                        PROGRESS_INTERVAL_MS while the student's code runs (stage 'define',
 *                        then 'call': `calls` returned so far, `fn` the last one called);
 *   supervisor → worker  { request, capMs }: one request, answered by answerRequest
 *                        (respond.js), stopped after `capMs` in all;
 *   worker → supervisor  the answer, { type: 'timeout', reason, running } when the engine
 *                        stopped their code (`running`: { stage: 'define' } or { stage: 'call',
 *                        fn, call, input }, the call that had not returned), or
 *                        { type: 'error', kind, fn?, message }, each with `reusable`;
 *                        { type: 'error', kind: 'load', message } when its engine did not load.
 * Their code's values reach this worker only as plain data (engine.js); the page checks the
 * answer again (protocol.js) before it shows anything.
 */
/// <reference types="vite/client" />
import wasmLocation from '@jitl/quickjs-wasmfile-release-sync/wasm?url';
import { clip } from './bridge.js';
import { compileEngine, loadEngine } from './engine.js';
import { loadFailureMessage } from './loadFailure.js';
import { answerRequest } from './respond.js';

/**
 * Largest WebAssembly memory of the engine after which the worker is replaced rather than
 * kept for the next run, in bytes: its memory never shrinks, and a careful solution's largest
 * run (Animate at 32 × 8) leaves it at its first size.
 */
const REUSE_MEMORY_BYTES = 64 * 2 ** 20;

/** @type {(message: unknown, transfer?: Transferable[]) => void} */
const post = /** @type {{ postMessage: (message: unknown, transfer?: Transferable[]) => void }} */ (
  /** @type {unknown} */ (self)
).postMessage.bind(self); // a worker's postMessage

/** @type {Promise<Awaited<ReturnType<typeof loadEngine>> | null> | null} The engine, once the supervisor's first message says how to load it (startEngine). */
let engine = null;

self.addEventListener('message', async (event) => {
  const data = event.data ?? {};
  if (data.type === 'engine') {
    if (!engine) startEngine(data.module);
    return;
  }
  if (!engine || !data.request) return;
  const loaded = await engine;
  if (!loaded) return;
  const [message, transfer, whole] = answerRequest(loaded, data, {
    post,
    log: (text) => console.log(`Your code logged: ${text}`),
  });
  // Whole: the run ended with an answer or the student's own error, its engine freed, and
  // the engine's memory not grown past what a careful solution needs.
  const reusable = whole && loaded.wasmMemory.buffer.byteLength <= REUSE_MEMORY_BYTES;
  post({ ...message, reusable }, transfer);
});

/**
 * Loads the engine from `module`, the WebAssembly.Module an earlier worker compiled (the
 * page keeps it: V8 shares its compiled and optimised code between workers, so the student's
 * code does not run in freshly compiled code at every request), or compiles the .wasm file
 * Vite gives a URL among the page's assets, and hands the module to the page for next time.
 * @param {unknown} module
 */
function startEngine(module) {
  const compiled = module instanceof WebAssembly.Module ? Promise.resolve(module) : null;
  engine = (compiled ?? compileEngine(wasmLocation)).then((wasmModule) => {
    if (!compiled) post({ type: 'engine', module: wasmModule });
    return loadEngine({ wasmModule });
  });
  engine = engine.then(
    (loaded) => {
      post({ type: 'ready' });
      return loaded;
    },
    async (error) => {
      // Its file not fetched (offline, or gone after an update), or not compiled (a content
      // security policy without 'wasm-unsafe-eval'): none of the student's code has run.
      const fetched = !(error instanceof TypeError) && !/ answered \d+$/.test(String(error?.message)); // prettier-ignore
      const message = fetched
        ? `The self-check could not start (none of your code ran): the engine for your code did not load: ${clip(String(error), 200)}`
        : await loadFailureMessage(wasmLocation);
      post({ type: 'error', kind: 'load', message });
      return null;
    },
  );
}
