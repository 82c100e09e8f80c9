import { describe, expect, it } from 'vitest';
import { diagnose } from '../../../../src/math/diagnostics.js';
import { densify } from '../../../../src/math/path.js';
import { phiToR } from '../../../../src/math/rotation.js';
import { DET_FLOOR, halfTurnBands, plotSeries } from '../../../../src/ui/page/figures/plots.js';
import { expectClose } from '../../../helpers/close.js';

describe('plotSeries', () => {
  it('gives uniform rotation a constant speed in degrees per interval, away from the ends', () => {
    const keyframes = [0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4].map((a, i) => ({
      position: [i, 0, 0],
      rotation: Array.from(phiToR([a, 0, 0])),
    }));
    const s = plotSeries(diagnose(densify(keyframes, { scheme: 'log-exp', levels: 3 })));
    expect(s.speed).toHaveLength(64);
    // The clamped ends reach up to three keyframe intervals in (the 4-point stencil's support).
    const interior = s.speed.filter((_, i) => s.speedT[i] > 3 && s.speedT[i] < 5);
    expect(interior).toHaveLength(16);
    for (const v of interior) expectClose(v, (0.5 * 180) / Math.PI, 1e-9);
    expectClose(s.speedT[0], 1 / 16, 0);
  });

  it('floors |det R − 1| for rotations and keeps the real size for direct-R', () => {
    const keyframes = [0, 1.2, 2.4].map((a, i) => ({
      position: [i, 0, 0],
      rotation: Array.from(phiToR([0, a, 0])),
    }));
    const rot = plotSeries(diagnose(densify(keyframes, { scheme: 'four-point', levels: 2 })));
    expect(Math.max(...rot.detDeviation)).toBeLessThan(1e-14);
    expect(Math.min(...rot.detDeviation)).toBeGreaterThanOrEqual(DET_FLOOR);
    const bad = plotSeries(diagnose(densify(keyframes, { scheme: 'direct-r', levels: 2 })));
    expect(Math.max(...bad.logDet)).toBeGreaterThan(-1);
  });

  it('draws a closed path round to its start: the closing speed, and t up to n keyframes', () => {
    const keyframes = [0, 1, 2, 3].map((a, i) => ({
      position: [i, 0, 0],
      rotation: Array.from(phiToR([0, 0, a])),
    }));
    const s = plotSeries(
      diagnose(densify(keyframes, { scheme: 'slerp', levels: 3, closed: true })),
    );
    expect(s.speed).toHaveLength(32);
    expect(s.t).toHaveLength(33);
    expectClose(s.t.at(-1), 4, 0);
    expect(s.logDet.at(-1)).toBe(s.logDet[0]);
    // The closing interval turns back by 3 rad.
    expectClose(s.speed.at(-1), (3 * 180) / Math.PI, 1e-9);
  });
});

describe('halfTurnBands', () => {
  it('shades each keyframe interval nearly a half turn apart once, from either path', () => {
    const keyframes = [0, 178, 200, 379].map((a, i) => ({
      position: [i, 0, 0],
      rotation: Array.from(phiToR([0, 0, (a * Math.PI) / 180])),
    }));
    const current = diagnose(densify(keyframes, { scheme: 'log-exp', levels: 2 }));
    const compare = diagnose(densify(keyframes, { scheme: 'slerp', levels: 2 }));
    expect(halfTurnBands(current, compare)).toEqual([
      [0, 1],
      [2, 3],
    ]);
    expect(halfTurnBands(current, null)).toEqual([
      [0, 1],
      [2, 3],
    ]);
  });
});
