// The worker threads of npm run grade: the time limit kept by the pool, threads replaced after
// a run it stopped, and a thread that stops without an answer.
import { afterAll, describe, expect, it } from 'vitest';
import { createCheckPool } from '../../scripts/grade/pool.js';
import { ALL_CORRECT } from '../selfcheck/subdivideStudents.js';

const pools = [];
const pool = (options) => {
  const made = createCheckPool({ size: 1, ...options });
  pools.push(made);
  return made;
};
afterAll(() => Promise.all(pools.map((p) => p.close())));

const BACKTRACKING = "function phiToR(phi) { /(a+)+b/.test('a'.repeat(40)); return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]; }\nfunction RTophi(R) { return [0, 0, 0]; }"; // prettier-ignore

describe('createCheckPool', () => {
  it('stops a regular expression that backtracks without end, then grades the next submission', async () => {
    const checks = pool();
    const stopped = await checks.check(BACKTRACKING);
    expect(stopped.type).toBe('timeout');
    expect(stopped.message).toMatch(/^Your code was stopped after 2 s: phiToR had not returned from its first call/); // prettier-ignore
    const graded = await checks.check(ALL_CORRECT);
    expect(graded.type).toBe('checks');
    expect(graded.rows.every((row) => row.status === 'pass')).toBe(true);
  }, 30_000);

  it('ends a thread that never answers at the time limit, with the page’s message', async () => {
    const stuck = pool({ script: new URL('./fixtures/stuckWorker.js', import.meta.url) });
    const answer = await stuck.check('function phiToR() {}');
    expect(answer.type).toBe('timeout');
    expect(answer.message).toMatch(/^Your code was stopped after 2 s while it was being defined/);
  }, 30_000);

  it('answers for a thread that stops without an answer, and starts another', async () => {
    const stuck = pool({ script: new URL('./fixtures/stuckWorker.js', import.meta.url) });
    const answer = await stuck.check('exit');
    expect(answer).toMatchObject({ type: 'error', kind: 'crashed' });
    expect(answer.message).toMatch(/^The worker running your code stopped without an answer/);
    expect((await stuck.check('again')).type).toBe('timeout');
  }, 30_000);
});
