import { describe, expect, it } from 'vitest';
import {
  fromAxisAngleDegrees,
  toAxisAngleDegrees,
  validateKeyframe,
  validateKeyframes,
} from '../../src/state/keyframes.js';
import { phiToR } from '../../src/math/rotation.js';
import { MAX_KEYFRAMES, ROTATION_TOLERANCE } from '../../src/math/limits.js';
import { InputError } from '../../src/state/messages.js';
import { refusalOf } from './refusal.js';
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
    expect(() => validateKeyframes([kf(0)])).toThrow(/At least 2 keyframes are needed, not 1\./);
  });

  it('names the keyframe whose position is not finite', () => {
    expect(() => validateKeyframes([kf(0), { position: [0, NaN, 0], rotation: I }])).toThrow(
      /^Keyframe 2: the position, entry 2, is not a finite number \(NaN\)\.$/,
    );
  });

  it('refuses a matrix that is not a rotation', () => {
    const scaled = I.map((x) => 2 * x);
    expect(() => validateKeyframes([kf(0), { position: [0, 0, 0], rotation: scaled }])).toThrow(
      /Keyframe 2: the matrix is not a rotation \(det R = 8\.00000/,
    );
  });

  it('refuses positions far outside the scene', () => {
    expect(() => validateKeyframe({ position: [1e6, 0, 0], rotation: I })).toThrow(
      /The keyframe: the position is too far away \(beyond ±50 on an axis/,
    );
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

describe('validateKeyframes on input from outside', () => {
  const rotZ = (a) => [Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a), 0, 0, 0, 1];
  const list = () => [
    { position: [0, 0, 0], rotation: rotZ(0.1) },
    { position: [1, 2, 3], rotation: rotZ(2.9) },
    { position: [-1, 0.5, 1e-9], rotation: rotZ(Math.PI) },
  ];
  it('accepts a rotation written as three rows and stores it column-major', () => {
    const R = rotZ(0.3);
    const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => R[c * 3 + r]));
    const out = validateKeyframes([{ position: [0, 0, 0], rotation: rows }, list()[1]]);
    expect(out[0].rotation).toEqual(R);
  });

  it('accepts exactly MAX_KEYFRAMES and refuses one more', () => {
    const many = Array.from({ length: MAX_KEYFRAMES + 1 }, () => list()[0]);
    expect(validateKeyframes(many.slice(1))).toHaveLength(MAX_KEYFRAMES);
    expect(refusalOf(() => validateKeyframes(many))).toBe(
      `Too many keyframes: ${MAX_KEYFRAMES + 1}; the page takes at most ${MAX_KEYFRAMES}.`,
    );
  });

  it('refuses wrong shapes, naming the keyframe and the part', () => {
    const k = list();
    k[1].position = [1, 2];
    expect(refusalOf(() => validateKeyframes(k))).toBe(
      'Keyframe 2: the position must have 3 numbers, not 2.',
    );
    const r = list();
    r[2].rotation = r[2].rotation.slice(0, 8);
    expect(refusalOf(() => validateKeyframes(r))).toBe(
      'Keyframe 3: the rotation must have 9 numbers, not 8.',
    );
    expect(refusalOf(() => validateKeyframes('abc'))).toBe('The keyframes must be a list.');
    expect(refusalOf(() => validateKeyframes([1, 2]))).toBe(
      'Keyframe 1 must be an object with a position and a rotation.',
    );
  });

  it('refuses a list with holes and things that only look like lists, naming the place', () => {
    const [a, b, c] = list();
    // eslint-disable-next-line no-sparse-arrays
    expect(refusalOf(() => validateKeyframes([, b]))).toBe(
      'Keyframe 1 is missing: the list has an empty place there (as in [, keyframe]).',
    );
    const gap = [a, b, c];
    delete gap[1];
    expect(refusalOf(() => validateKeyframes(gap))).toMatch(/^Keyframe 2 is missing/);
    expect(refusalOf(() => validateKeyframes(new Array(3)))).toMatch(/^Keyframe 1 is missing/);
    expect(refusalOf(() => validateKeyframes({ length: 2, 0: a, 1: b }))).toBe(
      'The keyframes must be a list.',
    );
    // eslint-disable-next-line no-sparse-arrays
    expect(refusalOf(() => validateKeyframes([a, { position: [1, , 3], rotation: I }]))).toBe(
      'Keyframe 2: the position, entry 2, is not a number.',
    );
  });

  it('refuses NaN, infinities, strings and null among the numbers', () => {
    const cases = [
      [(k) => (k[0].position = [0, NaN, 0]), 'Keyframe 1: the position, entry 2, is not a finite number (NaN).'], // prettier-ignore
      [(k) => (k[0].rotation = [...k[0].rotation.slice(0, 8), Infinity]), 'Keyframe 1: the rotation, entry 9, is not a finite number (Infinity).'], // prettier-ignore
      [(k) => (k[1].position = [0, '1', 0]), 'Keyframe 2: the position, entry 2, is not a number.'], // prettier-ignore
      [(k) => (k[1].position = [0, null, 0]), 'Keyframe 2: the position, entry 2, is not a number.'], // prettier-ignore
    ];
    for (const [spoil, message] of cases) {
      const k = list();
      spoil(k);
      expect(refusalOf(() => validateKeyframes(k))).toBe(message);
    }
  });

  it('refuses a matrix that is not a rotation: scaled, sheared, reflected', () => {
    const k = list();
    k[0].rotation = rotZ(0.1).map((x) => 0.9 * x);
    expect(refusalOf(() => validateKeyframes(k))).toMatch(
      /^Keyframe 1: the matrix is not a rotation \(det R = 0\.729/,
    );
    k[0].rotation = [-1, 0, 0, 0, 1, 0, 0, 0, 1];
    expect(refusalOf(() => validateKeyframes(k))).toMatch(/det R = -1\.0/);
    k[0].rotation = [1, 0, 0, 0.2, 1, 0, 0, 0, 1];
    expect(refusalOf(() => validateKeyframes(k))).toMatch(/^Keyframe 1: the matrix is not a/);
  });

  it('accepts rotations rounded to about seven digits, at the edge of ROTATION_TOLERANCE', () => {
    const k = list();
    k[1].rotation = k[1].rotation.map((x) => Math.round(x * 1e7) / 1e7);
    expect(() => validateKeyframes(k)).not.toThrow();
    k[1].rotation = rotZ(2.9).map((x, i) => (i === 0 ? x * (1 + 10 * ROTATION_TOLERANCE) : x));
    expect(() => validateKeyframes(k)).toThrow(InputError);
  });
});
