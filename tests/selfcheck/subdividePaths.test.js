import { describe, expect, it } from 'vitest';
import { thrownBy } from '../helpers/thrown.js';
import { StudentCodeError } from '../../src/selfcheck/bridge.js';
import { wrapStudentSubdivides } from '../../src/selfcheck/subdivideBridge.js';
import { subdivideTimes } from '../../src/selfcheck/subdividePaths.js';
import { Interrupted } from '../../src/selfcheck/thrown.js';
import { PRESETS } from '../../src/state/presets.js';
import { compileStudent } from './compileStudent.js';
import { CORRECT } from './students.js';
import { ALL_CORRECT, SUBDIVIDE } from './subdivideStudents.js';

const keyframes = PRESETS.find((p) => p.id === 'default').keyframes();

/**
 * The wrapped subdivide `fn` of `source`, and the same code, compiled apart (its globals its
 * own), making its passes on the page's side.
 */
function bothWays(source, fn = 'subdivide') {
  const inside = wrapStudentSubdivides(compileStudent(source))[fn];
  const other = wrapStudentSubdivides(compileStudent(source))[fn];
  const onPage = Object.assign((frames, options) => other(frames, options), { times: () => null }); // prettier-ignore
  return { inside, onPage };
}

/** A subdivide that misbehaves from pass `pass` on, as `change` says (code run on the frames x, R). */
function fromPass(pass, change) {
  return `${CORRECT}\nlet pass = 0;\n${SUBDIVIDE.replace('return { positions: x, rotations: R };', `if (++pass >= ${pass}) { ${change} }\n  return { positions: x, rotations: R };`)}`; // prettier-ignore
}

describe('subdivideTimes', () => {
  it('makes the passes inside the engine with exactly the frames of the page’s passes', () => {
    for (const fn of ['subdivide', 'subdivideLinear', 'subdivideDirect']) {
      const { inside, onPage } = bothWays(ALL_CORRECT, fn);
      const a = subdivideTimes(inside, fn, keyframes, 5);
      const b = subdivideTimes(onPage, fn, keyframes, 5);
      expect(a.positions.length, fn).toBe((keyframes.length - 1) * 32 + 1);
      expect(a.positions.map((p) => Array.from(p))).toEqual(b.positions.map((p) => Array.from(p)));
      expect(a.rotations.map((R) => Array.from(R))).toEqual(b.rotations.map((R) => Array.from(R)));
    }
  });

  it.each([
    ['a frame too many at pass 3', 3, 'x.push(x[0]); R.push(R[0]);'],
    ['a NaN at pass 2', 2, 'x[1] = [NaN, 0, 0];'],
    ['a position of 4 numbers at pass 2', 2, 'x[2] = [1, 2, 3, 4];'],
    ['a throw at pass 3', 3, "throw new Error('pass ' + pass);"],
  ])('says the same of %s as the page’s passes do', (_, pass, change) => {
    const { inside, onPage } = bothWays(fromPass(pass, change));
    const a = thrownBy(() => subdivideTimes(inside, 'subdivide', keyframes, 5));
    const b = thrownBy(() => subdivideTimes(onPage, 'subdivide', keyframes, 5));
    expect(a).toBeInstanceOf(StudentCodeError);
    expect(a.message).toBe(b.message);
  });

  it('keeps typed arrays a subdivide answers with, as the page’s passes do', () => {
    const source = fromPass(1, 'for (let k = 0; k < x.length; k++) x[k] = Float64Array.from(x[k]);'); // prettier-ignore
    const { inside, onPage } = bothWays(source);
    const a = subdivideTimes(inside, 'subdivide', keyframes, 4);
    const b = subdivideTimes(onPage, 'subdivide', keyframes, 4);
    expect(a.positions.map((p) => Array.from(p))).toEqual(b.positions.map((p) => Array.from(p)));
  });

  it('names the pass that did not return, by its call and the frames it was given', () => {
    const { inside } = bothWays(fromPass(3, 'for (;;) {}'));
    const error = thrownBy(() => subdivideTimes(inside, 'subdivide', keyframes, 5));
    expect(error).toBeInstanceOf(Interrupted);
    // Pass 3 was given the answer of pass 2: (n − 1) · 4 + 1 frames.
    expect(error).toMatchObject({ fn: 'subdivide', call: 3, frames: (keyframes.length - 1) * 4 + 1 }); // prettier-ignore
  });
});
