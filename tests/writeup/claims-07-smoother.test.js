// Section 7, "Smoother than 4-point": each sentence that states an order of smoothness, a growth,
// a number, a bound or where it holds, computed with src/math at that edge and just past it.
import { describe, expect } from 'vitest';
import { densify } from '../../src/math/path.js';
import { angleBetween, multiply, phiToR, RToPhi, transpose } from '../../src/math/rotation.js';
import { SIX_POINT_WEIGHTS } from '../../src/math/rules.js';
import { angularAcceleration } from '../../src/math/smoothness.js';
import { PRESETS } from '../../src/state/presets.js';
import { crossingFrames, endRules, fourPointEnd, fourPointGrowth, kinkSecondDifference, logExp6Sensitivity, omegaFrames, presetAcceleration, presetTurns, sixPointConvergence, sixPointDifferences, sixPointQuintic } from '../../src/ui/page/facts/quoted.js';
import { ROUNDING_ACCELERATION } from '../../src/ui/page/figures/smoothnessTable.js';
import { expectClose } from '../helpers/close.js';
import { claimsOf } from './claims.js';

const { claim, everyNumberQuoted } = claimsOf('writeup/07-smoother.md');
const DEG = Math.PI / 180;
const keyframesOf = (id) => PRESETS.find((p) => p.id === id).keyframes();
const largest = (id, scheme, L) => {
  const p = PRESETS.find((q) => q.id === id);
  return angularAcceleration(densify(p.keyframes(), { scheme, levels: L, closed: p.closed })).largest; // prettier-ignore
};
const line = (f, n) => Array.from({ length: n }, (_, k) => ({ position: [f(k), 0, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] })); // prettier-ignore
const xs = (scheme, f, n, levels) => {
  const frames = densify(line(f, n), { scheme, levels });
  return Array.from({ length: frames.count }, (_, i) => frames.positionData[3 * i]);
};

describe('section 7: smoother than 4-point', () => {
  claim(
    'as for $f(t) = t\\lvert t\\rvert$, which has no $f\'\'(0)$ and whose largest $\\lvert\\Delta^2 f\\rvert/h^2$ is {{kink.largest}} at every level from {{kink.from}} to {{kink.to}}.',
    () => {
      const k = kinkSecondDifference();
      expect(k.levels).toEqual([3, 4, 5, 6, 7, 8, 9, 10]);
      expect(k.largest.every((x) => x === 2)).toBe(true);
      // No f″(0): the one-sided second derivatives are +2 and −2.
      const h = 1e-4;
      const f = (t) => t * Math.abs(t);
      expectClose([(f(2 * h) - 2 * f(h) + f(0)) / h ** 2, (f(0) - 2 * f(-h) + f(-2 * h)) / h ** 2], [2, -2], 1e-9); // prettier-ignore
    },
  );
  claim(
    'They do: on the default keyframes the 6-point rule\'s largest $|\\dot{\\boldsymbol\\omega}|$ is {{sixPointConvergence.largest}} radians per interval² at levels {{sixPointConvergence.levels}}, each step {{sixPointConvergence.stepRatio}} times the one before, so the values converge.',
    () => {
      const c = sixPointConvergence();
      expectClose(c.largest, [10.409, 10.947, 11.251, 11.422, 11.519, 11.573], 0.001);
      for (const r of c.stepRatios) expectClose(r, 0.564, 0.002);
      // A geometric tail: the limit is within a step's ratio/(1 − ratio) of the last value.
      expect(c.largest.at(-1) - c.largest.at(-2)).toBeLessThan(0.06);
    },
  );
  claim('A largest $|\\dot{\\boldsymbol\\omega}|$ that doubles with each level is the sign of a corner.', () => {
    expectClose(largest('default', 'linear', 8) / largest('default', 'linear', 7), 2, 0.01);
  });
  claim(
    'The 4-point rule is $C^1$: the velocity is continuous, but the angular acceleration is not, and its largest value keeps growing as the levels grow.',
    () => {
      const a = [5, 6, 7, 8].map((L) => largest('default', 'four-point', L));
      for (let k = 1; k < a.length; k++) expect(a[k]).toBeGreaterThan(a[k - 1] * 1.2);
    },
  );
  claim(
    'on the default keyframes it grows ×{{fourPointGrowth.wholeRatio}} from level {{fourPointGrowth.previous}} to {{fourPointGrowth.levels}}, at the clamped open ends, where the limit starts like $x \\approx t^{ {{fourPointEnd.exponent}} }$',
    () => {
      const g = fourPointGrowth();
      expect([g.previous, g.levels]).toEqual([7, 8]);
      expectClose(g.wholeRatio, 1.644, 0.001);
      expectClose(fourPointEnd().exponent, 1.286, 0.001);
    },
  );
  claim(
    'so at the first dense frame, $t = h$, it grows by $2^{2 - {{fourPointEnd.exponent}} } = {{fourPointEnd.growth}}$ each time $h$ halves.',
    () => {
      const growth = 2 ** (2 - fourPointEnd().exponent);
      expectClose(growth, 1.640, 0.001);
      expectClose(fourPointGrowth().wholeRatio, growth, 0.01);
      // The ratio closes in on it: 1.650 at 6 → 7, 1.644 at 7 → 8.
      expect(Math.abs(fourPointGrowth(7).wholeRatio - growth)).toBeGreaterThan(Math.abs(fourPointGrowth(8).wholeRatio - growth)); // prettier-ignore
    },
  );
  claim(
    'Off the first and last interval it grows only by about {{fourPointGrowth.insideStep}} radians per interval² a level (from {{fourPointGrowth.insideFrom}} to {{fourPointGrowth.insideTo}}; on a closed loop {{fourPointGrowth.closedStep}} a level): the same amount at every level rather than the same factor, a logarithmic growth',
    () => {
      const rows = [5, 6, 7, 8].map((L) => fourPointGrowth(L));
      expectClose(rows.at(-1).inside, [35.305, 39.578], 0.001);
      for (const r of rows) {
        expectClose(r.insideStep, 4.27, 0.02);
        expectClose(r.closedStep, 4.72, 0.01);
      }
    },
  );
  claim(
    '\\mathbf{x}_{i+\\frac12} = \\tfrac{1}{256}\\left(3\\mathbf{x}_{i-2} - 25\\mathbf{x}_{i-1} + 150\\mathbf{x}_i + 150\\mathbf{x}_{i+1} - 25\\mathbf{x}_{i+2} + 3\\mathbf{x}_{i+3}\\right)',
    () => {
      const nodes = [-2, -1, 0, 1, 2, 3];
      const weights = nodes.map((tj, j) => nodes.reduce((p, tk, k) => (k === j ? p : (p * (0.5 - tk)) / (tj - tk)), 1)); // prettier-ignore
      expectClose(weights, SIX_POINT_WEIGHTS, 1e-16);
      expectClose(SIX_POINT_WEIGHTS.map((w) => w * 256), [3, -25, 150, 150, -25, 3], 1e-12);
    },
  );
  claim(
    'so it reproduces polynomials up to degree 5, away from the ends: at an open end the ghost points are reflections (below), which continue only straight lines, and a quintic comes out exact only from {{sixPointQuintic.exactFrom}} intervals from an open end on ({{sixPointQuintic.setup}}).',
    () => {
      const q = sixPointQuintic();
      expect([q.exactFrom, q.keyframes, q.levels]).toEqual([4, 12, 6]);
      expect(q.errors[3]).toBeGreaterThan(1e-9);
      for (const e of q.errors.slice(4, -4)) expect(e).toBeLessThan(1e-9);
      // Degree 6, just past: not reproduced even in the middle.
      const p6 = (t) => ((t - 5.5) / 5.5) ** 6;
      const x = xs('six-point', p6, 12, 6);
      const mid = x.slice(5 * 64, 6 * 64 + 1).map((v, j) => Math.abs(v - p6(5 + j / 64)));
      expect(Math.max(...mid)).toBeGreaterThan(1e-6);
    },
  );
  claim('Here $a(z) = (1+z)^6\\, b(z) / z^5$.', () => {
    // The mask's coefficients, z⁰ … z¹⁰ (a(1) = 2): six divisions by (1 + z) leave no remainder.
    let p = [3, 0, -25, 0, 150, 256, 150, 0, -25, 0, 3].map((c) => c / 256);
    expectClose(p.reduce((s, c) => s + c, 0), 2, 1e-15);
    for (let k = 0; k < 6; k++) {
      const q = [];
      let carry = 0;
      for (let i = p.length - 1; i > 0; i--) {
        carry = p[i] - carry;
        q.unshift(carry);
      }
      expectClose(p[0] - q[0], 0, 1e-15); // remainder of the k-th division
      p = q;
    }
    // Not a seventh time.
    expect(Math.abs(p.reduce((s, c, i) => s + c * (-1) ** i, 0))).toBeGreaterThan(0.01);
  });
  claim(
    'with a second derivative that is Hölder continuous of order about {{sixPointDifferences.holderOfSecond}} ($1 - \\log_2$ of the growth below), so the second divided differences converge while the third grow. Measured on one bump on a closed loop of 10 keyframes, from level {{sixPointDifferences.previous}} to {{sixPointDifferences.levels}}: the largest second divided difference changes by ×{{sixPointDifferences.secondGrowth}}, the largest third by ×{{sixPointDifferences.thirdGrowth}}.',
    () => {
      const d = sixPointDifferences();
      expect([d.previous, d.levels]).toEqual([7, 8]);
      expectClose(d.secondGrowth, 1.005, 0.001);
      expectClose(d.thirdGrowth, 1.126, 0.001);
      expectClose(1 - Math.log2(d.thirdGrowth), 0.83, 0.005);
      // The third differences over h², not h³, shrink: the contraction the text speaks of.
      expect(d.thirdGrowth / 2).toBeLessThan(1);
      expectClose(sixPointDifferences(7).thirdGrowth, d.thirdGrowth, 0.01);
    },
  );
  claim(
    'Every new point is an average with positive weights, so the path never overshoots the keyframes, and it is $C^2$.',
    () => {
      const step = (k) => (k >= 3 ? 1 : 0);
      const x = xs('b-spline', step, 8, 6);
      expect(Math.min(...x)).toBeGreaterThanOrEqual(0);
      expect(Math.max(...x)).toBeLessThanOrEqual(1);
      expectClose(largest('default', 'b-spline', 8) / largest('default', 'b-spline', 7), 1, 0.002);
    },
  );
  claim('The price: it is approximating, it does not pass through the inner keyframes.', () => {
    const x = xs('b-spline', (k) => k * k, 6, 4);
    expect(Math.abs(x[2 * 16] - 4)).toBeGreaterThan(0.1);
  });
  claim('the open ends stay on their keyframes.', () => {
    const keyframes = keyframesOf('default');
    const frames = densify(keyframes, { scheme: 'b-spline', levels: 5 }).rotations;
    expect(angleBetween(frames[0], keyframes[0].rotation)).toBeLessThan(1e-12);
    expect(angleBetween(frames.at(-1), keyframes.at(-1).rotation)).toBeLessThan(1e-12);
  });
  claim(
    'the midpoint is the same seen from either keyframe, so playing the keyframes backwards gives the same path backwards (log-exp 4-point is anchored there too).',
    () => {
      for (const scheme of ['log-exp-6', 'log-exp']) {
        const k = keyframesOf('non-commuting');
        const a = densify(k, { scheme, levels: 5 }).rotations;
        const b = densify([...k].reverse(), { scheme, levels: 5 }).rotations.reverse();
        expect(Math.max(...a.map((R, i) => angleBetween(R, b[i]))), scheme).toBeLessThan(1e-13);
      }
    },
  );
  claim(
    'The B-spline takes geodesic averages: $\\mathbf{R}_i \\exp\\bigl((\\log(\\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_{i-1}) + \\log(\\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_{i+1}))/8\\bigr)$ and the SLERP midpoints.',
    () => {
      const k = keyframesOf('non-commuting');
      const frames = densify(k, { scheme: 'b-spline', levels: 1 }).rotations;
      const R = k.map((f) => f.rotation);
      const log = (i, j) => RToPhi(multiply(transpose(R[i]), R[j]));
      const moved = multiply(R[1], phiToR(log(1, 0).map((x, c) => (x + log(1, 2)[c]) / 8)));
      expect(angleBetween(frames[2], moved)).toBeLessThan(1e-14);
      const mid = multiply(R[1], phiToR(log(1, 2).map((x) => x / 2)));
      expect(angleBetween(frames[3], mid)).toBeLessThan(1e-14);
    },
  );
  claim(
    'on $x = t$ over 8 keyframes at {{endRules.levels}} levels the 4-point path is off by up to {{endRules.clampedLine}}, on $x = t^2$ by {{endRules.clampedParabola}}, near the ends only: from {{endRules.clampedCubicFrom}} intervals from an end on, it reproduces cubics to rounding again. Reflected ghosts (the 6-point rules, the B-spline) keep straight lines exact ({{endRules.reflectedLine}}) and nothing more: with the 6-point rule $x = t^2$ is off by {{endRules.reflectedParabola}} near the ends; the B-spline, which does not pass through its keyframes, is off by {{endRules.bSplineParabola}} everywhere from one interval from each end on (its limit of $t^2$ is $t^2 + \\tfrac13$ there).',
    () => {
      const e = endRules();
      expect([e.levels, e.clampedCubicFrom]).toEqual([6, 2]);
      expectClose([e.clampedLine, e.clampedParabola, e.reflectedParabola], [0.0708, 1.05, 0.11], 0.005); // prettier-ignore
      expect(e.reflectedLine).toBeLessThan(1e-12);
      const bLine = xs('b-spline', (t) => t, 8, 6);
      expect(Math.max(...bLine.map((v, i) => Math.abs(v - i / 64)))).toBeLessThan(1e-12);
      // The B-spline on t²: at level L every frame from t = 1 to t = 6 is t² + (1 − 4^−L)/3 (its
      // limit t² + 1/3), and the error falls to 0 only towards the end keyframes.
      for (const L of [4, 6]) {
        const b = xs('b-spline', (t) => t * t, 8, L);
        const per = 2 ** L;
        const inner = b.slice(per, 6 * per + 1).map((v, j) => v - ((j + per) / per) ** 2);
        expectClose(inner, inner.map(() => (1 - 4 ** -L) / 3), 1e-12);
        expect(b[1] - (1 / per) ** 2).toBeLessThan(1.5 / per);
      }
      expectClose(e.bSplineParabola, (1 - 4 ** -6) / 3, 1e-12);
    },
  );
  claim(
    'keyframes as far apart as the {{largeTurns}} of the “Large turns” preset are outside what it proves',
    () => {
      expectClose(presetTurns('large-turns'), [160, 178.27, 90.44], 0.01);
    },
  );
  claim(
    'its largest $|\\dot{\\boldsymbol\\omega}|$ goes from {{crossingSixPoint.first}} at level {{crossingSixPoint.from}} to {{crossingSixPoint.last}} at level {{crossingSixPoint.to}} (radians per interval²), its frames up to {{crossingFrames.fromLogExp6}} from log-exp 6-point\'s at level {{crossingFrames.levels}} (consecutive 6-point frames there are up to {{crossingFrames.adjacent}} apart), while log-exp 6-point stays between {{crossingLogExp6.first}} and {{crossingLogExp6.last}}.',
    () => {
      const six = presetAcceleration('crossing-pi', 'six-point');
      expect(six.levels).toEqual([3, 8]);
      expectClose([six.largest[0] / 100, six.largest[1] / 1e5], [1.0008, 1.0313], 0.001);
      const f = crossingFrames();
      expectClose([f.fromLogExp6, f.adjacent], [180, 107.98], 0.01);
      const logExp6 = presetAcceleration('crossing-pi', 'log-exp-6', [3, 4, 5, 6, 7, 8]).largest;
      expectClose([logExp6[0], logExp6.at(-1)], [0.562, 0.609], 0.001);
      for (const x of logExp6) expect(x).toBeLessThanOrEqual(logExp6.at(-1));
    },
  );
  claim(
    'its outer parents are 2.5 intervals from M, and the logarithm of a turn continued past a whole turn wraps by 4π (a continued 361° comes out as {{logExp6Sensitivity.continued361}}).',
    () => {
      expectClose(logExp6Sensitivity().continued361, -359, 1e-9);
      const M = phiToR([0, 0, 1.5 * 30 * DEG]);
      expectClose(angleBetween(M, phiToR([0, 0, 4 * 30 * DEG])) / DEG, 75, 1e-9);
    },
  );
  claim(
    'unless the opposite one wraps too, the inserted frame jumps by $\\tfrac{3}{256}\\cdot 4\\pi \\approx$ {{logExp6Sensitivity.wrapStep}}.',
    () => {
      expectClose(logExp6Sensitivity().wrapStep, (3 / 256) * 720, 1e-12);
      expectClose(logExp6Sensitivity().uneven.moved, 8.44, 0.03);
    },
  );
  claim(
    'A uniform turn wraps both at once and stays exact: at {{logExp6Sensitivity.aside}} per interval the path is {{logExp6Sensitivity.asideOff}} off, and turning one keyframe by {{logExp6Sensitivity.nudge}} moves frames by {{logExp6Sensitivity.asideMoved}}; only at exactly {{logExp6Sensitivity.at}}, where the outer parents are a whole turn away and the branch is a toss-up, is it {{logExp6Sensitivity.atOff}} off.',
    () => {
      const s = logExp6Sensitivity();
      const [below, at, above] = s.uniform;
      expect([below.perInterval, at.perInterval, above.perInterval]).toEqual([143.9, 144, 144.1]);
      for (const r of [below, above]) {
        expect(r.off).toBeLessThan(1e-12);
        expectClose(r.moved, 0.01, 1e-6);
      }
      expectClose(at.off, 8.477, 0.001);
      expectClose(2.5 * 144, 360, 0);
      // Uniform turns well past 144° stay exact too.
      expect(logExp6Sensitivity([170]).uniform[0].off).toBeLessThan(1e-12);
    },
  );
  claim(
    'with turns of {{logExp6Sensitivity.unevenTurns}} between {{logExp6Sensitivity.unevenKeyframes}} keyframes, x = {{logExp6Sensitivity.unevenBelow}} and x = {{logExp6Sensitivity.unevenAbove}} give paths {{logExp6Sensitivity.unevenMoved}} apart.',
    () => {
      const s = logExp6Sensitivity();
      expect(s.uneven.x).toEqual([134.99, 135.01]);
      expect([s.uneven.around, s.uneven.keyframes]).toEqual([150, 8]);
      expectClose(s.uneven.moved, 8.459, 0.001);
      // Where the outer parent is a whole turn from M: 75° + 135° + 150° = 360°.
      expectClose(150 / 2 + 135 + 150, 360, 0);
      // Away from 135°, the same 0.02° moves the path by a fraction of a degree.
      const run = (x) => {
        let a = 0;
        const turns = [150, 150, 150, x, 150, 150, 150];
        const k = [0, ...turns].map((t, i) => ({ position: [i, 0, 0], rotation: Array.from(phiToR([0, 0, (a += t) * DEG])) })); // prettier-ignore
        return densify(k, { scheme: 'log-exp-6', levels: 5 }).rotations;
      };
      const [p, q] = [run(130), run(130.02)];
      expect(Math.max(...p.map((R, i) => angleBetween(R, q[i]))) / DEG).toBeLessThan(0.05);
    },
  );
  claim(
    'a rotation, so they have the same length (here to {{omegaFrames.speedGap}}), and so have their changes',
    () => {
      const o = omegaFrames();
      expect(o.levels).toBe(6);
      expect(o.speedGap).toBeLessThan(1e-13);
    },
  );
  claim(
    'differ by $\\mathbf{R}_{k+1}$ times the difference of the body ones.',
    () => {
      const frames = densify(keyframesOf('default'), { scheme: 'four-point', levels: 4 }).rotations;
      const body = (k) => RToPhi(multiply(transpose(frames[k]), frames[k + 1]));
      const world = (k) => RToPhi(multiply(frames[k + 1], transpose(frames[k])));
      const apply = (R, v) => [0, 1, 2].map((r) => R[r] * v[0] + R[3 + r] * v[1] + R[6 + r] * v[2]);
      for (const k of [3, 20, 40]) {
        const dWorld = world(k + 1).map((x, c) => x - world(k)[c]);
        const dBody = body(k + 1).map((x, c) => x - body(k)[c]);
        expectClose(dWorld, apply(frames[k + 1], dBody), 1e-15);
        // Not R_k: the difference turned by R_k misses by a turn of the dense step.
        expect(Math.hypot(...apply(frames[k], dBody).map((x, c) => x - dWorld[c]))).toBeGreaterThan(1e-6);
      }
    },
  );
  claim(
    'So $|\\dot{\\boldsymbol\\omega}|$ is the same in either frame: the largest of the two agree to {{omegaFrames.accelerationGap}} (relative) on the default keyframes with 4-point at {{omegaFrames.levels}} levels.',
    () => {
      expect(omegaFrames().accelerationGap).toBeLessThan(1e-13);
    },
  );
  claim(
    'it doubles with each level for linear and SLERP (the corners at the keyframes), grows more slowly for the 4-point rules, and settles for the $C^2$ rules where their averages are smooth (each level changes it less than the one before, by a steady factor): log-exp 6-point and the B-spline everywhere the keyframes are less than a half turn apart, 6-point only while φ stays away from θ = π.',
    () => {
      const ratio = (id, scheme) => largest(id, scheme, 8) / largest(id, scheme, 7);
      for (const scheme of ['linear', 'slerp']) expectClose(ratio('default', scheme), 2, 0.01);
      for (const scheme of ['four-point', 'log-exp']) {
        expect(ratio('default', scheme)).toBeGreaterThan(1.2);
        expect(ratio('default', scheme)).toBeLessThan(1.8);
      }
      for (const preset of PRESETS) {
        if (preset.id === 'same-axis' || preset.id === 'closed-loop') continue; // exact: rounding
        expect(presetTurns(preset.id).every((t) => t < 180)).toBe(true);
        for (const scheme of ['log-exp-6', 'b-spline']) expect(ratio(preset.id, scheme), `${scheme} on ${preset.id}`).toBeLessThan(1.01); // prettier-ignore
      }
      expect(ratio('default', 'six-point')).toBeLessThan(1.01);
      expect(ratio('crossing-pi', 'six-point')).toBeGreaterThan(1.05);
      // Uneven turns past log-exp 6-point's 144° edge (150°, 150°, 150°, 134.99°, …: the path
      // jumps by 8.46° at level 1) and 175° about changing axes: it settles all the same.
      const chain = (turns, axes) => {
        let R = phiToR([0, 0, 0]);
        return [0, ...turns].map((t, k) => {
          if (k > 0) R = multiply(R, phiToR(axes[(k - 1) % axes.length].map((x) => x * t * DEG)));
          return { position: [k, 0, 0], rotation: R };
        });
      };
      const cases = [
        chain([150, 150, 150, 134.99, 150, 150, 150], [[0, 0, 1]]),
        chain([175, 175, 175, 175, 175, 175], [[0, 0, 1], [1, 0, 0], [0, 1, 0]]),
      ];
      for (const keyframes of cases)
        for (const scheme of ['log-exp-6', 'b-spline']) {
          const values = [5, 6, 7, 8].map((L) => angularAcceleration(densify(keyframes, { scheme, levels: L })).largest); // prettier-ignore
          const steps = values.slice(1).map((x, k) => Math.abs(x - values[k]));
          for (let k = 1; k < steps.length; k++) expect(steps[k], scheme).toBeLessThanOrEqual(0.7 * steps[k - 1] + 1e-9); // prettier-ignore
        }
    },
  );
  claim(
    'On presets where a rule is exact (“Same axis”, a uniform turn), the values are rounding, below {{roundingFloor}} radians per interval², and the table says “0 (rounding)”.',
    () => {
      expect(ROUNDING_ACCELERATION).toBe(1e-6);
      for (const scheme of ['slerp', 'log-exp-6', 'b-spline']) {
        expect(largest('same-axis', scheme, 8), scheme).toBeLessThan(ROUNDING_ACCELERATION);
      }
      // A rule that is not exact there is far above it.
      expect(largest('same-axis', 'four-point', 8)).toBeGreaterThan(1);
    },
  );
  everyNumberQuoted();
});
