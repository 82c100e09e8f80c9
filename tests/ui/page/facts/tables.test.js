// The write-up's fixed tables, as the build computes them for the page.
import { describe, expect, it } from 'vitest';
import { nearPiRows, rodriguesRows } from '../../../../src/ui/page/facts/tables.js';

describe('rodriguesRows', () => {
  const rows = Object.fromEntries(rodriguesRows().map((r) => [r.label, r]));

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

describe('nearPiRows', () => {
  const rows = Object.fromEntries(nearPiRows().map((r) => [r.delta, r]));

  it('shows the textbook length error growing like 1e-16/δ² while arccos still sees δ', () => {
    for (const d of [1e-4, 1e-6]) {
      expect(rows[d].scaled).toBeGreaterThan(1e-17);
      expect(rows[d].scaled).toBeLessThan(1e-15);
    }
  });

  it('shows a wrong length of millions at π − 1e-10, with the right direction', () => {
    expect(rows[1e-10].lengthError).toBeGreaterThan(1e6);
    expect(rows[1e-10].directionError).toBeLessThan(1e-6);
  });

  it('shows the atan2 form right in length and the page exact at every δ', () => {
    for (const r of Object.values(rows)) {
      expect(r.pageError, String(r.delta)).toBeLessThan(1e-14);
      // The atan2 form loses only the axis, about 1e-16/δ of it.
      expect(r.atan2Error, String(r.delta)).toBeLessThan(1e-15 / r.delta);
    }
  });
});
