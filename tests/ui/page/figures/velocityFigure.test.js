import { describe, expect, it } from 'vitest';
import { densify } from '../../../../src/math/path.js';
import { phiToR } from '../../../../src/math/rotation.js';
import { velocitySeries } from '../../../../src/ui/page/figures/velocityFigure.js';
import { expectClose } from '../../../helpers/close.js';

const DEG = Math.PI / 180;
const pose = (x, phi) => ({ position: [x, 0, 0], rotation: Array.from(phiToR(phi)) });

describe('velocitySeries', () => {
  it('for a linear corner, keeps the speed and turns ω by 90° at the keyframe only', () => {
    const frames = densify(
      [pose(-1, [-40 * DEG, 0, 0]), pose(0, [0, 0, 0]), pose(1, [0, 40 * DEG, 0])],
      { scheme: 'linear', levels: 3 },
    );
    const s = velocitySeries(frames);
    expect(s.speed).toHaveLength(16);
    for (const v of s.speed) expectClose(v, 40, 1e-9);
    expectClose(s.largest, 90, 1e-9);
    expect(s.at).toBe(1);
    s.turning.forEach((a, i) => {
      if (s.turnT[i] !== 1) expect(a).toBeLessThan(1e-6);
    });
  });

  it('for a 4-point path through the same keyframes, turns ω by less at any one step', () => {
    const keyframes = [pose(-1, [-40 * DEG, 0, 0]), pose(0, [0, 0, 0]), pose(1, [0, 40 * DEG, 0])];
    const linear = velocitySeries(densify(keyframes, { scheme: 'linear', levels: 5 }));
    const four = velocitySeries(densify(keyframes, { scheme: 'four-point', levels: 5 }));
    expect(four.largest).toBeLessThan(linear.largest / 4);
  });

  it('puts speeds at interval midpoints and turns at the frames between them', () => {
    const frames = densify([pose(0, [0, 0, 0]), pose(1, [0, 0, 1])], {
      scheme: 'slerp',
      levels: 2,
    });
    const s = velocitySeries(frames);
    expect(s.speedT).toEqual([0.125, 0.375, 0.625, 0.875]);
    expect(s.turnT).toEqual([0.25, 0.5, 0.75]);
  });
});
