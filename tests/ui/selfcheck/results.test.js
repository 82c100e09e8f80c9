import { describe, expect, it } from 'vitest';
import { inputsText } from '../../../src/ui/selfcheck/results.js';

describe('inputsText', () => {
  it('gives the number of inputs, and how many failed when some did', () => {
    expect(inputsText({ count: 60, failures: 0 })).toBe('60 inputs');
    expect(inputsText({ count: 60, failures: 12 })).toBe('12 of 60 inputs fail');
  });
});
