/**
 * The bridge between a student's functions and the page's math.
 *
 * The assignment's Processing signatures work on arrays of rows: `float[][] phiToR(float[] phi)`
 * and `float[] RTophi(float[][] R)`, with R[i][j] the entry in row i, column j. The page's math
 * (src/math/rotation.js) uses gl-matrix's column-major mat3, R[col * 3 + row]. The bridge
 * converts both ways and checks every value a student's function returns, so that a wrong
 * shape or a NaN becomes a clear message instead of garbage further down. The values it reads
 * are plain data the engine wrote out (engine.js): arrays, numbers, StudentValues.
 */
import { fromRows, toRows } from '../math/rotation.js';
/** @typedef {import('./compile.js').StudentFunction} StudentFunction */
import { browserNote, kindOfThrown, StudentThrew, StudentValue } from './thrown.js';

/** An error in what a student's function returned or threw, with the function's name. */
export class StudentCodeError extends Error {
  /**
   * @param {string} message what went wrong, in words for the student
   * @param {{ fn?: string, kind?: string }} [details] the function's name and the kind of fault
   */
  constructor(message, { fn, kind = 'output' } = {}) {
    super(message);
    this.fn = fn;
    this.kind = kind;
  }
}
// On the prototype, not assigned in the constructor: once the worker has frozen
// Error.prototype, assigning `name` to an instance would throw (its `name` is read-only there).
Object.defineProperty(StudentCodeError.prototype, 'name', { value: 'StudentCodeError' });

/** Longest text of a student's error kept in a message, in characters. */
export const MAX_ERROR_TEXT = 300;

/**
 * Returns `text` cut to `max` characters, with an ellipsis when it was longer.
 * @param {string} text
 */
export function clip(text, max = MAX_ERROR_TEXT) {
  const s = String(text);
  return s.length > max ? `${s.slice(0, max - 1)}…` : s;
}

/**
 * Returns a short description of a value's shape for messages ("2 rows", "a number").
 * @param {unknown} value
 */
export function describeShape(value) {
  if (value instanceof StudentValue) return value.describe();
  if (value === undefined) return 'undefined (did you forget `return`?)';
  if (value === null) return 'null';
  if (typeof value === 'number') return `the number ${value}`;
  if (ArrayBuffer.isView(value) || Array.isArray(value)) {
    return `an array of ${/** @type {ArrayLike<unknown>} */ (value).length}`;
  }
  return `a ${typeof value}`;
}

/**
 * @param {unknown} value
 * @returns {value is ArrayLike<unknown>}
 */
function isArrayLike(value) {
  return Array.isArray(value) || (ArrayBuffer.isView(value) && !(value instanceof DataView));
}

/**
 * Returns the column-major Float64Array(9) of a student's 3×3 array of rows, or throws a
 * StudentCodeError saying what is wrong with its shape or entries. NaN and ±Infinity are
 * reported as such (`kind: 'nan'`), since they are the usual symptom of a division by zero.
 * @param {unknown} rows
 */
export function rowsToMat3(rows, fn = 'phiToR') {
  if (!isArrayLike(rows) || rows.length !== 3) {
    throw new StudentCodeError(
      `${fn} must return 3 rows (an array of 3 arrays of 3 numbers), but returned ${describeShape(rows)}`,
      { fn, kind: 'shape' },
    );
  }
  for (let i = 0; i < 3; i++) {
    const row = rows[i];
    if (!isArrayLike(row) || row.length !== 3) {
      throw new StudentCodeError(
        `${fn} must return 3 rows of 3 numbers, but row ${i} is ${describeShape(row)}`,
        { fn, kind: 'shape' },
      );
    }
    for (let j = 0; j < 3; j++) {
      const v = row[j];
      if (typeof v !== 'number') {
        throw new StudentCodeError(
          `${fn} returned R[${i}][${j}] = ${describeShape(v)}, not a number`,
          {
            fn,
            kind: 'shape',
          },
        );
      }
      if (!Number.isFinite(v)) {
        throw new StudentCodeError(`${fn} returned R[${i}][${j}] = ${v}`, { fn, kind: 'nan' });
      }
    }
  }
  // Checked above: 3 rows of 3 finite numbers.
  return fromRows(/** @type {number[][]} */ (rows));
}

/**
 * Returns the Float64Array(3) of a student's φ, or throws a StudentCodeError on a bad one.
 * @param {unknown} phi a student's value
 * @param {string} [fn]
 */
export function toPhi(phi, fn = 'RTophi') {
  if (!isArrayLike(phi) || phi.length !== 3) {
    throw new StudentCodeError(`${fn} must return 3 numbers, but returned ${describeShape(phi)}`, {
      fn,
      kind: 'shape',
    });
  }
  const out = new Float64Array(3);
  for (let k = 0; k < 3; k++) {
    const v = phi[k];
    if (typeof v !== 'number') {
      throw new StudentCodeError(`${fn} returned phi[${k}] = ${describeShape(v)}, not a number`, {
        fn,
        kind: 'shape',
      });
    }
    if (!Number.isFinite(v)) {
      throw new StudentCodeError(`${fn} returned phi[${k}] = ${v}`, { fn, kind: 'nan' });
    }
    out[k] = v;
  }
  return out;
}

/** @type {Record<string, (name: string, text: string, where: string) => string>} */
const THROWN_AS = {
  memory: (name, text, where) =>
    `${name} ran out of memory: ${text}${where}. It asked for more memory than the self-check ` +
    'gives it; phiToR and RTophi need only a few small arrays.',
  recursion: (name, text, where) =>
    `${name} calls itself without end: ${text}${where}. Look for a call that never reaches a case ` +
    'that returns.',
  threw: (name, text, where) => `${name} threw ${text}${where}`,
};

/**
 * Returns the StudentCodeError, naming the function `name`, of what a call of a student's
 * function threw: a StudentThrew (their code threw, or the value it returned threw when it was
 * read) or a StudentCodeError of the bridge. Anything else (the time limit, a failure of the
 * engine) is returned as it is: it is not the student's to read.
 * @param {unknown} error
 * @param {string} name
 */
export function studentError(error, name) {
  if (error instanceof StudentCodeError) {
    return error.fn ? error : new StudentCodeError(`${name}: ${error.message}`, { fn: name, kind: error.kind }); // prettier-ignore
  }
  if (!(error instanceof StudentThrew)) return error;
  const text = clip(error.text);
  const where = error.line ? ` at line ${error.line}` : '';
  if (error.phase === 'read') {
    return new StudentCodeError(
      `${name} returned a value that threw ${text}${where} when the self-check read it`,
      { fn: name, kind: 'threw' },
    );
  }
  const kind = kindOfThrown(text);
  return new StudentCodeError(THROWN_AS[kind](name, text, where) + browserNote(text), {
    fn: name,
    kind,
  });
}

/**
 * @param {StudentFunction} fn
 * @param {string} name
 * @param {unknown} arg
 */
function callStudent(fn, name, arg) {
  try {
    return fn(arg);
  } catch (error) {
    throw studentError(error, name);
  }
}

/**
 * @typedef {ReturnType<typeof wrapStudentFunctions>} StudentConversions a student's phiToR and
 *   RTophi on the page's layout (Float64Arrays out), also a `convert` of densify
 */

/**
 * Wraps a student's `phiToR(phi) → rows` and `RTophi(rows) → phi` into functions on the page's
 * layout: `phiToR(phi) → Float64Array(9)` (column-major) and `RToPhi(R) → Float64Array(3)`.
 * Each call hands the student fresh plain arrays (so changing them in place harms nothing) and
 * checks the result; anything wrong, or thrown, becomes a StudentCodeError.
 * `onCall(fn, input, count = 1)` is told before each call (the worker reports it, so that a
 * call that never returns can be named), and before each list of `count` calls of
 * `phiToRAll` / `RToPhiAll` with the first input.
 * @param {{ phiToR: StudentFunction, RTophi: StudentFunction }} functions
 * @param {{ onCall?: (fn: string, input: unknown, count?: number) => void }} [options]
 */
export function wrapStudentFunctions({ phiToR, RTophi }, { onCall = () => {} } = {}) {
  const wrapped = {
    /** @param {ArrayLike<number>} phi */
    phiToR(phi) {
      const input = [phi[0], phi[1], phi[2]];
      onCall('phiToR', input);
      return rowsToMat3(callStudent(phiToR, 'phiToR', [input[0], input[1], input[2]]));
    },
    /** @param {ArrayLike<number>} R */
    RToPhi(R) {
      onCall('RTophi', R);
      return toPhi(callStudent(RTophi, 'RTophi', toRows(R)), 'RTophi');
    },
    /**
     * phiToR of every φ of a list, in one trip into the engine when it can (compile.js).
     * @param {ArrayLike<number>[]} phis
     */
    phiToRAll(phis) {
      if (typeof phiToR.eachPacked !== 'function') return phis.map((phi) => wrapped.phiToR(phi)); // prettier-ignore
      // The φ go in as numbers, 3 a call, without JSON.
      const numbers = new Float64Array(3 * phis.length);
      phis.forEach((phi, k) => numbers.set([phi[0], phi[1], phi[2]], 3 * k));
      if (phis.length > 0) onCall('phiToR', [phis[0][0], phis[0][1], phis[0][2]], phis.length);
      return eachStudent(phiToR, 'phiToR', numbers, 3).map((/** @type {unknown} */ rows) =>
        rowsToMat3(rows),
      );
    },
    /**
     * RToPhi of every R of a list, in one trip into the engine when it can.
     * @param {ArrayLike<number>[]} Rs
     */
    RToPhiAll(Rs) {
      if (typeof RTophi.eachPacked !== 'function') return Rs.map((R) => wrapped.RToPhi(R));
      if (Rs.length > 0) onCall('RTophi', Rs[0], Rs.length);
      // Each R goes in as its rows, 9 numbers a call (R[i][j] at 3i + j), without JSON.
      const numbers = new Float64Array(9 * Rs.length);
      Rs.forEach((R, k) => {
        for (let i = 0; i < 3; i++) {
          for (let j = 0; j < 3; j++) numbers[9 * k + 3 * i + j] = R[3 * j + i];
        }
      });
      return eachStudent(RTophi, 'RTophi', numbers, 9).map((/** @type {unknown} */ phi) =>
        toPhi(phi, 'RTophi'),
      );
    },
  };
  return wrapped;
}

/**
 * @param {StudentFunction} fn
 * @param {string} name
 * @param {Float64Array} numbers the calls' arguments, `width` numbers a call
 * @param {3 | 9} width
 * @returns {unknown[]}
 */
function eachStudent(fn, name, numbers, width) {
  try {
    return /** @type {NonNullable<StudentFunction['eachPacked']>} */ (fn.eachPacked)(numbers, width); // prettier-ignore
  } catch (error) {
    throw studentError(error, name);
  }
}
