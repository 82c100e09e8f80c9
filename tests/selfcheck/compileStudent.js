// Compiles a student source from students.js into page-layout functions, as the worker does.
import { wrapStudentFunctions } from '../../src/selfcheck/bridge.js';
import { compileStudentCode, sourceLineOf } from '../../src/selfcheck/compile.js';

/** Returns the wrapped { phiToR, RToPhi } of a student's source. */
export function studentFrom(source) {
  return wrapStudentFunctions(compileStudentCode(source), { locate: sourceLineOf });
}
