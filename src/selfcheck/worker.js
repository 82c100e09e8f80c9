/**
 * The self-check worker: the only place a student's code runs. One worker serves one request
 * and is then terminated by the page (src/selfcheck/client.js), which also stops it after the
 * time limit. Requests:
 *   { type: 'check', source }                        → { type: 'checks', rows, subdivideRows }
 *   { type: 'animate', source, keyframes, levels, closed, schemes }
 *                                                    → { type: 'paths', paths: { [scheme]: { frames, deviation, frame } } }
 * Any failure of the student's code answers { type: 'error', kind, fn, message }.
 */
import { densify } from '../math/path.js';
import { StudentCodeError, wrapStudentFunctions } from './bridge.js';
import { runChecks } from './checks.js';
import { compileStudentCode, sourceLineOf } from './compile.js';
import { lockDown } from './lockdown.js';
import { densifyWith, largestDeviation, STUDENT_SCHEMES } from './studentPath.js';
import { packFrames } from './frames.js';
// subdivide: the student's subdivide functions (issue 11)
import { wrapStudentSubdivides } from './subdivideBridge.js';
import { runSubdivideChecks } from './subdivideChecks.js';
import { addStudentSubdividePaths, subdivideReferencePaths } from './subdividePaths.js';

const post = self.postMessage.bind(self);
let served = false;

self.addEventListener('message', (event) => {
  if (served) return;
  served = true;
  post(...answer(event.data));
});
post({ type: 'ready' });

/** Returns the postMessage arguments [message, transfer] for one request. */
function answer(request) {
  // The reference frames are computed before the lockdown, with nothing of the student's.
  let reference = null;
  try {
    if (request?.type === 'animate') reference = referencePaths(request);
    if (request?.type === 'animate') Object.assign(reference, subdivideReferencePaths(request));
    const makeFunction = lockDown(self);
    const compiled = compileStudentCode(request?.source, makeFunction);
    const student = wrapStudentFunctions(compiled, { locate: sourceLineOf });
    const subdivides = wrapStudentSubdivides(compiled, { locate: sourceLineOf });
    if (request.type === 'check') {
      const subdivideRows = runSubdivideChecks(student, subdivides);
      return [{ type: 'checks', rows: runChecks(student), subdivideRows }, []];
    }
    if (request.type === 'animate') {
      const paths = animate(request, student, reference);
      return addStudentSubdividePaths(paths, request, subdivides, reference);
    }
    return [{ type: 'error', kind: 'internal', message: `unknown request ${request?.type}` }, []];
  } catch (error) {
    if (error instanceof StudentCodeError) {
      return [{ type: 'error', kind: error.kind, fn: error.fn, message: error.message }, []];
    }
    // A student's code can throw outside the wrapped calls (e.g. freezing broke it); report it.
    const message = error instanceof Error ? `${error.name}: ${error.message}` : String(error);
    return [{ type: 'error', kind: 'internal', message }, []];
  }
}

function schemesOf(request) {
  return (request.schemes ?? Object.keys(STUDENT_SCHEMES)).filter((s) => s in STUDENT_SCHEMES);
}

function referencePaths(request) {
  const reference = {};
  for (const scheme of schemesOf(request)) {
    reference[scheme] = densify(request.keyframes, {
      scheme,
      levels: request.levels,
      closed: request.closed,
    });
  }
  return reference;
}

function animate(request, student, reference) {
  const paths = {};
  const transfer = [];
  for (const scheme of schemesOf(request)) {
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
    paths[scheme] = { frames: packed, ...largestDeviation(frames, reference[scheme]) };
  }
  return [{ type: 'paths', paths }, transfer];
}
