import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DECIMAL_NUMBER } from '../../src/state/numberText.js';
import { parseTrajectory } from '../../src/state/trajectory.js';

/** The pattern as it was written before, with two runs of digits that could share them. */
const BEFORE = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

describe('DECIMAL_NUMBER', () => {
  it('takes the texts the earlier pattern took, and no other', () => {
    const piece = fc.constantFrom('1', '0', '9', '.', 'e', 'E', '+', '-', 'x', ' ', '');
    fc.assert(fc.property(fc.array(piece, { maxLength: 12 }), (parts) => DECIMAL_NUMBER.test(parts.join('')) === BEFORE.test(parts.join(''))), { numRuns: 2000 }); // prettier-ignore
    for (const yes of ['1', '-0', '+.5', '1.', '1.5e-3', '2E+10']) expect(DECIMAL_NUMBER.test(yes)).toBe(true); // prettier-ignore
    for (const no of ['', '.', 'e5', '1e', '0x10', 'NaN', '1.2.3', '1 2']) expect(DECIMAL_NUMBER.test(no)).toBe(false); // prettier-ignore
  });
  it('refuses a line whose value is 2 MB of digits and a letter at once', () => {
    // With the earlier pattern 40 000 digits took 3 s and the time grew as their square.
    const digits = '1'.repeat(2 ** 21);
    expect(DECIMAL_NUMBER.test(`${digits}x`)).toBe(false);
    expect(DECIMAL_NUMBER.test(`${digits}e${digits}x`)).toBe(false);
    expect(() => parseTrajectory(`0 0 0 0 0 0 0 1\n${digits}x 0 0 0 0 0 0 1`)).toThrow(/line 2: the t value “1{20,}.*” is not a number/); // prettier-ignore
  });
});
