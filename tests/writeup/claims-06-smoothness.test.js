// Section 6, "Linear vs 4-point: smoothness": each sentence that states a smoothness, a number
// or where it holds, computed with src/math.
import { describe, expect } from 'vitest';
import { diagnose } from '../../src/math/diagnostics.js';
import { angularVelocities, turningAngles } from '../../src/math/geodesic.js';
import { densify } from '../../src/math/path.js';
import { angleBetween, multiply, phiToR, RToPhi, transpose } from '../../src/math/rotation.js';
import { subdivide } from '../../src/math/subdivision.js';
import { angularAcceleration } from '../../src/math/smoothness.js';
import { PRESETS } from '../../src/state/presets.js';
import { velocityCorner } from '../../src/ui/page/facts/quoted.js';
import { expectClose } from '../helpers/close.js';
import { claimsOf } from './claims.js';

const { claim, everyNumberQuoted } = claimsOf('writeup/06-smoothness.md');
const DEG = Math.PI / 180;
const pass = (x, rule, times) => {
  let v = x.map((s) => [s]);
  for (let l = 0; l < times; l++) v = subdivide(v, rule, { closed: true });
  return v.map((s) => s[0]);
};
/** The largest jump between consecutive first divided differences of a closed sequence. */
const velocityJump = (x, L) => {
  const v = x.map((s, i) => (x[(i + 1) % x.length] - s) * 2 ** L);
  return Math.max(...v.map((s, i) => Math.abs(v[(i + 1) % v.length] - s)));
};
const bump = [0, 0, 0, 1, 0, 0, 0, 0];
const corner = () => velocityCorner();

describe('section 6: linear vs 4-point', () => {
  claim(
    'Repeated linear subdivision converges to the polygon through the keyframes (in $\\vec\\phi$ as in $\\mathbf{x}$): the path has a corner at every keyframe where the step before it and the step after it differ, and the angular velocity jumps there (on “Same axis”, a uniform turn, there is none).',
    () => {
      // On the polygon: the jump of the velocity at the bump stays 2 at every level.
      for (const L of [3, 6]) {
        const x = pass(bump, 'linear', L);
        expectClose(x, x.map((_, i) => Math.max(0, 1 - Math.abs(i / 2 ** L - 3))), 1e-15);
        expectClose(velocityJump(x, L), 2, 1e-12);
      }
      expectClose(corner().turn, 90, 1e-9);
      // No corner where the steps agree: linear on "Same axis" has no angular acceleration.
      const sameAxis = PRESETS.find((p) => p.id === 'same-axis');
      const flat = densify(sameAxis.keyframes(), { scheme: 'linear', levels: 6 });
      expect(angularAcceleration(flat).largest).toBeLessThan(1e-9);
    },
  );
  claim(
    'The 4-point rule converges to a curve with a continuous tangent (it is $C^1$, Dubuc and Deslauriers), so both the path and the angular velocity flow through the keyframes.',
    () => {
      // The velocity's largest jump shrinks by a steady factor below 1 a level.
      const jumps = [5, 6, 7, 8].map((L) => velocityJump(pass(bump, 'four-point', L), L));
      for (let k = 1; k < jumps.length; k++) expect(jumps[k] / jumps[k - 1]).toBeLessThan(0.6);
      expect(jumps.at(-1)).toBeLessThan(0.06);
    },
  );
  claim('The price: the curve can overshoot, because of the negative weights.', () => {
    const x = pass([0, 0, 0, 1, 1, 1, 1, 0], 'four-point', 6);
    expect(Math.min(...x)).toBeLessThan(-0.01);
    expect(Math.max(...x)).toBeGreaterThan(1.01);
    const linear = pass([0, 0, 0, 1, 1, 1, 1, 0], 'linear', 6);
    expect([Math.min(...linear), Math.max(...linear)]).toEqual([0, 1]);
  });
  claim(
    '(section 7 uses the same turn in the object\'s own axes, $\\log(\\mathbf{R}_k^\\mathsf{T}\\mathbf{R}_{k+1})$, which has the same length); divided by the parameter step $\\Delta t = 2^{-L}$ it is the angular velocity',
    () => {
      const keyframes = PRESETS.find((p) => p.id === 'default').keyframes();
      const frames = densify(keyframes, { scheme: 'four-point', levels: 5 });
      expect(frames.step).toBe(2 ** -5);
      const world = angularVelocities(frames.rotations, frames.step);
      frames.rotations.slice(1).forEach((B, k) => {
        const A = frames.rotations[k];
        const body = Math.hypot(...RToPhi(multiply(transpose(A), B))) / frames.step;
        expectClose(Math.hypot(world[3 * k], world[3 * k + 1], world[3 * k + 2]), body, 1e-12);
      });
    },
  );
  claim(
    'how far the object would turn in one interval between keyframes at that rate (the angle between two consecutive dense frames times $2^L$).',
    () => {
      const keyframes = PRESETS.find((p) => p.id === 'default').keyframes();
      const frames = densify(keyframes, { scheme: 'linear', levels: 3 });
      const speed = diagnose(frames).angularSpeed;
      frames.rotations.slice(1).forEach((B, k) => {
        expectClose(speed[k], angleBetween(frames.rotations[k], B) * 8, 1e-12);
      });
    },
  );
  claim(
    'for keyframes −40° about x, the identity and +40° about y, the linear speed is {{velocity.before}} per interval on both sides of the middle keyframe, while $\\boldsymbol\\omega$ turns by {{velocity.turn}} there (and by {{velocity.elsewhere}} anywhere else; {{velocity.levels}} levels, computed when this page was built).',
    () => {
      const v = corner();
      expect(v.levels).toBe(4);
      expectClose([v.before, v.after], [40, 40], 1e-9);
      expectClose(v.turn, 90, 1e-9);
      expect(v.elsewhere).toBeLessThan(1e-6);
    },
  );
  claim('A linear path spikes at its keyframes; a 4-point path turns ω gradually.', () => {
    const keyframes = [
      { position: [-1, 0, 0], rotation: Array.from(phiToR([-40 * DEG, 0, 0])) },
      { position: [0, 0, 0], rotation: Array.from(phiToR([0, 0, 0])) },
      { position: [1, 0, 0], rotation: Array.from(phiToR([0, 40 * DEG, 0])) },
    ];
    const largestTurn = (scheme, levels = 5) => {
      const frames = densify(keyframes, { scheme, levels });
      return Math.max(...turningAngles(angularVelocities(frames.rotations, frames.step))) / DEG;
    };
    expectClose(largestTurn('linear'), 90, 1e-6);
    expectClose(largestTurn('linear', 7), 90, 1e-6);
    // 4-point: a few degrees from one dense interval to the next, fewer at each level.
    expect(largestTurn('four-point')).toBeLessThan(15);
    expect(largestTurn('four-point', 7)).toBeLessThan(largestTurn('four-point', 6));
  });
  everyNumberQuoted();
});
