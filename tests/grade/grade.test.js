import { strToU8, zipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { gradeClass, resultsOf } from '../../src/grade/grade.js';
import { readStop } from '../../src/grade/runChecks.js';

const zip = (code) => zipSync({ 'interpolation/student.js': strToU8(code) });
const CHECKS = { type: 'checks', rows: [{ status: 'pass' }, { status: 'fail', title: 'Near π', what: 'θ near π', worst: { message: 'RTophi returned NaN' }, hint: { text: 'Use the symmetric part.', anchor: '#near-pi', linkText: 'Numerical care near θ = π' } }], subdivideRows: [{ fn: 'subdivide', status: 'pass' }, { fn: 'subdivide', status: 'fail', title: 'Ends', what: 'ends', worst: { error: 0.5, label: 'four keyframes' }, hint: null }, { fn: 'subdivideLinear', status: 'missing' }, { fn: 'subdivideDirect', status: 'missing' }] }; // prettier-ignore
// The page's answers for a loop the engine stopped by its work, and for runs a clock stopped.
const LOOPS = readStop('', { type: 'timeout', reason: 'stalled', running: { stage: 'call', fn: 'phiToR', call: 1, input: [1, 0, 0] } }); // prettier-ignore
const CAPPED = readStop('', { type: 'timeout', reason: 'cap' });
const SILENT = readStop('', { type: 'timeout', reason: 'silent' });

describe('resultsOf', () => {
  it('counts the conversion rows and each written subdivide function’s rows', () => {
    const r = resultsOf(CHECKS);
    expect([r.checksPassed, r.checksTotal, r.subdivides]).toEqual([1, 2, { subdivide: '1/2', subdivideLinear: 'missing', subdivideDirect: 'missing' }]); // prettier-ignore
    expect(r.failed.map((f) => [f.group, f.title, f.worst])).toEqual([['phiToR and RTophi', 'Near π', 'RTophi returned NaN'], ['subdivide', 'Ends', 'worst error 5.0e-1 at four keyframes']]); // prettier-ignore
  });
  it('makes any other answer a problem', () => {
    expect(LOOPS.message).toMatch(/^Your code was stopped: phiToR had not returned from its first call, with phi = \[1, 0, 0\]/); // prettier-ignore
    expect(resultsOf(LOOPS)).toEqual({ problem: `student.js could not be checked: ${LOOPS.message}` }); // prettier-ignore
    expect(resultsOf({ type: 'error', kind: 'compile', message: 'Your code does not parse.' })).toEqual({ problem: 'student.js could not be checked: Your code does not parse.' }); // prettier-ignore
  });
});

describe('gradeClass', () => {
  it('runs a submission a clock stopped once more, alone, after the others; a stop by the work budget is final', async () => {
    const calls = [];
    let running = 0;
    let most = 0;
    const answers = { slow: [CAPPED, CHECKS], silent: [SILENT, SILENT], loops: [LOOPS] };
    const check = async (code) => {
      const k = calls.filter((c) => c === code).length;
      calls.push(code);
      most = Math.max(most, ++running);
      await new Promise((resolve) => setTimeout(resolve, 1));
      running--;
      return answers[code]?.[k] ?? CHECKS;
    };
    const submissions = ['a', 'slow', 'loops', 'silent', 'b', 'c'].map((code) => ({ file: `${code}.zip`, read: async () => zip(code) })); // prettier-ignore
    const grades = await gradeClass(submissions, { check, concurrency: 2 });
    expect(most).toBe(2);
    expect(calls.length).toBe(8);
    expect(calls.slice(6).sort()).toEqual(['silent', 'slow']);
    expect(grades.map((g) => [g.file, g.checksPassed, g.problem])).toEqual([['a.zip', 1, ''], ['slow.zip', 1, ''], ['loops.zip', null, `student.js could not be checked: ${LOOPS.message}`], ['silent.zip', null, `student.js could not be checked: ${SILENT.message}`], ['b.zip', 1, ''], ['c.zip', 1, '']]); // prettier-ignore
  });

  it('keeps the bytes of captures only up to captureBytes over the class, counting every capture', async () => {
    // 2 MB of PNG inflate from about 2 kB (a zip may hold 64 MB of them: a few dozen such
    // zips would fill the page's memory).
    const png = new Uint8Array(2 * 2 ** 20);
    png.set([137, 80, 78, 71, 13, 10, 26, 10]);
    const bomb = zipSync({ 'student.js': strToU8('x'), 'images/a.png': png, 'images/b.png': png }, { level: 9 }); // prettier-ignore
    expect(bomb.length).toBeLessThan(20_000);
    const submissions = Array.from({ length: 6 }, (_, k) => ({ file: `s${k}.zip`, bytes: bomb }));
    const grades = await gradeClass(submissions, { check: async () => CHECKS, captureBytes: 9 * 2 ** 20 }); // prettier-ignore
    const kept = grades.flatMap((g) => g.captures).reduce((sum, c) => sum + c.bytes.length, 0);
    expect(kept).toBe(4 * 2 * 2 ** 20);
    expect(grades.map((g) => g.captures.length)).toEqual(new Array(6).fill(2));
    expect(grades[5].captures.map((c) => [c.path, c.bytes.length])).toEqual([['images/a.png', 0], ['images/b.png', 0]]); // prettier-ignore
  });

  it('gives a zip that cannot be read or unzipped a problem and grades the others', async () => {
    const check = async () => CHECKS;
    const grades = await gradeClass(
      [
        { file: 'gone.zip', read: () => Promise.reject(new Error('ENOENT')) },
        { file: 'disk.zip', bytes: zip('x') },
        { file: 'ok.zip', bytes: zip('y') },
      ],
      { check, onOpened: (file) => { if (file === 'disk.zip') throw new Error('no space left'); } }, // prettier-ignore
    );
    expect(grades.map((g) => g.problem)).toEqual(['It could not be read: ENOENT', 'It could not be unzipped: no space left', '']); // prettier-ignore
  });
});
