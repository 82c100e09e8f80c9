import { describe, expect, it } from 'vitest';
import { compileStudent } from './compileStudent.js';
import { wrapStudentSubdivides } from '../../src/selfcheck/subdivideBridge.js';
import { runSubdivideChecks, VALUE_TOLERANCE } from '../../src/selfcheck/subdivideChecks.js';
import { SUBDIVIDE_HINT_KEYS, subdivideHint } from '../../src/selfcheck/subdivideHints.js';
import { validateSubdivideRows } from '../../src/selfcheck/subdivideAnswer.js';
import { TEMPLATE } from '../../src/selfcheck/template.js';
import { studentFrom } from './compileStudent.js';
import { CORRECT, NAIVE } from './students.js';
import {
  ALL_CORRECT,
  SUBDIVIDE,
  SUBDIVIDE_DIRECT,
  SUBDIVIDE_DIRECT_AS_PHI,
  SUBDIVIDE_FIXED_N,
  SUBDIVIDE_IN_PLACE,
  SUBDIVIDE_LINEAR,
  SUBDIVIDE_LINEAR_FIXED_PHI,
  SUBDIVIDE_LINEAR_PHI_KEPT,
  SUBDIVIDE_ONE_TOO_MANY,
  SUBDIVIDE_PAST_END,
  SUBDIVIDE_PHI_KEPT,
  SUBDIVIDE_TYPO,
  SUBDIVIDE_TYPO_WRAP,
} from './subdivideStudents.js';

/** Runs the subdivide checks of a source; returns the rows by id. */
function rowsOf(source) {
  const compiled = compileStudent(source);
  const rows = runSubdivideChecks(studentFrom(source), wrapStudentSubdivides(compiled));
  return Object.fromEntries(rows.map((row) => [row.id, row]));
}

const failing = (rows) =>
  Object.values(rows)
    .filter((row) => row.status === 'fail')
    .map((row) => row.id);

describe('runSubdivideChecks', () => {
  it('reports each function that is not written as one “not written yet” row, failing nothing', () => {
    const rows = rowsOf(CORRECT);
    expect(Object.keys(rows)).toEqual([
      'subdivide:missing',
      'subdivideLinear:missing',
      'subdivideDirect:missing',
    ]);
    for (const row of Object.values(rows)) {
      expect(row.status).toBe('missing');
      expect(row.what).toMatch(/not written yet/);
      expect(row.hint).toBeNull();
    }
  });

  it('passes every check of correct subdivide, subdivideLinear and subdivideDirect, at rounding level', () => {
    const rows = rowsOf(ALL_CORRECT);
    expect(failing(rows)).toEqual([]);
    expect(Object.keys(rows)).toEqual([
      'subdivide:count',
      'subdivide:even',
      'subdivide:values',
      'subdivide:ends',
      'subdivide:levels',
      'subdivide:inputs',
      'subdivide:cubics',
      'subdivideLinear:count',
      'subdivideLinear:even',
      'subdivideLinear:values',
      'subdivideLinear:levels',
      'subdivideLinear:inputs',
      'subdivideLinear:lines',
      'subdivideDirect:count',
      'subdivideDirect:even',
      'subdivideDirect:values',
      'subdivideDirect:ends',
      'subdivideDirect:levels',
      'subdivideDirect:inputs',
      'subdivideDirect:averages-r',
    ]);
    for (const row of Object.values(rows)) {
      expect(row.count, row.id).toBeGreaterThan(0);
      if (typeof row.worst.error === 'number') expect(row.worst.error, row.id).toBeLessThan(1e-14);
    }
  });

  it('checks one function without the others, and the others stay “not written yet”', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE_LINEAR);
    expect(rows['subdivide:missing'].status).toBe('missing');
    expect(rows['subdivideDirect:missing'].status).toBe('missing');
    expect(rows['subdivideLinear:lines'].status).toBe('pass');
  });

  it('grades the rule alone: a correct subdivide with naive conversions passes', () => {
    expect(failing(rowsOf(NAIVE + SUBDIVIDE + SUBDIVIDE_LINEAR + SUBDIVIDE_DIRECT))).toEqual([]);
  });

  it('applies levels 1 to 6: 4 frames grow to 193, each pass checked', () => {
    const levels = rowsOf(CORRECT + SUBDIVIDE)['subdivide:levels'];
    // Kept frames (2 numbers each: x and R) and the inner inserted frames, over every pass.
    expect(levels.count).toBeGreaterThan(2 * 193);
    expect(levels.what).toMatch(/193/);
  });

  it('shows for direct R that its frames are not rotations, as expected, with the worst det', () => {
    const row = rowsOf(CORRECT + SUBDIVIDE_DIRECT)['subdivideDirect:averages-r'];
    expect(row.status).toBe('pass');
    expect(row.note).toMatch(
      /^As expected, these frames are not rotations: the worst has det R = /,
    );
    expect(Math.abs(row.worstDet - 1)).toBeGreaterThan(0.1);
  });

  it('gives rows that survive a copy to the page (plain data) and pass the page’s check', () => {
    for (const source of [CORRECT, ALL_CORRECT, CORRECT + SUBDIVIDE_TYPO]) {
      const rows = Object.values(rowsOf(source));
      const copy = structuredClone(rows);
      expect(copy).toEqual(rows);
      expect(validateSubdivideRows(copy)).toEqual(JSON.parse(JSON.stringify(rows)));
    }
  });

  it('refuses a worst case whose values mix numbers and rows (the panel reads one or the other)', () => {
    const row = Object.values(rowsOf(CORRECT + SUBDIVIDE_TYPO)).find((r) => r.worst?.yours);
    const copy = structuredClone(row);
    expect(validateSubdivideRows([copy])).toHaveLength(1);
    for (const mixed of [
      [[1, 2, 3], 4, 5],
      [1, [2, 3, 4], 5],
    ]) {
      copy.worst.yours = mixed;
      expect(() => validateSubdivideRows([copy])).toThrow(
        /malformed answer \(row 1 worst values\)/,
      );
    }
  });

  it('leaves the template’s subdivide functions not written yet (they are in a comment)', () => {
    const rows = rowsOf(TEMPLATE);
    expect(Object.values(rows).map((r) => r.status)).toEqual(['missing', 'missing', 'missing']);
  });

  it('runs the template’s subdivide once uncommented: 2n + 1 frames, the inserted ones still to write', () => {
    const uncommented = TEMPLATE.replace('/*\nfunction subdivide(', 'function subdivide(').replace(
      'function subdivideLinear(',
      '/*\nfunction subdivideLinear(',
    );
    const rows = rowsOf(CORRECT + uncommented.slice(uncommented.indexOf('function subdivide(')));
    expect(rows['subdivide:count'].status).toBe('pass');
    expect(rows['subdivide:even'].status).toBe('pass');
    expect(rows['subdivide:values'].status).toBe('fail');
  });

  it('has a hint for every check, each linking to a write-up anchor', () => {
    for (const key of SUBDIVIDE_HINT_KEYS) {
      expect(subdivideHint(key).anchor).toMatch(/^#(subdivision|direct-r)$/);
    }
  });
});

describe('runSubdivideChecks on broken implementations', () => {
  it('fails only the end rule for x(n+1) read as 0, naming the typo, the frame and both values', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE_TYPO);
    expect(failing(rows)).toEqual(['subdivide:ends']);
    const ends = rows['subdivide:ends'];
    expect(ends.hint.text).toMatch(
      /^Your last inserted frame is the rule with x\(n\+1\) read as 0/,
    );
    expect(ends.hint.text).toMatch(/typo for x\(n\)/);
    expect(ends.hint.anchor).toBe('#subdivision');
    expect(ends.worst.label).toBe('the assignment’s keyframes');
    expect(ends.worst.frame).toBe(5);
    expect(ends.worst.quantity).toBe('position');
    expect(ends.worst.yours).toHaveLength(3);
    expect(ends.worst.rule).toHaveLength(3);
    expect(ends.worst.error).toBeGreaterThan(0.1);
  });

  it('names the wrap-around reading of x(n+1) when the last frame matches it', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE_TYPO_WRAP);
    expect(failing(rows)).toEqual(['subdivide:ends']);
    expect(rows['subdivide:ends'].hint.text).toMatch(
      /x\(n\+1\) read as the value at the other end/,
    );
  });

  it('reports a read past the end as the error it throws, with the line, in every check', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE_PAST_END);
    // undefined[k] is read inside the student's `rule`, where the error is reported.
    const line = (CORRECT + SUBDIVIDE_PAST_END).split('\n').findIndex((l) => l.includes('const rule =')) + 1; // prettier-ignore
    for (const row of Object.values(rows).filter((r) => r.fn === 'subdivide')) {
      expect(row.status, row.id).toBe('fail');
      expect(row.worst.message).toBe(
        `subdivide threw TypeError: cannot read property of undefined at line ${line}`,
      );
      expect(row.hint.text).toMatch(/index i \+ 2 at the last interval is n \+ 1/);
    }
  });

  it('fails only the levels check for a subdivide that keeps the assignment’s n = 3 as the list grows', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE_FIXED_N);
    expect(failing(rows)).toEqual(['subdivide:levels']);
    const levels = rows['subdivide:levels'];
    expect(levels.worst.label).toBe('the assignment’s keyframes, level 2 (7 frames in)');
    expect(levels.worst.message).toBe('7 frames in, 7 frames out (2n + 1 = 13 expected)');
    expect(levels.hint.text).toMatch(/Take n from the lengths of the lists/);
  });

  it('fails the count for 2n + 2 frames (and the checks that need the count: levels, cubics)', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE_ONE_TOO_MANY);
    expect(failing(rows)).toEqual(['subdivide:count', 'subdivide:levels', 'subdivide:cubics']);
    expect(rows['subdivide:count'].worst.message).toBe(
      '4 frames in, 8 frames out (2n + 1 = 7 expected)',
    );
    expect(rows['subdivide:count'].hint.text).toMatch(/2n \+ 1 frames out/);
  });

  it('fails only the inputs check for a subdivide that writes its result into its arguments', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE_IN_PLACE);
    expect(failing(rows)).toEqual(['subdivide:inputs']);
    const inputs = rows['subdivide:inputs'];
    expect(inputs.worst.message).toBe('positions had 4 entries and has 7 after the call');
    expect(inputs.failures).toBe(inputs.count);
    expect(inputs.hint.text).toMatch(/leave the arguments alone/);
  });

  it('fails only the levels check, with the φ hint, for a 4-point subdivide that keeps its φ', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE_PHI_KEPT);
    expect(failing(rows)).toEqual(['subdivide:levels']);
    const levels = rows['subdivide:levels'];
    expect(levels.worst.quantity).toBe('rotation');
    expect(levels.hint.text).toMatch(/must turn every R it is given into φ = RTophi\(R\) again/);
    // Besides the turned frames, the near-π keyframes show it from level 2 on.
    expect(levels.failures).toBeGreaterThan(levels.count / 200);
  });

  it('fails only the levels check, with the φ hint, for a linear subdivide that keeps its φ', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE_LINEAR_PHI_KEPT);
    expect(failing(rows)).toEqual(['subdivideLinear:levels']);
    expect(rows['subdivideLinear:levels'].worst.label).toMatch(/every rotation turned by 0\.4 rad/);
    expect(rows['subdivideLinear:levels'].hint.text).toMatch(/RTophi\(R\) again/);
  });

  it('gives the linear rule’s later levels the levels hint, never the kept-φ one', () => {
    // The linear rule keeps φ in the ball, so a kept φ cannot explain a wrong level 2.
    const rows = rowsOf(CORRECT + SUBDIVIDE_LINEAR_FIXED_PHI);
    const levels = rows['subdivideLinear:levels'];
    expect(levels.status).toBe('fail');
    expect(levels.worst.quantity).toBe('rotation');
    expect(levels.hint).toEqual(subdivideHint('levels'));
  });

  it('fails only “averages R” for a subdivideDirect that averages φ, saying its frames are rotations', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE_DIRECT_AS_PHI);
    expect(failing(rows)).toEqual(['subdivideDirect:averages-r']);
    const row = rows['subdivideDirect:averages-r'];
    expect(row.hint.text).toMatch(/^Your subdivideDirect returns rotations/);
    expect(row.hint.anchor).toBe('#direct-r');
    expect(row.note).toMatch(/^Your frames are all rotations/);
    expect(Math.abs(row.worstDet - 1)).toBeLessThan(1e-9);
    expect(row.worst.quantity).toBe('rotation');
    expect(row.worst.yours).toHaveLength(3);
  });

  it('compares to 1e-12: a last digit changed in the 4-point weights fails the inserted values', () => {
    const rows = rowsOf(CORRECT + SUBDIVIDE.replace(') / 16)', ') / 16.000001)'));
    expect(failing(rows)).toContain('subdivide:values');
    expect(rows['subdivide:values'].tolerance).toBe(VALUE_TOLERANCE);
    expect(rows['subdivide:values'].worst.error).toBeGreaterThan(VALUE_TOLERANCE);
    expect(rows['subdivide:values'].worst.error).toBeLessThan(1e-5);
  });

  it('fails the midpoint with brackets missing in the values and straight-line checks of linear', () => {
    const broken = SUBDIVIDE_LINEAR.replace('(v + b[k]) / 2', 'v + b[k] / 2');
    const rows = rowsOf(CORRECT + broken);
    expect(failing(rows)).toEqual(expect.arrayContaining(['subdivideLinear:values', 'subdivideLinear:lines'])); // prettier-ignore
    expect(rows['subdivideLinear:values'].hint.text).toMatch(/Brackets matter/);
  });
});
