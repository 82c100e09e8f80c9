import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { nearestRotationQuaternion } from '../../src/math/eigen.js';
import { polarFactor } from '../../src/math/polar.js';
import {
  fromRows,
  multiply,
  nearestRotation,
  phiToR,
  RFromQuaternion,
} from '../../src/math/rotation.js';
import { maxAbsDiff } from '../helpers/close.js';
import { rotationVector } from '../helpers/rotations.js';

const stretch = fc.double({ min: 0.2, max: 3, noNaN: true });

describe('polarFactor', () => {
  it("agrees with Horn's eigenvector method on Q·S for random Q and stretches (property)", () => {
    fc.assert(
      fc.property(
        rotationVector(),
        rotationVector(),
        stretch,
        stretch,
        stretch,
        (q, v, a, b, c) => {
          // M = Q·V·diag(a, b, c)·Vᵀ has polar factor Q.
          const V = phiToR(v);
          const D = fromRows([[a, 0, 0], [0, b, 0], [0, 0, c]]); // prettier-ignore
          const Vt = phiToR(v.map((x) => -x));
          const M = multiply(phiToR(q), multiply(V, multiply(D, Vt)));
          const out = new Float64Array(9);
          expect(polarFactor(M, out)).toBe(true);
          return (
            maxAbsDiff(out, phiToR(q)) < 1e-13 &&
            maxAbsDiff(out, RFromQuaternion(nearestRotationQuaternion(M))) < 1e-13
          );
        },
      ),
      { numRuns: 500 },
    );
  });

  it('declines a reflection and a singular matrix, leaving them to the eigenvector method', () => {
    const out = new Float64Array(9);
    expect(polarFactor(fromRows([[-1, 0, 0], [0, 1, 0], [0, 0, 1]]), out)).toBe(false); // prettier-ignore
    expect(polarFactor(fromRows([[1, 0, 0], [0, 1, 0], [0, 0, 0]]), out)).toBe(false); // prettier-ignore
  });

  it('takes a nearly singular matrix just above its cut-off and declines one just below', () => {
    // diag(1, 1, s): det = s against 1e-10 ‖M‖³, so the cut-off is s ≈ 1e-10 · 2^1.5.
    const cut = 1e-10 * 2 ** 1.5;
    const out = new Float64Array(9);
    expect(polarFactor(fromRows([[1, 0, 0], [0, 1, 0], [0, 0, 1.01 * cut]]), out)).toBe(true); // prettier-ignore
    expect(maxAbsDiff(out, [1, 0, 0, 0, 1, 0, 0, 0, 1])).toBeLessThan(1e-14);
    expect(polarFactor(fromRows([[1, 0, 0], [0, 1, 0], [0, 0, 0.99 * cut]]), out)).toBe(false); // prettier-ignore
    // Below it nearestRotation still finds the identity, by the eigenvector method.
    const M = fromRows([[1, 0, 0], [0, 1, 0], [0, 0, 0.99 * cut]]); // prettier-ignore
    expect(maxAbsDiff(nearestRotation(M), [1, 0, 0, 0, 1, 0, 0, 0, 1])).toBeLessThan(1e-14);
  });
});
