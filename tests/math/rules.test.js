import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { densify } from '../../src/math/path.js';
import { angleBetween, multiply, phiToR } from '../../src/math/rotation.js';
import { ruleById } from '../../src/math/schemes.js';

const sixPointFlat = (src, n, dim, closed, out) =>
  ruleById('six-point').vectorStep(src, n, dim, 0, closed, out);
import { angularAcceleration, summarizeSmoothness } from '../../src/math/smoothness.js';
import { PRESETS } from '../../src/state/presets.js';
import { expectClose } from '../helpers/close.js';
import { rotationVector, unitAxis } from '../helpers/rotations.js';

const deg = Math.PI / 180;
const I = phiToR([0, 0, 0]);
const keyframesOf = (xs, rotation = () => I) =>
  xs.map((x, i) => ({ position: [x, 0, 0], rotation: rotation(i) }));
const uniform = (u, alpha, n) =>
  Array.from({ length: n }, (_, i) => ({
    position: [i, 0, 0],
    rotation: phiToR(u.map((c) => c * i * alpha)),
  }));
const worstUniformError = (frames, u, alpha) =>
  Math.max(
    ...frames.rotations.map((R, k) =>
      angleBetween(R, phiToR(u.map((c) => c * k * frames.step * alpha))),
    ),
  );
/** Largest angle between frame k of a and frame count − 1 − k of b. */
const reversalAsymmetry = (a, b) =>
  Math.max(...a.rotations.map((R, k) => angleBetween(R, b.rotations[a.count - 1 - k])));
const randomKeyframes = (n, maxTurn) =>
  fc
    .array(
      fc.tuple(
        rotationVector(maxTurn),
        fc.tuple(
          fc.double({ min: -3, max: 3, noNaN: true }),
          fc.double({ min: -3, max: 3, noNaN: true }),
          fc.double({ min: -3, max: 3, noNaN: true }),
        ),
      ),
      { minLength: n, maxLength: n },
    ) // prettier-ignore
    .map((steps) => {
      let R = I;
      return steps.map(([phi, position]) => {
        R = multiply(R, phiToR(phi));
        return { position, rotation: R };
      });
    });

describe('the 6-point rule’s vector step', () => {
  it('uses the weights (3, −25, 150, 150, −25, 3) / 256', () => {
    const src = Float64Array.from([0, 0, 1, 0, 0, 0, 0, 0]);
    const out = sixPointFlat(src, 8, 1, true, new Float64Array(16));
    expectClose(
      [1, 3, 5, 7, 9, 11, 13, 15].map((k) => out[k] * 256),
      [-25, 150, 150, -25, 3, 0, 0, 3],
      1e-13,
    );
  });

  it('makes second divided differences converge (C²) while the third grow by 9/8 a level', () => {
    // The limit of a delta is the rule's basic function: C² but not C³.
    let x = Float64Array.from([0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0]);
    const second = [];
    const third = [];
    for (let level = 1; level <= 12; level++) {
      const n = x.length;
      x = sixPointFlat(x, n, 1, true, new Float64Array(2 * n));
      const h = 2 ** level;
      let d2 = 0;
      let d3 = 0;
      for (let i = 0; i < 2 * n; i++) {
        const [a, b, c, d] = [0, 1, 2, 3].map((k) => x[(i + k) % (2 * n)]);
        d2 = Math.max(d2, Math.abs(c - 2 * b + a) * h ** 2);
        d3 = Math.max(d3, Math.abs(d - 3 * c + 3 * b - a) * h ** 3);
      }
      second.push(d2);
      third.push(d3);
    }
    // Each level's change of the second differences is about half the one before.
    const steps = second.slice(1).map((v, k) => v - second[k]);
    expect(steps.at(-1)).toBeLessThan(0.6 * steps.at(-2));
    expect(steps.at(-1)).toBeLessThan(0.01);
    expectClose(third.at(-1) / third.at(-2), 1.125, 2e-3);
  });
});

describe('densify with six-point', () => {
  it('reproduces quintics away from the ends (4 keyframes in), at every level', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: 6, maxLength: 6 }),
        (c) => {
          const f = (t) => c.reduce((s, ck, k) => s + ck * (t / 13) ** k, 0);
          const frames = densify(keyframesOf(Array.from({ length: 14 }, (_, i) => f(i))), { scheme: 'six-point', levels: 4 }); // prettier-ignore
          for (let k = 0; k < frames.count; k++) {
            const t = k * frames.step;
            if (t >= 4 && t <= 9) expectClose(frames.positionData[k * 3], f(t), 1e-12);
          }
        },
      ),
      { numRuns: 50 },
    );
  });

  it('keeps straight lines straight up to the open ends (the reflected ghosts)', () => {
    const frames = densify(keyframesOf([2, 3.5, 5, 6.5]), { scheme: 'six-point', levels: 3 });
    frames.positions.forEach((p, k) => expectClose(p[0], 2 + 1.5 * k * frames.step, 1e-14));
  });

  it('does not reproduce a parabola at the ends, where the ghosts are reflected', () => {
    const f = (t) => t ** 2;
    const frames = densify(keyframesOf([0, 1, 2, 3, 4, 5, 6, 7].map(f)), { scheme: 'six-point', levels: 1 }); // prettier-ignore
    expect(Math.abs(frames.positionData[3] - f(0.5))).toBeGreaterThan(1e-3);
  });
});

describe('densify with log-exp-6', () => {
  it('reproduces uniform rotation on open paths up to 179.9° an interval', () => {
    fc.assert(
      fc.property(unitAxis, fc.double({ min: 1, max: 179.9, noNaN: true }), (u, a) => {
        const frames = densify(uniform(u, a * deg, 6), { scheme: 'log-exp-6', levels: 3 });
        expect(worstUniformError(frames, u, a * deg)).toBeLessThan(1e-12);
      }),
      { numRuns: 40 },
    );
  });

  it.each([3, 4, 5, 12])('reproduces uniform rotation on a closed loop of %i keyframes', (n) => {
    const u = [0.6, 0, 0.8];
    const frames = densify(uniform(u, (2 * Math.PI) / n, n), { scheme: 'log-exp-6', levels: 3, closed: true }); // prettier-ignore
    expect(worstUniformError(frames, u, (2 * Math.PI) / n)).toBeLessThan(1e-12);
  });

  it('is unchanged by turning every keyframe by the same G on the left or the right', () => {
    fc.assert(
      fc.property(randomKeyframes(5, 2.5), rotationVector(), (keyframes, g) => {
        const G = phiToR(g);
        const a = densify(keyframes, { scheme: 'log-exp-6', levels: 2 });
        const left = densify(keyframes.map((k) => ({ ...k, rotation: multiply(G, k.rotation) })), { scheme: 'log-exp-6', levels: 2 }); // prettier-ignore
        const right = densify(keyframes.map((k) => ({ ...k, rotation: multiply(k.rotation, G) })), { scheme: 'log-exp-6', levels: 2 }); // prettier-ignore
        a.rotations.forEach((R, k) => {
          expect(angleBetween(multiply(G, R), left.rotations[k])).toBeLessThan(1e-10);
          expect(angleBetween(multiply(R, G), right.rotations[k])).toBeLessThan(1e-10);
        });
      }),
      { numRuns: 30 },
    );
  });
});

describe('densify with b-spline', () => {
  it('never leaves the range of the keyframes on any axis (no overshoot)', () => {
    fc.assert(
      fc.property(randomKeyframes(6, 2), fc.boolean(), (keyframes, closed) => {
        const frames = densify(keyframes, { scheme: 'b-spline', levels: 4, closed });
        for (let d = 0; d < 3; d++) {
          const xs = keyframes.map((k) => k.position[d]);
          for (const p of frames.positions) {
            expect(p[d]).toBeGreaterThanOrEqual(Math.min(...xs) - 1e-12);
            expect(p[d]).toBeLessThanOrEqual(Math.max(...xs) + 1e-12);
          }
        }
      }),
      { numRuns: 40 },
    );
  });

  it('keeps turns about one axis within the keyframes’ angles', () => {
    const angles = [0, 120, -10, 110, 20].map((a) => a * deg);
    const frames = densify(keyframesOf([0, 1, 2, 3, 4], (i) => phiToR([0, 0, angles[i]])), { scheme: 'b-spline', levels: 4 }); // prettier-ignore
    for (const R of frames.rotations) {
      const theta = Math.atan2(R[1], R[0]);
      expect(theta).toBeGreaterThanOrEqual(-10 * deg - 1e-12);
      expect(theta).toBeLessThanOrEqual(120 * deg + 1e-12);
    }
  });

  it('starts and ends at the end keyframes of an open path, and misses the inner ones', () => {
    const keyframes = PRESETS.find((p) => p.id === 'default').keyframes();
    const frames = densify(keyframes, { scheme: 'b-spline', levels: 3 });
    expect(Array.from(frames.rotations[0])).toEqual(Array.from(keyframes[0].rotation));
    expect(Array.from(frames.positions[frames.count - 1])).toEqual(keyframes[3].position);
    expect(angleBetween(frames.rotations[8], keyframes[1].rotation)).toBeGreaterThan(5 * deg);
  });

  it('reproduces uniform rotation up to 179.9° an interval, open and closed', () => {
    for (const a of [1, 90, 150, 179.9]) {
      const frames = densify(uniform([0, 0.6, 0.8], a * deg, 5), { scheme: 'b-spline', levels: 3 });
      expect(worstUniformError(frames, [0, 0.6, 0.8], a * deg)).toBeLessThan(1e-12);
    }
    const loop = densify(uniform([1, 0, 0], (2 * Math.PI) / 3, 3), { scheme: 'b-spline', levels: 3, closed: true }); // prettier-ignore
    expect(worstUniformError(loop, [1, 0, 0], (2 * Math.PI) / 3)).toBeLessThan(1e-12);
  });
});

describe('the C² rules', () => {
  const keyframes = PRESETS.find((p) => p.id === 'default').keyframes();
  const largest = (scheme, levels) => angularAcceleration(densify(keyframes, { scheme, levels })).largest; // prettier-ignore

  it.each(['six-point', 'log-exp-6', 'b-spline'])(
    'keep the largest |ω̇| of %s bounded as the levels grow (within 2% from level 6 to 8)',
    (scheme) => {
      expect(largest(scheme, 8) / largest(scheme, 6)).toBeLessThan(1.02);
    },
  );

  it.each(['four-point', 'log-exp', 'linear'])('let the largest |ω̇| of %s grow', (scheme) => {
    expect(largest(scheme, 8) / largest(scheme, 6)).toBeGreaterThan(1.5);
  });
});

describe('reversal symmetry', () => {
  it.each(['log-exp', 'log-exp-6', 'b-spline', 'slerp'])(
    'gives the reversed path for reversed keyframes with %s, open and closed',
    (scheme) => {
      fc.assert(
        fc.property(randomKeyframes(5, 2.5), fc.boolean(), (keyframes, closed) => {
          const a = densify(keyframes, { scheme, levels: 3, closed });
          const reversed = [...keyframes].reverse();
          // A reversed loop starts at the old last keyframe: rotate it back to start at 0.
          const b = densify(closed ? [reversed.at(-1), ...reversed.slice(0, -1)] : reversed, { scheme, levels: 3, closed }); // prettier-ignore
          if (closed) {
            a.rotations.forEach((R, k) => {
              expect(angleBetween(R, b.rotations[(a.count - k) % a.count])).toBeLessThan(1e-12);
            });
          } else expect(reversalAsymmetry(a, b)).toBeLessThan(1e-12);
        }),
        { numRuns: 30 },
      );
    },
  );
});

describe('log-exp on the non-commuting preset', () => {
  it('gives the reversed path for the reversed keyframes (it was 2.78° off anchored at R_i)', () => {
    const keyframes = PRESETS.find((p) => p.id === 'non-commuting').keyframes();
    const a = densify(keyframes, { scheme: 'log-exp', levels: 5 });
    const b = densify([...keyframes].reverse(), { scheme: 'log-exp', levels: 5 });
    expect(reversalAsymmetry(a, b)).toBeLessThan(1e-12);
  });
});

describe('summarizeSmoothness', () => {
  const keyframes = PRESETS.find((p) => p.id === 'default').keyframes();
  const summary = (scheme) =>
    summarizeSmoothness(keyframes, (levels) => densify(keyframes, { scheme, levels }));

  it('says the linear rule grows and hits the keyframes, the B-spline stays and misses them', () => {
    const linear = summary('linear');
    expect(linear.grows).toBe(true);
    expect(linear.largest[4] / linear.largest[3]).toBeCloseTo(2, 1);
    expect([linear.keyframeAngle, linear.keyframeDistance]).toEqual([0, 0]);
    const bSpline = summary('b-spline');
    expect(bSpline.grows).toBe(false);
    expect(bSpline.keyframeAngle).toBeGreaterThan(10 * deg);
    expect(bSpline.keyframeDistance).toBeGreaterThan(0.5);
    expect(bSpline.overshoot).toBe(0);
  });

  it('finds the 6-point rule’s overshoot past the keyframes’ box', () => {
    expect(summary('six-point').overshoot).toBeGreaterThan(1e-3);
    expect(summary('six-point').grows).toBe(false);
  });
});
