// The check results the project's page shows, from a real run of the checks in the engine.
import { createHash } from 'node:crypto';
import { describe, expect, it } from 'vitest';
import { runChecks } from '../../../src/selfcheck/checks.js';
import { wrapStudentSubdivides } from '../../../src/selfcheck/subdivideBridge.js';
import { runSubdivideChecks } from '../../../src/selfcheck/subdivideChecks.js';
import { formatError } from '../../../src/ui/selfcheck/format.js';
import { checkReport } from '../../../src/ui/selfcheck/project.js';
import { compileStudent, studentFrom } from '../../selfcheck/compileStudent.js';
import { NAIVE } from '../../selfcheck/students.js';
import { SUBDIVIDE } from '../../selfcheck/subdivideStudents.js';

/** The worker's answer to "Run checks" for a source. */
function answerOf(source) {
  const student = studentFrom(source);
  return {
    type: 'checks',
    rows: runChecks(student),
    subdivideRows: runSubdivideChecks(student, wrapStudentSubdivides(compileStudent(source))),
  };
}

describe('checkReport', () => {
  const date = new Date('2026-04-09T10:00:00Z');
  const source = NAIVE + SUBDIVIDE;
  const answer = answerOf(source);
  const report = checkReport(answer, '5 of 8 checks pass.', date, source);

  it('keeps the date and the summary, and names the code checked by its SHA-256', () => {
    expect(report.date).toBe('2026-04-09T10:00:00.000Z');
    expect(report.summary).toBe('5 of 8 checks pass.');
    expect(report.sha256).toBe(createHash('sha256').update(source).digest('hex'));
  });

  it('keeps no rows of a run that ended without results, and says why', () => {
    const message = 'Your code was stopped: phiToR had not returned from its first call.';
    const stopped = checkReport({ type: 'timeout', message }, '', date, source);
    expect(stopped).toEqual({ date: date.toISOString(), summary: message, rows: [], sha256: report.sha256 }); // prettier-ignore
  });

  it('has a row per conversion check, then per subdivide check, grouped by function', () => {
    expect(report.rows.slice(0, answer.rows.length).map((r) => r.title)).toEqual(answer.rows.map((r) => r.title)); // prettier-ignore
    expect(report.rows.slice(0, answer.rows.length).every((r) => r.group === 'phiToR and RTophi')).toBe(true); // prettier-ignore
    const groups = new Set(report.rows.slice(answer.rows.length).map((r) => r.group));
    expect([...groups]).toEqual(['subdivide', 'subdivideLinear', 'subdivideDirect']);
    expect(report.rows.find((r) => r.group === 'subdivideLinear')).toMatchObject({ status: 'missing', error: '—' }); // prettier-ignore
  });

  it('writes a failed check’s worst error as the panel does: its sentence, or the number', () => {
    const failed = answer.rows.filter((r) => r.status === 'fail');
    expect(failed.length).toBeGreaterThan(0);
    const shown = Object.fromEntries(report.rows.map((r) => [r.title, r.error]));
    expect(failed.some((r) => r.worst.message)).toBe(true);
    for (const row of failed) {
      expect(shown[row.title]).toBe(row.worst.message ?? formatError(row.worst.error));
    }
    expect(shown[answer.rows.find((r) => r.status === 'pass').title]).toMatch(/^(0|\d\.\de-\d+)$/);
  });

  it('leaves out subdivide rows it cannot read, keeping the conversion rows', () => {
    const bad = checkReport({ type: 'checks', rows: answer.rows, subdivideRows: [{ nonsense: true }] }, 'x', date, source); // prettier-ignore
    expect(bad.rows).toHaveLength(answer.rows.length);
  });
});
