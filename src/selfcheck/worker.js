/**
 * The self-check worker: the only place a student's code runs. It is started by the
 * supervisor (src/selfcheck/supervisor.js), serves one request and is then terminated; the
 * supervisor also stops it after the time limit. Messages (docs/ARCHITECTURE.md, "The
 * self-check worker protocol"):
 *   worker → supervisor  { type: 'ready' } once loaded;
 *                        { type: 'progress', stage: 'define' } before the student's code runs;
 *                        { type: 'progress', stage: 'call', fn, call, input } before each call
 *                        of a student's function (so a call that never returns can be named);
 *   supervisor → worker  one request, handled by HANDLERS[request.type] (a check also
 *                        grades the student's subdivide functions, subdivideChecks.js);
 *   worker → supervisor  the answer, or { type: 'error', kind, fn?, message }.
 * Everything the answer is built with is captured or frozen before the student's code runs
 * (lockdown.js); the page checks the answer again (protocol.js) before it shows anything.
 */
import { clip, describeThrown, StudentCodeError, wrapStudentFunctions } from './bridge.js';
import { rowFacts, runChecks } from './checks.js';
import { compileStudentCode, sourceLineOf } from './compile.js';
import { packFrames } from './frames.js';
import { lockDown } from './lockdown.js';
import { densifyWith, STUDENT_SCHEMES } from './studentPath.js';
import { wrapStudentSubdivides } from './subdivideBridge.js';
import { runSubdivideChecks } from './subdivideChecks.js';
import { addStudentSubdividePaths } from './subdividePaths.js';

const post = self.postMessage.bind(self);
let served = false;

/**
 * What each request type computes with the student's wrapped functions, `student` ({ phiToR,
 * RToPhi } on the page's layout, see bridge.js). Each returns `[message, transfer]`. A new
 * kind of check adds its handler here and its answer's validation in protocol.js.
 */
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

self.addEventListener('message', (event) => {
  if (served) return;
  served = true;
  const [message, transfer] = answer(event.data);
  post(message, transfer);
});
// A student's code may leave rejected promises behind; each would be a console message.
self.addEventListener('unhandledrejection', (event) => event.preventDefault());
post({ type: 'ready' });

/** Returns the postMessage arguments [message, transfer] for one request. */
function answer(request) {
  const handler = Object.hasOwn(HANDLERS, request?.type) ? HANDLERS[request.type] : null;
  if (!handler) {
    return [{ type: 'error', kind: 'internal', message: `unknown request ${request?.type}` }, []];
  }
  try {
    const makeFunction = lockDown(self);
    post({ type: 'progress', stage: 'define' });
    const calls = { phiToR: 0, RTophi: 0 };
    const compiled = compileStudentCode(request.source, makeFunction);
    const subdivides = wrapStudentSubdivides(compiled, { locate: sourceLineOf });
    const student = wrapStudentFunctions(compiled, {
      locate: sourceLineOf,
      onCall(fn, input) {
        calls[fn]++;
        post({ type: 'progress', stage: 'call', fn, call: calls[fn], input: Array.from(input) });
      },
    });
    return handler(request, student, subdivides);
  } catch (error) {
    if (error instanceof StudentCodeError) {
      return [
        { type: 'error', kind: error.kind, fn: error.fn, message: clip(error.message, 600) },
        [],
      ];
    }
    // A student's code can throw outside the wrapped calls (e.g. freezing broke it); report it.
    return [{ type: 'error', kind: 'internal', message: describeThrown(error).text }, []];
  }
}

function animate(request, student) {
  const paths = {};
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
