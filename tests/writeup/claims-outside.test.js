// The sentences outside the write-up that state a number or where a guarantee holds (the
// docs/GUIDE.md, the notes of the presets, the guarantees in src/math/rules.js, path.js and smoothness.js),
// computed.
import { describe, expect } from 'vitest';
import { NEAR_HALF_TURN } from '../../src/math/diagnostics.js';
import { densify } from '../../src/math/path.js';
import { angularAcceleration } from '../../src/math/smoothness.js';
import { angleBetween, multiply, phiToR, quaternionToPhiUnchecked } from '../../src/math/rotation.js';
import { SIX_POINT_WEIGHTS } from '../../src/math/rules.js';
import { subdivideFlat } from '../../src/math/subdivision.js';
import { TENSION_RANGE } from '../../src/math/limits.js';
import { PRESETS } from '../../src/state/presets.js';
import { fourPointEnd, fourPointGrowth, kinkSecondDifference, logExp6Sensitivity, logExpUniform, presetAcceleration, presetTurns, sixPointQuintic } from '../../src/ui/page/facts/quoted.js';
import { expectClose } from '../helpers/close.js';
import { claimsOf } from './claims.js';

const DEG = Math.PI / 180;

/**
 * How the 4-point rule with tension w treats its velocity's jumps: the largest jump between
 * consecutive first divided differences of a bump on a closed loop, at level L over L − 1.
 */
function velocityJumpRatio(w, L = 14) {
  let n = 16;
  let x = new Float64Array(n);
  x[8] = 1;
  const jumps = [];
  for (let level = 1; level <= L; level++) {
    const out = new Float64Array(2 * n);
    subdivideFlat(x, n, 1, w, true, out);
    x = out;
    n *= 2;
    let m = 0;
    for (let i = 0; i < n; i++) m = Math.max(m, Math.abs(x[(i + 2) % n] - 2 * x[(i + 1) % n] + x[i]) * 2 ** level); // prettier-ignore
    jumps.push(m);
  }
  return jumps.at(-1) / jumps.at(-2);
}

describe('docs/GUIDE.md', () => {
  const { claim } = claimsOf('docs/GUIDE.md');
  claim(
    'take the long way round where the motion passes θ = π (4-point also where its overshoot does), not where it only comes near (the page says where).',
    () => {
      // Turns about z: the φ-rules against the same rule on the angle itself (no ball).
      const detour = (/** @type {number[]} */ angles, /** @type {string} */ scheme) => {
        const keyframes = angles.map((a) => ({ position: [a, 0, 0], rotation: phiToR([0, 0, a * DEG]) })); // prettier-ignore
        const f = densify(keyframes, { scheme, levels: 4 });
        let most = 0;
        for (let i = 0; i < f.count; i++)
          most = Math.max(most, angleBetween(f.rotations[i], phiToR([0, 0, f.positionData[3 * i] * DEG])) / DEG); // prettier-ignore
        return most;
      };
      for (const scheme of ['linear', 'four-point']) {
        expect(detour([150, 165, 179, 172], scheme), scheme).toBeLessThan(1e-9); // near π, not past
        expectClose(detour([150, 170, 190, 210], scheme), 180, 1e-9); // past π
      }
      expect(detour([140, 170, 179.5, 179.5, 170], 'linear')).toBeLessThan(1e-9);
      expect(detour([140, 170, 179.5, 179.5, 170], 'four-point')).toBeGreaterThan(170); // overshoot past π
    },
  );
  claim(
    'B-spline (geodesic averages) are C² where what they average is smooth: 6-point and the B-spline by their masks, the rotation rules by proximity to them on dense enough keyframes (`src/math/rules.js`). The page measures the consequence, a largest angular acceleration that settles as the levels grow (`src/math/smoothness.js`); bounded alone would show only a Lipschitz velocity (t|t| is bounded and not C²).',
    () => {
      // Settles: on the default keyframes each step of the largest |ω̇| is a steady fraction
      // below 1 of the one before, for the 6-point rule, log-exp 6-point and the B-spline.
      for (const scheme of ['six-point', 'log-exp-6', 'b-spline']) {
        const { largest } = presetAcceleration('default', scheme, [4, 5, 6, 7, 8]);
        const steps = largest.slice(1).map((x, k) => x - largest[k]);
        for (let k = 1; k < steps.length; k++)
          expect(Math.abs(steps[k]), scheme).toBeLessThanOrEqual(0.7 * Math.abs(steps[k - 1]) + 1e-9);
      }
      // Bounded and not C²: t|t|'s largest second divided difference is 2 at every level.
      expect(kinkSecondDifference().largest.every((x) => Math.abs(x - 2) < 1e-9)).toBe(true);
    },
  );
  claim(
    'θ = π” preset its largest |ω̇| goes from 100 at level 3 to 1.03·10⁵ at level 8 (the',
    () => {
      const { levels, largest } = presetAcceleration('crossing-pi', 'six-point');
      expect(levels).toEqual([3, 8]);
      expectClose(largest[0], 100, 0.5);
      expectClose(largest[1] / 1e5, 1.03, 0.005);
    },
  );
  claim(
    'turn with the keyframes when every one is turned by the same G on either side (S(GR) = G S(R), S(RG) = S(R) G)',
    () => {
      const keyframes = PRESETS[0].keyframes();
      const G = phiToR([0.7, -0.4, 1.1]);
      for (const scheme of ['slerp', 'log-exp', 'log-exp-6', 'b-spline']) {
        const path = densify(keyframes, { scheme, levels: 4 }).rotations;
        const turned = (/** @type {boolean} */ left) =>
          densify(keyframes.map((k) => ({ ...k, rotation: left ? multiply(G, k.rotation) : multiply(k.rotation, G) })), { scheme, levels: 4 }).rotations; // prettier-ignore
        const [l, r] = [turned(true), turned(false)];
        path.forEach((R, i) => {
          expect(angleBetween(l[i], multiply(G, R)), scheme).toBeLessThan(1e-12);
          expect(angleBetween(r[i], multiply(R, G)), scheme).toBeLessThan(1e-12);
        });
      }
    },
  );
  claim('(measured ≤ 5e-12° up to 179.9° per interval)', () => {
    const turns = Array.from({ length: 35 }, (_, k) => 5 * (k + 1)).concat([179.9]);
    for (const r of logExpUniform(turns)) expect(r.inside, `${r.perInterval}°`).toBeLessThan(5e-12);
  });
  claim(
    'which bends the two intervals at each open end (8 keyframes at 6 levels: 2.8°, 8.5° and 12.7° off on the first at 40°, 120° and 179.9° per interval, 0.18°, 0.55° and 0.82° on the second)',
    () => {
      const rows = logExpUniform();
      expect(rows.map((r) => [r.n, r.levels, r.perInterval])).toEqual([[8, 6, 40], [8, 6, 120], [8, 6, 179.9]]); // prettier-ignore
      expectClose(rows.map((r) => r.ends), [2.8, 8.5, 12.7], 0.05);
      expectClose(rows.map((r) => r.second), [0.18, 0.55, 0.82], 0.005);
      for (const r of rows) expect(r.inside).toBeLessThan(2e-13);
    },
  );
  claim('Within 5° of a half turn the shortest arc is nearly ambiguous for every scheme', () => {
    expectClose(NEAR_HALF_TURN, 5 * DEG, 1e-15);
  });
  claim(
    '(√5 − 1)/8 ≈ 0.1545, the bound up to which the 4-point rule is proven C¹ for tensions above 0 (0 is the linear rule, C⁰; it stays C¹ to about 0.19;',
    () => {
      expectClose(TENSION_RANGE[1], 0.1545, 0.0001);
      // At tension 0 the velocity's jumps at the keyframes stay (linear: corners).
      expectClose(velocityJumpRatio(0), 1, 1e-9);
      // The velocity's jumps shrink a level at 0.19 (C¹) and grow at 0.195 (not).
      expect(velocityJumpRatio(0.15)).toBeLessThan(0.9);
      expect(velocityJumpRatio(0.19)).toBeLessThan(1);
      expect(velocityJumpRatio(0.195)).toBeGreaterThan(1);
    },
  );
});

describe('the presets’ notes', () => {
  const { claim } = claimsOf('src/state/presets.js');
  claim('Consecutive keyframes differ by 160°, 178° and 90°: direct R shrinks and shears.', () => {
    expectClose(presetTurns('large-turns'), [160, 178, 90], 0.5);
    expect(PRESETS.find((p) => p.id === 'large-turns').note).toContain('160°, 178° and 90°');
  });
});

describe('src/math/rules.js', () => {
  const { claim } = claimsOf('src/math/rules.js');
  claim('open ends: a quintic comes out exact from 4 intervals from an open end on, since the', () => {
    expect(sixPointQuintic().exactFrom).toBe(4);
  });
  claim('a whole turn the quaternion logarithm wraps by 4π (q and −q are told apart: a continued', () => {
    const half = (361 / 2) * DEG;
    const out = new Float64Array(3);
    quaternionToPhiUnchecked(Math.cos(half), 0, 0, Math.sin(half), out);
    expectClose(out[2] / DEG, 361 - 720, 1e-9);
  });
  claim('a whole turn from M and the opposite one is not, the inserted frame moves by 3/256 · 4π ≈', () => {
    expectClose((SIX_POINT_WEIGHTS[0] * 4 * Math.PI) / DEG, 8.4375, 1e-12);
    expectClose(logExp6Sensitivity().uneven.moved, 8.44, 0.03);
  });
  claim('opposite multiples of 4π, which cancel under the equal weights), except at exactly 144° a', () => {
    const [below, at, above] = logExp6Sensitivity().uniform;
    expect(below.off).toBeLessThan(1e-12);
    expect(above.off).toBeLessThan(1e-12);
    expect(at.off).toBeGreaterThan(8);
    // Exact up to the open ends with reflected ghosts, below π a turn.
    const keyframes = Array.from({ length: 8 }, (_, k) => ({ position: [k, 0, 0], rotation: Array.from(phiToR([0, 0, 170 * k * DEG])) })); // prettier-ignore
    const frames = densify(keyframes, { scheme: 'log-exp-6', levels: 5 }).rotations;
    const off = Math.max(...frames.map((R, i) => angleBetween(R, phiToR([0, 0, ((170 * i) / 32) * DEG]))));
    expect(off / DEG).toBeLessThan(1e-12);
  });
});

describe('src/math/smoothness.js', () => {
  const { claim } = claimsOf('src/math/smoothness.js');
  /** The largest angle (radians) between consecutive ω of `scheme` on the defaults at L. */
  const largestTurn = (/** @type {string} */ scheme, /** @type {number} */ L) =>
    Math.max(...angularAcceleration(densify(PRESETS[0].keyframes(), { scheme, levels: L })).turn);
  claim("Lipschitz ω (t|t| is bounded and not C²)", () => {
    expect(kinkSecondDifference().largest.every((x) => Math.abs(x - 2) < 1e-9)).toBe(true);
  });
  claim('by 2^(2−α) a level where it starts like t^α * (1 < α < 2; ×1.64 at the 4-point rule\'s clamped ends), by a steady step for the 4-point rule * inside.', () => {
    const g = fourPointGrowth();
    expectClose(g.wholeRatio, 2 ** (2 - fourPointEnd().exponent), 0.01);
    expectClose(g.wholeRatio, 1.64, 0.005);
    expectClose(g.insideStep, fourPointGrowth(6).insideStep, 0.01);
  });
  claim('A C⁰ path\'s doubles with each level (its corners).', () => {
    const linear = presetAcceleration('default', 'linear', [7, 8]).largest;
    expectClose(linear[1] / linear[0], 2, 0.01);
  });
  claim('it stays for a C⁰ path and shrinks for a C¹ one, halving with each level * only once ω is Lipschitz (the B-spline: ×0.50; the 4-point rule: ×0.56 on the defaults).', () => {
    expectClose(largestTurn('linear', 8) / largestTurn('linear', 7), 1, 0.01);
    expectClose(largestTurn('b-spline', 8) / largestTurn('b-spline', 7), 0.5, 0.005);
    expectClose(largestTurn('four-point', 8) / largestTurn('four-point', 7), 0.56, 0.005);
  });
});

describe('src/math/path.js', () => {
  const { claim } = claimsOf('src/math/path.js');
  /** 8 keyframes turning by `turn` degrees about z, keyframe `k` then turned by δ about `axis`. */
  const nudged = (/** @type {number} */ turn, /** @type {number} */ k, /** @type {number[]} */ axis, /** @type {number} */ delta) => // prettier-ignore
    Array.from({ length: 8 }, (_, j) => {
      let R = phiToR([0, 0, turn * j * DEG]);
      if (j === k) R = multiply(phiToR(axis.map((x) => x * delta)), R);
      return { position: [j, 0, 0], rotation: R };
    });
  claim('by up to 1.006δ on a uniform turn of 179.9° with one keyframe turned * across the axis;', () => {
    const delta = 0.01 * DEG;
    let gain = 0;
    for (const k of [0, 1, 3, 4, 7]) {
      const a = densify(nudged(179.9, -1, [1, 0, 0], 0), { scheme: 'log-exp', levels: 5 }).rotations;
      const b = densify(nudged(179.9, k, [1, 0, 0], delta), { scheme: 'log-exp', levels: 5 }).rotations;
      a.forEach((R, i) => (gain = Math.max(gain, angleBetween(R, b[i]) / delta)));
    }
    expectClose(gain, 1.006, 0.0005);
  });
  claim('the second interval is bent from level 2 on, * 0.16° at 40° per interval, though no stencil there reaches the end)', () => {
    const [one, two] = [1, 2].map((L) => logExpUniform([40], 8, L)[0]);
    expect(one.second).toBeLessThan(1e-12);
    expectClose(two.second, 0.156, 0.001);
    for (const r of [one, two]) expect(r.inside).toBeLessThan(1e-12);
  });
  claim('log-exp-6 reproduces it everywhere but at exactly 144° per interval', () => {
    const [below, at, above] = logExp6Sensitivity().uniform;
    expect(Math.max(below.off, above.off)).toBeLessThan(1e-11);
    expect(at.off).toBeGreaterThan(8);
    for (const r of logExp6Sensitivity([20, 60, 100, 130, 150, 170, 179.9]).uniform)
      expect(r.off, `${r.perInterval}°`).toBeLessThan(1e-10);
  });
});

describe('src/math/quaternion.js', () => {
  const { claim } = claimsOf('src/math/quaternion.js');
  claim('|phi| ≤ pi when w ≥ 0 and in (pi, 2pi] when w < 0', () => {
    const out = new Float64Array(3);
    const len = (/** @type {number} */ w, /** @type {number} */ s) => Math.hypot(...quaternionToPhiUnchecked(w, s, 0, 0, out)); // prettier-ignore
    expectClose(len(0, 1), Math.PI, 1e-15);
    expect(len(1e-12, Math.sqrt(1 - 1e-24))).toBeLessThanOrEqual(Math.PI);
    expect(len(-1e-12, Math.sqrt(1 - 1e-24))).toBeGreaterThan(Math.PI);
    expectClose(len(-1, 1e-17), 2 * Math.PI, 1e-15);
  });
  claim('q = (−1, 0), a * whole turn, has no axis left and gives phi = 0', () => {
    const out = quaternionToPhiUnchecked(-1, 0, 0, 0, new Float64Array(3));
    expect(Array.from(out)).toEqual([0, 0, 0]);
  });
});
