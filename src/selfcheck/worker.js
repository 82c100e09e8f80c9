/**
 * The self-check worker: the only place a student's code runs, in the engine of engine.js
 * (QuickJS in WebAssembly: no browser in it, its own memory and stack limits, an interrupt
 * that stops a call that does not return). It is started by the supervisor
 * (src/selfcheck/supervisor.js), serves one request and is then terminated; the supervisor
 * also stops it when it falls silent, which bounds what the interrupt cannot (a builtin
 * filling a large array in one step). Messages (docs/ARCHITECTURE.md, "The self-check worker
 * protocol"):
 *   worker → supervisor  { type: 'ready' } once the engine is loaded;
 *                        { type: 'progress', stage, fn?, calls } at most every
 *                        PROGRESS_INTERVAL_MS while the student's code runs (stage 'define',
 *                        then 'call': `calls` returned so far, `fn` the last one called);
 *   supervisor → worker  { request, capMs }: one request, handled by HANDLERS[request.type]
 *                        (a check also grades the student's subdivide functions,
 *                        subdivideChecks.js), stopped after `capMs` in all;
 *   worker → supervisor  the answer, { type: 'timeout', reason, running } when the engine
 *                        stopped their code (`running`: { stage: 'define' } or { stage: 'call',
 *                        fn, call, input }, the call that had not returned), or
 *                        { type: 'error', kind, fn?, message }.
 * Their code's values reach this worker only as plain data (engine.js); the page checks the
 * answer again (protocol.js) before it shows anything.
 */
/// <reference types="vite/client" />
import wasmLocation from '@jitl/quickjs-wasmfile-release-sync/wasm?url';
import { clip, StudentCodeError, wrapStudentFunctions } from './bridge.js';
import { rowFacts, runChecks } from './checks.js';
import { compileStudentCode } from './compile.js';
import { compileEngine, loadEngine } from './engine.js';
import { packFrames } from './frames.js';
import { densifyWith, STUDENT_SCHEMES } from './studentPath.js';
import { wrapStudentSubdivides } from './subdivideBridge.js';
import { runSubdivideChecks } from './subdivideChecks.js';
import { addStudentSubdividePaths } from './subdividePaths.js';
import { Interrupted } from './thrown.js';
import { PROGRESS_INTERVAL_MS } from '../state/limits.js';

/** @type {(message: unknown, transfer?: Transferable[]) => void} */
const post = /** @type {any} */ (self).postMessage.bind(self); // a worker's postMessage
let served = false;

/**
 * What each request type computes with the student's wrapped functions, `student` ({ phiToR,
 * RToPhi } on the page's layout, see bridge.js). Each returns `[message, transfer]`. A new
 * kind of check adds its handler here and its answer's validation in protocol.js.
 */
/**
 * @typedef {(request: any, student: Required<import('../math/path.js').Conversions>,
 *   subdivides: ReturnType<typeof wrapStudentSubdivides>) => [object, Transferable[]]} Handler
 */
/** @type {Readonly<Record<string, Handler>>} */
const HANDLERS = Object.freeze({
  check: (request, student, subdivides) => [
    {
      type: 'checks',
      rows: runChecks(student).map(rowFacts),
      subdivideRows: runSubdivideChecks(student, subdivides),
    },
    [],
  ],
  animate: (request, student, subdivides) =>
    addStudentSubdividePaths(animate(request, student), request, subdivides),
});

/** @type {Promise<any> | null} The engine, once the supervisor's first message says how to load it (startEngine). */
let engine = null;

self.addEventListener('message', async (event) => {
  const data = event.data ?? {};
  if (data.type === 'engine') {
    if (!engine) startEngine(data.module);
    return;
  }
  if (served || !engine) return;
  served = true;
  const [message, transfer] = answer(await engine, data);
  post(message, transfer);
});

/**
 * Loads the engine from `module`, the WebAssembly.Module an earlier worker compiled (the
 * page keeps it: V8 shares its compiled and optimised code between workers, so the student's
 * code does not run in freshly compiled code at every request), or compiles the .wasm file
 * Vite gives a URL among the page's assets, and hands the module to the page for next time.
 * @param {any} module
 */
function startEngine(module) {
  const compiled = module instanceof WebAssembly.Module ? Promise.resolve(module) : null;
  engine = (compiled ?? compileEngine(wasmLocation)).then((wasmModule) => {
    if (!compiled) post({ type: 'engine', module: wasmModule });
    return loadEngine({ wasmModule });
  });
  engine.then(
    () => post({ type: 'ready' }),
    (error) => {
      served = true;
      post({ type: 'error', kind: 'internal', message: `The engine for your code did not load: ${clip(String(error), 200)}` }); // prettier-ignore
    },
  );
}

/**
 * The input of the call an Interrupted names, as the page's message shows it: φ, R
 * column-major (the page's layout), or the count of frames a subdivide function was given.
 * @param {Interrupted} error
 */
function runningOf(error) {
  if (!error.fn) return { stage: 'define' };
  const [first] = /** @type {any[]} */ (error.args ?? []);
  /** @type {unknown} */
  let input = null;
  if (error.fn === 'phiToR' && Array.isArray(first)) input = first.slice(0, 3);
  if (error.fn === 'RTophi' && Array.isArray(first)) {
    input = [0, 1, 2].flatMap((col) => [0, 1, 2].map((row) => first[row]?.[col]));
  }
  if (!input && Array.isArray(first)) input = { frames: first.length };
  return { stage: 'call', fn: error.fn, call: error.call, input };
}

/**
 * Returns the postMessage arguments [message, transfer] for one request.
 * @param {any} engine
 * @param {{ request: any, capMs: number }} message
 * @returns {[object, Transferable[]]}
 */
function answer(engine, { request, capMs }) {
  const handler = Object.hasOwn(HANDLERS, request?.type) ? HANDLERS[request.type] : null;
  if (!handler) {
    return [{ type: 'error', kind: 'internal', message: `unknown request ${request?.type}` }, []];
  }
  const progress = { type: 'progress', stage: 'define', fn: '', calls: 0 };
  let reported = 0;
  // At most one report every PROGRESS_INTERVAL_MS: the supervisor needs only to hear that
  // the worker is alive, and the page a count to show.
  const report = () => {
    const now = performance.now();
    if (now - reported < PROGRESS_INTERVAL_MS) return;
    reported = now;
    post(progress);
  };
  try {
    report();
    const compiled = compileStudentCode(request.source, engine, {
      deadline: performance.now() + capMs,
      onConsole: (/** @type {string} */ text) => console.log(`Your code logged: ${text}`),
      onPoll: report,
    });
    progress.stage = 'call';
    const subdivides = wrapStudentSubdivides(compiled);
    const student = wrapStudentFunctions(/** @type {any} */ (compiled), {
      onCall(fn, input, count = 1) {
        progress.fn = fn;
        progress.calls += count;
        report();
      },
    });
    return handler(request, student, subdivides);
  } catch (error) {
    if (error instanceof Interrupted) {
      return [{ type: 'timeout', reason: error.reason, running: runningOf(error) }, []];
    }
    if (error instanceof StudentCodeError) {
      return [
        { type: 'error', kind: error.kind, fn: error.fn, message: clip(error.message, 600) },
        [],
      ];
    }
    if (error instanceof RangeError && /Maximum call stack size/.test(error.message)) {
      // The browser's stack ran out under the engine's frames before the engine's own limit.
      const message = `Your code called a function without end${progress.stage === 'define' ? ' while it was being defined' : ''}: the stack ran out. Look for a call that never reaches a case that returns.`; // prettier-ignore
      return [{ type: 'error', kind: 'recursion', message }, []];
    }
    return [{ type: 'error', kind: 'internal', message: clip(String(error), 300) }, []];
  }
}

/**
 * The page's φ-scheme paths of the request's keyframes made with the student's conversions.
 * @param {any} request
 * @param {import('../math/path.js').Conversions} student
 * @returns {[object, Transferable[]]}
 */
function animate(request, student) {
  /** @type {Record<string, ReturnType<typeof packFrames>>} */
  const paths = {};
  /** @type {Transferable[]} */
  const transfer = [];
  for (const scheme of request.schemes) {
    if (!Object.hasOwn(STUDENT_SCHEMES, scheme)) continue;
    let frames;
    try {
      frames = densifyWith(
        request.keyframes,
        { scheme, levels: request.levels, closed: request.closed },
        student,
      );
    } catch (error) {
      if (error instanceof StudentCodeError)
        error.message += ` (while computing the ${scheme} path)`;
      throw error;
    }
    const packed = packFrames(frames);
    transfer.push(packed.positions.buffer, packed.rotations.buffer);
    paths[scheme] = packed;
  }
  return [{ type: 'paths', paths }, transfer];
}
