import { describe, expect, it } from 'vitest';
import { checkSource } from '../../src/selfcheck/checkSource.js';
import { CORRECT, ENDLESS, NAIVE } from './students.js';
import { ALL_CORRECT } from './subdivideStudents.js';

describe('checkSource', () => {
  it('passes every check of a careful solution with its three subdivide functions', async () => {
    const answer = await checkSource(ALL_CORRECT);
    expect(answer.type).toBe('checks');
    expect(answer.rows.map((row) => row.status)).toEqual(new Array(8).fill('pass'));
    const functions = new Set(answer.subdivideRows.map((row) => row.fn));
    expect([...functions]).toEqual(['subdivide', 'subdivideLinear', 'subdivideDirect']);
    expect(answer.subdivideRows.map((row) => row.status)).toEqual(new Array(20).fill('pass'));
  });

  it('gives the rows the page shows: titles, inputs and hints of the page’s own tables', async () => {
    const answer = await checkSource(NAIVE);
    const failed = answer.rows.filter((row) => row.status === 'fail');
    expect(failed.length).toBeGreaterThan(0);
    for (const row of failed) expect(row.hint).not.toBeNull();
    for (const row of answer.rows.filter((r) => r.status === 'pass')) expect(row.hint).toBeNull();
    expect(answer.subdivideRows.every((row) => row.status === 'missing')).toBe(true);
    expect((await checkSource(CORRECT)).rows.every((row) => row.status === 'pass')).toBe(true);
  });

  it('stops an endless loop by its work, with the page’s message', async () => {
    const answer = await checkSource(ENDLESS);
    expect(answer.type).toBe('timeout');
    expect(answer.message).toMatch(/^Your code was stopped: phiToR had not returned from its first call/); // prettier-ignore
  });

  it('says what is wrong with code that does not parse', async () => {
    const answer = await checkSource('function phiToR(phi) { return [1, 2; }');
    expect(answer).toMatchObject({ type: 'error', kind: 'compile' });
    expect(answer.message).toMatch(/^Your code does not parse: SyntaxError/);
  });
});
