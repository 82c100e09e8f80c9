/**
 * The self-check worker: the only place a student's code runs, in the engine of engine.js
 * (QuickJS in WebAssembly: no browser in it, its own memory and stack limits, an interrupt at
 * the deadline). It is started by the supervisor (src/selfcheck/supervisor.js), serves one
 * request and is then terminated; the supervisor also stops it after the time limit, which
 * bounds what the interrupt cannot (a builtin filling a large array in one step). Messages
 * (docs/ARCHITECTURE.md, "The self-check worker protocol"):
 *   worker → supervisor  { type: 'ready' } once the engine is loaded;
 *                        { type: 'progress', stage: 'define' } before the student's code runs;
 *                        { type: 'progress', stage: 'call', fn, call, input } before each call
 *                        of a student's function (so a call that never returns can be named);
 *   supervisor → worker  { request, timeLimitMs }: one request, handled by
 *                        HANDLERS[request.type] (a check also grades the student's subdivide
 *                        functions, subdivideChecks.js);
 *   worker → supervisor  the answer, { type: 'timeout', running } when the engine reached the
 *                        deadline, or { type: 'error', kind, fn?, message }.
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
 * Returns the postMessage arguments [message, transfer] for one request.
 * @param {any} engine
 * @param {{ request: any, timeLimitMs: number }} message
 * @returns {[object, Transferable[]]}
 */
function answer(engine, { request, timeLimitMs }) {
  const handler = Object.hasOwn(HANDLERS, request?.type) ? HANDLERS[request.type] : null;
  if (!handler) {
    return [{ type: 'error', kind: 'internal', message: `unknown request ${request?.type}` }, []];
  }
  /** @type {{ type: string, stage: string, fn?: string, call?: number, input?: number[] }} */
  let running = { type: 'progress', stage: 'define' };
  try {
    post(running);
    /** @type {Record<string, number>} */
    const calls = { phiToR: 0, RTophi: 0 };
    const compiled = compileStudentCode(request.source, engine, {
      deadline: performance.now() + timeLimitMs,
      onConsole: (/** @type {string} */ text) => console.log(`Your code logged: ${text}`),
    });
    const subdivides = wrapStudentSubdivides(compiled);
    const student = wrapStudentFunctions(/** @type {any} */ (compiled), {
      // A list of calls (Animate's paths) is named by its first.
      onCall(fn, input, count = 1) {
        calls[fn]++;
        running = { type: 'progress', stage: 'call', fn, call: calls[fn], input: Array.from(/** @type {ArrayLike<number>} */ (input)) }; // prettier-ignore
        post(running);
        calls[fn] += count - 1;
      },
    });
    return handler(request, student, subdivides);
  } catch (error) {
    if (error instanceof Interrupted) return [{ type: 'timeout', running }, []];
    if (error instanceof StudentCodeError) {
      return [
        { type: 'error', kind: error.kind, fn: error.fn, message: clip(error.message, 600) },
        [],
      ];
    }
    if (error instanceof RangeError && /Maximum call stack size/.test(error.message)) {
      // The browser's stack ran out under the engine's frames before the engine's own limit.
      const message = `Your code called a function without end${running.stage === 'define' ? ' while it was being defined' : ''}: the stack ran out. Look for a call that never reaches a case that returns.`; // prettier-ignore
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
