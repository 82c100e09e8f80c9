// The worker threads of npm run grade: a loop stopped by the engine's work budget, with the
// page's sentence naming the function; the clocks the pool keeps as the page's supervisor does
// (a silent thread, the outer cap); threads replaced after a run it stopped, and a thread that
// stops without an answer.
import { afterAll, describe, expect, it } from 'vitest';
import { createCheckPool } from '../../scripts/grade/pool.js';
import { stoppedByClock } from '../../src/grade/runChecks.js';
import { WORKER_SILENCE_LIMIT_MS } from '../../src/state/limits.js';
import { ALL_CORRECT } from '../selfcheck/subdivideStudents.js';

const pools = [];
const pool = (options) => {
  const made = createCheckPool({ size: 1, ...options });
  pools.push(made);
  return made;
};
afterAll(() => Promise.all(pools.map((p) => p.close())));

const STUCK = new URL('./fixtures/stuckWorker.js', import.meta.url);
const BACKTRACKING = "function phiToR(phi) { /(a+)+b/.test('a'.repeat(40)); return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]; }\nfunction RTophi(R) { return [0, 0, 0]; }"; // prettier-ignore

describe('createCheckPool', () => {
  it('stops a regular expression that backtracks without end by its work, naming phiToR, then grades the next submission', async () => {
    const checks = pool();
    const stopped = await checks.check(BACKTRACKING);
    expect(stopped.type).toBe('timeout');
    expect(stopped.message).toMatch(/^Your code was stopped: phiToR had not returned from its first call, with phi = \[1\.5707963267948966, 0, 0\], after 112 times the work of the largest call of a correct solution/); // prettier-ignore
    expect(stoppedByClock(stopped)).toBe(false);
    const graded = await checks.check(ALL_CORRECT);
    expect(graded.type).toBe('checks');
    expect(graded.rows.map((row) => row.status)).toEqual(new Array(8).fill('pass'));
    expect(graded.subdivideRows.map((row) => row.status)).toEqual(new Array(20).fill('pass'));
  }, 60_000);

  it('ends a thread that falls silent after WORKER_SILENCE_LIMIT_MS, with the page’s message', async () => {
    const stuck = pool({ script: STUCK });
    const answer = await stuck.check('function phiToR() {}');
    expect(answer.type).toBe('timeout');
    expect(answer.message).toMatch(new RegExp(`^Your code was stopped: the engine running it gave no sign of life for ${WORKER_SILENCE_LIMIT_MS / 1000} s`)); // prettier-ignore
    expect(stoppedByClock(answer)).toBe(true);
  }, 60_000);

  it('ends a thread that keeps reporting but never answers at the cap, with the page’s message', async () => {
    const chatty = pool({ script: STUCK, capMs: 500 });
    const answer = await chatty.check('chatty');
    expect(answer.type).toBe('timeout');
    expect(answer.message).toMatch(/^Your code was stopped after 0\.5 s, the longest a check may take: its calls returned/); // prettier-ignore
    expect(stoppedByClock(answer, 500)).toBe(true);
  }, 60_000);

  it('answers for a thread that stops without an answer, and starts another', async () => {
    const stuck = pool({ script: STUCK, capMs: 500 });
    const answer = await stuck.check('exit');
    expect(answer).toMatchObject({ type: 'error', kind: 'crashed' });
    expect(answer.message).toMatch(/^The worker running your code stopped without an answer/);
    expect((await stuck.check('chatty')).type).toBe('timeout');
  }, 60_000);
});
