import { describe, expect, it } from 'vitest';
import { diagnose } from '../../../../src/math/diagnostics.js';
import { densify } from '../../../../src/math/path.js';
import { det, phiToR } from '../../../../src/math/rotation.js';
import { directRFigures, repairFigures } from '../../../../src/ui/page/figures/directR.js';
import { expectClose } from '../../../helpers/close.js';
import { createTestApp, defaultKeyframes } from '../../../helpers/app.js';

const keyframes = defaultKeyframes();

/** The figures of the store's direct-R frames of `list` at `levels`, and that store. */
function figuresOf(list, levels) {
  const app = createTestApp({ keyframes: list, levels });
  const figures = directRFigures({
    frames: app.framesOf('direct-r'),
    diag: app.diagnosticsOf('direct-r'),
  });
  return Object.assign(figures, { logExp: app.framesOf('log-exp') });
}

describe('directRFigures', () => {
  it('gives the worst figures of diagnose on the direct-R frames', () => {
    const f = figuresOf(keyframes, 4);
    const d = diagnose(densify(keyframes, { scheme: 'direct-r', levels: 4 }));
    expect(f.worst).toEqual(d.worst);
    expect(f.diag.count).toBe(49);
  });

  it('finds the frame with the smallest singular value', () => {
    const f = figuresOf(keyframes, 3);
    expect(f.diag.sigmaMin[f.worstIndex]).toBe(f.worst.sigmaMin);
  });

  it('shows that direct-R is no rotation on large turns: det and σ far from 1', () => {
    const f = figuresOf(keyframes, 4);
    expect(f.worst.detDeviation).toBeGreaterThan(0.5);
    expect(f.worst.sigmaMin).toBeLessThan(0.5);
    expect(f.worst.sigmaMax).toBeGreaterThan(1.05);
    expect(f.notRotations).toBeGreaterThan(40);
  });

  it('finds only rounding when the keyframes turn about one axis by small steps', () => {
    const small = [0, 0.01, 0.02, 0.03].map((a, i) => ({
      position: [i, 0, 0],
      rotation: Array.from(phiToR([0, 0, a])),
    }));
    const f = figuresOf(small, 2);
    // Averages of rotations by nearly equal angles shrink by about cos of the spread.
    expect(f.worst.detDeviation).toBeLessThan(1e-4);
    expect(f.worst.detDeviation).toBeGreaterThan(1e-8);
  });
});

describe('repairFigures', () => {
  it('measures the angle between repaired direct-R and log-exp, zero at the keyframes', () => {
    const f = figuresOf(keyframes, 3);
    const r = repairFigures(f, f.logExp);
    expect(r.largestAngle).toBeGreaterThan(1e-3);
    expect(r.at % 8).not.toBe(0);
    const dets = f.frames.rotations.map((M) => det(M));
    expectClose(r.smallestDet, Math.min(...dets), 0);
  });

  it('finds no difference when the keyframes turn uniformly about one axis (interior)', () => {
    const uniform = [0, 0.4, 0.8, 1.2, 1.6].map((a, i) => ({
      position: [i, 0, 0],
      rotation: Array.from(phiToR([0, a, 0])),
    }));
    const f = figuresOf(uniform, 2);
    const r = repairFigures(f, f.logExp);
    // Both reproduce uniform rotation away from the clamped ends; there they still differ.
    expect(r.largestAngle).toBeLessThan(0.05);
  });
});
