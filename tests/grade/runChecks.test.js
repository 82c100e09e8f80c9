// The grader's adapter to the self-check in Node: the page's answers, limits and sentences.
import { describe, expect, it } from 'vitest';
import { checkInEngine, readStop, stoppedByClock } from '../../src/grade/runChecks.js';
import { ENDLESS } from '../selfcheck/students.js';
import { ALL_CORRECT } from '../selfcheck/subdivideStudents.js';

describe('checkInEngine', () => {
  it('gives the panel’s answer and the progress reports a thread keeper hears', async () => {
    const reports = [];
    const answer = await checkInEngine(ALL_CORRECT, { onProgress: (p) => reports.push({ ...p }) });
    expect(answer.type).toBe('checks');
    expect(answer.rows.map((row) => row.status)).toEqual(new Array(8).fill('pass'));
    // The first report comes as the code starts; how many follow depends on the machine.
    expect(reports[0]).toEqual({ type: 'progress', stage: 'define', fn: '', calls: 0 });
    for (const report of reports.slice(1)) expect(report).toMatchObject({ type: 'progress', stage: 'call' }); // prettier-ignore
  });

  it('stops an endless loop by the engine’s work budget, naming the function, not by a clock', async () => {
    const answer = await checkInEngine(ENDLESS);
    expect(answer.type).toBe('timeout');
    expect(answer.message).toMatch(/^Your code was stopped: phiToR had not returned from its first call/); // prettier-ignore
    expect(stoppedByClock(answer)).toBe(false);
  });
});

describe('readStop and stoppedByClock', () => {
  it('read the keeper’s stops as the page reads its supervisor’s, and tell a clock’s stop from the work budget’s', () => {
    const capped = readStop('', { type: 'timeout', reason: 'cap' });
    expect(capped.message).toMatch(
      /^Your code was stopped after 60 s, the longest a check may take/,
    );
    expect(stoppedByClock(capped)).toBe(true);
    expect(stoppedByClock(readStop('', { type: 'timeout', reason: 'cap' }, 500), 500)).toBe(true);
    expect(stoppedByClock(readStop('', { type: 'timeout', reason: 'silent' }))).toBe(true);
    const crashed = readStop('', { type: 'error', kind: 'crashed', message: 'heap' });
    expect(crashed.message).toMatch(/^The worker running your code stopped without an answer \(heap\)/); // prettier-ignore
    expect(stoppedByClock(crashed)).toBe(false);
    expect(stoppedByClock({ type: 'checks', rows: [], subdivideRows: [] })).toBe(false);
  });
});
