/**
 * The bridge between a student's subdivide functions and the page's layout.
 *
 * A student writes, in the assignment's shapes, `subdivide(positions, rotations)`,
 * `subdivideLinear(…)` and `subdivideDirect(…)`: `positions` a list of [x, y, z], `rotations` a
 * list of 3×3 arrays of rows (R[i][j] row i, column j), n + 1 frames in, and
 * `{ positions, rotations }` with 2n + 1 frames out. The wrapper hands each call fresh plain
 * arrays, checks every value that comes back (shapes and finite numbers, not the count: that
 * is a graded check), and says whether the call wrote into the arrays it was given.
 * Frames on the page's side are `{ positions: Float64Array(3)[], rotations: Float64Array(9)[] }`,
 * rotations column-major (src/math/rotation.js).
 */
import { EXERCISES } from '../math/schemes.js';
import { toRows } from '../math/rotation.js';
import { describeShape, rowsToMat3, StudentCodeError, studentError } from './bridge.js';

/** The student's subdivide functions: their names, the page's scheme each one is, its rule. */
export const SUBDIVIDE_VARIANTS = EXERCISES;

/** Most frames a call may return, relative to the 2n + 1 it should (a runaway list stops here). */
const EXTRA_FRAMES = 64;

/**
 * @param {unknown} value
 * @returns {value is ArrayLike<unknown>}
 */
function isArrayLike(value) {
  return Array.isArray(value) || (ArrayBuffer.isView(value) && !(value instanceof DataView));
}

/**
 * Calls a student's function `fn` (compile.js) with `args` and returns `{ value, args }`: what it
 * returned, and its arguments after the call (the engine's copy when the call changed them).
 * @param {import('./compile.js').StudentFunction} fn
 * @param {string} name
 * @param {unknown[]} args
 * @param {boolean} watch
 */
function callStudent(fn, name, args, watch) {
  try {
    if (!watch || typeof fn.watch !== 'function') return { value: fn(...args), args };
    const { value, args: after } = fn.watch(...args);
    return { value, args: after ?? args };
  } catch (error) {
    throw studentError(error, name);
  }
}

/**
 * @param {string} message
 * @param {string} fn
 */
function shapeError(message, fn) {
  return new StudentCodeError(message, { fn, kind: 'shape' });
}

/**
 * Returns the Float64Array(3) of a returned position, or throws saying what is wrong.
 * @param {unknown} p a student's value
 * @param {string} fn
 * @param {number} k
 */
function toPosition(p, fn, k) {
  if (!isArrayLike(p) || p.length !== 3) {
    throw shapeError(`${fn} returned positions[${k}] = ${describeShape(p)}, not [x, y, z]`, fn);
  }
  const out = new Float64Array(3);
  for (let d = 0; d < 3; d++) {
    const v = p[d];
    if (typeof v !== 'number') {
      throw shapeError(`${fn} returned positions[${k}][${d}] = ${describeShape(v)}`, fn);
    }
    if (!Number.isFinite(v)) {
      throw new StudentCodeError(`${fn} returned positions[${k}][${d}] = ${v}`, {
        fn,
        kind: 'nan',
      });
    }
    out[d] = v;
  }
  return out;
}

/**
 * @param {unknown} rows
 * @param {string} fn
 * @param {number} k
 */
function toRotation(rows, fn, k) {
  try {
    return rowsToMat3(rows, fn);
  } catch (error) {
    const e = /** @type {Error} */ (error);
    e.message = `rotations[${k}]: ${e.message}`;
    throw e;
  }
}

/**
 * Returns the list `value` of a result, checked to be a list of at most `most` entries.
 * @param {unknown} result
 * @param {string} key
 * @param {string} fn
 * @param {number} most
 */
function resultList(result, key, fn, most) {
  const list = /** @type {Record<string, unknown> | null | undefined} */ (result)?.[key];
  if (!isArrayLike(list)) {
    throw shapeError(
      `${fn} must return { positions, rotations }, but its ${key} is ${describeShape(list)}`,
      fn,
    );
  }
  if (list.length > most) {
    throw shapeError(`${fn} returned ${list.length} ${key}, far more than the 2n + 1 expected`, fn);
  }
  return list;
}

/** @typedef {ArrayLike<ArrayLike<unknown> | undefined>} Rows a student's list, as read back */

/**
 * Returns a description of the first difference between the arrays given and the arrays now.
 * @param {{ positions: number[][], rotations: number[][][] }} given
 * @param {Rows} positions the student's arguments after the call (arrays, as they were given)
 * @param {ArrayLike<Rows | undefined>} rotations
 */
function inputChange(given, positions, rotations) {
  if (positions.length !== given.positions.length) {
    return `positions had ${given.positions.length} entries and has ${positions.length} after the call`;
  }
  if (rotations.length !== given.rotations.length) {
    return `rotations had ${given.rotations.length} entries and has ${rotations.length} after the call`;
  }
  for (let k = 0; k < positions.length; k++) {
    for (let d = 0; d < 3; d++) {
      if (!Object.is(positions[k]?.[d], given.positions[k][d])) {
        return `positions[${k}][${d}] was ${given.positions[k][d]} and is ${positions[k]?.[d]} after the call`;
      }
    }
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        if (!Object.is(rotations[k]?.[i]?.[j], given.rotations[k][i][j])) {
          return `rotations[${k}][${i}][${j}] was ${given.rotations[k][i][j]} and is ${rotations[k]?.[i]?.[j]} after the call`;
        }
      }
    }
  }
  return null;
}

/**
 * Returns the checked `{ positions, rotations }` of a student's subdivide result, on the
 * page's layout, given `most` frames at most.
 * @param {unknown} result
 * @param {string} name
 * @param {number} most
 */
function readFrames(result, name, most) {
  return {
    positions: Array.from(resultList(result, 'positions', name, most), (p, k) =>
      toPosition(p, name, k),
    ),
    rotations: Array.from(resultList(result, 'rotations', name, most), (rows, k) =>
      toRotation(rows, name, k),
    ),
  };
}

/**
 * Wraps a student's subdivide function `fn` (named `name`) into
 * `(frames, { watch = true }) → { positions, rotations, inputChange }` on the page's layout:
 * `positions` and `rotations` as the student returned them (any count), `inputChange` null or
 * a sentence on what the call changed in its arguments (always null without `watch`, which
 * saves the engine a copy of the arguments: "Animate" does not grade them). Throws a StudentCodeError for a wrong shape, a
 * non-finite number or an exception.
 * @param {import('./compile.js').StudentFunction} fn
 * @param {string} name
 */
export function wrapStudentSubdivide(fn, name) {
  /**
   * @param {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }} frames
   * @param {{ watch?: boolean }} [options]
   */
  const wrapped = (frames, { watch = true } = {}) => {
    const positions = frames.positions.map((p) => [p[0], p[1], p[2]]);
    const rotations = frames.rotations.map((R) => toRows(R));
    // Without `watch` the engine's copy of the arguments is not read back: nothing to compare.
    const given = watch
      ? {
          positions: positions.map((p) => p.slice()),
          rotations: rotations.map((rows) => rows.map((row) => row.slice())),
        }
      : null;
    const { value: result, args } = callStudent(fn, name, [positions, rotations], watch);
    const most = 2 * frames.positions.length + EXTRA_FRAMES;
    return {
      ...readFrames(result, name, most),
      // prettier-ignore
      inputChange: given ? inputChange(given, /** @type {Rows} */ (args[0]), /** @type {ArrayLike<Rows>} */ (args[1])) : null,
    };
  };
  /**
   * The function's passes over `frames`, `levels` of them, in one trip into the engine (each
   * given fresh arrays of the last one's answer, as the page would give them): returns
   * `{ positions, rotations, level }`, the checked answer of the last pass, or of the first
   * that did not answer 2m − 1 frames of finite numbers, and that pass's number. Null when
   * the compiled function cannot (the page then makes the passes).
   * @param {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }} frames
   * @param {number} levels at least 1
   */
  wrapped.times = (frames, levels) => {
    if (typeof fn.times !== 'function') return null;
    const positions = frames.positions.map((p) => [p[0], p[1], p[2]]);
    const rotations = frames.rotations.map((R) => toRows(R));
    let answer;
    try {
      answer = fn.times([positions, rotations], levels);
    } catch (error) {
      throw studentError(error, name);
    }
    const given = (frames.positions.length - 1) * 2 ** (answer.level - 1) + 1;
    return { ...readFrames(answer.value, name, 2 * given + EXTRA_FRAMES), level: answer.level };
  };
  return wrapped;
}

/**
 * Returns `{ [fn]: wrapped | undefined }` for the three subdivide functions of a compiled
 * student source (`{ subdivide?, subdivideLinear?, subdivideDirect? }`, see compile.js).
 * @param {Partial<Record<string, import('./compile.js').StudentFunction>> | null | undefined} compiled
 */
export function wrapStudentSubdivides(compiled) {
  /** @type {Record<string, ReturnType<typeof wrapStudentSubdivide> | undefined>} */
  const wrapped = {};
  for (const { fn } of SUBDIVIDE_VARIANTS) {
    wrapped[fn] =
      typeof compiled?.[fn] === 'function' ? wrapStudentSubdivide(compiled[fn], fn) : undefined;
  }
  return wrapped;
}
