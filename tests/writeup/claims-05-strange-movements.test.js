// Section 5, "Strange movements": each sentence that states a number, a jump, a bound or where
// a guarantee holds, computed with src/math at that edge and just past it.
import { describe, expect } from 'vitest';
import { diagnose } from '../../src/math/diagnostics.js';
import { slerp } from '../../src/math/geodesic.js';
import { densify } from '../../src/math/path.js';
import {
  angleBetween,
  continuedRelativeLog,
  multiply,
  phiToR,
  quaternionToPhiUnchecked,
  RToPhi,
  transpose,
} from '../../src/math/rotation.js';
import { PRESETS } from '../../src/state/presets.js';
import { crossingCounts, nearPiSets } from '../../src/ui/page/facts/nearPiSets.js';
import { fullTurns, logExpOuterReach, longWay, phiAveragingFrames } from '../../src/ui/page/facts/quoted.js';
import { expectClose } from '../helpers/close.js';
import { claimsOf } from './claims.js';

const { claim, everyNumberQuoted } = claimsOf('writeup/05-strange-movements.md');
const DEG = Math.PI / 180;
const u = [2, -3, 6].map((x) => x / 7);
const turn = (degrees, axis = u) => phiToR(axis.map((x) => x * degrees * DEG));
const length = (v) => Math.hypot(...v);

describe('section 5: strange movements', () => {
  claim(
    'then comes back in from the opposite point, as $(\\theta - 2\\pi)\\mathbf{u}$, because a turn by 200° about $\\mathbf{u}$ is a turn by 160° about $-\\mathbf{u}$.',
    () => {
      expectClose(turn(200), turn(160, u.map((x) => -x)), 1e-15);
      expectClose(RToPhi(turn(200)), u.map((x) => x * (200 - 360) * DEG), 1e-14);
      // Out along u up to half a turn.
      expectClose(RToPhi(turn(179)), u.map((x) => x * 179 * DEG), 1e-13);
    },
  );
  claim(
    'following a steady turn all the way round, φ comes back to where it started only by jumping.',
    () => {
      const phis = Array.from({ length: 361 }, (_, k) => RToPhi(turn(k)));
      const steps = phis.slice(1).map((p, k) => length(p.map((x, i) => x - phis[k][i])) / DEG);
      // One step of about 2π (at half a turn), every other step 1°.
      expect(steps.filter((s) => s > 2).length).toBe(1);
      expectClose(Math.max(...steps), 358, 1.01);
      expectClose(phis[360], phis[0], 1e-13);
    },
  );
  claim(
    'Every rotation has a rotation vector in the ball $\\lVert\\vec\\phi\\rVert \\le \\pi$, but on its boundary opposite points $\\vec\\phi$ and $-\\vec\\phi$ are the same rotation.',
    () => {
      for (const a of [0, 90, 180, 270, 359]) expect(length(RToPhi(turn(a)))).toBeLessThanOrEqual(Math.PI * (1 + 1e-15)); // prettier-ignore
      expectClose(turn(180), turn(-180), 1e-15);
    },
  );
  claim(
    'The second is reported as $-170^\\circ$ ($\\theta \\le \\pi$), so the φ-average of the two is $0^\\circ$: the object swings back through {{longWay.phiDistance}} instead of turning on by {{longWay.turn}}.',
    () => {
      const z = [0, 0, 1];
      expectClose(RToPhi(turn(190, z)), [0, 0, -170 * DEG], 1e-14);
      const w = longWay();
      expectClose([w.phiDistance, w.turn], [340, 20], 1e-9);
    },
  );
  claim(
    'The linear rule takes that detour between the two keyframes, but it never jumps across θ = π: a midpoint of two vectors in the ball stays in the ball.',
    () => {
      const sets = nearPiSets(40);
      const c = crossingCounts(sets, 3, ['linear', 'four-point']);
      expect(c.linear).toBe(0);
      const a = RToPhi(turn(179));
      const b = RToPhi(turn(-179, [1, 0, 0]));
      expect(length(a.map((x, k) => (x + b[k]) / 2))).toBeLessThanOrEqual(Math.PI);
    },
  );
  claim(
    'The 4-point rule takes the same detour and can also overshoot past $\\lVert\\vec\\phi\\rVert = \\pi$ between dense frames',
    () => {
      expect(crossingCounts(nearPiSets(40), 3, ['four-point'])['four-point']).toBeGreaterThan(0);
    },
  );
  claim(
    'SLERP and log-exp take the short way; their φ jumps (dashed) only where the motion really passes through a half turn',
    () => {
      // The Crossing θ = π preset turns 110° → 230° about z: through 180° once.
      const keyframes = PRESETS.find((p) => p.id === 'crossing-pi').keyframes();
      for (const scheme of ['slerp', 'log-exp']) {
        const frames = densify(keyframes, { scheme, levels: 4 });
        expect(diagnose(frames).crossings.length, scheme).toBe(1);
        const steps = frames.rotations.slice(1).map((R, i) => angleBetween(R, frames.rotations[i]));
        // The object turns on smoothly there: no frame-to-frame jump.
        expect(Math.max(...steps) / DEG, scheme).toBeLessThan(3);
      }
    },
  );
  claim(
    'Every vector $(\\theta + 2\\pi k)\\,\\mathbf{u}$, for every whole $k$, is a logarithm of the same rotation (those with $k < 0$ point along $-\\mathbf{u}$: $(\\theta - 2\\pi)\\,\\mathbf{u} = (2\\pi - \\theta)(-\\mathbf{u})$), and of the identity every vector whose length is a whole number of turns, in any direction; `RTophi` picks the principal one, the shortest.',
    () => {
      const theta = 50;
      for (const k of [-2, -1, 1, 2]) {
        expectClose(turn(theta + 360 * k), turn(theta), 1e-13);
        expectClose(turn(360 * k - theta, u.map((x) => -x)), turn(theta), 1e-13);
      }
      expectClose(length(RToPhi(turn(theta))), theta * DEG, 1e-15);
      // The identity: whole turns about any axis.
      for (const k of [1, 2, 3])
        for (const axis of [u, [0.6, 0, 0.8], [0, -1, 0]]) expectClose(turn(360 * k, axis), turn(0), 1e-14);
    },
  );
  claim(
    'has length at most π exactly when $w \\ge 0$ (π itself at $w = 0$).',
    () => {
      const out = new Float64Array(3);
      const len = (w) => {
        const s = Math.sqrt(1 - w * w);
        return length(quaternionToPhiUnchecked(w, s * u[0], s * u[1], s * u[2], out));
      };
      expectClose(len(0), Math.PI, 1e-15);
      expect(len(1e-9)).toBeLessThan(Math.PI);
      expect(len(-1e-9)).toBeGreaterThan(Math.PI);
      expect(len(-0.5)).toBeLessThan(2 * Math.PI);
      // q and −q: the same rotation, vectors on opposite sides of π.
      expectClose(len(0.5) + len(-0.5), 2 * Math.PI, 4e-15);
    },
  );
  claim(
    'past a half turn $w < 0$, and the log, between π and 2π, is the continued branch as long as the continued turn is less than a whole turn; past it the log wraps back by 4π',
    () => {
      const z = [0, 0, 1];
      const continued = (a) => continuedRelativeLog(turn(0, z), turn(a / 2, z), turn(a, z))[2] / DEG;
      expectClose(continued(200), 200, 1e-9);
      expectClose(continued(359), 359, 1e-9);
      expectClose(continued(361), 361 - 720, 1e-9);
    },
  );
  claim(
    'for turns about z of {{fullTurns.turns}}, RTophi gives $\\phi_z$ = {{fullTurns.principal}}; the nearer of φ and its alternative gives {{fullTurns.oneAlternative}}, which still turns back at the end; the nearest $(\\theta + 2\\pi k)\\,\\mathbf{u}$ gives {{fullTurns.nearest}}, and linear subdivision of those, kept between passes, is uniform rotation to {{fullTurns.fromUniform}}.',
    () => {
      const f = fullTurns();
      expect(f.turns).toEqual([0, 170, 340, 510]);
      expectClose(f.principal, [0, 170, -20, 150], 1e-9);
      expectClose(f.oneAlternative, [0, 170, 340, 150], 1e-9);
      expectClose(f.nearest, [0, 170, 340, 510], 1e-9);
      expect(f.fromUniform).toBeLessThan(1e-9);
    },
  );
  claim(
    'SLERP’s are those of neighbours, shorter than π whenever consecutive keyframes are less than π apart; log-exp’s, taken from the midpoint M of the two middle parents, reach beyond π for turns above {{logExpOuterReach.reachesPi}} per interval',
    () => {
      expectClose(length(RToPhi(multiply(transpose(turn(0)), turn(179.9)))), 179.9 * DEG, 1e-12);
      expectClose(logExpOuterReach().reachesPi, 120, 1e-12);
    },
  );
  claim(
    'their logarithms are taken on the branch that continues the two short arcs ($\\vec\\psi - 2\\pi\\,\\vec\\psi/\\lVert\\vec\\psi\\rVert$ where that is the continuation).',
    () => {
      const psi = RToPhi(turn(200)); // the principal log of a 200° turn: 160° about −u
      const alternative = psi.map((x) => x - (2 * Math.PI * x) / length(psi));
      expectClose(continuedRelativeLog(turn(0), turn(100), turn(200)), alternative, 1e-13);
    },
  );
  claim(
    'within a few degrees of it a small turn of a keyframe can send the path round the other side.',
    () => {
      const a = slerp(turn(0), turn(179.95), 0.5);
      const b = slerp(turn(0), turn(180.05), 0.5);
      expect(angleBetween(a, b) / DEG).toBeGreaterThan(179);
    },
  );
  claim(
    '(on the default keyframes with 4-point, $S(\\mathbf{G}\\mathbf{R}\\mathbf{G}^\\mathsf{T})$ and $\\mathbf{G}\\,S(\\mathbf{R})\\,\\mathbf{G}^\\mathsf{T}$ differ by {{frames.conjugated}}), while $\\mathbf{G}$ on one side moves the centre ($S(\\mathbf{G}\\mathbf{R})$ and $\\mathbf{G}\\,S(\\mathbf{R})$ differ by {{frames.left}} for a quarter turn about (1, 1, 1)/√3, at {{frames.levels}} levels).',
    () => {
      const f = phiAveragingFrames();
      expect(f.levels).toBe(4);
      expect(f.conjugated).toBeLessThan(1e-9);
      expectClose(f.left, 179.6, 0.05);
    },
  );
  claim(
    'so SLERP and log-exp are exactly invariant; direct-R is too, being linear in $\\mathbf{R}$, but it does not give rotations.',
    () => {
      const keyframes = PRESETS.find((p) => p.id === 'default').keyframes();
      const G = phiToR([1, 1, 1].map((x) => (x * Math.PI) / 2 / Math.sqrt(3)));
      const turned = keyframes.map((k) => ({ ...k, rotation: Array.from(multiply(G, k.rotation)) }));
      for (const scheme of ['slerp', 'log-exp', 'direct-r']) {
        const plain = densify(keyframes, { scheme, levels: 4 }).rotations.map((R) => multiply(G, R));
        const moved = densify(turned, { scheme, levels: 4 }).rotations;
        const gap = Math.max(...moved.map((M, i) => Math.max(...M.map((x, e) => Math.abs(x - plain[i][e])))));
        expect(gap, scheme).toBeLessThan(1e-12);
      }
    },
  );
  everyNumberQuoted();
});
