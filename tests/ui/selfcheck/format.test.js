import { describe, expect, it } from 'vitest';
import * as numbers from '../../../src/selfcheck/format.js';
import {
  formatError,
  formatInput,
  formatNumber,
  summarize,
} from '../../../src/ui/selfcheck/format.js';

describe('the panel’s numbers', () => {
  it('are the self-check’s own (src/selfcheck/format.js), so the panel and the grader agree', () => {
    expect(formatError).toBe(numbers.formatError);
    expect(formatInput).toBe(numbers.formatInput);
    expect(formatNumber).toBe(numbers.formatNumber);
  });
});

describe('summarize', () => {
  it('counts the passing checks', () => {
    expect(summarize([{ status: 'pass' }, { status: 'pass' }])).toBe('All 2 checks pass.');
    expect(summarize([{ status: 'pass' }, { status: 'fail' }])).toBe('1 of 2 checks pass.');
  });
});
