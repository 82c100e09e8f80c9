import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  angleBetween,
  assertRotation,
  continuedRelativeLog,
  det,
  fromRows,
  hat,
  identity,
  multiply,
  multiplyTransposeA,
  nearestRotation,
  orthogonalityError,
  phiToR,
  logScale,
  quaternionToPhiUnchecked,
  SERIES_HALF_TAN,
  SMALL_ANGLE,
  RFromQuaternion,
  RToPhi,
  toRows,
  transpose,
  vee,
  apply,
} from '../../src/math/rotation.js';
import { expectClose, maxAbsDiff } from '../helpers/close.js';
import {
  EDGE_CASES,
  isRotation,
  rotationVector,
  unitAxis,
  unitQuaternion,
} from '../helpers/rotations.js';

/** R from the half-angle quaternion: an independent way to the same matrix. */
function referenceR(theta, axis) {
  const s = Math.sin(theta / 2);
  return RFromQuaternion([Math.cos(theta / 2), s * axis[0], s * axis[1], s * axis[2]]);
}

const scale = (v, k) => v.map((c) => c * k);
const entry = (R, row, col) => R[col * 3 + row];

describe('phiToR', () => {
  it('turns 90° about z into the matrix sending x to y', () => {
    const R = phiToR([0, 0, Math.PI / 2]);
    expectClose(toRows(R).flat(), [0, -1, 0, 1, 0, 0, 0, 0, 1], 1e-16);
  });

  it('turns 90° about x and about y into the right matrices', () => {
    expectClose(toRows(phiToR([Math.PI / 2, 0, 0])).flat(), [1, 0, 0, 0, 0, -1, 0, 1, 0], 1e-16);
    expectClose(toRows(phiToR([0, Math.PI / 2, 0])).flat(), [0, 0, 1, 0, 1, 0, -1, 0, 0], 1e-16);
  });

  it('permutes the axes for 120° about (1,1,1)/√3', () => {
    const t = (2 * Math.PI) / 3 / Math.sqrt(3);
    const R = phiToR([t, t, t]);
    expectClose(apply(R, [1, 0, 0]), [0, 1, 0], 1e-15);
    expectClose(apply(R, [0, 1, 0]), [0, 0, 1], 1e-15);
    expectClose(apply(R, [0, 0, 1]), [1, 0, 0], 1e-15);
  });

  it('gives the identity, with no NaN, for phi = 0', () => {
    expect(Array.from(phiToR([0, 0, 0]))).toEqual(Array.from(identity()));
  });

  it.each([1e-162, 1e-300, 5e-324])(
    'is exact at theta = %s, where (1 − cos θ)/θ² would be 0/0 = NaN',
    (theta) => {
      // R = I + θ[u]× to rounding: θ² is far below one ulp of 1.
      expect(Array.from(phiToR([0, 0, theta]))).toEqual([1, theta, 0, -theta, 1, 0, 0, 0, 1]);
      expect(Array.from(phiToR([theta, 0, 0]))).toEqual([1, 0, 0, 0, 1, theta, 0, -theta, 1]);
      const R = phiToR([theta, -theta, theta]);
      expect(Array.from(R)).toEqual([1, theta, theta, -theta, 1, theta, -theta, -theta, 1]);
    },
  );

  it('agrees with the series to the last digits on both sides of SMALL_ANGLE', () => {
    // The reference: A, B and cos θ from their series to θ⁶, exact to 1e-30 at θ = 1e-4.
    const reference = (phi) => {
      const t2 = phi[0] ** 2 + phi[1] ** 2 + phi[2] ** 2;
      const A = 1 - (t2 / 6) * (1 - (t2 / 20) * (1 - t2 / 42));
      const B = 0.5 - (t2 / 24) * (1 - (t2 / 30) * (1 - t2 / 56));
      const K = hat(phi);
      const K2 = multiply(K, K);
      return identity().map((v, k) => v + A * K[k] + B * K2[k]);
    };
    const u = [2, -3, 6].map((c) => c / 7);
    for (const scale of [1 - 1e-9, 1 - 1e-15, 1, 1 + 1e-15, 1 + 1e-9]) {
      const phi = u.map((c) => c * SMALL_ANGLE * scale);
      expect(maxAbsDiff(phiToR(phi), reference(phi)), `θ = SMALL_ANGLE · ${scale}`).toBeLessThan(4e-16); // prettier-ignore
      expect(orthogonalityError(phiToR(phi))).toBeLessThan(1e-15);
    }
  });

  it.each(EDGE_CASES)('matches the quaternion formula at %s', (_name, theta, axis) => {
    expectClose(phiToR(scale(axis, theta)), referenceR(theta, axis), 1e-15);
  });

  it('is exact at tiny angles, where R = I + [phi]x + ½[phi]x² to rounding', () => {
    const phi = [1e-12, -2e-12, 3e-12];
    const K = hat(phi);
    const K2 = multiply(K, K);
    const R = phiToR(phi);
    // Off the diagonal, entries of size 1e-12 are exact to 1e-28; diagonal entries are
    // within an ulp of 1, so there the series is only seen to 1e-16.
    for (const k of [1, 2, 3, 5, 6, 7]) expectClose(R[k], K[k] + 0.5 * K2[k], 1e-28);
    for (const k of [0, 4, 8]) expectClose(R[k], 1 + 0.5 * K2[k], 1.2e-16);
  });

  it('gives RᵀR = I and det R = 1 for every phi (property)', () => {
    fc.assert(
      fc.property(rotationVector(20), (phi) => {
        const R = phiToR(phi);
        return orthogonalityError(R) < 2e-15 && Math.abs(det(R) - 1) < 2e-15;
      }),
      { numRuns: 2000 },
    );
  });

  it('writes into out and returns it', () => {
    const out = new Float64Array(9);
    expect(phiToR([0.1, 0.2, 0.3], out)).toBe(out);
  });

  it('reduces an angle beyond 1.3e154, where theta² overflows, mod 2pi: no NaN', () => {
    // 1e155 / 2 is exact, so the half-angle quaternion is the same rotation, reduced by Math.sin.
    for (const [axis, k] of [
      [[1, 0, 0], 0],
      [[0, 1, 0], 1],
      [[0, 0, 1], 2],
    ]) {
      const phi = [0, 0, 0];
      phi[k] = 1e155;
      expectClose(phiToR(phi), referenceR(1e155, axis), 1e-15);
      phi[k] = -1.5e300;
      expectClose(phiToR(phi), referenceR(1.5e300, scale(axis, -1)), 1e-15);
    }
  });

  it('gives a rotation about phi for every huge phi, even when |phi| itself overflows', () => {
    for (const phi of [
      [3e200, -4e200, 12e200],
      [1.7e308, 1.7e308, -1.7e308],
      [Number.MAX_VALUE, Number.MAX_VALUE, Number.MAX_VALUE],
    ]) {
      const R = phiToR(phi);
      expect(R.every(Number.isFinite)).toBe(true);
      expect(orthogonalityError(R)).toBeLessThan(1e-15);
      expectClose(det(R), 1, 1e-15);
      const u = scale(phi, 1 / Math.max(...phi.map(Math.abs)));
      expectClose(apply(R, u), u, 1e-15);
    }
  });

  it('agrees on both sides of the overflow of theta² (|phi| = 1.3e154 … 1.35e154)', () => {
    for (const theta of [1.3e154, 1.34078e154, 1.34079e154, 1.35e154]) {
      expectClose(phiToR([0, theta, 0]), referenceR(theta, [0, 1, 0]), 1e-15);
    }
  });

  it('refuses NaN, infinities and wrong lengths with a RangeError', () => {
    expect(() => phiToR([NaN, 0, 0])).toThrow(/finite/);
    expect(() => phiToR([0, Infinity, 0])).toThrow(RangeError);
    expect(() => phiToR([1, 2])).toThrow(/3 numbers/);
    expect(() => phiToR(null)).toThrow(RangeError);
  });
});

describe('RToPhi', () => {
  it.each(EDGE_CASES)('recovers phi to 1e-15 at %s', (_name, theta, axis) => {
    const phi = RToPhi(referenceR(theta, axis));
    const expected = scale(axis, theta);
    // At exactly pi, phi and -phi are the same rotation: either sign is right.
    const err = Math.min(
      maxAbsDiff(phi, expected),
      theta === Math.PI ? maxAbsDiff(phi, scale(expected, -1)) : Infinity,
    );
    expect(err).toBeLessThanOrEqual(1e-15 * Math.max(1, theta));
  });

  it('keeps every digit of theta = 1e-12, where acos of the trace returns 0', () => {
    const R = phiToR([0, 0, 1e-12]);
    expect(Math.acos((R[0] + R[4] + R[8] - 1) / 2)).toBe(0);
    expectClose(RToPhi(R), [0, 0, 1e-12], 1e-27);
  });

  it.each([1e-160, 1e-200, 1e-300])(
    'keeps theta = %s, where the squares of the quaternion underflow',
    (theta) => {
      const u = [1, -2, 3].map((c) => c / Math.sqrt(14));
      const R = referenceR(theta, u);
      const phi = RToPhi(R);
      expectClose(Math.hypot(...phi) / theta, 1, 1e-15);
      for (let k = 0; k < 3; k++) expectClose(phi[k] / theta, u[k], 1e-15);
      expectClose(RToPhi(phiToR([0, 0, theta])), [0, 0, theta], theta * 1e-15);
    },
  );

  it('returns the vector whose largest component is positive at theta = pi exactly', () => {
    expectClose(RToPhi(fromRows([[1, 0, 0], [0, -1, 0], [0, 0, -1]])), [Math.PI, 0, 0], 1e-15); // prettier-ignore
    expectClose(RToPhi(fromRows([[-1, 0, 0], [0, -1, 0], [0, 0, 1]])), [0, 0, Math.PI], 1e-15); // prettier-ignore
    // phiToR([-pi, 0, 0]) is not exactly a half turn: sin(pi) = 1.2e-16 in float64 leaves it
    // a turn by pi - 1.2e-16 about -x, and RToPhi reports just that.
    expectClose(RToPhi(phiToR([-Math.PI, 0, 0])), [-Math.PI, 0, 0], 1e-15);
  });

  it('gives |phi| = pi − 1e-10 to rounding just below pi', () => {
    const phi = RToPhi(referenceR(Math.PI - 1e-10, [0, 0.6, 0.8]));
    expectClose(Math.hypot(...phi), Math.PI - 1e-10, 1e-15);
  });

  it('inverts phiToR for |phi| < pi (property)', () => {
    fc.assert(
      fc.property(rotationVector(Math.PI - 1e-6), (phi) => {
        return maxAbsDiff(RToPhi(phiToR(phi)), phi) < 4e-15;
      }),
      { numRuns: 3000 },
    );
  });

  it('recovers phi to 4e-15 for angles within 1e-3 of pi, up to the sign at pi (property)', () => {
    const angle = fc.double({ min: 0, max: 1e-3, noNaN: true }).map((d) => Math.PI - d * d * 1e3);
    const within = (/** @type {number[]} */ phi) => {
      const back = RToPhi(phiToR(phi));
      return Math.min(maxAbsDiff(back, phi), maxAbsDiff(back, scale(phi, -1))) < 4e-15;
    };
    // At fl(π) about this axis the round trip is off by 2.2e-15, 10 ulps of π (a run's seed
    // found it past an earlier 2e-15): the same bound as the inverse below π.
    expect(within(scale([-0.9999999832750686, 0.00018289303747578826, 0], Math.PI))).toBe(true);
    fc.assert(
      fc.property(unitAxis, angle, (u, theta) => within(scale(u, theta))),
      { numRuns: 3000 },
    );
  });

  it('is inverted by phiToR for every rotation (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const R = RFromQuaternion(q);
        return maxAbsDiff(phiToR(RToPhi(R)), R) < 4e-15;
      }),
      { numRuns: 3000 },
    );
  });

  it('gives |phi| ≤ pi for every rotation (property)', () => {
    fc.assert(
      fc.property(rotationVector(30), (phi) => Math.hypot(...RToPhi(phiToR(phi))) <= Math.PI),
      { numRuns: 1000 },
    );
  });

  it('refuses matrices that are not rotations, saying why', () => {
    expect(() => RToPhi(new Float64Array(8))).toThrow(/8 entries instead of 9/);
    expect(() => RToPhi([1, 0, 0, 0, 1, 0, 0, 0, NaN])).toThrow(
      /non-finite entry at row 3, column 3/,
    );
    expect(() => RToPhi(fromRows([[-1, 0, 0], [0, 1, 0], [0, 0, 1]]))).toThrow(/determinant/); // prettier-ignore
    expect(() => RToPhi(fromRows([[2, 0, 0], [0, 1, 0], [0, 0, 0.5]]))).toThrow(/not orthogonal/); // prettier-ignore
    expect(() => RToPhi(new Float64Array(9))).toThrow(/determinant 0\.000 ≤ 0/);
    expect(() => RToPhi('not a matrix')).toThrow(RangeError);
  });

  it('accepts a rotation rounded to 8 digits, as typed or imported values are', () => {
    const R = Array.from(phiToR([0.3, -0.4, 1.2])).map((c) => Number(c.toFixed(8)));
    expect(isRotation(R)).toBe(true);
    expectClose(RToPhi(R), [0.3, -0.4, 1.2], 1e-7);
  });
});

describe('quaternionToPhiUnchecked', () => {
  it('gives the principal log for w ≥ 0 and phi − 2pi phi/|phi| for w < 0, at any scale', () => {
    const u = [2, -1, 2].map((c) => c / 3);
    const q = [Math.cos(0.5), ...u.map((c) => c * Math.sin(0.5))];
    expectClose(quaternionToPhiUnchecked(...q.map((c) => 3 * c), new Float64Array(3)), u, 1e-15);
    const minus = quaternionToPhiUnchecked(...q.map((c) => -c), new Float64Array(3));
    expectClose(minus, scale(u, 1 - 2 * Math.PI), 1e-14);
    expectClose(phiToR(minus), phiToR(u), 1e-15);
  });
});

describe('logScale', () => {
  /** 2 atan2(|v|, w) / |v| written plainly, for comparison (the norm scaled against underflow). */
  const plain = (w, v) => {
    const s = Math.max(...v.map(Math.abs)) * Math.hypot(...v.map((c) => c / Math.max(...v.map(Math.abs)))); // prettier-ignore
    return (2 * Math.atan2(s, w)) / s;
  };
  const axis = [1, -2, 3].map((c) => c / Math.sqrt(14));

  it('agrees with 2 atan2(|v|, w)/|v| to 2 ulps on both sides of SERIES_HALF_TAN, where it switches to the series', () => {
    for (const t of [
      SERIES_HALF_TAN * (1 - 1e-12),
      SERIES_HALF_TAN,
      SERIES_HALF_TAN * (1 + 1e-12),
      1e-3,
      1e-8,
    ]) {
      const halfTurn = Math.atan(t);
      for (const scaleBy of [1, 3, 1e-3]) {
        const w = scaleBy * Math.cos(halfTurn);
        const v = axis.map((c) => c * scaleBy * Math.sin(halfTurn));
        const expected = plain(w, v);
        expectClose(logScale(w, ...v), expected, 4.5e-16 * expected);
      }
    }
  });

  it('keeps every digit of a turn whose squares underflow (|v| = 1e-200)', () => {
    const v = axis.map((c) => c * 1e-200);
    expectClose(logScale(1, ...v), 2, 0);
    expect(quaternionToPhiUnchecked(1, ...v, new Float64Array(3))[0]).toBe(2 * v[0]);
  });

  it.each(EDGE_CASES)('gives phi = theta·u for the quaternion of %s', (_name, theta, u) => {
    const w = Math.cos(theta / 2);
    const v = u.map((c) => c * Math.sin(theta / 2));
    const k = logScale(w, ...v);
    expectClose(
      v.map((c) => c * k),
      scale(u, theta),
      4e-16 * Math.max(theta, 1e-300),
    );
  });
});

describe('continuedRelativeLog', () => {
  it('continues two 150° arcs about z to 300°, where the principal log gives −60°', () => {
    const Rz = (d) => phiToR([0, 0, (d * Math.PI) / 180]);
    expectClose(
      continuedRelativeLog(Rz(0), Rz(150), Rz(300)),
      [0, 0, (300 * Math.PI) / 180],
      1e-14,
    );
    expectClose(RToPhi(Rz(300)), [0, 0, (-60 * Math.PI) / 180], 1e-14);
  });

  it('is the principal log of AᵀC while the two arcs add up to less than pi (property)', () => {
    fc.assert(
      fc.property(rotationVector(), rotationVector(1.5), rotationVector(1.5), (a, b, c) => {
        const A = phiToR(a);
        const B = multiply(A, phiToR(b));
        const C = multiply(B, phiToR(c));
        return maxAbsDiff(continuedRelativeLog(A, B, C), RToPhi(multiplyTransposeA(A, C))) < 1e-14;
      }),
      { numRuns: 500 },
    );
  });
});

describe('hat and vee', () => {
  it('make hat(phi)·v the cross product phi × v', () => {
    expectClose(apply(hat([1, 2, 3]), [4, 5, 6]), [2 * 6 - 3 * 5, 3 * 4 - 1 * 6, 1 * 5 - 2 * 4], 0);
  });

  it('are inverse to each other', () => {
    expectClose(vee(hat([0.1, -0.2, 0.3])), [0.1, -0.2, 0.3], 0);
  });
});

describe('multiply, multiplyTransposeA and transpose', () => {
  it('compose rotations: exp(a u) exp(b u) = exp((a + b) u)', () => {
    expectClose(multiply(phiToR([0, 0, 0.3]), phiToR([0, 0, 0.4])), phiToR([0, 0, 0.7]), 1e-15);
  });

  it('use the column-major layout R[col * 3 + row]', () => {
    const R = fromRows([[1, 2, 3], [4, 5, 6], [7, 8, 9]]); // prettier-ignore
    expect(entry(R, 0, 1)).toBe(2);
    expect(Array.from(R)).toEqual([1, 4, 7, 2, 5, 8, 3, 6, 9]);
    expect(toRows(transpose(R))).toEqual([[1, 4, 7], [2, 5, 8], [3, 6, 9]]); // prettier-ignore
  });

  it('give AᵀB from multiplyTransposeA', () => {
    const A = phiToR([0.2, 0.5, -1]);
    const B = phiToR([1, 0.1, 0.3]);
    expectClose(multiplyTransposeA(A, B), multiply(transpose(A), B), 1e-16);
  });
});

describe('angleBetween', () => {
  it('is the angle of the relative rotation, also past pi/2', () => {
    expectClose(angleBetween(phiToR([0, 0, 0.1]), phiToR([0, 0, 2.9])), 2.8, 1e-15);
    expectClose(angleBetween(phiToR([0, 0, 170 * (Math.PI / 180)]), phiToR([0, 0, -170 * (Math.PI / 180)])), 20 * (Math.PI / 180), 1e-14); // prettier-ignore
  });
});

describe('nearestRotation', () => {
  it('returns a rotation unchanged', () => {
    const R = phiToR([0.4, -1.1, 2.0]);
    expectClose(nearestRotation(R), R, 1e-15);
  });

  it('returns the polar factor Q of M = Q·S for S symmetric positive definite', () => {
    const Q = phiToR([1.2, 0.3, -0.7]);
    const S = fromRows([[1.3, 0.2, 0.1], [0.2, 0.8, -0.1], [0.1, -0.1, 1.1]]); // prettier-ignore
    expectClose(nearestRotation(multiply(Q, S)), Q, 1e-14);
  });

  it('returns a rotation closer to M than any other (property)', () => {
    const M = fromRows([[0.9, -0.3, 0.2], [0.4, 0.7, 0.1], [-0.2, 0.3, 1.2]]); // prettier-ignore
    const R = nearestRotation(M);
    const d = (A) => Math.hypot(...Array.from(A, (c, k) => c - M[k]));
    fc.assert(fc.property(unitQuaternion, (q) => d(RFromQuaternion(q)) >= d(R) - 1e-12));
    expect(orthogonalityError(R)).toBeLessThan(1e-15);
    expect(det(R)).toBeCloseTo(1, 14);
  });

  it('still gives a rotation for a reflection and for a singular matrix', () => {
    expect(isRotation(nearestRotation(fromRows([[-1, 0, 0], [0, 1, 0], [0, 0, 1]])))).toBe(true); // prettier-ignore
    expect(isRotation(nearestRotation(new Float64Array(9).fill(1)))).toBe(true);
  });

  it('refuses NaN', () => {
    expect(() => nearestRotation([NaN, 0, 0, 0, 1, 0, 0, 0, 1])).toThrow(/non-finite/);
  });
});

describe('assertRotation', () => {
  it('names what it checks in its message', () => {
    expect(() => assertRotation([1, 0, 0], 'keyframe 2: rotation')).toThrow(
      'Keyframe 2: rotation is not a rotation matrix: it has 3 entries instead of 9.',
    );
  });
});
