import { describe, expect, it } from 'vitest';
import {
  fromAxisAngleDegrees,
  toAxisAngleDegrees,
  validateKeyframe,
  validateKeyframes,
} from '../../src/state/keyframes.js';
import { phiToR } from '../../src/math/rotation.js';
import { expectClose } from '../helpers/close.js';

const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const kf = (x) => ({ position: [x, 0, 0], rotation: I });

describe('validateKeyframes', () => {
  it('returns plain copies that do not share arrays with the input', () => {
    const input = [kf(0), kf(1)];
    const out = validateKeyframes(input);
    expect(out).toEqual([
      { position: [0, 0, 0], rotation: I },
      { position: [1, 0, 0], rotation: I },
    ]);
    expect(out[0].position).not.toBe(input[0].position);
  });

  it('refuses fewer than two keyframes with a message', () => {
    expect(() => validateKeyframes([kf(0)])).toThrow(/at least 2 keyframes/);
  });

  it('names the keyframe whose position is not finite', () => {
    expect(() => validateKeyframes([kf(0), { position: [0, NaN, 0], rotation: I }])).toThrow(
      /keyframe 2: position/,
    );
  });

  it('refuses a matrix that is not a rotation', () => {
    const scaled = I.map((x) => 2 * x);
    expect(() => validateKeyframes([kf(0), { position: [0, 0, 0], rotation: scaled }])).toThrow(
      /keyframe 2: rotation is not a rotation/,
    );
  });

  it('refuses positions far outside the scene', () => {
    expect(() => validateKeyframe({ position: [1e6, 0, 0], rotation: I })).toThrow(/within ±50/);
  });

  it('accepts phi in place of a rotation and converts it', () => {
    const out = validateKeyframe({ position: [0, 0, 0], phi: [0, 0, Math.PI / 2] });
    expectClose(out.rotation, phiToR([0, 0, Math.PI / 2]), 1e-15);
  });
});

describe('toAxisAngleDegrees', () => {
  it('reads 90 degrees about z back from its matrix', () => {
    const { axis, angle } = toAxisAngleDegrees(phiToR([0, 0, Math.PI / 2]));
    expectClose(axis, [0, 0, 1], 1e-15);
    expectClose(angle, 90, 1e-12);
  });

  it('reports the identity as 0 degrees about z', () => {
    expect(toAxisAngleDegrees(I)).toEqual({ axis: [0, 0, 1], angle: 0 });
  });
});

describe('fromAxisAngleDegrees', () => {
  it('normalises the axis', () => {
    expectClose(fromAxisAngleDegrees([0, 0, 5], 90), phiToR([0, 0, Math.PI / 2]), 1e-15);
  });

  it('round-trips through toAxisAngleDegrees for an oblique axis', () => {
    const u = [1 / Math.sqrt(14), -2 / Math.sqrt(14), 3 / Math.sqrt(14)];
    const { axis, angle } = toAxisAngleDegrees(fromAxisAngleDegrees(u, 137));
    expectClose(axis, u, 1e-14);
    expectClose(angle, 137, 1e-12);
  });

  it('refuses a zero axis and a non-finite angle', () => {
    expect(() => fromAxisAngleDegrees([0, 0, 0], 30)).toThrow(/axis must not be zero/);
    expect(() => fromAxisAngleDegrees([1, 0, 0], NaN)).toThrow(/finite number of degrees/);
  });
});
