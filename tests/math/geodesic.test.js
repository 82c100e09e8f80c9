import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { angularVelocities, slerp, turningAngles, worldTurn } from '../../src/math/geodesic.js';
import { angleBetween, multiply, phiToR } from '../../src/math/rotation.js';
import { expectClose } from '../helpers/close.js';
import { unitAxis } from '../helpers/rotations.js';

const DEG = Math.PI / 180;

describe('slerp', () => {
  it('starts at R0 and ends at R1', () => {
    const R0 = phiToR([0.3, -1.1, 0.4]);
    const R1 = phiToR([-0.8, 0.2, 1.5]);
    expectClose(slerp(R0, R1, 0), R0, 1e-15);
    expectClose(slerp(R0, R1, 1), R1, 1e-14);
  });

  it('turns at a constant rate: the angle from R0 is t times the whole angle', () => {
    fc.assert(
      fc.property(
        unitAxis,
        unitAxis,
        fc.double({ min: 0, max: 3, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, b, angle, t) => {
          const R0 = phiToR(a.map((x) => x * 1.3));
          const R1 = multiply(R0, phiToR(b.map((x) => x * angle)));
          expect(Math.abs(angleBetween(R0, slerp(R0, R1, t)) - t * angle)).toBeLessThan(1e-12);
        },
      ),
    );
  });
});

describe('worldTurn', () => {
  it('is the world-frame turn: exp(worldTurn(A, B))·A = B', () => {
    const A = phiToR([0.3, -1.1, 0.4]);
    const B = phiToR([-0.8, 0.2, 1.5]);
    expectClose(multiply(phiToR(worldTurn(A, B)), A), B, 1e-14);
  });
});

describe('angularVelocities', () => {
  it('is the same vector at every interval of a uniform turn, in radians per keyframe interval', () => {
    const u = [2, -3, 6].map((x) => x / 7);
    const R0 = phiToR([0.5, 0.1, -0.2]);
    const frames = Array.from({ length: 9 }, (_, k) =>
      multiply(phiToR(u.map((x) => x * k * 10 * DEG)), R0),
    );
    // 10° a frame at a step of 1/4: 40° per keyframe interval about u.
    const omega = angularVelocities(frames, 0.25);
    expect(omega.length).toBe(24);
    for (let i = 0; i < 8; i++)
      expectClose(
        omega.subarray(i * 3, i * 3 + 3),
        u.map((x) => x * 40 * DEG),
        1e-13,
      );
  });
});

describe('turningAngles', () => {
  it('is 90° where the axis changes from x to y, and 0 along one axis', () => {
    const omega = Float64Array.from([1, 0, 0, 2, 0, 0, 0, 3, 0]);
    expectClose(turningAngles(omega), [0, Math.PI / 2], 1e-15);
  });

  it('keeps small angles that acos would round away', () => {
    const a = 1e-9;
    const omega = Float64Array.from([1, 0, 0, Math.cos(a), Math.sin(a), 0]);
    expect(Math.abs(turningAngles(omega)[0] - a) / a).toBeLessThan(1e-6);
  });

  it('counts an interval that does not turn as 0', () => {
    expect(Array.from(turningAngles(Float64Array.from([0, 0, 0, 1, 0, 0])))).toEqual([0]);
  });
});
