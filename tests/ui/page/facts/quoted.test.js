// Each figure the write-up quotes, checked against the claim the text makes about it.
import { describe, expect, it } from 'vitest';
import { densify } from '../../../../src/math/path.js';
import { angleBetween } from '../../../../src/math/rotation.js';
import { PRESETS } from '../../../../src/state/presets.js';
import {
  directRAverages,
  fourPointEnd,
  fullTurns,
  logExpReversal,
  longWay,
  phiAveragingFrames,
  phiToRNearZero,
  RToPhiNearZero,
  sameAxisSpeeds,
  smallestDirectRDet,
  velocityCorner,
} from '../../../../src/ui/page/facts/quoted.js';
import { expectClose } from '../../../helpers/close.js';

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
