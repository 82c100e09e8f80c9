// The experiments on seeded random near-π keyframes that the write-up's notes report.
import { describe, expect, it } from 'vitest';
import { DEG2RAD } from '../../../../src/math/angles.js';
import { randomAxis, seededRandom } from '../../../../src/math/random.js';
import { angleBetween, phiToR } from '../../../../src/math/rotation.js';
import {
  crossingCounts,
  NEAR_PI_ANGLES,
  nearPiExperiments,
  nearPiSets,
  reDerivingPhi,
} from '../../../../src/ui/page/facts/nearPiSets.js';

describe('nearPiSets', () => {
  it('is the same at every build (seeded) and has angles in NEAR_PI_ANGLES', () => {
    const a = nearPiSets(5);
    const b = nearPiSets(5);
    expect(a).toEqual(b);
    const identity = [1, 0, 0, 0, 1, 0, 0, 0, 1];
    for (const set of a) {
      for (const k of set) {
        const angle = (angleBetween(identity, k.rotation) * 180) / Math.PI;
        expect(angle).toBeGreaterThanOrEqual(NEAR_PI_ANGLES.from - 1e-9);
        expect(angle).toBeLessThanOrEqual(NEAR_PI_ANGLES.to + 1e-9);
      }
    }
  });

  it('draws from the page’s one seeded generator (src/math/random.js): axis, then angle', () => {
    const random = seededRandom(13);
    const [first] = nearPiSets(1);
    for (const keyframe of first) {
      const axis = randomAxis(random);
      const degrees = NEAR_PI_ANGLES.from + (NEAR_PI_ANGLES.to - NEAR_PI_ANGLES.from) * random();
      const R = phiToR(axis.map((x) => x * degrees * DEG2RAD));
      expect(keyframe.rotation).toEqual(Array.from(R));
    }
  });
});

describe('nearPiSets of a count that is not a whole number of at least 1', () => {
  it('says what is wrong with the count', () => {
    for (const count of [0, -1, 2.5, NaN]) {
      expect(() => nearPiSets(count)).toThrow(/the count is a whole number of at least 1/);
    }
    expect(nearPiSets(1)).toHaveLength(1);
  });
});

describe('crossingCounts', () => {
  it('finds no jump across θ = π for the linear rule and some for the 4-point rule', () => {
    const c = crossingCounts(nearPiSets(60));
    expect(c.linear).toBe(0);
    expect(c['four-point']).toBeGreaterThan(0);
  });
});

describe('reDerivingPhi', () => {
  it('changes the linear path by rounding only and the 4-point path by degrees', () => {
    const r = reDerivingPhi(nearPiSets(60));
    expect(r.linear).toBeLessThan(1e-9);
    expect(r.fourPoint).toBeGreaterThan(1);
  });
});

describe('nearPiExperiments', () => {
  it('gives both experiments on the same seeded sets, as the notes report them', () => {
    const sets = nearPiSets(30, 7);
    const e = nearPiExperiments(30, 7);
    expect(e.sets).toBe(30);
    expect(e.angles).toEqual(NEAR_PI_ANGLES);
    expect(e.crossings).toEqual(crossingCounts(sets));
    expect(e.reDeriving).toEqual(reDerivingPhi(sets));
  });

  it('draws other sets from another seed', () => {
    expect(nearPiSets(3, 7)).not.toEqual(nearPiSets(3, 8));
  });
});
