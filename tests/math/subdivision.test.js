import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  FOUR_POINT_TENSION,
  MAX_TENSION,
  subdivide,
  subdividedCount,
} from '../../src/math/subdivision.js';
import { expectClose } from '../helpers/close.js';

const cubic = (t) => 0.5 * t * t * t - 2 * t * t + t - 3;
const samples = (f, n) => Array.from({ length: n }, (_, i) => [f(i), 2 * f(i) + 1]);
const finite = fc.double({ min: -1e3, max: 1e3, noNaN: true });

describe('subdivide', () => {
  it('keeps the inputs at even indices and doubles the count (2n − 1)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(finite, finite, finite), { minLength: 2, maxLength: 20 }),
        (values) => {
          for (const rule of ['linear', 'four-point']) {
            const out = subdivide(values, rule);
            if (out.length !== 2 * values.length - 1) return false;
            if (!values.every((v, i) => v.every((c, d) => out[2 * i][d] === c))) return false;
          }
          return true;
        },
      ),
    );
  });

  it('takes midpoints with the linear rule (eq. 1)', () => {
    expect(subdivide([[0], [2], [6]], 'linear')).toEqual([[0], [1], [2], [4], [6]]);
  });

  it('reproduces linear data exactly with the linear rule', () => {
    const out = subdivide(
      samples((t) => 3 * t - 1, 5),
      'linear',
    );
    out.forEach((v, k) => expectClose(v, [3 * (k / 2) - 1, 2 * (3 * (k / 2) - 1) + 1], 1e-14));
  });

  it('reproduces cubic data away from the ends with the 4-point rule (eq. 3)', () => {
    const out = subdivide(samples(cubic, 7), 'four-point');
    for (let k = 3; k <= 9; k += 2) {
      expectClose(out[k], [cubic(k / 2), 2 * cubic(k / 2) + 1], 1e-12);
    }
  });

  it('uses the weights (−1, 9, 9, −1)/16 in the interior', () => {
    expect(subdivide([[0], [0], [16], [0]], 'four-point')[3]).toEqual([9]);
    expect(subdivide([[16], [0], [0], [0]], 'four-point')[3]).toEqual([-1]);
  });

  it('duplicates the end keyframes, matching hand-computed end values', () => {
    // x(0.5) = (−x0 + 9x0 + 9x1 − x2)/16 = (8·0 + 9·16 − 32)/16 = 7
    // x(2.5) = (−x1 + 9x2 + 9x3 − x3)/16 = (−16 + 288 + 8·48)/16 = 41
    const out = subdivide([[0], [16], [32], [48]], 'four-point');
    expect(out[1]).toEqual([7]);
    expect(out[5]).toEqual([41]);
  });

  it('gives the midpoint for two values with either rule', () => {
    expect(subdivide([[0], [4]], 'four-point')).toEqual([[0], [2], [4]]);
  });

  it('takes the tension w as (−w, ½ + w, ½ + w, −w); w = 0 is linear', () => {
    const values = [[0], [1], [5], [2]];
    expect(subdivide(values, 'four-point', { tension: 0 })).toEqual(subdivide(values, 'linear'));
    expect(subdivide(values, 'four-point', { tension: 0.125 })[3]).toEqual([
      -0.125 * 0 + 0.625 * 1 + 0.625 * 5 - 0.125 * 2,
    ]);
  });

  it('wraps around on a closed path, adding n new values (2n in all)', () => {
    const out = subdivide([[0], [16], [0], [-16]], 'four-point', { closed: true });
    expect(out).toHaveLength(8);
    expect(subdividedCount(4, true)).toBe(8);
    // between x3 = −16 and x0 = 0, neighbours x2 = 0 and x1 = 16: (−0 − 144 + 0 − 16)/16
    expect(out[7]).toEqual([-10]);
    // between x0 = 0 and x1 = 16, neighbours x3 = −16 and x2 = 0: (16 + 0 + 144 − 0)/16
    expect(out[1]).toEqual([10]);
  });

  it('accepts a tension from 0 up to, not including, MAX_TENSION and refuses any other', () => {
    for (const tension of [0, FOUR_POINT_TENSION, MAX_TENSION - 1e-12]) {
      expect(() => subdivide([[1], [2]], 'four-point', { tension })).not.toThrow();
    }
    for (const tension of [MAX_TENSION, -0.01, 1e308, -Infinity]) {
      expect(() => subdivide([[1], [2]], 'four-point', { tension })).toThrow(RangeError);
    }
    expect(() => subdivide([[1], [2]], 'four-point', { tension: 1e308 })).toThrow(
      /tension must be from 0 \(linear\) up to, not including, 0\.1545 .*got 1e\+308/i,
    );
  });

  it('refuses bad input with a clear message', () => {
    expect(() => subdivide([[1]], 'linear')).toThrow(/at least 2 values, got 1/);
    expect(() => subdivide([[1], [2, 3]], 'linear')).toThrow(/value 1 has 2 numbers/);
    expect(() => subdivide([[1], [NaN]], 'linear')).toThrow(/non-finite/);
    expect(() => subdivide([[1], [2]], 'cubic')).toThrow(/unknown subdivision rule "cubic"/i);
    expect(() => subdivide([[1], [2]], 'four-point', { tension: NaN })).toThrow(/tension/i);
    expect(() => subdivide('12', 'linear')).toThrow(RangeError);
  });
});
