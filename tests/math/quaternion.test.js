import fc from 'fast-check';
import { describe, it } from 'vitest';
import {
  quatExp,
  SERIES_ANGLE,
  quatHalf,
  quatMultiply,
  quatShortRelative,
  quatToR,
} from '../../src/math/quaternion.js';
import {
  multiplyTransposeA,
  phiToR,
  quaternionToPhiUnchecked,
  RFromQuaternion,
} from '../../src/math/rotation.js';
import { expectClose } from '../helpers/close.js';
import { EDGE_CASES, rotationVector, unitQuaternion } from '../helpers/rotations.js';

const exp = (phi) => quatExp(phi[0], phi[1], phi[2], new Float64Array(4), 0);
const log = (q) => quaternionToPhiUnchecked(q[0], q[1], q[2], q[3], new Float64Array(3));
const R = (q) => quatToR(q, 0, new Float64Array(9), 0);

describe('quatExp', () => {
  it.each(EDGE_CASES)('gives the rotation of phiToR at %s', (_name, theta, u) => {
    const phi = u.map((c) => c * theta);
    expectClose(R(exp(phi)), phiToR(phi), 2e-16 * 4);
  });

  it.each(EDGE_CASES)(
    'is undone by the logarithm to relative rounding at %s',
    (_name, theta, u) => {
      const phi = u.map((c) => c * theta);
      const back = log(exp(phi));
      // Relative to |phi|: the series below SMALL_ANGLE keeps every digit of a tiny angle.
      expectClose(back, phi, 4e-16 * Math.max(theta, Number.MIN_VALUE));
    },
  );

  it('agrees with cos and sin to 2 ulps on both sides of SERIES_ANGLE, where it switches to the series', () => {
    for (const theta of [
      SERIES_ANGLE * (1 - 1e-12),
      SERIES_ANGLE,
      SERIES_ANGLE * (1 + 1e-12),
      1e-3,
      1e-9,
    ]) {
      const q = exp([0, theta, 0]);
      expectClose(q[0], Math.cos(theta / 2), 2.3e-16);
      expectClose(q[2], Math.sin(theta / 2), 4.5e-16 * Math.sin(theta / 2));
      expectClose(Math.hypot(...q), 1, 2.3e-16);
    }
  });
});

describe('quatHalf', () => {
  it.each(EDGE_CASES)('squares back to the short arc at %s', (_name, theta, u) => {
    const q = exp(u.map((c) => c * theta));
    const h = quatHalf(q, 0, new Float64Array(4), 0);
    expectClose(quatMultiply(h, 0, h, 0, new Float64Array(4), 0), q, 4e-16);
    expectClose(log(h), u.map((c) => (c * theta) / 2), 4e-16 * Math.max(theta, Number.MIN_VALUE)); // prettier-ignore
  });
});

describe('quatShortRelative', () => {
  it('is the quaternion of AᵀB with w ≥ 0 (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, (a, b) => {
        const qa = Float64Array.from(a);
        const qb = Float64Array.from(b);
        const q = quatShortRelative(qa, 0, qb, 0, new Float64Array(4), 0);
        const AtB = multiplyTransposeA(RFromQuaternion(qa), RFromQuaternion(qb));
        return q[0] >= 0 && Math.max(...R(q).map((x, k) => Math.abs(x - AtB[k]))) < 1e-14;
      }),
    );
  });

  it('gives the identity for a frame and itself, and a turn of at most π for any two (property)', () => {
    fc.assert(
      fc.property(rotationVector(), rotationVector(), (phiA, phiB) => {
        const a = exp(phiA);
        const q = quatShortRelative(a, 0, exp(phiB), 0, new Float64Array(4), 0);
        const self = quatShortRelative(a, 0, a, 0, new Float64Array(4), 0);
        // |log q| is at most π, up to the rounding of k·v.
        return Math.hypot(...log(q)) <= Math.PI * (1 + 4e-16) && Math.hypot(...log(self)) < 1e-15;
      }),
    );
  });
});

describe('quatToR', () => {
  it('agrees with RFromQuaternion (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const a = R(Float64Array.from(q));
        const b = RFromQuaternion(q);
        return a.every((x, k) => Math.abs(x - b[k]) < 1e-15);
      }),
    );
  });
});
