import { describe, expect, it } from 'vitest';
import { multiply, phiToR } from '../../../../src/math/rotation.js';
import { geodesicComparison } from '../../../../src/ui/page/figures/geodesicFigure.js';
import { expectClose } from '../../../helpers/close.js';

const DEG = Math.PI / 180;

describe('geodesicComparison', () => {
  it('finds the straight line in φ the geodesic when φ0 ∥ φ1', () => {
    const c = geodesicComparison(phiToR([0, 0, 20 * DEG]), phiToR([0, 0, 100 * DEG]));
    expect(c.parallel).toBe(true);
    expect(c.largestAngle).toBeLessThan(1e-12);
    expectClose(c.linear, c.slerp, 1e-12);
  });

  it('finds it straight from R = I (φ0 = 0)', () => {
    const c = geodesicComparison(phiToR([0, 0, 0]), phiToR([0.5, -1, 1.2]));
    expect(c.parallel).toBe(true);
    expect(c.largestAngle).toBeLessThan(1e-12);
  });

  it('finds them apart for keyframes about different axes, most in the middle', () => {
    const c = geodesicComparison(phiToR([90 * DEG, 0, 0]), phiToR([0, 90 * DEG, 0]));
    expect(c.parallel).toBe(false);
    expect(c.largestAngle).toBeGreaterThan(1 * DEG);
    expectClose(c.at, 0.5, 0.05);
  });

  it('gives SLERP one constant world angular velocity ω = log(R1 R0ᵀ)', () => {
    const R0 = phiToR([0.4, 1.1, -0.3]);
    const R1 = multiply(phiToR([0, 0, 2]), R0);
    const c = geodesicComparison(R0, R1);
    expectClose(c.omega, [0, 0, 2], 1e-12);
    expect(c.spread).toBeLessThan(1e-10);
  });

  it('finds the long way when φ0 and φ1 point opposite ways across θ = π', () => {
    const c = geodesicComparison(phiToR([0, 0, 170 * DEG]), phiToR([0, 0, -170 * DEG]));
    expect(c.parallel).toBe(true);
    expect(c.largestAngle).toBeGreaterThan(170 * DEG);
  });

  it('starts and ends both paths at the keyframes', () => {
    const c = geodesicComparison(phiToR([1, 0.2, 0]), phiToR([0.1, -1, 0.5]), 9);
    expectClose(c.linear.subarray(0, 3), c.slerp.subarray(0, 3), 1e-12);
    expectClose(c.linear.subarray(24, 27), c.slerp.subarray(24, 27), 1e-12);
  });
});
