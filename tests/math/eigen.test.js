import fc from 'fast-check';
import { describe, it } from 'vitest';
import { singularValues, symmetricEigen } from '../../src/math/eigen.js';
import { fromRows, multiply, phiToR } from '../../src/math/rotation.js';
import { expectClose } from '../helpers/close.js';
import { rotationVector } from '../helpers/rotations.js';

describe('symmetricEigen', () => {
  it('finds the eigenvalues 3 and 1 of [[2, 1], [1, 2]], largest first, with unit vectors', () => {
    const { values, vectors } = symmetricEigen([2, 1, 1, 2], 2);
    expectClose(values, [3, 1], 1e-15);
    expectClose(vectors[0].map(Math.abs), [Math.SQRT1_2, Math.SQRT1_2], 1e-15);
  });

  it('satisfies A·v = λ·v for a random symmetric 4×4 matrix (property)', () => {
    const entry = fc.double({ min: -5, max: 5, noNaN: true });
    fc.assert(
      fc.property(fc.array(entry, { minLength: 10, maxLength: 10 }), (u) => {
        const A = new Float64Array(16);
        let k = 0;
        for (let i = 0; i < 4; i++)
          for (let j = i; j < 4; j++) A[i * 4 + j] = A[j * 4 + i] = u[k++];
        const { values, vectors } = symmetricEigen(A, 4);
        return values.every((l, m) => {
          const v = vectors[m];
          return [0, 1, 2, 3].every(
            (i) => Math.abs(v.reduce((s, vj, j) => s + A[i * 4 + j] * vj, 0) - l * v[i]) < 1e-12,
          );
        });
      }),
      { numRuns: 200 },
    );
  });
});

describe('singularValues', () => {
  it('gives |diagonal| sorted for a diagonal matrix', () => {
    expectClose(singularValues(fromRows([[3, 0, 0], [0, -2, 0], [0, 0, 1]])), [3, 2, 1], 1e-15); // prettier-ignore
  });

  it('is unchanged by rotations on either side (property)', () => {
    const D = fromRows([[2, 0, 0], [0, 0.5, 0], [0, 0, 1.25]]); // prettier-ignore
    fc.assert(
      fc.property(rotationVector(), rotationVector(), (a, b) => {
        const s = singularValues(multiply(multiply(phiToR(a), D), phiToR(b)));
        return (
          Math.abs(s[0] - 2) < 1e-14 &&
          Math.abs(s[1] - 1.25) < 1e-14 &&
          Math.abs(s[2] - 0.5) < 1e-14
        );
      }),
      { numRuns: 200 },
    );
  });
});
