import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { phiToR, RToPhi, toRows, fromRows } from '../../src/math/rotation.js';
import { CHECKS, runCheck, runChecks, TOLERANCE } from '../../src/selfcheck/checks.js';
import { HINTED_CHECKS } from '../../src/selfcheck/hints.js';
import { TEMPLATE } from '../../src/selfcheck/template.js';
import { studentFrom } from './compileStudent.js';
import { CORRECT, NAIVE, NAIVE_UNGUARDED, NO_RETURN, TRANSPOSED } from './students.js';

const byId = (rows) => Object.fromEntries(rows.map((row) => [row.id, row]));

/** The page's own functions in the student's layout, the best a student can do. */
const reference = {
  phiToR: (phi) => phiToR(phi),
  RToPhi: (R) => RToPhi(R),
};

describe('runChecks', () => {
  it('passes every check for the page’s own functions, with errors at rounding level', () => {
    const rows = runChecks(reference);
    expect(rows.map((r) => r.status)).toEqual(CHECKS.map(() => 'pass'));
    for (const row of rows) expect(row.worst.error).toBeLessThan(1e-14);
  });

  it('passes every check for a careful student implementation', () => {
    const rows = runChecks(studentFrom(CORRECT));
    expect(rows.filter((r) => r.status !== 'pass').map((r) => r.id)).toEqual([]);
    for (const row of rows) expect(row.worst.error).toBeLessThan(1e-13);
  });

  it('fails exactly the small-angle, near-π and exactly-π checks of the naive acos/sin version', () => {
    const rows = byId(runChecks(studentFrom(NAIVE)));
    const failed = Object.values(rows)
      .filter((r) => r.status === 'fail')
      .map((r) => r.id);
    expect(failed.sort()).toEqual(['half-turn', 'near-pi', 'small-angles']);
    for (const id of failed) expect(rows[id].failedFns).toEqual(['RTophi']);
  });

  it('counts the failing inputs: none where a check passes, only RTophi’s where it fails', () => {
    const rows = byId(runChecks(studentFrom(NAIVE)));
    expect(rows['known-values'].failures).toBe(0);
    const small = rows['small-angles'];
    // Every small-angle case has one phiToR and one RTophi input; phiToR passes them all.
    expect(small.failures).toBeGreaterThanOrEqual(18);
    expect(small.failures).toBeLessThanOrEqual(small.count / 2);
  });

  it('reports the naive version’s lost small angle as a relative error of 1 at θ ≤ 1e-8', () => {
    const row = byId(runChecks(studentFrom(NAIVE)))['small-angles'];
    expect(row.worst.error).toBe(1);
    expect(row.worst.label).toMatch(/^θ = 1e-(8|10|12) about /);
    expect(row.worst.fn).toBe('RTophi');
    expect(row.worst.input.R).toHaveLength(3);
  });

  it('gives each failure of the naive version the hint for RTophi, with its section', () => {
    const rows = byId(runChecks(studentFrom(NAIVE)));
    expect(rows['small-angles'].hint.text).toMatch(/acos of the trace/);
    expect(rows['small-angles'].hint.anchor).toBe('#rodrigues');
    expect(rows['near-pi'].hint.text).toMatch(/sin θ → 0/);
    expect(rows['near-pi'].hint.anchor).toBe('#near-pi');
    expect(rows['half-turn'].hint.anchor).toBe('#near-pi');
    expect(rows['known-values'].hint).toBeNull();
  });

  it('reports the NaN of an unguarded division at the zero vector with the message', () => {
    const row = byId(runChecks(studentFrom(NAIVE_UNGUARDED)))['zero-vector'];
    expect(row.status).toBe('fail');
    expect(row.worst.message).toBe('phiToR returned R[0][0] = NaN');
    expect(row.worst.input).toEqual({ phi: [0, 0, 0] });
    expect(row.hint.text).toMatch(/0\/0 = NaN/);
  });

  it('catches a transposed phiToR in the known values, with the phiToR hint', () => {
    const rows = byId(runChecks(studentFrom(TRANSPOSED)));
    expect(rows['known-values'].status).toBe('fail');
    expect(rows['known-values'].failedFns).toEqual(['phiToR']);
    expect(Math.abs(rows['known-values'].worst.error - 2)).toBeLessThan(1e-12);
    expect(rows['known-values'].hint.text).toMatch(/transpose/);
    expect(rows.orthogonality.status).toBe('pass');
  });

  it('reports a missing return as a shape problem in every check', () => {
    const rows = runChecks(studentFrom(NO_RETURN));
    for (const row of rows) {
      expect(row.status).toBe('fail');
      expect(row.worst.message).toMatch(/returned undefined \(did you forget `return`\?\)/);
    }
    expect(byId(rows).shapes.hint.text).toMatch(/3 rows of 3 numbers/);
  });

  it('fails the untouched template on the known values but finds no shape problem', () => {
    const rows = byId(runChecks(studentFrom(TEMPLATE)));
    expect(rows['known-values'].status).toBe('fail');
    expect(rows.shapes.status).toBe('pass');
  });

  it('has a hint for every check', () => {
    expect(CHECKS.map((c) => c.id).sort()).toEqual([...HINTED_CHECKS].sort());
  });
});

describe('runCheck', () => {
  it('fails a function that is off by twice the tolerance at one random input only', () => {
    const check = CHECKS.find((c) => c.id === 'round-trip');
    let calls = 0;
    const student = {
      phiToR: reference.phiToR,
      RToPhi: (R) => {
        calls++;
        const phi = RToPhi(R);
        if (calls === 17) phi[1] += 2 * TOLERANCE;
        return phi;
      },
    };
    const row = runCheck(check, student);
    expect(row.status).toBe('fail');
    expect(row.worst.label).toBe('RTophi(phiToR(φ)), random rotation #17');
    expect(Math.abs(row.worst.error - 2 * TOLERANCE)).toBeLessThan(1e-15);
  });

  it('keeps NaN as the worst error even when larger numbers follow', () => {
    const check = CHECKS.find((c) => c.id === 'orthogonality');
    let calls = 0;
    const student = {
      phiToR: (phi) => {
        const R = phiToR(phi);
        calls++;
        if (calls === 1) return R.map(() => NaN);
        if (calls === 2) return R.map((x) => 5 * x);
        return R;
      },
      RToPhi: reference.RToPhi,
    };
    expect(Number.isNaN(runCheck(check, student).worst.error)).toBe(true);
  });

  it('accepts either sign at exactly π for any axis', () => {
    const check = CHECKS.find((c) => c.id === 'half-turn');
    const flipped = { phiToR: reference.phiToR, RToPhi: (R) => RToPhi(R).map((x) => -x) };
    expect(runCheck(check, flipped).status).toBe('pass');
  });

  it('rejects the antipode away from π', () => {
    const check = CHECKS.find((c) => c.id === 'known-values');
    const flipped = { phiToR: reference.phiToR, RToPhi: (R) => RToPhi(R).map((x) => -x) };
    expect(runCheck(check, flipped).status).toBe('fail');
  });

  it('gives the student a copy of the input so an in-place change harms nothing', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.1, max: 3, noNaN: true }), (theta) => {
        const student = studentFrom(
          'function phiToR(p) { const R = [[1,0,0],[0,1,0],[0,0,1]]; p[0] = 99; return R; }\n' +
            'function RTophi(R) { R[0][0] = 99; return [0, 0, 0]; }',
        );
        const R = phiToR([theta, 0, 0]);
        const before = Array.from(R);
        student.RToPhi(R);
        expect(Array.from(R)).toEqual(before);
        expect(fromRows(toRows(R))).toEqual(R);
      }),
      { numRuns: 5 },
    );
  });
});
