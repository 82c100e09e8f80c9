// Section 2, "Rotation matrix ⇄ rotation vector": each sentence that states a number, a bound
// or where it holds, computed with src/math at that edge and just past it.
import { describe, expect } from 'vitest';
import { angleBetween, hat, multiply, phiToR, RToPhi, transpose, vee } from '../../src/math/rotation.js';
import { arccosNearZero, atan2AxisAtPi, expOfSum, phiToRNearZero, phiToRUnderflow, RToPhiNearZero } from '../../src/ui/page/facts/quoted.js';
import { nearPiLaw, nearPiRounding } from '../../src/ui/page/facts/tables.js';
import { seededRandom } from '../../src/math/random.js';
import { atan2RToPhi, textbookPhiToR, textbookRToPhi } from '../../src/ui/page/facts/textbook.js';
import { expectClose, maxAbsDiff } from '../helpers/close.js';
import { claimsOf } from './claims.js';

const { claim, everyNumberQuoted } = claimsOf('writeup/02-rodrigues.md');
const AXIS = [2, -3, 6].map((x) => x / 7);
const along = (theta) => AXIS.map((x) => x * theta);
const DEG = Math.PI / 180;
const length = (v) => Math.hypot(...v);
/** Angles from 10^from down to 10^to, perDecade a decade. */
const sweep = (from, to, perDecade) =>
  Array.from({ length: (from - to) * perDecade + 1 }, (_, k) => 10 ** (from - k / perDecade));
const trace = (R) => R[0] + R[4] + R[8];
/** The angle (radians) between φ and AXIS, accurate for small angles. */
const offAxis = (phi) => {
  const cross = [
    phi[1] * AXIS[2] - phi[2] * AXIS[1],
    phi[2] * AXIS[0] - phi[0] * AXIS[2],
    phi[0] * AXIS[1] - phi[1] * AXIS[0],
  ];
  return Math.atan2(length(cross), phi.reduce((s, x, k) => s + x * AXIS[k], 0));
};

describe('section 2: rotation matrix ⇄ rotation vector', () => {
  claim(
    '$[\\mathbf{u}]_\\times \\mathbf{v} = \\mathbf{u} \\times \\mathbf{v}$ (this page’s code calls it `hat`, and its inverse `vee`',
    () => {
      const u = [0.3, -1.2, 2];
      const v = [-0.7, 0.4, 1.1];
      const K = hat(u);
      const Kv = [0, 1, 2].map((r) => K[r] * v[0] + K[3 + r] * v[1] + K[6 + r] * v[2]);
      expectClose(Kv, [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]], 1e-15); // prettier-ignore
      expectClose(vee(K), u, 0);
    },
  );
  claim('The rotation by $\\theta$ about the unit axis $\\mathbf{u}$ is Rodrigues’ formula', () => {
    // Both lines of (6.2), as written, against the page's phiToR at θ = 1.
    const theta = 1;
    const K = hat(AXIS);
    const K2 = multiply(K, K);
    const first = Array.from(K, (k, e) => (e % 4 === 0 ? 1 : 0) + Math.sin(theta) * k + (1 - Math.cos(theta)) * K2[e]); // prettier-ignore
    expectClose(first, phiToR(along(theta)), 1e-15);
    expectClose(textbookPhiToR(along(theta)), phiToR(along(theta)), 1e-15);
  });
  claim('Going back (`RTophi`), the trace gives the angle and the skew-symmetric part gives the axis:', () => {
    const R = phiToR(along(1));
    expectClose(Math.acos((trace(R) - 1) / 2), 1, 1e-15);
    expectClose(textbookRToPhi(R), along(1), 1e-15);
  });
  claim(
    'Then $\\exp(\\log\\mathbf{R}) = \\mathbf{R}$ always, and $\\log(\\exp\\vec\\phi) = \\vec\\phi$ when $\\lVert\\vec\\phi\\rVert < \\pi$.',
    () => {
      for (const theta of [0, 1e-300, 1e-8, 1, Math.PI - 1e-6, Math.PI, Math.PI + 1e-6, 5]) {
        const R = phiToR(along(theta));
        expect(maxAbsDiff(phiToR(RToPhi(R)), R), `exp(log R) at θ = ${theta}`).toBeLessThan(1e-12);
      }
      // Inside the edge log gives φ back; just past it, the other side of the ball.
      expectClose(RToPhi(phiToR(along(Math.PI - 1e-6))), along(Math.PI - 1e-6), 1e-9);
      expectClose(RToPhi(phiToR(along(Math.PI + 1e-6))), along(-(Math.PI - 1e-6)), 1e-9);
    },
  );
  claim(
    'only when $\\vec a$ and $\\vec b$ are parallel (turns about one axis commute), for vectors shorter than 2π: a turn by 2π about x and one by 2π about $(-\\tfrac12, \\tfrac{\\sqrt3}2, 0)$ are both the identity, and so is $\\exp$ of their sum, which is 2π long ({{expOfSum.fullTurns}} apart; {{expOfSum.fullTurnsInside}} once both are shortened by {{expOfSum.shortenedBy}}).',
    () => {
      const f = expOfSum();
      const gap = (a, b) =>
        angleBetween(multiply(phiToR(a), phiToR(b)), phiToR(a.map((x, k) => x + b[k]))) / DEG;
      const a = [2 * Math.PI, 0, 0];
      const b = [-Math.PI, Math.sqrt(3) * Math.PI, 0];
      expectClose(length(a.map((x, k) => x + b[k])), 2 * Math.PI, 1e-15);
      expect(gap(a, b)).toBeLessThan(1e-9);
      expect(f.fullTurns).toBeLessThan(1e-9);
      // Just inside 2π the equality fails.
      expectClose(f.fullTurnsInside, gap(a.map((x) => x * 0.99), b.map((x) => x * 0.99)), 1e-12);
      expect(f.fullTurnsInside).toBeGreaterThan(0.05);
      // Random pairs shorter than 2π, not parallel (60° or more apart): never equal.
      const random = seededRandom(5);
      let smallest = Infinity;
      for (let k = 0; k < 300; k++) {
        const v = () => Array.from({ length: 3 }, () => random() * 2 - 1);
        const [p, q] = [v(), v()];
        const cos = p.reduce((s, x, i) => s + x * q[i], 0) / length(p) / length(q);
        if (Math.abs(cos) > 0.5) continue;
        const [la, lb] = [random(), random()].map((r) => 0.05 + r * (2 * Math.PI - 0.1));
        smallest = Math.min(smallest, gap(p.map((x) => (x * la) / length(p)), q.map((x) => (x * lb) / length(q)))); // prettier-ignore
      }
      expect(smallest).toBeGreaterThan(1e-3);
    },
  );
  claim(
    'A turn of {{expOfSum.degrees}} about x followed by one of {{expOfSum.degrees}} about y is {{expOfSum.apart}} away from $\\exp$ of their sum; two half-radian turns about z are {{expOfSum.parallel}} away.',
    () => {
      const f = expOfSum();
      expect(f.degrees).toBe(90);
      const q = Math.PI / 2;
      const apart = angleBetween(multiply(phiToR([q, 0, 0]), phiToR([0, q, 0])), phiToR([q, q, 0]));
      expectClose(f.apart, apart / DEG, 1e-12);
      expectClose(f.apart, 62.35, 0.01);
      expect(f.parallel).toBeLessThan(1e-12);
    },
  );
  claim(
    'averaging the logs of $\\mathbf{M}^\\mathsf{T}\\mathbf{R}_j$ and multiplying by $\\mathbf{M}$ gives a different answer for each anchor $\\mathbf{M}$.',
    () => {
      const Rs = [[0.9, 0, 0], [0, 0.9, 0], [0, 0, 0.9]].map((p) => phiToR(p)); // prettier-ignore
      const average = (M) => {
        const logs = Rs.map((R) => RToPhi(multiply(transpose(M), R)));
        return multiply(M, phiToR([0, 1, 2].map((k) => logs.reduce((s, l) => s + l[k], 0) / 3)));
      };
      expect(angleBetween(average(Rs[0]), average(phiToR([0, 0, 0]))) / DEG).toBeGreaterThan(1);
    },
  );
  claim(
    'its angle, $\\lVert\\log(\\mathbf{R}_i^\\mathsf{T}\\mathbf{R}_j)\\rVert$ between 0 and π, is the angle between the two orientations',
    () => {
      const A = phiToR([0.3, 2, -1]);
      const B = phiToR([-2, 0.5, 1.4]);
      const body = length(RToPhi(multiply(transpose(A), B)));
      expect(body).toBeLessThanOrEqual(Math.PI);
      expectClose(angleBetween(A, B), body, 1e-14);
      // (It is the same as the world-axes turn.)
      expectClose(length(RToPhi(multiply(B, transpose(A)))), body, 1e-14);
    },
  );
  claim(
    'and for tiny angles, where $\\theta^2$ underflows to 0 and $(1-\\cos\\theta)/\\theta^2$ is 0/0 again (NaN here for every θ up to {{phiToRUnderflow}}).',
    () => {
      const edge = phiToRUnderflow();
      expectClose(edge / 1e-162, 1.5717, 0.0001);
      for (const theta of [edge, edge / 2, 1e-200, 1e-300]) {
        expect(Number.isNaN(textbookPhiToR(along(theta))[4]), `θ = ${theta}`).toBe(true);
      }
      expect(Number.isNaN(textbookPhiToR(along(edge * (1 + 1e-12)))[4])).toBe(false);
      expect(textbookPhiToR(along(edge * 1.01))[4]).toBe(1);
      expect(Number.isNaN(textbookPhiToR([0, 0, 0])[0])).toBe(true);
    },
  );
  claim(
    'Between the two, as written it matches this page’s careful version to {{phiToRNearZero.largest}} (rounding) for every θ from {{phiToRNearZero.from}} down to {{phiToRNearZero.to}}, and to {{phiToRNearZero.atPi}} at θ = π',
    () => {
      const f = phiToRNearZero();
      expect([f.from, f.to]).toEqual([1e-3, 1e-12]);
      // A denser sweep than the fact's, 400 angles: never more than the quoted figure.
      let worst = 0;
      for (const theta of sweep(-3, -12, 44)) {
        worst = Math.max(worst, maxAbsDiff(textbookPhiToR(along(theta)), phiToR(along(theta))));
      }
      expect(worst).toBeLessThanOrEqual(f.largest);
      expect(f.largest).toBeLessThanOrEqual(2.3e-16);
      expect(f.atPi).toBeLessThanOrEqual(4.5e-16);
    },
  );
  claim(
    'below a small threshold use their Taylor series $1 - \\theta^2/6$ and $1/2 - \\theta^2/24$, and elsewhere compute $1-\\cos\\theta$ as $2\\sin^2(\\theta/2)$, which does not cancel.',
    () => {
      const theta = 1e-4;
      expectClose((1 - theta ** 2 / 6) / (Math.sin(theta) / theta), 1, 2.3e-16);
      const exactB = 0.5 - theta ** 2 / 24 + theta ** 4 / 720;
      expectClose((2 * Math.sin(theta / 2) ** 2) / theta ** 2 / exactB, 1, 4.5e-16);
      // 1 − cos θ as written cancels: at θ = 1e-5 it loses about 6 digits.
      const t = 1e-5;
      expect(Math.abs((1 - Math.cos(t)) / t ** 2 / 0.5 - 1)).toBeGreaterThan(1e-8);
      expect(Math.abs((2 * Math.sin(t / 2) ** 2) / t ** 2 / 0.5 - 1)).toBeLessThan(1e-10);
    },
  );
  claim(
    'so a rounding error of $10^{-16}$ in the trace becomes an error of up to about $10^{-16}/\\theta$ in θ ({{arccosNearZero.errors}}), and below about {{RToPhiNearZero.traceThree}} θ alone comes out as 0 (where the trace rounds to exactly 3) or as noise.',
    () => {
      const [a, b] = arccosNearZero();
      expectClose([a.theta, b.theta], [1e-4, 1e-6], 0);
      expectClose([a.error / 1e-13, b.error / 1e-11], [2.62, 4.44], 0.01);
      // error·θ within a factor 3 of 10⁻¹⁶ (and up to it) over 300 angles from 10⁻³ to 2·10⁻⁸.
      const rows = arccosNearZero(sweep(-3, -7.7, 64));
      expect(Math.max(...rows.map((r) => r.scaled))).toBeLessThan(3e-16);
      expect(Math.max(...rows.map((r) => r.scaled))).toBeGreaterThan(1e-16 / 3);
      // Below the edge θ is 0 or noise: an error as large as θ itself.
      const { traceThree } = RToPhiNearZero();
      expect(arccosNearZero([traceThree])[0].error).toBe(traceThree);
      for (const r of arccosNearZero(sweep(-7.75, -9, 40))) expect(r.error / r.theta).toBeGreaterThan(0.05); // prettier-ignore
    },
  );
  claim(
    '(6.8) multiplies the skew part by $\\theta/\\sin\\theta \\approx 1 + \\theta^2/6$, which hardly depends on θ, so the textbook φ has a relative error of at most {{RToPhiNearZero.relative}} over {{RToPhiNearZero.count}} angles from θ = {{RToPhiNearZero.from}} to {{RToPhiNearZero.to}}.',
    () => {
      const f = RToPhiNearZero();
      expect(f.count).toBeGreaterThan(1500);
      expect(f.relative).toBeLessThan(4.5e-16);
      // The fact's own edge: just above `from` the trace differs from 3, at `from` too.
      expect(trace(phiToR(along(f.from)))).not.toBe(3);
      const err = (t) => length(textbookRToPhi(phiToR(along(t))).map((x, k) => x - along(t)[k])) / t;
      expect(err(f.from)).toBeLessThanOrEqual(f.relative);
      expect(err(f.to)).toBeLessThanOrEqual(f.relative);
      expectClose(1 / (Math.sin(1e-3) / 1e-3), 1 + 1e-6 / 6, 3e-14);
    },
  );
  claim(
    'Its one failure is 0/0 when the trace rounds to exactly 3, which here happens at every θ below {{RToPhiNearZero.alwaysThree}} and at some up to {{RToPhiNearZero.traceThree}}',
    () => {
      const f = RToPhiNearZero();
      for (const t of sweep(Math.log10(f.alwaysThree), -12, 50)) {
        expect(trace(phiToR(along(t))), `θ = ${t}`).toBe(3);
        expect(textbookRToPhi(phiToR(along(t))).every(Number.isNaN)).toBe(true);
      }
      expect(trace(phiToR(along(f.traceThree)))).toBe(3);
      // Between the two, some angles do not round to 3; above traceThree, none does.
      const between = sweep(Math.log10(f.traceThree), Math.log10(f.alwaysThree), 500);
      expect(between.some((t) => trace(phiToR(along(t))) !== 3)).toBe(true);
      expect(sweep(-7.7, Math.log10(f.traceThree * 1.01), 500).some((t) => trace(phiToR(along(t))) === 3)).toBe(false); // prettier-ignore
    },
  );
  claim('$\\theta = \\operatorname{atan2}\\bigl(\\tfrac12\\lVert \\operatorname{vee}(\\mathbf{R}-\\mathbf{R}^\\mathsf{T})\\rVert,\\ \\tfrac12(\\operatorname{tr}\\mathbf{R}-1)\\bigr)$, which is accurate for small angles', () => {
    for (const t of [1e-4, 1e-8, 1e-12, 1e-300]) {
      const R = phiToR(along(t));
      const v = [R[5] - R[7], R[6] - R[2], R[1] - R[3]].map((x) => x / 2);
      const theta = Math.atan2(length(v), (trace(R) - 1) / 2);
      expect(Math.abs(theta - t) / t, `θ = ${t}`).toBeLessThan(4.5e-16);
    }
  });
  claim(
    'The textbook φ keeps the direction, to about $10^{-16}/\\delta$ (the table’s fourth column), and gets the wrong length:',
    () => {
      for (const d of [1e-4, 1e-6, 1e-8, 1e-12]) {
        const phi = textbookRToPhi(phiToR(along(Math.PI - d)));
        const off = offAxis(phi);
        expect(off * d, `δ = ${d}`).toBeLessThan(3e-16);
        expect(Math.abs(length(phi) - (Math.PI - d)), `δ = ${d}`).toBeGreaterThan(1e-13);
      }
    },
  );
  claim(
    'so with $\\delta = \\pi - \\theta$ the rounding of the trace becomes an error of about $10^{-16}/\\delta$ in θ, and dividing by the wrong $\\sin\\theta$ turns it into an error of about $10^{-16}/\\delta^2$ in the length: {{nearPiLaw.lawError}} at $\\theta = \\pi - 10^{-6}$, where the law gives {{nearPiLaw.lawPredicted}}.',
    () => {
      for (const d of [1e-4, 1e-5, 1e-6, 1e-7]) {
        const r = nearPiRounding(d);
        expect(r.thetaGap - d, `θ at δ = ${d}`).toBeLessThan((3e-16) / d);
        const ratio = Math.abs(r.lengthError) / (1e-16 / d ** 2);
        expect(ratio, `length at δ = ${d}`).toBeGreaterThan(1 / 10);
        expect(ratio, `length at δ = ${d}`).toBeLessThan(10);
      }
      const law = nearPiLaw();
      expect(law.lawDelta).toBe(1e-6);
      expectClose(law.lawError / 1e-4, 1.396, 0.001);
      expect(law.lawPredicted).toBe(1e-16 / 1e-12);
    },
  );
  claim(
    'must stay above the trace’s rounding step, {{traceStep}}: here the error stays within a factor {{nearPiLaw.within}} of the law for δ down to about {{nearPiLaw.edge}}, where $\\delta^2$ is only {{nearPiLaw.edgeSteps}} steps.',
    () => {
      const law = nearPiLaw();
      const ok = (d) => {
        const r = nearPiRounding(d);
        const ratio = Math.abs(r.lengthError) / (1e-16 / d ** 2);
        return r.cosine > -1 && ratio < law.within && ratio > 1 / law.within;
      };
      // At the edge and above it, the law; one step of the sweep (20 a decade) below, not.
      expect(ok(law.edge)).toBe(true);
      for (const d of sweep(-6, Math.log10(law.edge), 20)) expect(ok(d), `δ = ${d}`).toBe(true);
      expect(ok(law.edge / 10 ** (1 / 20))).toBe(false);
      expect(law.edge).toBeGreaterThan(1e-8);
      expect(law.edge).toBeLessThan(3e-8);
      // The trace's rounding step near −1, and δ² there a few times it.
      expect(law.above.tracePlusOne).toBe(2 ** -52);
      expect(law.edge ** 2 / 2 ** -52).toBeGreaterThan(1);
      expect(law.edge ** 2 / 2 ** -52).toBeLessThan(3);
      expectClose(law.edgeSteps, law.edge ** 2 / law.above.tracePlusOne, 1e-12);
    },
  );
  claim(
    'Where it is −1 (at $\\delta = {{nearPiLaw.clamped.delta}}$ the trace is $-1 - {{nearPiLaw.clamped.step}}$, at ${{nearPiLaw.minusOne.delta}}$ exactly −1), θ comes out as π, the computed $\\sin\\theta$ is $\\sin(\\mathrm{fl}(\\pi)) \\approx {{sinPi}}$ instead of δ, and the length is about $\\pi\\delta/({{sinPi}})$: off by {{nearPiLaw.clamped.error}} and {{nearPiLaw.minusOne.error}}, where that gives {{nearPiLaw.clamped.predicted}} and {{nearPiLaw.minusOne.predicted}}.',
    () => {
      const { clamped, minusOne } = nearPiLaw();
      expect([clamped.delta, minusOne.delta]).toEqual([1e-8, 1e-10]);
      expect(clamped.tracePlusOne).toBe(-(2 ** -52));
      expect(minusOne.tracePlusOne).toBe(0);
      expectClose(Math.sin(Math.PI) / 1e-16, 1.2246, 0.0001);
      for (const r of [clamped, minusOne]) {
        expect(r.thetaGap).toBe(0);
        expectClose(r.lengthError / r.predicted, 1, 1e-4);
      }
      expectClose([clamped.lengthError / 1e8, minusOne.lengthError / 1e6], [2.565, 2.565], 0.001);
    },
  );
  claim(
    'Where it is one step above (at $\\delta = {{nearPiLaw.above.delta}}$, the trace $-1 + {{nearPiLaw.above.step}}$), θ comes out as $\\pi - {{nearPiLaw.above.thetaGap}}$, far further from π than δ, and the length collapses: off by {{nearPiLaw.above.error}}, nearly all of π (table below).',
    () => {
      const { above } = nearPiLaw();
      expect(above.delta).toBe(1e-12);
      expect(above.tracePlusOne).toBe(2 ** -52);
      expectClose(above.thetaGap, Math.sqrt(2 ** -52), 1e-16);
      expect(above.thetaGap / above.delta).toBeGreaterThan(1e4);
      expectClose(-above.lengthError, Math.PI, 1e-3);
    },
  );
  claim('The atan2 form above fixes the length.', () => {
    for (const d of [1e-4, 1e-8, 1e-10, 1e-12, 0]) {
      const theta = Math.PI - d;
      expectClose(length(atan2RToPhi(phiToR(along(theta)))), theta, 1e-15);
    }
  });
  claim(
    'Its axis, from the skew part alone, still loses digits as $10^{-16}/\\delta$, and at $\\theta = \\pi$, where $\\mathbf{R}-\\mathbf{R}^\\mathsf{T}$ is 0 in exact arithmetic and rounding in floating point, it is noise ({{atan2AxisAtPi}} off at θ = fl(π) here);',
    () => {
      for (const d of [1e-4, 1e-6, 1e-8]) {
        const phi = atan2RToPhi(phiToR(along(Math.PI - d)));
        const off = offAxis(phi);
        expect(off, `δ = ${d}`).toBeLessThan(3e-16 / d);
      }
      expect(atan2AxisAtPi()).toBeGreaterThan(1);
    },
  );
  claim(
    '$\\tfrac12(\\mathbf{R}+\\mathbf{R}^\\mathsf{T}) - \\cos\\theta\\,\\mathbf{I} = (1-\\cos\\theta)\\,\\mathbf{u}\\mathbf{u}^\\mathsf{T}$, so take $\\mathbf{u}$ from the column with the largest diagonal entry (normalised)',
    () => {
      const theta = Math.PI - 1e-12;
      const R = phiToR(along(theta));
      const S = Array.from(R, (x, e) => (x + R[(e % 3) * 3 + Math.floor(e / 3)]) / 2 - (e % 4 === 0 ? Math.cos(theta) : 0)); // prettier-ignore
      const uuT = Array.from({ length: 9 }, (_, e) => (1 - Math.cos(theta)) * AXIS[e % 3] * AXIS[Math.floor(e / 3)]); // prettier-ignore
      expectClose(S, uuT, 1e-15);
      const c = [0, 4, 8].indexOf(Math.max(S[0], S[4], S[8]) === S[0] ? 0 : Math.max(S[4], S[8]) === S[4] ? 4 : 8); // prettier-ignore
      const column = S.slice(3 * c, 3 * c + 3);
      expectClose(column.map((x) => x / length(column)), AXIS, 1e-15);
    },
  );
  claim('At exactly π, $\\vec\\phi$ and $-\\vec\\phi$ are the same rotation', () => {
    expectClose(phiToR(along(Math.PI)), phiToR(along(-Math.PI)), 1e-15);
  });
  everyNumberQuoted();
});
