import { describe, expect, it } from 'vitest';
import { formatError, formatInput, formatNumber } from '../../src/selfcheck/format.js';

describe('formatError', () => {
  it('writes errors in short scientific notation and names NaN and the absence of one', () => {
    expect(formatError(2.220446049250313e-16)).toBe('2.2e-16');
    expect(formatError(1)).toBe('1.0e0');
    expect(formatError(0)).toBe('0');
    expect(formatError(NaN)).toBe('NaN');
    expect(formatError(null)).toBe('—');
    expect(formatError(Infinity)).toBe('Infinity');
  });
});

describe('formatInput', () => {
  it('writes φ and R as code a student can paste, at full precision', () => {
    expect(formatInput({ phi: [Math.PI, 0, -0] })).toBe('phi = [3.141592653589793, 0, -0]');
    expect(
      formatInput({
        R: [
          [1, 0, 0],
          [0, 1, 0],
          [0, 0, 1],
        ],
      }),
    ).toBe('R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]');
    expect(formatInput(null)).toBe('');
    expect(Number(formatNumber(0.1 + 0.2))).toBe(0.1 + 0.2);
  });
});
