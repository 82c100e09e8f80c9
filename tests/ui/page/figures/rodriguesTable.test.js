import { describe, expect, it } from 'vitest';
import { phiToR } from '../../../../src/math/rotation.js';
import {
  phiError,
  tableRows,
  textbookRToPhi,
} from '../../../../src/ui/page/figures/rodriguesTable.js';
import { expectClose } from '../../../helpers/close.js';

describe('textbookRToPhi', () => {
  it('is right for an ordinary angle', () => {
    expectClose(textbookRToPhi(phiToR([0.3, -0.4, 0.5])), [0.3, -0.4, 0.5], 1e-14);
  });
});

describe('tableRows', () => {
  const rows = Object.fromEntries(tableRows().map((r) => [r.label, r]));

  it('shows the textbook formulas failing at tiny angles and at π', () => {
    // The trace rounds to exactly 3, so θ = 0 and (6.8) divides 0 by 0.
    expect(rows['10⁻¹²'].textbook).toBeNaN();
    expect(rows['10⁻⁸'].textbook).toBeNaN();
    // sin θ ≈ 1e-10 carries the rounding of the entries: the axis comes out huge.
    expect(rows['π − 10⁻¹⁰'].textbook).toBeGreaterThan(1e3);
    expect(rows['π'].textbook).toBeGreaterThan(0.1);
  });

  it('shows the page’s RToPhi exact to rounding everywhere', () => {
    for (const r of Object.values(rows)) expect(r.careful, r.label).toBeLessThan(1e-14);
  });
});

describe('phiError', () => {
  it('accepts −φ at θ = π only', () => {
    expect(phiError([-1, 0, 0], [1, 0, 0], true)).toBe(0);
    expect(phiError([-1, 0, 0], [1, 0, 0], false)).toBe(2);
  });
});
