import { describe, expect, it } from 'vitest';
import { formatValues, summarizeFunction, whereText } from '../../../src/ui/selfcheck/subdivide.js';

describe('formatValues', () => {
  it('writes a position as [x, y, z] and a rotation as 3 rows, with every digit', () => {
    expect(formatValues([0.1, -0, 2])).toBe('[0.1, -0, 2]');
    expect(
      formatValues([
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 1 / 3],
      ]),
    ).toBe('[[1, 0, 0], [0, 1, 0], [0, 0, 0.3333333333333333]]');
  });
});

describe('whereText', () => {
  it('names the input, the frame, the student’s value and the rule’s', () => {
    expect(
      whereText({ label: 'the assignment’s keyframes', frame: 5, quantity: 'position', yours: [1, 2, 3], rule: [1, 2, 3.5] }), // prettier-ignore
    ).toBe('the assignment’s keyframes; frame 5; your x = [1, 2, 3], the rule’s [1, 2, 3.5]');
  });

  it('gives the label alone when the failure is a sentence (a count, an exception)', () => {
    expect(whereText({ label: 'random keyframes #2', message: 'x' })).toBe('random keyframes #2');
    expect(whereText(null)).toBe('');
  });
});

describe('summarizeFunction', () => {
  it('says not written yet, all pass, or how many of how many pass', () => {
    expect(summarizeFunction('subdivide', [{ status: 'missing' }])).toBe(
      'subdivide: not written yet.',
    );
    expect(summarizeFunction('subdivideLinear', [{ status: 'pass' }, { status: 'pass' }])).toBe(
      'subdivideLinear: all 2 checks pass.',
    );
    expect(summarizeFunction('subdivideDirect', [{ status: 'pass' }, { status: 'fail' }])).toBe(
      'subdivideDirect: 1 of 2 checks pass.',
    );
  });
});
