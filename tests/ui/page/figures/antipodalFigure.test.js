import { describe, expect, it } from 'vitest';
import { angleBetween } from '../../../../src/math/rotation.js';
import {
  ANTIPODAL_AXIS,
  antipodalState,
  antipodalTrail,
} from '../../../../src/ui/page/figures/antipodalFigure.js';
import { expectClose } from '../../../helpers/close.js';

describe('antipodalState', () => {
  it('runs φ out along u up to a half turn', () => {
    for (const d of [0, 1, 90, 179]) {
      const s = antipodalState(d);
      expect(s.flipped).toBe(false);
      expectClose(s.theta, d, 1e-9);
    }
  });

  it('is on the surface at 180°', () => {
    expectClose(antipodalState(180).theta, 180, 1e-9);
  });

  it('comes back from the opposite side past 180°: 200° about u is 160° about −u', () => {
    const s = antipodalState(200);
    expect(s.flipped).toBe(true);
    expectClose(s.theta, 160, 1e-9);
    expectClose(
      s.phi,
      ANTIPODAL_AXIS.map((x) => (-x * 160 * Math.PI) / 180),
      1e-12,
    );
  });

  it('turns the object smoothly while φ jumps: 1° between steps, across 180° too', () => {
    for (let d = 0; d < 360; d++) {
      const step = (angleBetween(antipodalState(d).R, antipodalState(d + 1).R) * 180) / Math.PI;
      expectClose(step, 1, 1e-9);
    }
    const jump = Math.hypot(
      ...Array.from(antipodalState(179).phi, (x, k) => x - antipodalState(181).phi[k]),
    );
    expect(jump).toBeGreaterThan(Math.PI);
  });
});

describe('antipodalTrail', () => {
  it('has one φ a degree, starting at the centre', () => {
    const trail = antipodalTrail(360);
    expect(trail.length).toBe(361 * 3);
    expect(Array.from(trail.subarray(0, 3))).toEqual([0, 0, 0]);
  });
});
