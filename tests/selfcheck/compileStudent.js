// Compiles a student source from students.js into page-layout functions, as the worker does:
// in the engine (QuickJS in WebAssembly), loaded once for the test file.
import { wrapStudentFunctions } from '../../src/selfcheck/bridge.js';
import { compileStudentCode } from '../../src/selfcheck/compile.js';
import { loadEngine } from '../../src/selfcheck/engine.js';

/** The engine, loaded once for each test file that imports this. */
export const engine = await loadEngine();

/** Returns the student's own functions of `source`, compiled in the engine (see compile.js). */
export function compileStudent(source, options) {
  return compileStudentCode(source, engine, options);
}

/** Returns the wrapped { phiToR, RToPhi } of a student's source. */
export function studentFrom(source) {
  return wrapStudentFunctions(compileStudent(source));
}
