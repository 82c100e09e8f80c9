import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  nearerOfTwo,
  nearestBranch,
  subdividePhiKept,
  unwrapPhi,
} from '../../src/math/branches.js';
import { angleBetween, phiToR } from '../../src/math/rotation.js';
import { expectClose } from '../helpers/close.js';
import { unitAxis } from '../helpers/rotations.js';

const DEG = Math.PI / 180;
const aboutZ = (degrees) => phiToR([0, 0, degrees * DEG]);

describe('nearestBranch', () => {
  it('returns the same rotation, the representative nearest to the reference', () => {
    fc.assert(
      fc.property(
        unitAxis,
        fc.double({ min: 1e-6, max: Math.PI, noNaN: true }),
        fc.integer({ min: -3, max: 3 }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        (u, theta, k, wobble) => {
          const phi = u.map((x) => x * theta);
          // A reference near the k-th representative (θ + 2πk)u.
          const reference = u.map((x) => x * (theta + 2 * Math.PI * k + wobble));
          const chosen = nearestBranch(phi, reference);
          expect(angleBetween(phiToR(chosen), phiToR(phi))).toBeLessThan(1e-9);
          expectClose(
            chosen,
            u.map((x) => x * (theta + 2 * Math.PI * k)),
            1e-9,
          );
        },
      ),
    );
  });

  it('keeps the zero vector', () => {
    expect(Array.from(nearestBranch([0, 0, 0], [5, 0, 0]))).toEqual([0, 0, 0]);
  });
});

describe('unwrapPhi', () => {
  it('follows turns about z of 0°, 170°, 340°, 510° past a full turn', () => {
    const phi = unwrapPhi([0, 170, 340, 510].map(aboutZ));
    expectClose(
      [phi[2], phi[5], phi[8], phi[11]].map((z) => z / DEG),
      [0, 170, 340, 510],
      1e-12,
    );
  });

  it('with only one alternative (nearerOfTwo) turns back after a full turn', () => {
    const phi = unwrapPhi([0, 170, 340, 510].map(aboutZ), nearerOfTwo);
    expectClose(
      [phi[2], phi[5], phi[8], phi[11]].map((z) => z / DEG),
      [0, 170, 340, 150],
      1e-12,
    );
  });
});

describe('subdividePhiKept', () => {
  it('is uniform rotation for the linear rule on unwrapped keyframes 170° apart', () => {
    const turns = [0, 170, 340, 510];
    const phi = unwrapPhi(turns.map(aboutZ));
    const { rotations, count } = subdividePhiKept(phi, 4, 3, 0);
    expect(count).toBe(25);
    for (let i = 0; i < count; i++) {
      const R = rotations.subarray(i * 9, i * 9 + 9);
      expect(angleBetween(R, aboutZ((i * 170) / 8))).toBeLessThan(1e-12);
    }
  });

  it('keeps the keyframes at indices k·2^levels', () => {
    const phi = Float64Array.from([0.1, 0.2, 0.3, -1, 0.5, 2, 0.4, 0.4, -0.4]);
    const kept = subdividePhiKept(phi, 3, 2, 1 / 16);
    for (let k = 0; k < 3; k++)
      expectClose(kept.phi.subarray(k * 12, k * 12 + 3), phi.subarray(k * 3, k * 3 + 3), 0);
  });
});
