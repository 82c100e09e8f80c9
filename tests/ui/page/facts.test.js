// Each figure the write-up quotes, checked against the claim the text makes about it.
import { describe, expect, it } from 'vitest';
import { densify } from '../../../src/math/path.js';
import { angleBetween } from '../../../src/math/rotation.js';
import { PRESETS } from '../../../src/state/presets.js';
import {
  crossingCounts,
  directRAverages,
  fourPointEnd,
  fullTurns,
  logExpReversal,
  longWay,
  NEAR_PI_ANGLES,
  nearPiRows,
  nearPiSets,
  phiAveragingFrames,
  phiToRNearZero,
  reDerivingPhi,
  RToPhiNearZero,
  sameAxisSpeeds,
  seededRandom,
  slowFactsSteps,
  smallestDirectRDet,
  velocityCorner,
} from '../../../src/ui/page/facts.js';
import { expectClose } from '../../helpers/close.js';

describe('phiToRNearZero', () => {
  it('finds the textbook phiToR equal to the careful one to rounding from 1e-3 to 1e-12 and at π', () => {
    const z = phiToRNearZero();
    expect(z.largest).toBeLessThan(1e-15);
    expect(z.atPi).toBeLessThan(1e-15);
  });

  it('finds the one failure at φ = 0 (0/0)', () => {
    expect(phiToRNearZero().atZero).toBeNaN();
  });
});

describe('RToPhiNearZero', () => {
  it('finds φ accurate to rounding wherever the trace differs from 3', () => {
    const r = RToPhiNearZero();
    expect(r.relative).toBeLessThan(1e-15);
    expect(r.to).toBe(1e-4);
  });

  it('finds the trace rounding to exactly 3 near θ = 1e-8, just below the accurate range', () => {
    const r = RToPhiNearZero();
    expect(r.traceThree).toBeGreaterThan(5e-9);
    expect(r.traceThree).toBeLessThan(5e-8);
    expect(r.from).toBeGreaterThan(r.traceThree);
    expect(r.from / r.traceThree).toBeLessThan(1.1);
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

describe('fourPointEnd', () => {
  const end = fourPointEnd();

  it('inserts x(0.5) = 7/16 for x = t with the end value repeated', () => {
    expect(end.firstInserted).toBe(7 / 16);
  });

  it('starts from rest, x ~ t^1.29, and overshoots the speed by about 15% near t = 0.8', () => {
    expect(end.exponent).toBeGreaterThan(1.25);
    expect(end.exponent).toBeLessThan(1.32);
    expect(end.overshoot).toBeGreaterThan(1.1);
    expect(end.overshoot).toBeLessThan(1.2);
    expect(end.overshootAt).toBeGreaterThan(0.7);
    expect(end.overshootAt).toBeLessThan(0.9);
  });
});

describe('sameAxisSpeeds', () => {
  it('finds a uniform 40° per interval slowed at the ends and overshooting inside', () => {
    const s = sameAxisSpeeds();
    expectClose(s.uniform, 40, 1e-9);
    expect(s.atEnds).toBeLessThan(0.5 * s.uniform);
    expect(s.peak).toBeGreaterThan(1.1 * s.uniform);
  });

  it('slows further at the ends as levels grow (the limit starts from rest)', () => {
    expect(sameAxisSpeeds(6).atEnds).toBeLessThan(sameAxisSpeeds(4).atEnds);
  });
});

describe('directRAverages', () => {
  const d = directRAverages();

  it('repairs the average of ±α to no turn below 90° and to a half turn above', () => {
    expect(d.below).toBeLessThan(1e-9);
    expectClose(d.above, 180, 1e-6);
  });

  it('gets the 170°/190° midpoint right where averaging φ is a half turn off', () => {
    expect(d.at170).toBeLessThan(1e-9);
    expectClose(d.phiAt170, 180, 1e-9);
  });
});

describe('smallestDirectRDet', () => {
  it('finds a direct-R matrix with a negative determinant among the presets', () => {
    const n = smallestDirectRDet();
    expect(n.det).toBeLessThan(0);
    expect(PRESETS.map((p) => p.label)).toContain(n.label);
  });
});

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

  it('uses a generator of numbers in [0, 1)', () => {
    const random = seededRandom(1);
    for (let k = 0; k < 100; k++) {
      const x = random();
      expect(x >= 0 && x < 1).toBe(true);
    }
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

describe('slowFactsSteps', () => {
  it('yields between batches and sums to the figures of all the sets at once', () => {
    const steps = slowFactsSteps(50);
    const yielded = [];
    let step = steps.next();
    while (!step.done) {
      yielded.push(step.value);
      step = steps.next();
    }
    expect(yielded).toEqual([50, 100, 150, 200]);
    const sets = nearPiSets();
    expect(step.value.crossings).toEqual(crossingCounts(sets));
    expect(step.value.reDeriving.fourPoint).toBe(reDerivingPhi(sets).fourPoint);
  });
});

describe('fullTurns', () => {
  it('shows one alternative failing after a full turn and the nearest branch following it', () => {
    const f = fullTurns();
    expectClose(f.principal, [0, 170, -20, 150], 1e-9);
    expectClose(f.oneAlternative, [0, 170, 340, 150], 1e-9);
    expectClose(f.nearest, [0, 170, 340, 510], 1e-9);
    expect(f.fromUniform).toBeLessThan(1e-9);
  });
});

describe('longWay', () => {
  it('finds 340° of φ for a 20° turn from 170° to 190°', () => {
    const w = longWay();
    expectClose(w.turn, 20, 1e-9);
    expectClose(w.phiDistance, 340, 1e-9);
  });
});

describe('phiAveragingFrames', () => {
  it('finds φ-averaging unchanged by G·R·Gᵀ and changed by G·R', () => {
    const f = phiAveragingFrames();
    expect(f.conjugated).toBeLessThan(1e-9);
    expect(f.left).toBeGreaterThan(1);
  });
});

describe('velocityCorner', () => {
  it('finds the same 40° speed on both sides while ω turns by 90° at the keyframe only', () => {
    const v = velocityCorner();
    expectClose(v.before, 40, 1e-9);
    expectClose(v.after, 40, 1e-9);
    expectClose(v.turn, 90, 1e-9);
    expect(v.elsewhere).toBeLessThan(1e-6);
  });
});

describe('logExpReversal', () => {
  it('moves log-exp, anchored at the SLERP midpoint, by rounding only when the keyframes are reversed', () => {
    const r = logExpReversal();
    expect(r.thirty).toBeLessThan(1e-9);
    expect(r.nonCommuting).toBeLessThan(1e-9);
  });

  it('has SLERP symmetric, as the write-up says', () => {
    const keyframes = PRESETS.find((p) => p.id === 'non-commuting').keyframes();
    const a = densify(keyframes, { scheme: 'slerp', levels: 4 }).rotations;
    const b = densify([...keyframes].reverse(), { scheme: 'slerp', levels: 4 }).rotations.reverse();
    for (let i = 0; i < a.length; i++) expect(angleBetween(a[i], b[i])).toBeLessThan(1e-12);
  });
});
