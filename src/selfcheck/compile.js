/**
 * Turning the text a student typed into their functions. Their code is evaluated in the engine
 * of engine.js (QuickJS in WebAssembly, with its own memory, stack and time limits); what this
 * returns are the page's functions that call into it and receive plain data.
 */
import { StudentCodeError } from './bridge.js';
import { startStudentCode } from './engine.js';
/**
 * @typedef {((...args: unknown[]) => unknown) & {
 *   watch?: (...args: unknown[]) => { value: unknown, args?: unknown[] },
 *   each?: (argsList: unknown[][]) => unknown[],
 *   eachPacked?: (numbers: Float64Array, width: 3 | 9) => unknown[],
 *   times?: (args: unknown[], levels: number) => { value: unknown, level: number } }} StudentFunction
 *   a compiled function of a student's code: plain calls, and `watch` (with its arguments
 *   after the call), `each` (many calls in one trip into the engine) and, for a subdivide
 *   function, `times` (its passes in one trip, engine.js)
 */
import { MAX_SOURCE_LENGTH } from '../state/limits.js';
import { browserNote, kindOfThrown, StudentThrew } from './thrown.js';

/** The functions a student's code must define, by the assignment's names. */
export const REQUIRED_FUNCTIONS = Object.freeze(['phiToR', 'RTophi']);

/** The functions a student may define as well (checked when written; see subdivideChecks.js). */
export const OPTIONAL_FUNCTIONS = Object.freeze([
  'subdivide',
  'subdivideLinear',
  'subdivideDirect',
]);

const NAMES = [...REQUIRED_FUNCTIONS, ...OPTIONAL_FUNCTIONS];

/**
 * Returns the StudentCodeError of code that did not parse or threw while it was defined.
 * @param {import('./thrown.js').StudentThrew} error
 * @param {string} source
 */
function definingError(error, source) {
  const where = error.line ? ` (line ${error.line})` : '';
  if (error.phase === 'parse') {
    const hint = /\bfloat\b|\[\]\s*\w+\s*\(/.test(source)
      ? ' This is JavaScript, not Processing: write `function phiToR(phi) { … }` without types.'
      : '';
    return new StudentCodeError(`Your code does not parse: ${error.text}${where}.${hint}`, {
      kind: 'compile',
    });
  }
  const kind = kindOfThrown(error.text);
  const what = {
    memory: 'Your code ran out of memory while it was being defined',
    recursion: 'Your code called a function without end while it was being defined',
    threw: 'Your code threw while it was being defined',
  }[kind];
  return new StudentCodeError(`${what}: ${error.text}${where}${browserNote(error.text)}`, {
    kind: kind === 'threw' ? 'compile' : kind,
  });
}

/**
 * Evaluates a student's source (in strict mode) in `engine` (loadEngine() of engine.js) and
 * returns `{ phiToR, RTophi, subdivide?, subdivideLinear?, subdivideDirect?, dispose }`: each
 * a function of plain data returning plain data (arrays, numbers, a StudentValue for anything
 * else), with `watch(...args)` → `{ value, args? }` (the arguments after the call, when it
 * changed them) and `each(argsList)` → the values of one call for each entry, in one trip. A call throws a StudentThrew for what their code threw, Interrupted at the
 * deadline. Throws a StudentCodeError with a message for code that does not parse, throws
 * while it is defined, or lacks a required function. `options`: `{ deadline, onConsole }`
 * (see startStudentCode).
 * @param {string} source
 * @param {import('quickjs-emscripten-core').QuickJSWASMModule} engine
 */
export function compileStudentCode(source, engine, options = {}) {
  if (typeof source !== 'string') {
    throw new StudentCodeError('The code must be text.', { kind: 'compile' });
  }
  if (source.length > MAX_SOURCE_LENGTH) {
    throw new StudentCodeError(`The code is longer than ${MAX_SOURCE_LENGTH} characters.`, {
      kind: 'compile',
    });
  }
  let code;
  try {
    code = startStudentCode(engine, source, NAMES, options);
  } catch (error) {
    throw error instanceof StudentThrew ? definingError(error, source) : error;
  }
  const missing = REQUIRED_FUNCTIONS.filter((name) => !code.found[name]);
  if (missing.length > 0) {
    code.dispose();
    throw new StudentCodeError(
      `Define ${missing.map((name) => `function ${name}(…)`).join(' and ')}: the check calls them by these names.`,
      { kind: 'compile' },
    );
  }
  /** @type {Record<string, StudentFunction>} */
  const functions = { dispose: code.dispose };
  for (const name of NAMES) {
    if (!code.found[name]) continue;
    const frames = OPTIONAL_FUNCTIONS.includes(name);
    /** @type {StudentFunction} */
    const fn = (/** @type {unknown[]} */ ...args) => code.call(name, args, { frames }).value;
    fn.watch = (/** @type {unknown[]} */ ...args) => code.call(name, args, { watch: true, frames });
    fn.each = (/** @type {unknown[][]} */ argsList) => code.each(name, argsList);
    fn.eachPacked = (/** @type {Float64Array} */ numbers, /** @type {3 | 9} */ width) =>
      code.eachPacked(name, numbers, width);
    if (frames) {
      fn.times = (/** @type {unknown[]} */ args, /** @type {number} */ levels) =>
        code.times(name, args, levels);
    }
    functions[name] = fn;
  }
  return functions;
}
