/**
 * The graded checks of a student's `subdivide`, `subdivideLinear` and `subdivideDirect`
 * (wrapped by subdivideBridge.js), against one pass of the rule computed with the student's own
 * phiToR and RTophi (subdivideReference.js). Each written function gets its rows; a missing one
 * gets a single row saying it is not written yet, and fails nothing.
 *
 * Each check looks at one thing, so that one mistake fails one row:
 *   count    2n + 1 frames, of the right shapes (one pass on four keyframes)
 *   even     the given frames at the even indices
 *   values   the inserted frames away from the ends (the linear rule has no ends: all of them)
 *   ends     the first and last inserted frames (the end value repeated; the x(n+1) typo)
 *   levels   levels 1 … 6, each pass on the list the previous one returned: counts, kept frames,
 *            the inserted frames away from the ends; φ re-derived from R at every pass
 *   inputs   the arrays given are left unchanged
 *   averages-r (direct only)  the inserted R are eq. (6) on the entries, at every level; and
 *            they are not rotations, which is the expected outcome (worst det shown)
 *   lines (linear) / cubics (4-point)  the rule reproduces straight lines / cubics
 * subdivideDirect's rotations are graded by averages-r alone; its positions by the others.
 */
import { multiply, phiToR, toRows } from '../math/rotation.js';
import { ruleOf, schemeOf } from '../math/schemes.js';
import { StudentCodeError } from './bridge.js';
import { TOLERANCE } from './checks.js';
import { matrixDistance, vectorDistance } from './measures.js';
import { SUBDIVIDE_VARIANTS } from './subdivideBridge.js';
import { subdivideHint } from './subdivideHints.js';
import {
  cubicCases,
  END_READINGS,
  endValueWith,
  lineCases,
  polynomialAt,
  referencePass,
  repeatedCases,
  singlePassCases,
  TURN,
} from './subdivideReference.js';

/**
 * @typedef {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }} FrameLists
 * @typedef {ReturnType<typeof import('./subdivideBridge.js').wrapStudentSubdivide>} Wrapped a
 *   student's subdivide on the page's layout (subdivideBridge.js)
 * @typedef {ReturnType<Wrapped>} Result what it returned, checked: `{ positions, rotations,
 *   inputChange }`
 * @typedef {import('../math/schemes.js').Exercise} Variant
 * @typedef {{ label: string, frame?: number, quantity?: string, yours?: number[] | number[][],
 *   rule?: number[] | number[][], message?: string }} Detail what a comparison looked at
 * @typedef {Detail & { error: number | null }} Compared a comparison and its error (null for a
 *   failure told by a sentence), as a row's `worst` shows it
 * @typedef {{ deviation: number, det: number, label: string, frame: number }} WorstDet
 * @typedef {{ label: string, inputChange?: string | null, thrown?: string }} Call
 * @typedef {{ end: 'first' | 'last', reading: (typeof END_READINGS)[number] }} EndMatch
 * @typedef {{ label: string, frames: FrameLists, failure: string | null, result?: Result,
 *   reference?: FrameLists, wrongCount?: boolean }} SinglePass
 */

/** How close the student's frames must be to the rule's: only rounding separates them. */
export const VALUE_TOLERANCE = 1e-12;

/** How far from det R = 1 a frame of subdivideDirect is reported as "not a rotation". */
const NOT_A_ROTATION = 1e-6;

/** What each check shows, by id: its title and what it runs on. */
const CHECK_TEXT = {
  count: ['2n + 1 frames', 'four keyframes in, 7 frames out, positions [x, y, z] and R 3×3'],
  even: ['Keyframes at even indices', 'out[2i] = in[i], to 1e-12'],
  values: ['Inserted frames', 'the rule’s values to 1e-12, away from the ends'],
  ends: ['The end rule', 'first and last inserted frames repeat the end value, to 1e-12'],
  levels: ['Levels 1 to 6', 'each pass on the previous pass’s frames (7, 13, … 193)'],
  inputs: ['Inputs unchanged', 'the positions and rotations given are not written into'],
  'averages-r': ['Averages R (eq. 6)', 'inserted R are eq. (6) on the entries, to 1e-12'],
  lines: ['Straight lines', 'keyframes on lines in x and φ: every frame stays on them, to 1e-9'],
  cubics: ['Cubics', 'keyframes on cubics in x and φ: x(1.5) and φ(1.5) on them, to 1e-9'],
};

/** What differs for one variant: linear has no end rule; direct R's R are in averages-r. */
const VARIANT_TEXT = {
  linear: {
    values: 'the rule’s x and φ at every inserted frame, to 1e-12 (linear needs no end rule)',
  },
  'direct-r': {
    values: 'the inserted positions by eq. (3), to 1e-12, away from the ends (R: “Averages R”)',
    ends: 'the first and last inserted positions repeat the end value (R: “Averages R”)',
    levels: 'each pass on the previous pass’s frames (7, 13, … 193): counts, positions',
    'averages-r': 'inserted R are eq. (6) on the entries, to 1e-12, at every level',
  },
};

/**
 * Returns the checks of the variant of `scheme`, in the order they are shown (its exercise in
 * the registry); throws for a scheme that is no exercise.
 * @param {string} scheme
 * @returns {readonly string[]}
 */
function checksOf(scheme) {
  const exercise = schemeOf(scheme)?.exercise;
  if (!exercise) throw new RangeError(`scheme "${scheme}" has no subdivide exercise`);
  return exercise.checks;
}

/**
 * Whether `scheme` averages the entries of R (direct R), whose frames are not rotations.
 * @param {string} scheme
 */
const averagesEntries = (scheme) => schemeOf(scheme)?.rotations === false;

/** A running count of one check's comparisons: the first failure, else the largest error. */
class Tally {
  /** @param {number} tolerance */
  constructor(tolerance) {
    this.tolerance = tolerance;
    this.count = 0;
    this.failures = 0;
    /** @type {Compared | null} */
    this.first = null;
    /** @type {(Detail & { error: number }) | null} */
    this.largest = null;
    /** @type {string | null} */
    this.hintKey = null;
    /** @type {EndMatch | null} the end reading a failed end rule matches (matchEndReading) */
    this.reading = null;
  }

  /**
   * Counts one comparison; `detail()` (called only when needed) describes it.
   * @param {number} error
   * @param {() => Detail} detail
   * @param {string | null} [hintKey]
   */
  add(error, detail, hintKey = null) {
    this.count++;
    const failed = !(error <= this.tolerance);
    if (failed) {
      this.failures++;
      if (!this.first) {
        this.first = { error, ...detail() };
        this.hintKey = hintKey;
      }
    } else if (!this.largest || error > this.largest.error) {
      this.largest = { error, ...detail() };
    }
  }

  /**
   * Counts one failure described by a sentence (an exception, a wrong count).
   * @param {string} label
   * @param {string} message
   * @param {string | null} [hintKey]
   */
  fail(label, message, hintKey = null) {
    this.count++;
    this.failures++;
    if (!this.first) {
      this.first = { error: null, label, message };
      this.hintKey = hintKey;
    }
  }
}

/**
 * @param {string} label
 * @param {number} frame
 * @param {string} quantity
 * @param {ArrayLike<number>} yours
 * @param {ArrayLike<number>} rule
 */
function vectorDetail(label, frame, quantity, yours, rule) {
  return () => ({ label, frame, quantity, yours: Array.from(yours), rule: Array.from(rule) });
}

/**
 * @param {string} label
 * @param {number} frame
 * @param {ArrayLike<number>} yours
 * @param {ArrayLike<number>} rule
 */
function rotationDetail(label, frame, yours, rule) {
  return () => ({
    label,
    frame,
    quantity: 'rotation',
    yours: toRows(yours),
    rule: toRows(rule),
  });
}

/**
 * Runs `work()`, returning its value or the StudentCodeError it threw as `{ error }`.
 * @template T
 * @param {() => T} work
 * @returns {{ value: T, error?: undefined } | { value?: undefined, error: StudentCodeError }}
 */
function attempt(work) {
  try {
    return { value: work() };
  } catch (error) {
    if (error instanceof StudentCodeError) return { error };
    throw error;
  }
}

/**
 * @param {FrameLists} result
 * @param {number} m
 */
function hasCount(result, m) {
  return result.positions.length === 2 * m - 1 && result.rotations.length === 2 * m - 1;
}

/**
 * @param {FrameLists} result
 * @param {number} m
 */
function countMessage(result, m) {
  const p = result.positions.length;
  const r = result.rotations.length;
  const out = p === r ? `${p} frames` : `${p} positions and ${r} rotations`;
  return `${m} frames in, ${out} out (2n + 1 = ${2 * m - 1} expected)`;
}

/**
 * Inserted indices i (frame 2i + 1) of m frames: the ends, or the ones between them.
 * @param {number} m
 * @param {'all' | 'ends' | 'inner'} which
 */
function insertedIndices(m, which) {
  const all = Array.from({ length: m - 1 }, (_, i) => i);
  if (which === 'all') return all;
  /**
   * @param {number} [i]
   */
  const isEnd = (i) => i === 0 || i === m - 2;
  return all.filter((i) => (which === 'ends' ? isEnd(i) : !isEnd(i)));
}

/**
 * Compares the kept frames (even indices) of a result with its input.
 * @param {Tally} tally
 * @param {string} label
 * @param {FrameLists} frames
 * @param {FrameLists} result
 */
function compareKept(tally, label, frames, result, { rotations = true } = {}) {
  frames.positions.forEach((p, i) => {
    const q = result.positions[2 * i];
    tally.add(vectorDistance(q, p), vectorDetail(label, 2 * i, 'position', q, p));
    if (!rotations) return;
    const R = result.rotations[2 * i];
    tally.add(
      matrixDistance(R, frames.rotations[i]),
      rotationDetail(label, 2 * i, R, frames.rotations[i]),
    );
  });
}

/**
 * Compares inserted frames 2i + 1 of a result with the reference, for i in `indices`.
 * @param {Tally} tally
 * @param {string} label
 * @param {FrameLists} result the student's frames
 * @param {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }} reference
 * @param {number[]} indices
 * @param {{ positions?: boolean, rotations?: boolean, hintKey?: string | null,
 *   positionHintKey?: string | null }} [options]
 */
function compareInserted(
  tally,
  label,
  result,
  reference,
  indices,
  { positions = true, rotations = true, hintKey = null, positionHintKey = hintKey } = {},
) {
  for (const i of indices) {
    const k = 2 * i + 1;
    if (positions) {
      const p = result.positions[k];
      const q = reference.positions[k];
      tally.add(vectorDistance(p, q), vectorDetail(label, k, 'position', p, q), positionHintKey);
    }
    if (rotations) {
      const R = result.rotations[k];
      const S = reference.rotations[k];
      tally.add(matrixDistance(R, S), rotationDetail(label, k, R, S), hintKey);
    }
  }
}

/**
 * Returns the end reading (END_READINGS) that the student's end frame `k` matches, for x and
 * φ together (each is either that reading or the rule), or null: `{ end: 'first' | 'last', reading }`.
 * @param {FrameLists} result
 * @param {FrameLists} frames
 * @param {FrameLists} reference
 * @param {number} k
 * @param {import('../math/path.js').Conversions} student
 * @param {string} scheme
 * @returns {EndMatch | null}
 */
function matchEndReading(result, frames, reference, k, student, scheme) {
  const m = frames.positions.length;
  const end = k === 1 ? 0 : m - 1;
  /**
   * @param {ArrayLike<number>} a
   * @param {ArrayLike<number>} b
   * @param {(a: ArrayLike<number>, b: ArrayLike<number>) => number} distance
   */
  const near = (a, b, distance) => distance(a, b) <= 1e-9;
  const positions = frames.positions.map((p) => Array.from(p));
  const phis = ruleOf(scheme).reach > 0 && schemeOf(scheme)?.averages === 'phi' ? frames.rotations.map((R) => Array.from(student.RToPhi(R))) : null; // prettier-ignore
  const p = result.positions[k];
  const R = result.rotations[k];
  const positionRight = near(p, reference.positions[k], vectorDistance);
  const rotationRight = !phis || near(R, reference.rotations[k], matrixDistance);
  for (const reading of END_READINGS) {
    const x = endValueWith(positions, end, reading.value(positions, end));
    const positionRead = near(p, x, vectorDistance);
    let rotationRead = false;
    if (phis) {
      const S = attempt(() => student.phiToR(endValueWith(phis, end, reading.value(phis, end))));
      rotationRead = S.value !== undefined && near(R, S.value, matrixDistance);
    }
    const consistent = (positionRead || positionRight) && (rotationRead || rotationRight);
    if (consistent && (positionRead || rotationRead)) {
      return { end: end === 0 ? 'first' : 'last', reading };
    }
  }
  return null;
}

/**
 * The single-pass runs of a variant: `{ label, frames, result, reference, failure }`.
 * @param {Wrapped} wrapped
 * @param {string} scheme
 * @param {import('../math/path.js').Conversions} student
 * @param {Call[]} calls
 * @returns {SinglePass[]}
 */
function singlePasses(wrapped, scheme, student, calls) {
  return singlePassCases().map(({ label, frames }) => {
    const run = attempt(() => wrapped(frames));
    if (run.error) {
      calls.push({ label, thrown: run.error.message });
      return { label, frames, failure: run.error.message };
    }
    calls.push({ label, inputChange: run.value.inputChange });
    if (!hasCount(run.value, frames.positions.length)) {
      return { label, frames, result: run.value, failure: null, wrongCount: true };
    }
    const reference = attempt(() => referencePass(frames, scheme, student));
    if (reference.error) return { label, frames, failure: reference.error.message };
    return { label, frames, result: run.value, reference: reference.value, failure: null };
  });
}

/**
 * The worst |det R − 1| over frames, kept as `{ deviation, det, label, frame }`.
 * @param {WorstDet} worst
 * @param {ArrayLike<number>[]} rotations
 * @param {string} label
 */
function trackDet(worst, rotations, label) {
  for (let k = 0; k < rotations.length; k++) {
    const R = rotations[k];
    const det =
      R[0] * (R[4] * R[8] - R[7] * R[5]) -
      R[3] * (R[1] * R[8] - R[7] * R[2]) +
      R[6] * (R[1] * R[5] - R[4] * R[2]);
    const deviation = Math.abs(det - 1);
    if (!(deviation <= worst.deviation)) Object.assign(worst, { deviation, det, label, frame: k });
  }
}

/**
 * Applies the variant to each repeated case its number of times (levels 1 … 6), each pass graded against the rule on
 * its own input; and, for the φ rules, feeds the frames of the second pass back with every
 * rotation turned by TURN (a subdivide that keeps its φ from the last call misses the turn).
 * @param {Wrapped} wrapped
 * @param {string} scheme
 * @param {import('../math/path.js').Conversions} student
 * @param {Record<string, Tally>} tallies
 * @param {Call[]} calls
 * @param {WorstDet} det
 */
function repeatedPasses(wrapped, scheme, student, tallies, calls, det) {
  const direct = averagesEntries(scheme);
  const levels = tallies.levels;
  for (const [
    index,
    { label: caseLabel, frames: start, levels: passes },
  ] of repeatedCases().entries()) {
    /** @type {FrameLists} */
    let frames = start;
    for (let level = 1; level <= passes; level++) {
      const m = frames.positions.length;
      const label = `${caseLabel}, level ${level} (${m} frames in)`;
      const run = attempt(() => wrapped(frames));
      if (run.error) {
        calls.push({ label, thrown: run.error.message });
        levels.fail(label, run.error.message, 'threw');
        break;
      }
      calls.push({ label, inputChange: run.value.inputChange });
      if (!hasCount(run.value, m)) {
        levels.fail(label, countMessage(run.value, m), 'levels');
        break;
      }
      const reference = attempt(() => referencePass(frames, scheme, student));
      if (reference.error) {
        levels.fail(label, reference.error.message, 'threw');
        break;
      }
      const result = run.value;
      // Re-deriving φ matters only where a rule can average φ past π: the linear rule's
      // midpoints stay in the ball |φ| ≤ π (RTophi gives them back, to 1e-13°), so there a
      // wrong later level is never the kept φ of 'levels-phi'.
      const keptPhi = !direct && level > 1 && !ruleOf(scheme).convex;
      const phiHint = keptPhi ? 'levels-phi' : 'levels';
      compareKept(levels, label, frames, result);
      compareInserted(levels, label, result, reference.value, insertedIndices(m, 'inner'), {
        rotations: !direct,
        hintKey: phiHint,
        positionHintKey: 'levels',
      });
      if (direct) {
        compareInserted(
          tallies['averages-r'],
          label,
          result,
          reference.value,
          insertedIndices(m, 'all'),
          { positions: false },
        );
        trackDet(det, result.rotations, label);
      }
      if (!direct && level === 2 && index === 0) {
        turnedPass(wrapped, scheme, student, result, levels, calls);
      }
      frames = result;
    }
  }
}

/**
 * @param {Wrapped} wrapped
 * @param {string} scheme
 * @param {import('../math/path.js').Conversions} student
 * @param {Result} previous
 * @param {Tally} levels
 * @param {Call[]} calls
 */
function turnedPass(wrapped, scheme, student, previous, levels, calls) {
  const G = phiToR(TURN.phi);
  const frames = {
    positions: previous.positions,
    rotations: previous.rotations.map((R) => multiply(G, R)),
  };
  const m = frames.positions.length;
  const label = `the frames of level 2 again, every rotation turned by ${TURN.label}`;
  const run = attempt(() => wrapped(frames));
  if (run.error) {
    calls.push({ label, thrown: run.error.message });
    return levels.fail(label, run.error.message, 'threw');
  }
  calls.push({ label, inputChange: run.value.inputChange });
  if (!hasCount(run.value, m)) return levels.fail(label, countMessage(run.value, m), 'levels');
  const reference = attempt(() => referencePass(frames, scheme, student));
  if (reference.error) return levels.fail(label, reference.error.message, 'threw');
  compareInserted(levels, label, run.value, reference.value, insertedIndices(m, 'inner'), {
    positions: false,
    hintKey: 'levels-phi',
  });
}

/**
 * Runs the line or cubic check: frames `indices` of one pass against the curve at t = k/2.
 * @param {Tally} tally
 * @param {ReturnType<typeof lineCases>} cases
 * @param {Wrapped} wrapped
 * @param {number[]} indices
 */
function curveCheck(tally, cases, wrapped, indices) {
  for (const { label, position, phi, frames } of cases) {
    const run = attempt(() => wrapped(frames));
    if (run.error) {
      tally.fail(label, run.error.message, 'threw');
      continue;
    }
    if (!hasCount(run.value, frames.positions.length)) {
      tally.fail(label, countMessage(run.value, frames.positions.length), 'count');
      continue;
    }
    for (const k of indices) {
      const x = polynomialAt(position, k / 2);
      const R = phiToR(polynomialAt(phi, k / 2));
      const p = run.value.positions[k];
      const S = run.value.rotations[k];
      tally.add(vectorDistance(p, x), vectorDetail(`${label}, t = ${k / 2}`, k, 'position', p, x));
      tally.add(matrixDistance(S, R), rotationDetail(`${label}, t = ${k / 2}`, k, S, R));
    }
  }
}

/**
 * Returns the rows of one written variant.
 * @param {Variant} variant
 * @param {Wrapped} wrapped
 * @param {import('../math/path.js').Conversions} student
 */
function variantRows(variant, wrapped, student) {
  const { scheme } = variant;
  const direct = averagesEntries(scheme);
  /** @type {Record<string, Tally>} */
  const tallies = {};
  const checks = checksOf(scheme);
  for (const id of checks) {
    tallies[id] = new Tally(id === 'lines' || id === 'cubics' ? TOLERANCE : VALUE_TOLERANCE);
  }
  /** @type {Call[]} */
  const calls = [];
  const det = { deviation: -1, det: NaN, label: '', frame: 0 };
  const singles = singlePasses(wrapped, scheme, student, calls);
  const singleChecks = checks.filter((id) =>
    ['count', 'even', 'values', 'ends', 'averages-r'].includes(id),
  );
  const valueIndices = ruleOf(scheme).reach === 0 ? 'all' : 'inner';
  for (const run of singles) {
    const m = run.frames.positions.length;
    if (run.failure) {
      for (const id of singleChecks) tallies[id].fail(run.label, run.failure, 'threw');
      continue;
    }
    // Past a failure, every run has the student's result, and past a wrong count the rule's.
    const result = /** @type {Result} */ (run.result);
    if (run.wrongCount) {
      tallies.count.fail(run.label, countMessage(result, m), 'count');
      continue;
    }
    tallies.count.add(0, () => ({ label: run.label, message: countMessage(result, m) }));
    compareKept(tallies.even, run.label, run.frames, result);
    const reference = /** @type {FrameLists} */ (run.reference);
    compareInserted(
      tallies.values,
      run.label,
      result,
      reference,
      insertedIndices(m, valueIndices),
      {
        rotations: !direct,
        hintKey: ruleOf(scheme).reach === 0 ? 'values-linear' : 'values',
      },
    );
    if (tallies.ends) {
      const before = tallies.ends.failures;
      compareInserted(tallies.ends, run.label, result, reference, insertedIndices(m, 'ends'), {
        rotations: !direct,
        hintKey: 'ends',
      });
      if (before === 0 && tallies.ends.failures > 0) {
        const k = /** @type {number} */ (tallies.ends.first?.frame);
        tallies.ends.reading = matchEndReading(result, run.frames, reference, k, student, scheme);
      }
    }
    if (direct) {
      compareInserted(
        tallies['averages-r'],
        run.label,
        result,
        reference,
        insertedIndices(m, 'all'),
        { positions: false },
      );
      trackDet(det, result.rotations, run.label);
    }
  }
  repeatedPasses(wrapped, scheme, student, tallies, calls, det);
  for (const { label, inputChange, thrown } of calls) {
    if (thrown) {
      tallies.inputs.fail(label, thrown, 'threw');
      continue;
    }
    tallies.inputs.add(
      inputChange ? Infinity : 0,
      () => ({ label, message: inputChange ?? 'unchanged' }),
      'inputs',
    );
  }
  if (tallies.inputs.first) tallies.inputs.first.error = null;
  if (tallies.lines) curveCheck(tallies.lines, lineCases(), wrapped, [0, 1, 2, 3, 4, 5, 6]);
  if (tallies.cubics) curveCheck(tallies.cubics, cubicCases(), wrapped, [3]);
  return checks.map((id) => rowOf(variant, id, tallies[id], { det }));
}

/**
 * Returns the hint of a failed check, choosing the one its first failure calls for.
 * @param {string} id
 * @param {Tally} tally
 * @param {WorstDet} det
 */
function hintOf(id, tally, det) {
  if (tally.hintKey === 'threw') return subdivideHint('threw');
  if (id === 'ends' && tally.reading) {
    const { end, reading } = tally.reading;
    const base = subdivideHint(end === 'last' ? 'ends-typo' : 'ends');
    const outside = end === 'last' ? 'x(n+1)' : 'x(−1)';
    return {
      ...base,
      text: `Your ${end} inserted frame is the rule with ${outside} read ${reading.text}. ${base.text}`,
    };
  }
  if (id === 'averages-r' && det.deviation >= 0 && det.deviation < NOT_A_ROTATION) {
    return subdivideHint('averages-r-phi');
  }
  return subdivideHint(tally.hintKey ?? id) ?? subdivideHint(id);
}

/**
 * The note under the averages-R row: the worst det, and whether that is what we expect.
 * @param {WorstDet} det
 */
function detNote(det) {
  if (!(det.deviation >= 0)) return null;
  const value = Number.isFinite(det.det) ? det.det.toPrecision(6) : String(det.det);
  const where = `frame ${det.frame} of ${det.label}`;
  if (det.deviation >= NOT_A_ROTATION) {
    return `As expected, these frames are not rotations: the worst has det R = ${value} (${where}), where a rotation has det R = 1. Averaging R leaves the set of rotations; the write-up’s section on direct R shows what that does to the object.`;
  }
  return `Your frames are all rotations (the worst det R is ${value}, ${where}). Averaging the entries of R directly (eq. 6) should not give rotations.`;
}

/**
 * @param {Variant} variant
 * @param {string} id
 * @param {Tally} tally
 * @param {{ det: WorstDet }} measured
 */
function rowOf(variant, id, tally, { det }) {
  const [title, generalWhat] = /** @type {Record<string, string[]>} */ (CHECK_TEXT)[id];
  const what = /** @type {Record<string, Record<string, string>>} */ (VARIANT_TEXT)[variant.scheme]?.[id] ?? generalWhat; // prettier-ignore
  const status = tally.failures > 0 ? 'fail' : 'pass';
  /** @type {Record<string, unknown>} */
  const row = {
    id: `${variant.fn}:${id}`,
    fn: variant.fn,
    check: id,
    title,
    what,
    tolerance: tally.tolerance,
    count: tally.count,
    failures: tally.failures,
    status,
    worst: tally.first ?? tally.largest,
    hint: status === 'fail' ? hintOf(id, tally, det) : null,
    note: id === 'averages-r' ? detNote(det) : null,
  };
  if (id === 'averages-r' && det.deviation >= 0) row.worstDet = det.det;
  return row;
}

/**
 * The row of a subdivide function the student has not written.
 * @param {{ fn: string, label: string }} variant
 */
function missingRow({ fn, label }) {
  return {
    id: `${fn}:missing`,
    fn,
    check: 'missing',
    title: `${fn}(positions, rotations)`,
    what: `${label}: not written yet. Define function ${fn}(positions, rotations) to check it.`,
    tolerance: VALUE_TOLERANCE,
    count: 0,
    failures: 0,
    status: 'missing',
    worst: null,
    hint: null,
    note: null,
  };
}

/**
 * Runs the checks of every subdivide function the student wrote. `student` is the wrapped
 * `{ phiToR, RToPhi }` (bridge.js), `subdivides` the wrapped `{ subdivide?, subdivideLinear?,
 * subdivideDirect? }` (subdivideBridge.js). Returns the rows, grouped by function in the order
 * of SUBDIVIDE_VARIANTS; plain JSON-able data.
 * @param {import('../math/path.js').Conversions} student
 * @param {Record<string, Wrapped | undefined> | null | undefined} subdivides
 */
export function runSubdivideChecks(student, subdivides) {
  return SUBDIVIDE_VARIANTS.flatMap((variant) => {
    const wrapped = subdivides?.[variant.fn];
    return wrapped ? variantRows(variant, wrapped, student) : [missingRow(variant)];
  });
}
