import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { tickLabel, withCommas } from '../../src/ui/numbers.js';

describe('withCommas', () => {
  it('puts a comma every three digits of the integer part', () => {
    expect(withCommas(4865)).toBe('4,865');
    expect(withCommas(1234567)).toBe('1,234,567');
    expect(withCommas(-12345.5)).toBe('-12,345.5');
    expect(withCommas(0.12345)).toBe('0.12345');
  });

  it('leaves up to three digits, and what is not a plain numeral, alone (edge cases)', () => {
    expect(withCommas(999)).toBe('999');
    expect(withCommas(0)).toBe('0');
    expect(withCommas(NaN)).toBe('NaN');
    expect(withCommas(-Infinity)).toBe('-Infinity');
    expect(withCommas(1e21)).toBe('1e+21');
  });

  it('writes what en-US number formatting writes for integers', () => {
    fc.assert(
      fc.property(fc.integer({ min: -1e15, max: 1e15 }), (n) => {
        expect(withCommas(n)).toBe(n.toLocaleString('en-US'));
      }),
    );
  });
});

describe('tickLabel', () => {
  it('gives a tick the decimals of the tick spacing', () => {
    expect(tickLabel(1.25, 0.25)).toBe('1.25');
    expect(tickLabel(1, 0.25)).toBe('1.00');
    expect(tickLabel(12000, 2000)).toBe('12,000');
    expect(tickLabel(2e-7, 1e-7)).toBe('0.0000002');
  });

  it("reads a spacing with rounding error as the spacing it stands for (0.1 · 3 is 0.3's)", () => {
    expect(tickLabel(0.1 * 3, 0.1 * 3)).toBe('0.3');
    expect(tickLabel(3, 0.30000000000000004)).toBe('3.0');
  });

  it('never writes -0, and falls back to integers for a spacing that is not a positive number', () => {
    expect(tickLabel(-1e-17, 0.5)).toBe('0.0');
    expect(tickLabel(-0, 1)).toBe('0');
    expect(tickLabel(2.6, NaN)).toBe('3');
    expect(tickLabel(2.6, 0)).toBe('3');
  });

  it('labels the ticks of a spacing apart differently, and each within half a spacing', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: -6, max: 6 }),
        fc.constantFrom(1, 2, 2.5, 5),
        fc.integer({ min: -50, max: 50 }),
        (exponent, mantissa, k) => {
          const step = Number((mantissa * 10 ** exponent).toPrecision(12));
          const v = k * step;
          const a = tickLabel(v, step);
          const b = tickLabel(v + step, step);
          expect(a).not.toBe(b);
          expect(Math.abs(Number(a.replaceAll(',', '')) - v)).toBeLessThanOrEqual(step / 2);
        },
      ),
    );
  });
});
