// The figures behind the write-up's corrected claims (issue 19), each computed with src/math
// and checked at the edge of what the text says.
import { describe, expect, it } from 'vitest';
import { densify } from '../../../src/math/path.js';
import { angleBetween, phiToR } from '../../../src/math/rotation.js';
import {
  endRules,
  expOfSum,
  fourPointGrowth,
  logExp6Sensitivity,
  logExpOuterReach,
  logExpUniform,
  omegaFrames,
  phiToRUnderflow,
  presetAcceleration,
  sixPointDifferences,
  sixPointQuintic,
} from '../../../src/ui/page/facts/quoted.js';
import { nearPiLaw, nearPiRows } from '../../../src/ui/page/facts/tables.js';
import { textbookPhiToR } from '../../../src/ui/page/facts/textbook.js';
import { expectClose } from '../../helpers/close.js';

describe('nearPiLaw', () => {
  const law = nearPiLaw();
  it('finds the 10⁻¹⁶/δ² length law within a factor of 3 at δ = 1e-6', () => {
    expect(law.lawError / law.lawPredicted).toBeGreaterThan(1 / 3);
    expect(law.lawError / law.lawPredicted).toBeLessThan(3);
  });
  it('holds from 1e-4 to 1e-7, where the trace does not yet round to −1', () => {
    for (const row of nearPiRows([1e-4, 1e-5, 1e-6, 1e-7])) {
      expect(row.scaled).toBeGreaterThan(1e-17);
      expect(row.scaled).toBeLessThan(1e-15);
    }
  });
  it('finds the edge of the law between δ = 1e-8 and 3e-8', () => {
    expect(law.edge).toBeGreaterThan(1e-8);
    expect(law.edge).toBeLessThan(3e-8);
  });
});

describe('phiToRUnderflow', () => {
  it('finds the textbook phiToR NaN from θ ≈ 1.57e-162 down, where θ² underflows', () => {
    const theta = phiToRUnderflow();
    expect(theta).toBeGreaterThan(1.5e-162);
    expect(theta).toBeLessThan(1.6e-162);
    expect(Number.isNaN(textbookPhiToR([theta, 0, 0])[4])).toBe(true);
    expect(Number.isNaN(textbookPhiToR([theta / 10, 0, 0])[4])).toBe(true);
    expect(textbookPhiToR([1e-161, 0, 0])[4]).toBe(1);
  });
});

describe('logExpUniform', () => {
  const rows = logExpUniform();
  it('is off by 2.8°, 8.5° and 12.7° on the clamped first and last interval', () => {
    expectClose(
      rows.map((r) => r.ends),
      [2.821, 8.463, 12.688],
      0.001,
    );
  });
  it('reproduces the turn to rounding two intervals or more from either end, up to 179.9°', () => {
    for (const r of rows) expect(r.inside).toBeLessThan(2e-13);
  });
  it('reproduces it two intervals in at every turn per interval swept up to 179.99°', () => {
    const turns = [...Array.from({ length: 17 }, (_, k) => 10 * (k + 1)), 175, 179, 179.9, 179.99];
    for (const r of logExpUniform(turns, 8, 5)) {
      expect(r.inside, `${r.perInterval}°`).toBeLessThan(2e-13);
      expect(r.ends, `${r.perInterval}°`).toBeGreaterThan(0.5);
    }
  });
  it('reproduces it all round a closed loop (8 keyframes at 40° a step, 5 levels)', () => {
    const keyframes = Array.from({ length: 9 }, (_, k) => ({
      position: [Math.cos(k), Math.sin(k), 0],
      rotation: Array.from(phiToR([0, 0, (40 * k * Math.PI) / 180])),
    }));
    const { rotations } = densify(keyframes, { scheme: 'log-exp', levels: 5, closed: true });
    let worst = 0;
    rotations.forEach((R, i) => {
      worst = Math.max(worst, angleBetween(R, phiToR([0, 0, ((40 * i) / 32) * (Math.PI / 180)])));
    });
    expect(worst).toBeLessThan(1e-12);
  });
});

describe('logExpOuterReach', () => {
  it('puts the outer parents 1.5 intervals from M, past π above 120° per interval', () => {
    const r = logExpOuterReach();
    expectClose(r.ratio, 1.5, 1e-12);
    expectClose(r.reachesPi, 120, 1e-10);
  });
});

describe('logExp6Sensitivity', () => {
  it('moves frames by 0.01° for a 0.01° nudge beside 144° per interval, 8.45° at 144°', () => {
    const s = logExp6Sensitivity();
    expectClose(
      s.uniform.map((r) => r.moved),
      [0.01, 8.4456, 0.01],
      1e-4,
    );
  });
  it('moves them by a fraction of the nudge away from 144° (120° per interval)', () => {
    expect(logExp6Sensitivity([120]).uniform[0].moved).toBeLessThan(0.0101);
  });
});

describe('sixPointDifferences', () => {
  const d = sixPointDifferences();
  it('finds the second divided differences settled (×1.005 from level 7 to 8)', () => {
    expect(Math.abs(d.secondGrowth - 1)).toBeLessThan(0.01);
  });
  it('finds the third growing ×1.126 a level (Hölder ≈ 2.83), not bounded', () => {
    expectClose(d.thirdGrowth, 1.126, 0.002);
    expectClose(3 - Math.log2(d.thirdGrowth), 2.83, 0.005);
  });
});

describe('sixPointQuintic', () => {
  it('reproduces a quintic to rounding only from 4 intervals from an open end on', () => {
    const q = sixPointQuintic();
    expect(q.exactFrom).toBe(4);
    expect(q.errors[3]).toBeGreaterThan(1e-6);
    for (const e of q.errors.slice(4, -4)) expect(e).toBeLessThan(1e-15);
  });
});

describe('presetAcceleration', () => {
  it('finds 6-point on φ growing from 100 to 1.03·10⁵ on “Crossing θ = π” from L3 to L8', () => {
    const { largest } = presetAcceleration('crossing-pi', 'six-point');
    expectClose(largest[0], 100.08, 0.01);
    expectClose(largest[1] / 1e5, 1.031, 0.001);
  });
  it('finds log-exp 6-point bounded there (0.56 to 0.61)', () => {
    const { largest } = presetAcceleration('crossing-pi', 'log-exp-6');
    expect(largest[1]).toBeLessThan(0.62);
    expect(largest[1] / largest[0]).toBeLessThan(1.1);
  });
});

describe('fourPointGrowth', () => {
  const g = fourPointGrowth();
  it('grows ×1.64 a level over the whole default path (the clamped ends)', () => {
    expectClose(g.wholeRatio, 1.644, 0.001);
  });
  it('grows by a constant +4.3 a level inside, +4.7 on the closed loop', () => {
    expectClose(g.insideStep, 4.273, 0.001);
    expectClose(g.closedStep, 4.718, 0.001);
  });
});

describe('endRules', () => {
  const e = endRules();
  it('keeps a straight line exact with reflected ghosts, and bends it when clamped', () => {
    expect(e.reflectedLine).toBeLessThan(1e-14);
    expect(e.clampedLine).toBeGreaterThan(0.07);
  });
  it('finds the clamped 4-point rule exact on a cubic again from 2 intervals from an end', () => {
    expect(e.clampedCubicFrom).toBe(2);
  });
  it('bends a parabola near the ends with either rule', () => {
    expect(e.reflectedParabola).toBeGreaterThan(0.1);
    expect(e.clampedParabola).toBeGreaterThan(1);
  });
});

describe('expOfSum', () => {
  it('finds exp(a)exp(b) 62.4° from exp(a + b) for quarter turns about x and y', () => {
    expectClose(expOfSum().apart, 62.35, 0.01);
  });
  it('finds them equal to rounding for parallel a and b', () => {
    expect(expOfSum().parallel).toBeLessThan(1e-6);
  });
});

describe('omegaFrames', () => {
  it('finds |ω| and the largest |ω̇| the same in the world and body frames', () => {
    const o = omegaFrames();
    expect(o.speedGap).toBeLessThan(1e-12);
    expect(o.accelerationGap).toBeLessThan(1e-10);
  });
});
