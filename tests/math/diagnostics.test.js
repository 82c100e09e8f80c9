import { describe, expect, it } from 'vitest';
import { diagnose, keyframeDetours } from '../../src/math/diagnostics.js';
import { densify } from '../../src/math/path.js';
import { det, phiToR } from '../../src/math/rotation.js';
import { expectClose } from '../helpers/close.js';

const deg = Math.PI / 180;
const aboutZ = (angles) =>
  angles.map((a, i) => ({ position: [i, 0, 0], rotation: phiToR([0, 0, a * deg]) }));

describe('diagnose', () => {
  it('finds no defect in a path of rotations: det 1, singular values 1', () => {
    const d = diagnose(densify(aboutZ([0, 40, 80, 120]), { scheme: 'four-point', levels: 3 }));
    expect(d.worst.detDeviation).toBeLessThan(1e-15);
    expect(d.worst.sigmaMin).toBe(1);
    expect(d.worst.sigmaMax).toBe(1);
    expect(d.crossings).toEqual([]);
  });

  it('measures the angular speed per keyframe interval: 40° for steps of 40°', () => {
    const d = diagnose(densify(aboutZ([0, 40, 80, 120]), { scheme: 'slerp', levels: 2 }));
    expect(d.angularSpeed).toHaveLength(12);
    for (const s of d.angularSpeed) expectClose(s, 40 * deg, 1e-13);
    expectClose(
      d.speedT,
      Array.from({ length: 12 }, (_, i) => (i + 0.5) / 4),
      0,
    );
  });

  it('reports the shrinking of direct-R: det, singular values and ‖RᵀR − I‖', () => {
    const frames = densify(aboutZ([0, 90, 180, 270]), { scheme: 'direct-r', levels: 1 });
    const d = diagnose(frames);
    // Between 90° and 180° about z, with neighbours 0° and 270°: cos averages to
    // (−1 + 0 − 9 − 0)/16 and sin to (0 + 9 + 0 + 1)/16, so the x-y block is a rotation by
    // 135° scaled by (10/16)·√2 = 0.884, and det = 0.78125 (the z entry stays 1).
    expectClose(d.sigmaMin[3], (10 / 16) * Math.SQRT2, 1e-15);
    expectClose(d.det[3], det(frames.rotations[3]), 0);
    expectClose(d.det[3], 0.78125, 1e-15);
    expectClose(d.sigmaMax[3], 1, 1e-15);
    expectClose(d.theta[3], 135 * deg, 1e-14);
    expect(d.worst.sigmaMin).toBe(Math.min(...d.sigmaMin));
    expect(d.worst.orthogonality).toBeGreaterThan(0.1);
  });

  it('marks where phi jumps across theta = pi: slerp from 170° to 190° crosses once', () => {
    const d = diagnose(densify(aboutZ([170, 190]), { scheme: 'slerp', levels: 3 }));
    expect(d.crossings).toEqual([{ index: 3, t: 0.4375 }]);
    expectClose(d.theta[4], Math.PI, 1e-15);
    expectClose(d.distanceToPi[4], 0, 1e-15);
  });

  it('shows the long way of the phi-schemes as a spike in angular speed, with no crossing', () => {
    const d = diagnose(densify(aboutZ([150, 170, 190, 210]), { scheme: 'four-point', levels: 3 }));
    expect(d.crossings).toEqual([]);
    expect(Math.max(...d.angularSpeed)).toBeGreaterThan(10 * 20 * deg);
  });
});

describe('keyframeDetours', () => {
  it('flags 170° to 190° about z as the long way for phi, and 10° steps as not', () => {
    const detours = keyframeDetours(aboutZ([160, 170, 190]).map((k) => k.rotation));
    expect(detours.map((d) => d.longWay)).toEqual([false, true]);
    expectClose(detours[1].angle, 20 * deg, 1e-14);
    expectClose(detours[1].phiDistance, 340 * deg, 1e-14);
  });
});
