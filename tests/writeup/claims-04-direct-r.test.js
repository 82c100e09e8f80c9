// Section 4, "What goes wrong with direct-R": each sentence that states a number, a bound or
// where it holds, computed with src/math at that edge and just past it.
import { describe, expect } from 'vitest';
import { keyframeDetours, NEAR_HALF_TURN } from '../../src/math/diagnostics.js';
import { singularValues } from '../../src/math/eigen.js';
import { densify } from '../../src/math/path.js';
import {
  angleBetween,
  continuedRelativeLog,
  det,
  multiply,
  nearestRotation,
  phiToR,
  RToPhi,
  transpose,
} from '../../src/math/rotation.js';
import { slerp } from '../../src/math/geodesic.js';
import { PRESETS } from '../../src/state/presets.js';
import { anchoredAtRiReversal, directRAverages, logExpOuterReach, logExpReversal, logExpUniform, smallestDirectRDet } from '../../src/ui/page/facts/quoted.js';
import { expectClose } from '../helpers/close.js';
import { claimsOf } from './claims.js';

const { claim, everyNumberQuoted } = claimsOf('writeup/04-direct-r.md');
const DEG = Math.PI / 180;
const Rz = (degrees) => phiToR([0, 0, degrees * DEG]);
const mean = (A, B) => A.map((x, e) => (x + B[e]) / 2);
const frobenius = (A, B) => Math.hypot(...Array.from(A, (x, e) => x - B[e]));
const uniform = (n, perInterval) =>
  Array.from({ length: n }, (_, k) => ({
    position: [k, 0, 0],
    rotation: Array.from(Rz(perInterval * k)),
  }));

describe('section 4: direct-R and its repair', () => {
  claim('A weighted sum of rotations is not a rotation.', () => {
    const M = mean(phiToR([1, 0, 0]), phiToR([0, 1, 0]));
    expect(Math.abs(det(M) - 1)).toBeGreaterThan(0.1);
  });
  claim(
    'For $0 < \\alpha < 90^\\circ$ this does not turn the object at all but squashes it by $\\cos\\alpha$ across the axis: $\\det = \\cos^2\\alpha < 1$, and at $\\alpha = 90^\\circ$ the object is flattened onto a line.',
    () => {
      for (const a of [10, 60, 89.9]) {
        const M = mean(Rz(a), Rz(-a));
        const c = Math.cos(a * DEG);
        expectClose(M, [c, 0, 0, 0, c, 0, 0, 0, 1], 1e-15);
        expectClose(det(M), c * c, 1e-15);
      }
      expectClose(singularValues(mean(Rz(90), Rz(-90))), [1, 0, 0], 1e-15);
    },
  );
  claim(
    'Beyond 90°, $\\cos\\alpha < 0$ and the average is $\\mathbf{R}_z(\\pi)\\operatorname{diag}(\\lvert\\cos\\alpha\\rvert, \\lvert\\cos\\alpha\\rvert, 1)$: a squashed half turn, whose nearest rotation is the half turn itself.',
    () => {
      for (const a of [90.1, 120, 170]) {
        const c = Math.abs(Math.cos(a * DEG));
        expectClose(mean(Rz(a), Rz(-a)), multiply(Rz(180), [c, 0, 0, 0, c, 0, 0, 0, 1]), 1e-15);
        expect(angleBetween(nearestRotation(mean(Rz(a), Rz(-a))), Rz(180))).toBeLessThan(1e-12);
      }
    },
  );
  claim(
    'So repaired direct-R gets the midpoint of 170° and 190° about z right ({{directR.at170}} from 180°), where averaging φ lands {{directR.phiAt170}} away (section 5).',
    () => {
      const d = directRAverages();
      expect(d.at170).toBeLessThan(1e-12);
      const phi = mean(RToPhi(Rz(170)), RToPhi(Rz(190)));
      expectClose(d.phiAt170, angleBetween(phiToR(phi), Rz(180)) / DEG, 1e-9);
      expectClose(d.phiAt170, 180, 1e-9);
    },
  );
  claim(
    '$\\alpha = 90^\\circ \\mp \\varepsilon$ with ε = {{directR.nudge}} radians repairs to a turn of {{directR.below}} and of {{directR.above}}',
    () => {
      const d = directRAverages();
      expect(d.nudge).toBe(1e-6);
      expectClose([d.below, d.above], [0, 180], 1e-6);
      expectClose(mean(Rz(90), Rz(-90)), [0, 0, 0, 0, 0, 0, 0, 0, 1], 1e-16);
    },
  );
  claim(
    'the singular values of $\\mathbf{R}$ (the stretch factors along its principal directions, all 1 for a rotation) spread apart.',
    () => {
      const keyframes = PRESETS.find((p) => p.id === 'default').keyframes();
      const frames = densify(keyframes, { scheme: 'direct-r', levels: 4 }).rotations;
      const spread = Math.max(...frames.map((M) => { const s = singularValues(M); return s[0] - s[2]; })); // prettier-ignore
      expect(spread).toBeGreaterThan(0.1);
      expectClose(singularValues(keyframes[1].rotation), [1, 1, 1], 1e-14);
    },
  );
  claim('The negative weights of the 4-point rule can also overshoot, giving singular values above 1.', () => {
    let largest = 0;
    for (const preset of PRESETS) {
      const frames = densify(preset.keyframes(), { scheme: 'direct-r', levels: 4, closed: preset.closed }); // prettier-ignore
      for (const M of frames.rotations) largest = Math.max(largest, singularValues(M)[0]);
    }
    expect(largest).toBeGreaterThan(1.01);
  });
  claim(
    'the nearest rotation to $\\mathbf{M} = \\mathbf{U}\\boldsymbol\\Sigma\\mathbf{V}^\\mathsf{T}$',
    () => {
      // Nearest: no small turn of it comes closer to M, here one with det M < 0.
      const M = [0.2, -0.9, 0.1, 0.8, 0.1, 0.3, 0.1, 0.4, -0.7];
      expect(det(M)).toBeLessThan(0);
      const Q = nearestRotation(M);
      expectClose(det(Q), 1, 1e-12);
      const d = frobenius(Q, M);
      for (const axis of [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]]) { // prettier-ignore
        for (const e of [1e-3, -1e-3]) {
          expect(frobenius(multiply(Q, phiToR(axis.map((x) => x * e))), M)).toBeGreaterThan(d);
        }
      }
    },
  );
  claim(
    'direct-R’s combinations do reach $\\det\\mathbf{M} < 0$: {{negativeDet.det}} on the “{{negativeDet.label}}” preset at {{negativeDet.levels}} levels.',
    () => {
      const f = smallestDirectRDet();
      expect(f.levels).toBe(4);
      expect(f.det).toBeLessThan(0);
      const preset = PRESETS.find((p) => p.label === f.label);
      const frames = densify(preset.keyframes(), { scheme: 'direct-r', levels: 4, closed: preset.closed }); // prettier-ignore
      expectClose(Math.min(...frames.rotations.map(det)), f.det, 0);
    },
  );
  claim(
    '($\\tfrac12(\\mathbf{I} + \\mathbf{R}_z(\\pi)) = \\operatorname{diag}(0, 0, 1)$), whose nearest rotation is not unique',
    () => {
      const M = mean(Rz(0), Rz(180));
      expectClose(M, [0, 0, 0, 0, 0, 0, 0, 0, 1], 1e-16);
      // Every turn about z is as near: the Frobenius distance is the same.
      expectClose(frobenius(Rz(0), M), frobenius(Rz(123), M), 1e-15);
    },
  );
  claim(
    'The logarithms of neighbours, $\\log(\\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_{i+1})$, are the short turns between them whenever consecutive keyframes are less than π apart.',
    () => {
      for (const a of [10, 179.9]) {
        expectClose(RToPhi(multiply(transpose(Rz(0)), Rz(a))), [0, 0, a * DEG], 1e-12);
      }
      // Past π the short turn is the other way round.
      expectClose(RToPhi(Rz(180.1)), [0, 0, -179.9 * DEG], 1e-12);
    },
  );
  claim(
    'turn by {{logExpOuterReach.ratio}} times the turn per interval, so they exceed π for turns above {{logExpOuterReach.reachesPi}} per interval; their logarithms are then taken on the branch that continues the adjacent ones.',
    () => {
      const r = logExpOuterReach();
      expectClose([r.ratio, r.reachesPi], [1.5, 120], 1e-12);
      const outer = (a) => {
        const M = Rz(a / 2);
        return { principal: angleBetween(M, Rz(2 * a)) / DEG, continued: Math.hypot(...continuedRelativeLog(M, Rz(a), Rz(2 * a))) / DEG }; // prettier-ignore
      };
      expectClose(outer(119).principal, 178.5, 1e-9);
      expectClose(outer(121).principal, 178.5, 1e-9); // the short way: 360° − 181.5°
      expectClose(outer(121).continued, 181.5, 1e-9);
    },
  );
  claim(
    '$\\log(\\mathbf{M}^\\mathsf{T}\\mathbf{R}_i) = -\\log(\\mathbf{M}^\\mathsf{T}\\mathbf{R}_{i+1})$, and likewise $\\log(\\mathbf{M}^\\mathsf{T}\\mathbf{R}_{i-1}) = -\\log(\\mathbf{M}^\\mathsf{T}\\mathbf{R}_{i+2})$; under the symmetric weights the two 9/16 terms cancel, the two −1/16 terms cancel',
    () => {
      const axis = [2, -3, 6].map((x) => x / 7);
      const R = (k) => phiToR(axis.map((x) => x * 0.7 * k));
      const M = slerp(R(1), R(2), 0.5);
      const log = (k) => RToPhi(multiply(transpose(M), R(k)));
      expectClose(log(1), log(2).map((x) => -x), 1e-15);
      expectClose(log(0), log(3).map((x) => -x), 1e-15);
    },
  );
  claim(
    'So, two intervals or more from an open end, log-exp reproduces a uniform rotation about a fixed axis to rounding at any turn below 180° per interval: on {{logExpUniform.setup}}, {{logExpUniform.inside}} off at {{logExpUniform.turns}} per interval.',
    () => {
      const rows = logExpUniform();
      expect(rows.map((r) => r.perInterval)).toEqual([40, 120, 179.9]);
      expect([rows[0].n, rows[0].levels]).toEqual([8, 6]);
      for (const r of rows) expect(r.inside).toBeLessThan(2e-13);
      // At the edge and just past it: at 179.99° exact; at 180.01° the short way is the other.
      const [at, past] = logExpUniform([179.99, 180.01], 8, 5);
      expect(at.inside).toBeLessThan(2e-13);
      expectClose(past.inside, 180, 1e-9);
    },
  );
  claim(
    'which bends the motion on the two intervals at each open end: the same path is off by {{logExpUniform.ends}} on the first and last interval, by {{logExpUniform.second}} on the second and the one before last, and by rounding from the third on.',
    () => {
      const rows = logExpUniform();
      expectClose(rows.map((r) => r.ends), [2.821, 8.463, 12.688], 0.001);
      expectClose(rows.map((r) => r.second), [0.1832, 0.5497, 0.8241], 0.0001);
      for (const r of rows) expect(r.second).toBeGreaterThan(0.1);
    },
  );
  claim('On a closed loop there is no end, and the turn is reproduced all round.', () => {
    const keyframes = uniform(9, 40).map((k, i) => ({ ...k, position: [Math.cos(i), Math.sin(i), 0] })); // prettier-ignore
    const frames = densify(keyframes, { scheme: 'log-exp', levels: 5, closed: true }).rotations;
    const off = Math.max(...frames.map((R, i) => angleBetween(R, Rz((40 * i) / 32))));
    expect(off / DEG).toBeLessThan(1e-12);
  });
  claim(
    'Where consecutive keyframes are themselves nearly π apart, the shortest arc between them is ambiguous for every scheme, SLERP included, and the page flags them.',
    () => {
      const flag = (a) => keyframeDetours([Rz(0), Rz(a)])[0].nearHalfTurn;
      expect(NEAR_HALF_TURN / DEG).toBe(5);
      expect([flag(175.1), flag(174.9)]).toEqual([true, false]);
      // SLERP’s midpoints for keyframes 179.99° and 180.01° apart: opposite ways round.
      expectClose(angleBetween(slerp(Rz(0), Rz(179.99), 0.5), slerp(Rz(0), Rz(180.01), 0.5)) / DEG, 179.99, 1e-6); // prettier-ignore
    },
  );
  claim(
    'reversing the keyframes moves its path by {{anchoredAtRi.nonCommuting}} on the “Non-commuting” preset and {{anchoredAtRi.default}} on the default keyframes (at {{anchoredAtRi.levels}} levels).',
    () => {
      const r = anchoredAtRiReversal();
      expect(r.levels).toBe(5);
      expectClose([r.nonCommuting, r.default], [2.783, 9.962], 0.001);
    },
  );
  claim(
    'run on the keyframes in reverse order, the path moves by {{reversal.thirty}} for turns of 30° about x, y, z and x in turn, and by {{reversal.nonCommuting}} on the “Non-commuting” preset (at {{reversal.levels}} levels, computed when this page was built): rounding.',
    () => {
      const r = logExpReversal();
      expect(r.levels).toBe(5);
      expect(r.thirty).toBeLessThan(1e-12);
      expect(r.nonCommuting).toBeLessThan(1e-12);
    },
  );
  claim('SLERP, which uses two neighbours only, is symmetric too.', () => {
    const keyframes = PRESETS.find((p) => p.id === 'non-commuting').keyframes();
    const a = densify(keyframes, { scheme: 'slerp', levels: 5 }).rotations;
    const b = densify([...keyframes].reverse(), { scheme: 'slerp', levels: 5 }).rotations.reverse();
    expect(Math.max(...a.map((R, i) => angleBetween(R, b[i]))) / DEG).toBeLessThan(1e-12);
  });
  everyNumberQuoted();
});
