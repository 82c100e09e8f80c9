// Section 3, "Subdivision: the linear and 4-point rules": each sentence that states a weight, an
// exactness, a number or where it holds, computed with src/math.
import { describe, expect } from 'vitest';
import { diagnose } from '../../src/math/diagnostics.js';
import { densify } from '../../src/math/path.js';
import { angleBetween, phiToR } from '../../src/math/rotation.js';
import { subdivide } from '../../src/math/subdivision.js';
import { PRESETS } from '../../src/state/presets.js';
import { endRules, fourPointEnd, sameAxisSpeeds } from '../../src/ui/page/facts/quoted.js';
import { nearPiSets, reDerivingPhi } from '../../src/ui/page/facts/nearPiSets.js';
import { expectClose } from '../helpers/close.js';
import { claimsOf } from './claims.js';

const { claim, everyNumberQuoted } = claimsOf('writeup/03-subdivision.md');
const DEG = Math.PI / 180;
const column = (values) => values.map((v) => v[0]);
const values = (f, n) => Array.from({ length: n }, (_, k) => [f(k)]);

describe('section 3: the linear and 4-point rules', () => {
  claim('The linear rule takes the midpoint, for positions and for rotation vectors alike:', () => {
    expectClose(column(subdivide(values((t) => t * t, 4), 'linear')), [0, 0.5, 1, 2.5, 4, 6.5, 9], 0); // prettier-ignore
    // For rotation vectors: the linear scheme's inserted frame is exp of the φ midpoint.
    const keyframes = [[0.2, 0.5, -0.1], [1.0, -0.3, 0.4]].map((phi, k) => ({ position: [k, 0, 0], rotation: Array.from(phiToR(phi)) })); // prettier-ignore
    const mid = densify(keyframes, { scheme: 'linear', levels: 1 }).rotations[1];
    expect(angleBetween(mid, phiToR([0.6, 0.1, 0.15]))).toBeLessThan(1e-15);
  });
  claim(
    'Its weights are those of the cubic through the four points, evaluated at the middle, so away from open ends, from {{endRules.clampedCubicFrom}} intervals from an open end on, it reproduces cubic motion exactly.',
    () => {
      // Lagrange weights of the cubic through t = −1, 0, 1, 2, at t = ½.
      const nodes = [-1, 0, 1, 2];
      const weights = nodes.map((tj, j) =>
        nodes.reduce((p, tk, k) => (k === j ? p : (p * (0.5 - tk)) / (tj - tk)), 1),
      );
      expectClose(weights, [-1 / 16, 9 / 16, 9 / 16, -1 / 16], 1e-16);
      // A cubic on 8 keyframes: exact on the inner intervals (2 from each end), not at the ends.
      const cubic = (t) => t ** 3 - 4 * t ** 2 + t;
      let x = values(cubic, 8);
      for (let l = 0; l < 4; l++) x = subdivide(x, 'four-point');
      const err = column(x).map((v, i) => Math.abs(v - cubic(i / 16)));
      expect(Math.max(...err.slice(2 * 16, 5 * 16 + 1))).toBeLessThan(1e-12);
      expect(Math.max(...err.slice(0, 16))).toBeGreaterThan(1e-3);
      expect(Math.max(...err.slice(16, 2 * 16 + 1))).toBeGreaterThan(1e-9); // the second: not yet
      expect(endRules().clampedCubicFrom).toBe(2);
    },
  );
  claim(
    'At the ends the missing neighbour is the end frame itself: the first line of (3) reads $(-\\mathbf{x}(0) + 9\\mathbf{x}(0) + 9\\mathbf{x}(1) - \\mathbf{x}(2))/16$.',
    () => {
      const x = [3, -1, 4, 1, 5];
      const out = column(subdivide(x.map((v) => [v]), 'four-point'));
      expectClose(out[1], (-x[0] + 9 * x[0] + 9 * x[1] - x[2]) / 16, 1e-15);
      expectClose(out[7], (-x[2] + 9 * x[3] + 9 * x[4] - x[4]) / 16, 1e-15);
    },
  );
  claim(
    'for $x = t$ (keyframes 0, 1, 2, 3) the first inserted value is $x(0.5) = {{fourPointEnd.firstInserted}} = {{fourPointEnd.firstInserted16ths}}/16$ instead of 1/2.',
    () => {
      expect(fourPointEnd().firstInserted).toBe(7 / 16);
      expect(column(subdivide(values((t) => t, 4), 'four-point'))[1]).toBe(0.4375);
    },
  );
  claim(
    'After many passes the object starts from rest, $x \\approx t^{ {{fourPointEnd.exponent}} }$ near $t = 0$, and its speed then overshoots by up to {{fourPointEnd.overshootPercent}} near $t \\approx {{fourPointEnd.overshootAt}}$ (computed over {{fourPointEnd.levels}} passes).',
    () => {
      const [a, b, c] = [8, 10, 12].map((L) => fourPointEnd(L));
      expect(b.levels).toBe(10);
      // Converged: two more passes change the exponent by < 1e-4, the overshoot by < 1e-5.
      expectClose([b.exponent, b.overshoot, b.overshootAt], [c.exponent, c.overshoot, c.overshootAt], 2e-4); // prettier-ignore
      expectClose([b.exponent, b.overshoot], [1.286, 1.1551], 0.0005);
      // The exponent is the end's own: the clamped rule's local matrix on x(0) … x(3) has the
      // eigenvalues 1, (9 ± √17)/32 and −1/16, and x ~ t^α with 2^−α = (9 + √17)/32.
      const S = [[16, 0, 0, 0], [8, 9, -1, 0], [0, 16, 0, 0], [-1, 9, 9, -1]].map((r) => r.map((x) => x / 16)); // prettier-ignore
      const lambda = (9 + Math.sqrt(17)) / 32;
      const det4 = (M) => {
        const minor = (A, c) => A.slice(1).map((r) => r.filter((_, j) => j !== c));
        const d = (A) => (A.length === 1 ? A[0][0] : A[0].reduce((s, x, c) => s + (c % 2 ? -1 : 1) * x * d(minor(A, c)), 0)); // prettier-ignore
        return d(M);
      };
      for (const ev of [1, lambda, (9 - Math.sqrt(17)) / 32, -1 / 16])
        expect(Math.abs(det4(S.map((r, i) => r.map((x, j) => x - (i === j ? ev : 0)))))).toBeLessThan(1e-15); // prettier-ignore
      expectClose(b.exponent, -Math.log2(lambda), 0.0005);
      // From rest: the speed over the first dense interval falls as the passes go on.
      const firstSpeed = (L) => {
        let x = values((t) => t, 4);
        for (let l = 0; l < L; l++) x = subdivide(x, 'four-point');
        return x[1][0] * 2 ** L;
      };
      expect(firstSpeed(10)).toBeLessThan(firstSpeed(8));
      expect(firstSpeed(10)).toBeLessThan(0.5);
      expect(a.overshoot).toBeGreaterThan(1.15);
    },
  );
  claim(
    'on the “Same axis” preset, a uniform {{sameAxis.uniform}} per interval about z, the 4-point angular speed at {{sameAxis.levels}} levels is {{sameAxis.atEnds}} per interval at the ends and peaks at {{sameAxis.peak}}.',
    () => {
      const s = sameAxisSpeeds();
      const keyframes = PRESETS.find((p) => p.id === 'same-axis').keyframes();
      for (let k = 0; k + 1 < keyframes.length; k++) {
expectClose(angleBetween(keyframes[k].rotation, keyframes[k + 1].rotation) / DEG, 40, 1e-12);
      }
      const speed = Array.from(
        diagnose(densify(keyframes, { scheme: 'four-point', levels: 5 })).angularSpeed,
        (w) => w / DEG,
      );
      expectClose([s.atEnds, s.peak], [speed[0], Math.max(...speed)], 1e-9);
      expectClose([s.atEnds, s.peak], [16.41, 46.18], 0.01);
      expectClose(speed.at(-1), speed[0], 1e-9);
    },
  );
  claim(
    '\\mathbf{x}(1.75) = \\frac{-\\mathbf{x}(1) + 9\\,\\mathbf{x}(1.5) + 9\\,\\mathbf{x}(2) - \\mathbf{x}(2.5)}{16}',
    () => {
      const first = subdivide(values((t) => Math.sin(t), 5), 'four-point');
      const second = column(subdivide(first, 'four-point'));
      const x = (t) => first[t * 2][0];
      expectClose(second[7], (-x(1) + 9 * x(1.5) + 9 * x(2) - x(2.5)) / 16, 1e-15);
    },
  );
  claim('After $L$ passes the $n + 1$ keyframes have become $n\\,2^L + 1$ frames.', () => {
    const keyframes = PRESETS.find((p) => p.id === 'default').keyframes();
    for (const L of [0, 1, 5, 8]) {
      expect(densify(keyframes, { scheme: 'four-point', levels: L }).count).toBe(3 * 2 ** L + 1);
    }
  });
  claim(
    'For the linear rule, no; for the 4-point rule near θ = π, yes.',
    () => {
      const r = reDerivingPhi(nearPiSets(30));
      expect(r.linear).toBeLessThan(1e-9);
      expect(r.fourPoint).toBeGreaterThan(10);
    },
  );
  claim(
    'a = max(i−1, 0);  d = min(i+2, n−1)   // ends clamped: x(−1) is x(0), x(n) is x(n−1)',
    () => {
      const x = [2, 7, 1, 8];
      const n = x.length;
      const out = column(subdivide(x.map((v) => [v]), 'four-point'));
      for (let i = 0; i <= n - 2; i++) {
        const [a, d] = [Math.max(i - 1, 0), Math.min(i + 2, n - 1)];
        expectClose(out[2 * i + 1], (-x[a] + 9 * x[i] + 9 * x[i + 1] - x[d]) / 16, 1e-15);
        expect(out[2 * i]).toBe(x[i]);
      }
    },
  );
  everyNumberQuoted();
});
