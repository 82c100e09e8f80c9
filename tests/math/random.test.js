import { describe, expect, it } from 'vitest';
import { randomAxis, randomPhi, seededRandom } from '../../src/math/random.js';

describe('seededRandom', () => {
  it('gives the same numbers for the same seed, in [0, 1)', () => {
    const a = seededRandom(1106);
    const b = seededRandom(1106);
    for (let k = 0; k < 1000; k++) {
      const x = a();
      expect(b()).toBe(x);
      expect(x >= 0 && x < 1).toBe(true);
    }
  });

  it('is mulberry32: its first outputs for seed 0 are the reference ones', () => {
    // The reference C code: state += 0x6D2B79F5, then the three xor-multiply rounds.
    const random = seededRandom(0);
    expect(Math.round(random() * 4294967296)).toBe(1144304738);
    expect(Math.round(random() * 4294967296)).toBe(1416247);
  });
});

describe('randomPhi', () => {
  it('has a unit axis and an angle in [min, max)', () => {
    const random = seededRandom(7);
    for (let k = 0; k < 200; k++) {
      expect(Math.hypot(...randomAxis(random))).toBeCloseTo(1, 14);
      const theta = Math.hypot(...randomPhi(random, 1, 2));
      expect(theta >= 1 - 1e-15 && theta < 2).toBe(true);
    }
  });
});
