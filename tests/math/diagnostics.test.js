import { describe, expect, it } from 'vitest';
import { diagnose, keyframeDetours, NEAR_HALF_TURN } from '../../src/math/diagnostics.js';
import { densify } from '../../src/math/path.js';
import { det, phiToR } from '../../src/math/rotation.js';
import { findPreset } from '../../src/state/presets.js';
import { expectClose } from '../helpers/close.js';

const deg = Math.PI / 180;
const aboutZ = (angles) =>
  angles.map((a, i) => ({ position: [i, 0, 0], rotation: phiToR([0, 0, a * deg]) }));

describe('diagnose', () => {
  it('finds no defect in a path of rotations: det 1, singular values 1', () => {
    const d = diagnose(densify(aboutZ([0, 40, 80, 120]), { scheme: 'four-point', levels: 3 }));
    expect(d.worst.detDeviation).toBeLessThan(1e-15);
    expect(d.worst.sigmaMin).toBe(1);
    expect(d.worst.sigmaMax).toBe(1);
    expect(d.crossings).toEqual([]);
  });

  it('measures the angular speed per keyframe interval: 40° for steps of 40°', () => {
    const d = diagnose(densify(aboutZ([0, 40, 80, 120]), { scheme: 'slerp', levels: 2 }));
    expect(d.angularSpeed).toHaveLength(12);
    for (const s of d.angularSpeed) expectClose(s, 40 * deg, 1e-13);
    expectClose(
      d.speedT,
      Array.from({ length: 12 }, (_, i) => (i + 0.5) / 4),
      0,
    );
  });

  it('reports the shrinking of direct-R: det, singular values and ‖RᵀR − I‖', () => {
    const frames = densify(aboutZ([0, 90, 180, 270]), { scheme: 'direct-r', levels: 1 });
    const d = diagnose(frames);
    // Between 90° and 180° about z, with neighbours 0° and 270°: cos averages to
    // (−1 + 0 − 9 − 0)/16 and sin to (0 + 9 + 0 + 1)/16, so the x-y block is a rotation by
    // 135° scaled by (10/16)·√2 = 0.884, and det = 0.78125 (the z entry stays 1).
    expectClose(d.sigmaMin[3], (10 / 16) * Math.SQRT2, 1e-15);
    expectClose(d.det[3], det(frames.rotations[3]), 0);
    expectClose(d.det[3], 0.78125, 1e-15);
    expectClose(d.sigmaMax[3], 1, 1e-15);
    expectClose(d.theta[3], 135 * deg, 1e-14);
    expect(d.worst.sigmaMin).toBe(Math.min(...d.sigmaMin));
    expect(d.worst.orthogonality).toBeGreaterThan(0.1);
  });

  it('marks where phi jumps across theta = pi: slerp from 170° to 190° crosses once', () => {
    const d = diagnose(densify(aboutZ([170, 190]), { scheme: 'slerp', levels: 3 }));
    expect(d.crossings).toEqual([{ index: 3, t: 0.4375 }]);
    expectClose(d.theta[4], Math.PI, 1e-15);
    expectClose(d.distanceToPi[4], 0, 1e-15);
  });

  it('shows the long way of the phi-schemes as a spike in angular speed, with no crossing', () => {
    const d = diagnose(densify(aboutZ([150, 170, 190, 210]), { scheme: 'four-point', levels: 3 }));
    expect(d.crossings).toEqual([]);
    expect(Math.max(...d.angularSpeed)).toBeGreaterThan(10 * 20 * deg);
  });
});

describe('keyframeDetours', () => {
  it('flags 170° to 190° about z as the long way for phi, and 10° steps as not', () => {
    const detours = keyframeDetours(aboutZ([160, 170, 190]).map((k) => k.rotation));
    expect(detours.map((d) => d.longWay)).toEqual([false, true]);
    expectClose(detours[1].angle, 20 * deg, 1e-14);
    expectClose(detours[1].phiDistance, 340 * deg, 1e-14);
  });

  it('covers the pair from the last keyframe back to the first of a closed path, as unrolled', () => {
    const rotations = aboutZ([0, 100, 150, 190]).map((k) => k.rotation);
    const closed = keyframeDetours(rotations, { closed: true });
    expect(closed).toHaveLength(4);
    expect(closed).toEqual(keyframeDetours([...rotations, rotations[0]]));
    // 190° back to 0° is a turn of 170°, seen by φ as −170° to 0°: the short way.
    expectClose(closed[3].angle, 170 * deg, 1e-13);
    expect(closed.map((d) => d.longWay)).toEqual([false, false, true, false]);
  });
});

/** The frames of a closed path listed as the open path of the same loop, unrolled. */
const unrolled = (frames) => ({
  rotations: [...frames.rotations, frames.rotations[0]],
  step: frames.step,
});

describe('diagnose on closed paths', () => {
  it('gives a closed path of 4 keyframes 32 speed samples for its 32 intervals at 3 levels', () => {
    const frames = densify(aboutZ([0, 40, 80, 120]), { scheme: 'slerp', levels: 3, closed: true });
    const d = diagnose(frames);
    expect(d.closed).toBe(true);
    expect(d.count).toBe(32);
    expect(d.angularSpeed).toHaveLength(32);
    expectClose(d.speedT[31], 31.5 / 8, 0);
    // The closing interval turns back by 120°, 8 steps of 15°.
    expectClose(d.angularSpeed[31], 120 * deg, 1e-13);
  });

  it.each(['linear', 'four-point', 'direct-r', 'slerp', 'log-exp'])(
    'agrees with the same loop unrolled, for %s',
    (scheme) => {
      const keyframes = aboutZ([100, 150, 190, 250]).map((k, i) => ({
        ...k,
        rotation: i === 1 ? phiToR([0.4, -0.3, 150 * deg]) : k.rotation,
      }));
      const frames = densify(keyframes, { scheme, levels: 3, closed: true });
      const closed = diagnose(frames);
      const open = diagnose(unrolled(frames));
      expect(Array.from(closed.angularSpeed)).toEqual(Array.from(open.angularSpeed));
      expect(Array.from(closed.speedT)).toEqual(Array.from(open.speedT));
      expect(closed.crossings).toEqual(open.crossings);
      expect(closed.nearHalfTurns).toEqual(open.nearHalfTurns);
      for (const key of ['t', 'det', 'theta', 'sigmaMin', 'sigmaMax', 'orthogonality']) {
        expect(Array.from(closed[key])).toEqual(Array.from(open[key]).slice(0, closed.count));
      }
    },
  );

  it('marks the θ = π crossing on the closing interval (from 260° back to 100° through 180°)', () => {
    const frames = densify(aboutZ([100, 140, 190, 230, 260]), {
      scheme: 'slerp',
      levels: 2,
      closed: true,
    });
    const d = diagnose(frames);
    // Slerp crosses θ = π from 140° to 190° (interval 1) and again on the way back from 260°
    // to 100° (interval 4, frames 16 … 19 and back to frame 0).
    expect(d.crossings.map((c) => Math.floor(c.t))).toEqual([1, 4]);
    expect(d.crossings[1].index).toBeGreaterThanOrEqual(16);
  });
});

describe('nearHalfTurns', () => {
  it('flags keyframe intervals within 5° of a half turn, and no others', () => {
    const frames = densify(aboutZ([0, 176, 180, 356]), { scheme: 'slerp', levels: 2 });
    const d = diagnose(frames);
    expect(d.nearHalfTurns.map((b) => [b.index, b.t0, b.t1])).toEqual([
      [0, 0, 1],
      [2, 2, 3],
    ]);
    expectClose(d.nearHalfTurns[0].angle, 176 * deg, 1e-13);
  });

  it('flags a turn of 175° + ε and not one of 175° − ε (π − NEAR_HALF_TURN)', () => {
    const edge = Math.PI - NEAR_HALF_TURN;
    expectClose(edge, 175 * deg, 1e-15);
    const turn = (theta) => [phiToR([0, 0, 0]), phiToR([0, 0, theta])];
    expect(keyframeDetours(turn(edge + 1e-9))[0].nearHalfTurn).toBe(true);
    expect(keyframeDetours(turn(edge - 1e-9))[0].nearHalfTurn).toBe(false);
  });

  it('flags the closing interval of a closed path', () => {
    const frames = densify(aboutZ([0, 60, 120, 182]), { scheme: 'log-exp', levels: 1, closed: true }); // prettier-ignore
    expect(diagnose(frames).nearHalfTurns.map((b) => [b.index, b.t0, b.t1])).toEqual([[3, 3, 4]]);
  });

  it('flags the 178.3° turn of the "Large turns" preset', () => {
    const rotations = findPreset('large-turns')
      .keyframes()
      .map((k) => k.rotation);
    const flagged = keyframeDetours(rotations).filter((d) => d.nearHalfTurn);
    expect(flagged.map((d) => d.index)).toEqual([1]);
    expectClose(flagged[0].angle / deg, 178.27, 0.01);
  });
});
