/**
 * Turning the text a student typed into two functions. This is where student code is
 * evaluated, so it is only ever called inside the self-check worker (src/selfcheck/worker.js),
 * after the worker has locked itself down (src/selfcheck/lockdown.js).
 */
import { describeThrown, StudentCodeError } from './bridge.js';
import { MAX_SOURCE_LENGTH } from '../math/limits.js';

/** The functions a student's code must define, by the assignment's names. */
export const REQUIRED_FUNCTIONS = Object.freeze(['phiToR', 'RTophi']);

/** The functions a student may define as well (checked when written; see subdivideChecks.js). */
export const OPTIONAL_FUNCTIONS = Object.freeze([
  'subdivide',
  'subdivideLinear',
  'subdivideDirect',
]);

/** Longest code accepted, in characters (the reason is in src/math/limits.js). */
export { MAX_SOURCE_LENGTH };

/** Lines the Function constructor and our "use strict" put before the student's first line. */
const LINES_BEFORE_SOURCE = 3;

/**
 * Returns the line of the student's source where `error` was thrown (1-based), read from
 * V8's stack ("<anonymous>:line:column" for code made by the Function constructor), or null.
 */
export function sourceLineOf(error) {
  const match = /<anonymous>:(\d+):\d+/.exec(String(error?.stack ?? ''));
  if (!match) return null;
  const line = Number(match[1]) - LINES_BEFORE_SOURCE;
  return line >= 1 ? line : null;
}

/**
 * Returns a message when the source contains the word `import` anywhere (code, comment or
 * string), or null. Dynamic `import(…)` is syntax, not a global, so the lockdown cannot
 * remove it, and the worker has no Content Security Policy to stop what it loads; a search
 * for the keyword in the tokens would have to agree with the engine's own parser on every
 * comment and regular expression (`import/**\/(…)`, `import //⏎(…)`). A keyword cannot be
 * written with escapes (`\u0069mport` is a SyntaxError) and code generation is gone once the
 * worker is locked down, so refusing the bare word anywhere is a check that cannot be fooled.
 */
export function forbiddenSyntax(source) {
  if (/\bimport\b/.test(source)) {
    return (
      'The word `import` cannot be used in the self-check, not even in a comment or a string: ' +
      'your code may not load other code. phiToR and RTophi need only Math.'
    );
  }
  return null;
}

/**
 * Compiles a student's source, in strict mode, into `{ phiToR, RTophi }` (their own
 * functions, taking and returning arrays of rows). Throws a StudentCodeError with a message
 * for a syntax error, code that throws while it is defined, or a missing function.
 * `makeFunction` is the Function constructor (passed in so the worker can keep it after
 * removing it from the global scope).
 */
export function compileStudentCode(source, makeFunction = Function) {
  if (typeof source !== 'string') {
    throw new StudentCodeError('The code must be text.', { kind: 'compile' });
  }
  if (source.length > MAX_SOURCE_LENGTH) {
    throw new StudentCodeError(`The code is longer than ${MAX_SOURCE_LENGTH} characters.`, {
      kind: 'compile',
    });
  }
  const forbidden = forbiddenSyntax(source);
  if (forbidden) throw new StudentCodeError(forbidden, { kind: 'compile' });
  let factory;
  try {
    factory = makeFunction(
      `"use strict";\n${source}\n;return {` +
        [...REQUIRED_FUNCTIONS, ...OPTIONAL_FUNCTIONS]
          .map((name) => `${name}: typeof ${name} === 'function' ? ${name} : undefined`)
          .join(', ') +
        '};',
    );
  } catch (error) {
    const hint = /\bfloat\b|\[\]\s*\w+\s*\(/.test(source)
      ? ' This is JavaScript, not Processing: write `function phiToR(phi) { … }` without types.'
      : '';
    throw new StudentCodeError(`Your code does not parse: ${describeThrown(error).text}.${hint}`, {
      kind: 'compile',
    });
  }
  let functions;
  try {
    functions = factory();
  } catch (error) {
    if (error instanceof StudentCodeError) {
      throw new StudentCodeError(`Your code threw while it was being defined: ${error.message}`, {
        kind: error.kind,
      });
    }
    const { kind, text } = describeThrown(error);
    const line = sourceLineOf(error);
    const where = line ? ` (line ${line})` : '';
    const what = {
      memory: 'Your code ran out of memory while it was being defined',
      recursion: 'Your code called a function without end while it was being defined',
      threw: 'Your code threw while it was being defined',
    }[kind];
    throw new StudentCodeError(`${what}: ${text}${where}`, {
      kind: kind === 'threw' ? 'compile' : kind,
    });
  }
  const missing = REQUIRED_FUNCTIONS.filter((name) => typeof functions[name] !== 'function');
  if (missing.length > 0) {
    throw new StudentCodeError(
      `Define ${missing.map((name) => `function ${name}(…)`).join(' and ')}: the check calls them by these names.`,
      { kind: 'compile' },
    );
  }
  return functions;
}
