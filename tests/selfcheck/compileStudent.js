// Compiles a student source from students.js into page-layout functions, as the worker does:
// in the engine (QuickJS in WebAssembly), a fresh instance of it for each test.
import { beforeEach } from 'vitest';
import { wrapStudentFunctions } from '../../src/selfcheck/bridge.js';
import { compileStudentCode } from '../../src/selfcheck/compile.js';
import { loadEngine } from '../../src/selfcheck/engine.js';

/**
 * The engine of the running test: a new instance before each one (about 10 ms), so that no
 * test runs in an engine another test's code has used (a failed teardown could leave it
 * broken). Sources compiled while a file's tests are collected use the first.
 */
export let engine = await loadEngine();
beforeEach(async () => {
  engine = await loadEngine();
});

/** Returns the student's own functions of `source`, compiled in the engine (see compile.js). */
export function compileStudent(source, options) {
  return compileStudentCode(source, engine, options);
}

/** Returns the wrapped { phiToR, RToPhi } of a student's source. */
export function studentFrom(source) {
  return wrapStudentFunctions(compileStudent(source));
}
