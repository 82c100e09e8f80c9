import { describe, expect, it } from 'vitest';
import { phiToR } from '../../src/math/rotation.js';
import { CHECKS, rowFacts, runChecks } from '../../src/selfcheck/checks.js';
import { packFrames } from '../../src/selfcheck/frames.js';
import { ANCHORS } from '../../src/selfcheck/hints.js';
import { readAnswer, timeoutMessage } from '../../src/selfcheck/protocol.js';
import { densifyWith } from '../../src/selfcheck/studentPath.js';
import { studentFrom } from './compileStudent.js';
import { CORRECT, NAIVE } from './students.js';

const LIMIT = { capMs: 60_000 };
const checkRequest = { type: 'check', source: '' };

/** The answer the worker sends for a student's source, before structured cloning. */
function checksAnswer(source) {
  return {
    type: 'checks',
    rows: runChecks(studentFrom(source)).map(rowFacts),
    subdivideRows: [],
    elapsedMs: 12,
  };
}

const keyframes = [
  { position: [0, 0, 0], rotation: Array.from(phiToR([0, 0, 0])) },
  { position: [3, 1, 0], rotation: Array.from(phiToR([0, 2.9, 0])) },
  { position: [5, -1, 2], rotation: Array.from(phiToR([1.5, 0.3, -1])) },
];
const animateRequest = {
  type: 'animate',
  source: '',
  keyframes,
  levels: 3,
  closed: false,
  schemes: ['linear', 'four-point'],
};

function pathsAnswer(source) {
  const student = studentFrom(source);
  const paths = {};
  for (const scheme of animateRequest.schemes) {
    paths[scheme] = packFrames(densifyWith(keyframes, { scheme, levels: 3 }, student));
  }
  return { type: 'paths', paths, elapsedMs: 5 };
}

const refused = /^The self-check's answer was refused: it did not have /;

describe('readAnswer for the checks', () => {
  it('rebuilds every row of an honest answer with the page’s own titles, inputs and hints', () => {
    const answer = readAnswer(checkRequest, structuredClone(checksAnswer(NAIVE)), LIMIT);
    expect(answer.type).toBe('checks');
    expect(answer.elapsedMs).toBe(12);
    expect(answer.rows).toEqual(runChecks(studentFrom(NAIVE)));
  });

  it.each([
    ['a passing row with failures', (a) => Object.assign(a.rows[3], { status: 'pass' })],
    ['a passing row whose error is above the tolerance', (a) => Object.assign(a.rows[3], { status: 'pass', failures: 0, failedFns: [] })], // prettier-ignore
    ['a row count the check does not have', (a) => (a.rows[0].count = 2_000_000)],
    ['rows out of order', (a) => a.rows.reverse()],
    ['a missing row', (a) => a.rows.pop()],
    ['an extra row', (a) => a.rows.push(a.rows[0])],
    ['a worst input that is not one of the check’s', (a) => (a.rows[0].worst.index = 10_000)],
    ['a function name of its own', (a) => (a.rows[3].failedFns = ['<img src=x>'])],
    ['an error that is not a number', (a) => (a.rows[0].worst.error = '0')],
    ['a message on a passing row', (a) => (a.rows[0].worst.message = 'All 8 checks pass.')],
    ['rows that are not an array', (a) => (a.rows = { length: 8 })],
    ['another type of answer', (a) => (a.type = 'paths')],
  ])('refuses %s', (_, forge) => {
    const forged = structuredClone(checksAnswer(NAIVE));
    forge(forged);
    const answer = readAnswer(checkRequest, forged, LIMIT);
    expect(answer.type).toBe('error');
    expect(answer.kind).toBe('invalid');
    expect(answer.message).toMatch(refused);
  });

  it('takes no hint, title or link from the worker: they come from the page', () => {
    const forged = structuredClone(checksAnswer(NAIVE));
    for (const row of forged.rows) {
      Object.assign(row, { title: 'Forged', hint: { anchor: 'https://example.com/', text: 'x' } });
    }
    const answer = readAnswer(checkRequest, forged, LIMIT);
    const anchors = Object.values(ANCHORS);
    for (const row of answer.rows) {
      expect(row.title).toBe(CHECKS.find((c) => c.id === row.id).title);
      if (row.hint) expect(anchors).toContain(row.hint.anchor);
    }
  });

  it('cuts a long message from the worker to 600 characters', () => {
    const forged = structuredClone(checksAnswer(NAIVE));
    forged.rows[3].worst = { index: 0, error: null, fn: 'RTophi', message: 'x'.repeat(1e6) };
    const answer = readAnswer(checkRequest, forged, LIMIT);
    expect(answer.rows[3].worst.message).toHaveLength(600);
  });
});

describe('readAnswer for the paths', () => {
  it('measures the deviation itself, from the frames', () => {
    const honest = pathsAnswer(CORRECT);
    const answer = readAnswer(animateRequest, structuredClone(honest), LIMIT);
    expect(answer.type).toBe('paths');
    for (const scheme of animateRequest.schemes) {
      expect(answer.paths[scheme].deviation).toBeLessThan(1e-12);
      expect(answer.paths[scheme].frames.count).toBe(17);
    }
    const forged = structuredClone(pathsAnswer(NAIVE.replace('2 * Math.sin', '3 * Math.sin')));
    forged.paths.linear.deviation = 0;
    const read = readAnswer(animateRequest, forged, LIMIT);
    expect(read.paths.linear.deviation).toBeGreaterThan(0.1);
  });

  it.each([
    ['2,000,000 frames', (a) => (a.paths.linear = { count: 2_000_000, positions: new Float64Array(6e6), rotations: new Float64Array(18e6) })], // prettier-ignore
    ['a frame count that disagrees with the arrays', (a) => (a.paths.linear.count = 16)],
    ['a NaN in a rotation', (a) => (a.paths['four-point'].rotations[40] = NaN)],
    ['plain arrays instead of Float64Array', (a) => (a.paths.linear.positions = Array.from(a.paths.linear.positions))], // prettier-ignore
    ['a scheme that was not asked for', (a) => (a.paths.slerp = a.paths.linear)],
    ['a missing scheme', (a) => delete a.paths.linear],
  ])('refuses %s', (_, forge) => {
    const forged = structuredClone(pathsAnswer(CORRECT));
    forge(forged);
    const answer = readAnswer(animateRequest, forged, LIMIT);
    expect(answer.kind).toBe('invalid');
    expect(answer.message).toMatch(refused);
  });
});

describe('readAnswer for failures', () => {
  it('keeps an error’s kind and message, and refuses a kind it does not know', () => {
    const error = { type: 'error', kind: 'threw', fn: 'phiToR', message: 'phiToR threw Error: x' };
    expect(readAnswer(checkRequest, error, LIMIT)).toEqual({ ...error, elapsedMs: 0 });
    expect(readAnswer(checkRequest, { ...error, kind: 'pass' }, LIMIT).kind).toBe('invalid');
  });

  it('says a worker that stopped without an answer most likely ran out of memory', () => {
    const answer = readAnswer(checkRequest, { type: 'error', kind: 'crashed', message: '' }, LIMIT);
    expect(answer.message).toMatch(/stopped without an answer.*used up the memory/);
  });
});

describe('timeoutMessage', () => {
  it('names the stage that did not finish, and the function that had not returned', () => {
    const stalled = (running) => timeoutMessage({ reason: 'stalled', running }, 60_000);
    expect(stalled({ stage: 'define' })).toMatch(
      /^Your code was stopped while it was being defined: .* after 112 times the work of the largest call of a correct solution/,
    );
    expect(
      stalled({ stage: 'call', fn: 'RTophi', call: 5, input: [1, 0, 0, 0, 1, 0, 0, 0, 1] }),
    ).toMatch(/^Your code was stopped: RTophi had not returned from call 5 \(the 4 before it returned\), with R = \[\[1, 0, 0\], \[0, 1, 0\], \[0, 0, 1\]\], after 112 times/); // prettier-ignore
    expect(stalled({ stage: 'call', fn: 'phiToR', call: 1, input: [0, 0, 1] })).toMatch(
      /phiToR had not returned from its first call, with phi = \[0, 0, 1\]/,
    );
  });

  it('names a subdivide function that had not returned, with the frames it was given', () => {
    for (const fn of ['subdivide', 'subdivideLinear', 'subdivideDirect']) {
      const message = timeoutMessage(
        { reason: 'stalled', running: { stage: 'call', fn, call: 3, input: { frames: 21 } } },
        60_000,
      );
      expect(message).toMatch(
        new RegExp(`^Your code was stopped: ${fn} had not returned from call 3 \\(the 2 before it returned\\), given 21 frames`), // prettier-ignore
      );
    }
  });

  it('says the cap, a silent worker or an unknown call without naming a function', () => {
    expect(timeoutMessage({ reason: 'cap', running: null }, 60_000)).toMatch(
      /^Your code was stopped after 60 s, the longest a check may take: its calls returned/,
    );
    expect(timeoutMessage({ reason: 'silent', running: null }, 60_000)).toMatch(
      /^Your code was stopped: the engine running it gave no sign of life for 10 s/,
    );
    expect(
      timeoutMessage(
        { reason: 'stalled', running: { stage: 'call', fn: 'alert', call: 1 } },
        60_000,
      ),
    ).toBe(
      'Your code was stopped: a call did not return. Is there a loop that never ends (a while whose condition stays true)?',
    );
  });
});
