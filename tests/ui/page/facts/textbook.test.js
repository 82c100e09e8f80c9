// The textbook conversions, as the write-up measures them.
import { describe, expect, it } from 'vitest';
import { phiToR } from '../../../../src/math/rotation.js';
import { phiError, textbookRToPhi } from '../../../../src/ui/page/facts/textbook.js';
import { expectClose } from '../../../helpers/close.js';

describe('textbookRToPhi', () => {
  it('is right for an ordinary angle', () => {
    expectClose(textbookRToPhi(phiToR([0.3, -0.4, 0.5])), [0.3, -0.4, 0.5], 1e-14);
  });
});

describe('phiError', () => {
  it('accepts −φ at θ = π only', () => {
    expect(phiError([-1, 0, 0], [1, 0, 0], true)).toBe(0);
    expect(phiError([-1, 0, 0], [1, 0, 0], false)).toBe(2);
  });
});
