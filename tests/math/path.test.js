import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { listWords } from '../../src/math/errors.js';
import { SCHEME_IDS } from '../../src/math/schemes.js';
import { NEAR_HALF_TURN } from '../../src/math/diagnostics.js';
import {
  densify,
  frameCount,
  INTERPOLATING,
  PHI_SCHEMES,
  PRINCIPAL_PHI,
  SCHEMES,
} from '../../src/math/path.js';
import { BASELINE_SCHEMES, densifyBaseline } from '../../bench/baseline.js';
import { MAX_KEYFRAMES } from '../../src/math/limits.js';
import {
  angleBetween,
  det,
  fromRows,
  multiply,
  orthogonalityError,
  phiToR,
  RToPhi,
  toRows,
} from '../../src/math/rotation.js';
import { expectClose, maxAbsDiff } from '../helpers/close.js';
import { logExpReference } from '../helpers/logExpReference.js';
import { matrixLevels } from '../helpers/matrixLevels.js';
import { EDGE_ANGLES, isRotation, rotationVector, unitAxis } from '../helpers/rotations.js';

const deg = Math.PI / 180;
const IDS = SCHEMES.map((s) => s.id);

/** Four keyframes with large, non-commuting turns: the schemes differ visibly here. */
const LARGE_TURNS = [
  { position: [0, 0, 0], rotation: phiToR([0, 0, 0]) },
  { position: [2, 1, 0], rotation: phiToR([100 * deg, 0, 0]) },
  { position: [4, 0, 1], rotation: phiToR([0, 120 * deg, 40 * deg]) },
  { position: [6, -1, 0], rotation: phiToR([-30 * deg, 20 * deg, 150 * deg]) },
];

const turnAll = (keyframes, G, side) =>
  keyframes.map((k) => ({
    position: k.position,
    rotation: side === 'left' ? multiply(G, k.rotation) : multiply(k.rotation, G),
  }));

/** Largest angle between corresponding rotations of two lists. */
const worstAngle = (as, bs) => Math.max(...as.map((A, i) => angleBetween(A, bs[i])));

describe('densify', () => {
  it.each(IDS)('makes (n − 1)·2^levels + 1 frames with %s, n·2^levels when closed', (scheme) => {
    for (const levels of [0, 1, 3, 5]) {
      expect(densify(LARGE_TURNS, { scheme, levels }).count).toBe(3 * 2 ** levels + 1);
      const closed = densify(LARGE_TURNS, { scheme, levels, closed: true });
      expect(closed.rotations).toHaveLength(4 * 2 ** levels);
      expect(closed.positions).toHaveLength(frameCount(4, levels, true));
    }
  });

  it.each(INTERPOLATING)('keeps the keyframes exactly at frames k·2^levels with %s', (scheme) => {
    const f = densify(LARGE_TURNS, { scheme, levels: 4 });
    LARGE_TURNS.forEach((k, i) => {
      expect(Array.from(f.positions[i * 16])).toEqual(k.position);
      expect(Array.from(f.rotations[i * 16])).toEqual(Array.from(k.rotation));
    });
  });

  it('returns views into flat position and rotation data, with the parameter step', () => {
    const f = densify(LARGE_TURNS, { scheme: 'four-point', levels: 2 });
    expect(f.positionData).toHaveLength(13 * 3);
    expect(f.rotationData).toHaveLength(13 * 9);
    expect(f.rotations[5].buffer).toBe(f.rotationData.buffer);
    expect(f.step).toBe(0.25);
  });

  it('gives level L − 1 at the even frames of level L (repeating the step, eq. 5)', () => {
    for (const scheme of INTERPOLATING) {
      const coarse = densify(LARGE_TURNS, { scheme, levels: 2 });
      const fine = densify(LARGE_TURNS, { scheme, levels: 3 });
      coarse.rotations.forEach((R, i) => expect(maxAbsDiff(fine.rotations[2 * i], R)).toBe(0));
    }
  });

  it('linear: the new frame is R((phi_0 + phi_1) / 2) (eq. 2)', () => {
    const a = [0.3, -0.2, 0.9];
    const b = [-0.5, 1.1, 0.2];
    const f = densify(
      [
        { position: [0, 0, 0], rotation: phiToR(a) },
        { position: [2, 4, 6], rotation: phiToR(b) },
      ],
      { scheme: 'linear', levels: 1 },
    );
    expectClose(f.positions[1], [1, 2, 3], 0);
    expectClose(f.rotations[1], phiToR(a.map((c, k) => (c + b[k]) / 2)), 1e-15);
  });

  it('four-point: the new frames are R of the 4-point rule on phi (eq. 4)', () => {
    const phis = LARGE_TURNS.map((k) => RToPhi(k.rotation));
    const f = densify(LARGE_TURNS, { scheme: 'four-point', levels: 1 });
    const mid = phis[0].map(
      (_, d) => (-phis[0][d] + 9 * phis[1][d] + 9 * phis[2][d] - phis[3][d]) / 16,
    );
    expectClose(f.rotations[3], phiToR(mid), 1e-15);
  });

  it('direct-r: gives matrices that are not rotations, det ≠ 1 (measured here: worst |det R − 1| = 0.89)', () => {
    const f = densify(LARGE_TURNS, { scheme: 'direct-r', levels: 3 });
    const worst = Math.max(...f.rotations.map((R) => Math.abs(det(R) - 1)));
    expect(worst).toBeGreaterThan(0.3);
    expect(f.rotations.filter((R) => !isRotation(R)).length).toBeGreaterThan(20);
  });

  it('direct-r: is the 4-point rule on the nine entries (eq. 6)', () => {
    const f = densify(LARGE_TURNS, { scheme: 'direct-r', levels: 1 });
    const [R0, R1, R2, R3] = LARGE_TURNS.map((k) => k.rotation);
    expectClose(
      f.rotations[3],
      R0.map((_, k) => (-R0[k] + 9 * R1[k] + 9 * R2[k] - R3[k]) / 16),
      1e-16,
    );
  });

  it.each(['linear', 'four-point', 'slerp', 'log-exp'])(
    '%s: every frame is a rotation (property)',
    (scheme) => {
      fc.assert(
        fc.property(fc.array(rotationVector(), { minLength: 2, maxLength: 6 }), (phis) => {
          const keyframes = phis.map((phi, i) => ({ position: [i, 0, 0], rotation: phiToR(phi) }));
          const f = densify(keyframes, { scheme, levels: 3 });
          return f.rotations.every(
            (R) => orthogonalityError(R) < 1e-13 && Math.abs(det(R) - 1) < 1e-13,
          );
        }),
        { numRuns: 60 },
      );
    },
  );

  it('slerp: moves at constant angular speed along the shortest arc within a segment', () => {
    const f = densify(LARGE_TURNS, { scheme: 'slerp', levels: 4 });
    for (let seg = 0; seg < 3; seg++) {
      const total = angleBetween(LARGE_TURNS[seg].rotation, LARGE_TURNS[seg + 1].rotation);
      for (let k = 0; k < 16; k++) {
        const i = seg * 16 + k;
        expectClose(angleBetween(f.rotations[i], f.rotations[i + 1]), total / 16, 1e-13);
      }
    }
  });

  it('log-exp: turning every keyframe by G on the left turns the path by G', () => {
    const G = phiToR([0.7, -1.9, 0.4]);
    const path = densify(LARGE_TURNS, { scheme: 'log-exp', levels: 4 });
    const turned = densify(turnAll(LARGE_TURNS, G, 'left'), { scheme: 'log-exp', levels: 4 });
    expect(
      worstAngle(
        turned.rotations,
        path.rotations.map((R) => multiply(G, R)),
      ),
    ).toBeLessThan(1e-13);
  });

  it('log-exp: turning every keyframe by G on the right turns the path by G', () => {
    const G = phiToR([0.7, -1.9, 0.4]);
    const path = densify(LARGE_TURNS, { scheme: 'log-exp', levels: 4 });
    const turned = densify(turnAll(LARGE_TURNS, G, 'right'), { scheme: 'log-exp', levels: 4 });
    expect(
      worstAngle(
        turned.rotations,
        path.rotations.map((R) => multiply(R, G)),
      ),
    ).toBeLessThan(1e-13);
  });

  it('four-point (the seed): depends on the world frame, by 0.1 rad or more here', () => {
    const G = phiToR([0.7, -1.9, 0.4]);
    const path = densify(LARGE_TURNS, { scheme: 'four-point', levels: 4 });
    const turned = densify(turnAll(LARGE_TURNS, G, 'left'), { scheme: 'four-point', levels: 4 });
    const gap = worstAngle(
      turned.rotations,
      path.rotations.map((R) => multiply(G, R)),
    );
    // Measured: 0.23 rad (13°) between S(G·R) and G·S(R); log-exp and SLERP: 5e-16.
    expect(gap).toBeGreaterThan(0.1);
  });

  it('log-exp: reproduces uniform rotation about a fixed axis away from the ends', () => {
    const u = [0.36, 0.48, 0.8];
    const omega = 50 * deg;
    const keyframes = Array.from({ length: 6 }, (_, k) => ({
      position: [k, 0, 0],
      rotation: phiToR(u.map((c) => c * omega * k)),
    }));
    const f = densify(keyframes, { scheme: 'log-exp', levels: 3 });
    // The duplicated end keyframes bend the path within 2 intervals of each end (t < 2, t > 3).
    for (let i = 16; i <= 24; i++) {
      const expected = phiToR(u.map((c) => c * omega * (i / 8)));
      expect(angleBetween(f.rotations[i], expected)).toBeLessThan(1e-14);
    }
  });

  it('four-point and slerp take different ways from 170° to 190° about z (θ = π crossing)', () => {
    const keyframes = [170, 190].map((a, i) => ({
      position: [i, 0, 0],
      rotation: phiToR([0, 0, a * deg]),
    }));
    const mid4 = densify(keyframes, { scheme: 'four-point', levels: 1 }).rotations[1];
    const midS = densify(keyframes, { scheme: 'slerp', levels: 1 }).rotations[1];
    // phi goes from 170° to −170° through 0: the midpoint is the identity, the long way.
    expect(angleBetween(mid4, phiToR([0, 0, 0]))).toBeLessThan(1e-14);
    expect(angleBetween(midS, phiToR([0, 0, Math.PI]))).toBeLessThan(1e-14);
  });

  // A keyframe itself (finite position, rotation matrix) is the state's one check
  // (tests/state/keyframes.test.js); densify takes the keyframes it returns.
  it('refuses a bad list, scheme, level or tension with the page’s sentence', () => {
    const one = [LARGE_TURNS[0]];
    expect(() => densify(one, { scheme: 'linear', levels: 1 })).toThrow(
      'At least 2 keyframes are needed, not 1.',
    );
    expect(() =>
      densify(LARGE_TURNS.slice(0, 2), { scheme: 'linear', levels: 1, closed: true }),
    ).toThrow('A closed path needs at least 3 keyframes, not 2.');
    expect(() => densify(LARGE_TURNS, { scheme: 'cubic', levels: 1 })).toThrow(
      `Unknown scheme “cubic”; known schemes: ${listWords(SCHEME_IDS)}.`,
    );
    expect(() => densify(LARGE_TURNS, { scheme: 'linear', levels: 9 })).toThrow(
      'The subdivision levels must be a whole number from 0 to 8.',
    );
    expect(() => densify(LARGE_TURNS, { scheme: 'linear', levels: 1.5 })).toThrow(/whole number/);
    // A tension of 1e308 used to give NaN frames; the page only ever uses 0 and 1/16.
    for (const scheme of IDS) {
      expect(() => densify(LARGE_TURNS, { scheme, levels: 1, tension: 1e308 })).toThrow(
        /tension must be from 0 \(linear\) up to, not including, 0\.1545/i,
      );
    }
    expect(() => densify(LARGE_TURNS, { scheme: 'log-exp', levels: 1, tension: -1 })).toThrow(
      RangeError,
    );
    const many = Array.from({ length: MAX_KEYFRAMES + 1 }, () => LARGE_TURNS[0]);
    expect(() => densify(many, { scheme: 'linear', levels: 0 })).toThrow(
      `Too many keyframes: ${MAX_KEYFRAMES + 1}; the page takes at most ${MAX_KEYFRAMES}.`,
    );
    expect(() => densify('keyframes', { scheme: 'linear', levels: 0 })).toThrow(
      'The keyframes must be a list.',
    );
  });
});

/** n keyframes turning uniformly by `alpha` (radians) an interval about the unit axis u. */
const uniformTurn = (u, alpha, n) =>
  Array.from({ length: n }, (_, k) => ({
    position: [k, 0, 0],
    rotation: phiToR(u.map((c) => c * alpha * k)),
  }));

/**
 * Largest angle, in degrees, between the frames of f and exp(t·alpha·u) at their t, over
 * the frames with t in [from, to].
 */
function uniformDeviationDegrees(f, u, alpha, from = -Infinity, to = Infinity) {
  let worst = 0;
  for (let k = 0; k < f.count; k++) {
    const t = k * f.step;
    if (t < from || t > to) continue;
    const expected = phiToR(u.map((c) => c * alpha * t));
    worst = Math.max(worst, angleBetween(f.rotations[k], expected) / deg);
  }
  return worst;
}

/** A random rotation R_0, then each keyframe turned from the one before by at most maxTurn. */
const chainOfTurns = (maxTurn, { minLength = 3, maxLength = 6 } = {}) =>
  fc
    .tuple(rotationVector(), fc.array(rotationVector(maxTurn), { minLength, maxLength }))
    .map(([start, turns]) => {
      let R = phiToR(start);
      const keyframes = [{ position: [0, 0, 0], rotation: R }];
      turns.forEach((turn, k) => {
        R = multiply(R, phiToR(turn));
        keyframes.push({ position: [k + 1, 0, 0], rotation: R });
      });
      return keyframes;
    });

const turnPerInterval = fc.double({ min: 0, max: 179, minExcluded: true, noNaN: true });

describe('densify with log-exp where keyframes are far apart', () => {
  it('reproduces uniform rotation to 1e-9° on the interior at every turn in (0°, 179°] an interval (property)', () => {
    fc.assert(
      fc.property(unitAxis, turnPerInterval, (u, degrees) => {
        const f = densify(uniformTurn(u, degrees * deg, 8), { scheme: 'log-exp', levels: 3 });
        // The clamped end keyframes bend the path within 2 intervals of each end.
        return uniformDeviationDegrees(f, u, degrees * deg, 2, 5) <= 1e-9;
      }),
      { numRuns: 200 },
    );
  });

  it.each([89, 91, 120, 150, 170, 179, 179.9])(
    'reproduces uniform rotation at %s° an interval about an oblique axis (was 22.5° off above 90°)',
    (degrees) => {
      const u = [1, -2, 3].map((c) => c / Math.sqrt(14));
      const f = densify(uniformTurn(u, degrees * deg, 9), { scheme: 'log-exp', levels: 4 });
      // Measured: at most 1.5e-12° (at 179.9°).
      expect(uniformDeviationDegrees(f, u, degrees * deg, 2, 6)).toBeLessThanOrEqual(1e-9);
    },
  );

  it('reproduces uniform rotation on every frame of a closed loop, n keyframes k/n of a turn apart (property)', () => {
    const loop = fc
      .integer({ min: 3, max: MAX_KEYFRAMES })
      .chain((n) => fc.tuple(fc.constant(n), fc.integer({ min: 1, max: Math.floor((n - 1) / 2) })));
    fc.assert(
      fc.property(unitAxis, loop, (u, [n, k]) => {
        const alpha = (2 * Math.PI * k) / n;
        const f = densify(uniformTurn(u, alpha, n), { scheme: 'log-exp', levels: 2, closed: true });
        return uniformDeviationDegrees(f, u, alpha) <= 1e-9;
      }),
      { numRuns: 40 },
    );
  });

  it('reproduces a closed loop of 23 keyframes 172.2° apart (11/23 of a turn, the nearest to 180° within MAX_KEYFRAMES) to 1e-9°', () => {
    const u = [0.36, 0.48, 0.8];
    const alpha = (2 * Math.PI * 11) / 23;
    const f = densify(uniformTurn(u, alpha, 23), { scheme: 'log-exp', levels: 3, closed: true });
    // Measured with 99 keyframes at 178.2° when the limit allowed them: 4.7e-12°.
    expect(uniformDeviationDegrees(f, u, alpha)).toBeLessThanOrEqual(1e-9);
  });

  it.each([false, true])(
    'agrees with a reference that follows the branch of log(R_iᵀR_{i+2}) by continuation, closed = %s (property)',
    (closed) => {
      fc.assert(
        fc.property(chainOfTurns(179 * deg), (keyframes) => {
          const f = densify(keyframes, { scheme: 'log-exp', levels: 2, closed });
          const ref = logExpReference(
            keyframes.map((k) => k.rotation),
            2,
            closed,
          );
          return worstAngle(f.rotations, ref) < 1e-12;
        }),
        { numRuns: 60 },
      );
    },
  );

  it.each([false, true])(
    'is unchanged by turning every keyframe by G on either side at turns up to 179°, closed = %s (property)',
    (closed) => {
      fc.assert(
        fc.property(chainOfTurns(179 * deg), rotationVector(), (keyframes, g) => {
          const G = phiToR(g);
          const f = densify(keyframes, { scheme: 'log-exp', levels: 3, closed });
          const left = densify(turnAll(keyframes, G, 'left'), { scheme: 'log-exp', levels: 3, closed }); // prettier-ignore
          const right = densify(turnAll(keyframes, G, 'right'), { scheme: 'log-exp', levels: 3, closed }); // prettier-ignore
          return (
            worstAngle(
              left.rotations,
              f.rotations.map((R) => multiply(G, R)),
            ) < 1e-12 &&
            worstAngle(
              right.rotations,
              f.rotations.map((R) => multiply(R, G)),
            ) < 1e-12
          );
        }),
        { numRuns: 60 },
      );
    },
  );

  it.each([false, true])(
    'moves every frame by at most 0.1° when the keyframe at 180° about z turns to 180.1° (0°, 90°, 180°, 270°), closed = %s',
    (closed) => {
      const aboutZ = (angles) =>
        angles.map((a, i) => ({ position: [i, 0, 0], rotation: phiToR([0, 0, a * deg]) }));
      const before = densify(aboutZ([0, 90, 180, 270]), { scheme: 'log-exp', levels: 5, closed });
      const after = densify(aboutZ([0, 90, 180.1, 270]), { scheme: 'log-exp', levels: 5, closed });
      // About one axis log-exp is the 4-point rule on the angle, whose basis function peaks at
      // 1 on its own keyframe: the keyframe itself moves by 0.1°, every other frame by less
      // (measured before the fix: 22.5°).
      const change = before.rotations.map((R, k) => angleBetween(R, after.rotations[k]) / deg);
      expect(Math.max(...change)).toBeLessThanOrEqual(0.1 + 1e-12);
      expectClose(change[64], 0.1, 1e-12);
    },
  );

  it('stays continuous where the nearest-to-L_i + L_{i+1} choice of branch would jump', () => {
    // With 175° about z, then about (0.6, 0, 0.8): the representative of log(R_0ᵀR_2) nearest
    // to L_0 + L_1 jumps from one branch to the other as the second turn passes 160.55°.
    const keyframesFor = (second) => {
      const R1 = phiToR([0, 0, 175 * deg]);
      const R2 = multiply(R1, phiToR([0.6 * second * deg, 0, 0.8 * second * deg]));
      return [phiToR([0, 0, 0]), R1, R2, multiply(R2, phiToR([0.3, 0.2, 0.1]))].map(
        (rotation, i) => ({ position: [i, 0, 0], rotation }),
      );
    };
    const a = densify(keyframesFor(160.5), { scheme: 'log-exp', levels: 4 });
    const b = densify(keyframesFor(160.6), { scheme: 'log-exp', levels: 4 });
    // Measured: 0.08°, for a keyframe turned by 0.1°.
    expect(worstAngle(a.rotations, b.rotations) / deg).toBeLessThan(0.2);
  });

  it('changes every frame by at most 3 times a small turn of one keyframe, at turns up to 175° (property)', () => {
    fc.assert(
      fc.property(
        chainOfTurns(180 * deg - NEAR_HALF_TURN, { minLength: 3, maxLength: 5 }),
        fc.nat(),
        unitAxis,
        fc.boolean(),
        (keyframes, which, u, closed) => {
          const delta = 1e-7;
          const i = which % keyframes.length;
          const moved = keyframes.map((k, j) =>
            j === i ? { ...k, rotation: multiply(k.rotation, phiToR(u.map((c) => c * delta))) } : k,
          );
          const a = densify(keyframes, { scheme: 'log-exp', levels: 3, closed });
          const b = densify(moved, { scheme: 'log-exp', levels: 3, closed });
          return worstAngle(a.rotations, b.rotations) <= 3 * delta;
        },
      ),
      { numRuns: 200 },
    );
  });

  it.each([170, 175, 179, 179.9])(
    'moves no frame by more than a keyframe turn, for two turns about one axis of %s°',
    (degrees) => {
      // Anchored at the midpoint M of R_1 and R_2, the far parent R_3 is 1½ turns from M,
      // below 270°: far from the full turn where the direction of a logarithm is sensitive.
      // (Anchored at R_1, R_1ᵀR_3 lay near a full turn: measured gains 2.0× at 175°, 10.3×
      // at 179°.)
      const turns = [0, 0, degrees, degrees];
      let R = phiToR([0, 0, 0]);
      const keyframes = turns.map((t, i) => {
        R = multiply(R, phiToR([0, t * deg, 0]));
        return { position: [i, 0, 0], rotation: R };
      });
      const delta = 1e-7;
      const moved = keyframes.map((k, j) =>
        j === 3 ? { ...k, rotation: multiply(k.rotation, phiToR([delta, 0, 0])) } : k,
      );
      const a = densify(keyframes, { scheme: 'log-exp', levels: 3 });
      const b = densify(moved, { scheme: 'log-exp', levels: 3 });
      const gain = worstAngle(a.rotations, b.rotations) / delta;
      expect(gain).toBeLessThan(1 + 1e-6);
    },
  );
});

/** n keyframes each turned from the one before by `turn(k)` (a rotation vector). */
const chainOf = (n, turn, start = [0.3, -0.2, 0.5]) => {
  let R = phiToR(start);
  return Array.from({ length: n }, (_, k) => {
    if (k > 0) R = multiply(R, phiToR(turn(k)));
    return { position: [k, Math.sin(k), 0], rotation: R };
  });
};

/** Largest entry difference between densify's rotations and the level-by-level matrix steps. */
const fastPathGap = (keyframes, scheme, levels, closed) =>
  maxAbsDiff(
    densify(keyframes, { scheme, levels, closed }).rotationData,
    matrixLevels(
      keyframes.map((k) => k.rotation),
      scheme,
      levels,
      closed,
    ),
  );

// densify carries φ (φ-schemes) and unit quaternions (relative-rotation schemes) from level to
// level and builds the matrices once; tests/helpers/matrixLevels.js takes each step on the
// matrices, R → φ or R_iᵀR_j → q at every level. They are the same algorithm: the frames agree
// to rounding at the edges of every guarantee.
describe('densify, carrying φ and quaternions from level to level', () => {
  const edgeTurns = EDGE_ANGLES.filter(([, t]) => t < Math.PI);
  const axis = [1, -2, 3].map((c) => c / Math.sqrt(14));
  const cases = edgeTurns.flatMap(([name, theta]) => [
    [`uniform turns of ${name}`, () => axis.map((c) => c * theta)],
    [`turns of ${name} about changing axes`, (k) => [Math.cos(k), Math.sin(k), 0.5].map((c) => (c * theta) / Math.hypot(Math.cos(k), Math.sin(k), 0.5))], // prettier-ignore
  ]);

  it.each(IDS)(
    'agrees with the matrix steps to 1e-12 at tiny turns and turns near π, %s',
    (scheme) => {
      for (const [name, turn] of cases) {
        for (const closed of [false, true]) {
          const gap = fastPathGap(chainOf(6, turn), scheme, 4, closed);
          expect(gap, `${name}, closed = ${closed}`).toBeLessThanOrEqual(1e-12);
        }
      }
    },
  );

  it.each(PHI_SCHEMES)(
    'agrees with the matrix steps where a made φ is just below PRINCIPAL_PHI, just above it and past π, %s',
    (scheme) => {
      // The next level reads a made φ as it is below PRINCIPAL_PHI, and through its matrix above
      // (past π, that is the φ on the other side). Keyframes about z at angles c, a, a, c put
      // |φ| = target at frame 3 of the first level: (18a − 2c)/16 with the 4-point weights,
      // (294a − 38c)/256 with the 6-point ones (its ghosts are 2c − a); the linear rule's
      // midpoints never pass π, so it gets two keyframes just either side of the target.
      const a = Math.PI - 1e-4;
      const targets = [PRINCIPAL_PHI - 1e-9, PRINCIPAL_PHI + 1e-9, Math.PI + 1e-7];
      for (const target of scheme === 'linear' ? targets.slice(0, 2) : targets) {
        const angles =
          scheme === 'linear'
            ? [0, target - 1e-7, target + 1e-7] // midpoints of |φ| ≤ π stay below π
            : scheme === 'four-point'
              ? [9 * a - 8 * target, a, a, 9 * a - 8 * target]
              : [(294 * a - 256 * target) / 38, a, a, (294 * a - 256 * target) / 38];
        const keyframes = angles.map((t, k) => ({ position: [k, 0, 0], rotation: phiToR([0, 0, t]) })); // prettier-ignore
        const R = densify(keyframes, { scheme, levels: 1 }).rotations[3];
        const made = target <= Math.PI ? target : 2 * Math.PI - target;
        expectClose(angleBetween(phiToR([0, 0, 0]), R), made, 1e-12);
        expect(fastPathGap(keyframes, scheme, 3, false), `|φ| = ${target}`).toBeLessThanOrEqual(1e-12); // prettier-ignore
      }
    },
  );

  it.each(IDS)('agrees with the matrix steps at the ends: 2 and 3 keyframes, %s', (scheme) => {
    const turn = (k) => [0.4 * k, -0.7, 1.1];
    expect(fastPathGap(chainOf(2, turn), scheme, 5, false)).toBeLessThanOrEqual(1e-12);
    expect(fastPathGap(chainOf(3, turn), scheme, 5, false)).toBeLessThanOrEqual(1e-12);
    expect(fastPathGap(chainOf(3, turn), scheme, 5, true)).toBeLessThanOrEqual(1e-12);
  });

  it.each(IDS)(
    'agrees with the matrix steps on random keyframes up to 179° apart, open and closed, %s (property)',
    (scheme) => {
      fc.assert(
        fc.property(
          chainOfTurns(179 * deg, { minLength: 2, maxLength: 7 }),
          fc.boolean(),
          (keyframes, closed) => {
            if (closed && keyframes.length < 3) return true;
            return fastPathGap(keyframes, scheme, 3, closed) <= 1e-12;
          },
        ),
        { numRuns: 40 },
      );
    },
  );

  it('agrees with the matrix steps where φ of the frames crosses the half turn (φ-schemes)', () => {
    // About one axis from 100° to 260°: the φ-schemes' frames pass |φ| = π, where RToPhi wraps.
    const about = (degrees) => degrees.map((a, i) => ({ position: [i, 0, 0], rotation: phiToR(axis.map((c) => c * a * deg)) })); // prettier-ignore
    for (const scheme of ['linear', 'four-point', 'six-point']) {
      for (const list of [
        [100, 150, 179.99, 200, 260],
        [0, 120, 180, 240, 300],
      ]) {
        expect(fastPathGap(about(list), scheme, 5, false), `${scheme} ${list}`).toBeLessThanOrEqual(1e-12); // prettier-ignore
      }
    }
  });

  it('agrees with the textbook baseline of bench/baseline.js at moderate turns', () => {
    const keyframes = chainOf(8, (k) => [Math.sin(k), 0.8 * Math.cos(2 * k), 0.3]);
    const rows = keyframes.map((k) => ({ position: k.position, rotation: toRows(k.rotation) }));
    expect(BASELINE_SCHEMES.length).toBeGreaterThanOrEqual(8);
    for (const scheme of BASELINE_SCHEMES) {
      const ours = densify(keyframes, { scheme, levels: 4 });
      const base = densifyBaseline(rows, { scheme, levels: 4 });
      const gap = Math.max(
        ...base.rotations.map((R, k) => maxAbsDiff(ours.rotations[k], fromRows(R))),
      );
      expect(gap, scheme).toBeLessThanOrEqual(1e-12);
    }
  });
});

describe('densify with conversions', () => {
  const keyframes = chainOf(5, (k) => [0.3 * k, -0.7, 1.1 + 0.2 * k]);

  it.each(PHI_SCHEMES)(
    'gives the page’s %s path to rounding with the page’s own conversions',
    (scheme) => {
      for (const closed of [false, true]) {
        const mine = densify(keyframes, { scheme, levels: 4, closed, convert: { phiToR, RToPhi } });
        const page = densify(keyframes, { scheme, levels: 4, closed });
        // densify carries φ from level to level; the conversions re-derive it: 1e-15 apart.
        expect(maxAbsDiff(mine.rotationData, page.rotationData)).toBeLessThan(1e-14);
        expect(Array.from(mine.positionData)).toEqual(Array.from(page.positionData));
      }
    },
  );

  it('calls the list forms once a level, and converts only the inserted frames back', () => {
    const calls = { RToPhiAll: 0, phiToRAll: 0, inserted: 0 };
    const convert = {
      phiToR,
      RToPhi,
      RToPhiAll: (Rs) => (calls.RToPhiAll++, Rs.map((R) => RToPhi(R))),
      phiToRAll: (phis) => (calls.phiToRAll++, (calls.inserted += phis.length), phis.map((p) => phiToR(p))), // prettier-ignore
    };
    const frames = densify(keyframes, { scheme: 'four-point', levels: 3, convert });
    expect(calls).toEqual({ RToPhiAll: 3, phiToRAll: 3, inserted: frames.count - keyframes.length }); // prettier-ignore
  });

  it('refuses conversions for a scheme that does not average φ, and with keep', () => {
    const convert = { phiToR, RToPhi };
    expect(() => densify(keyframes, { scheme: 'slerp', levels: 1, convert })).toThrow(/φ-schemes/);
    expect(() => densify(keyframes, { scheme: 'linear', levels: 1, convert, keep: true })).toThrow(
      /without keep/,
    );
  });
});
