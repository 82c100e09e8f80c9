import { describe, expect, it } from 'vitest';
import { densify } from '../../src/math/path.js';
import { phiToR, RToPhi } from '../../src/math/rotation.js';
import { packFrames, unpackFrames } from '../../src/selfcheck/frames.js';
import { densifyWith, largestDeviation } from '../../src/selfcheck/studentPath.js';
import { studentFrom } from './compileStudent.js';
import { CORRECT, NAIVE, TRANSPOSED } from './students.js';

const keyframes = [
  { position: [0, 0, 0], rotation: phiToR([0, 0, 0]) },
  { position: [3, 1, 0], rotation: phiToR([0, 2.9, 0]) },
  { position: [5, -1, 2], rotation: phiToR([1.5, 0.3, -1]) },
  { position: [2, 4, -3], rotation: phiToR([-0.2, 0.1, 3.1]) },
];

describe('densifyWith', () => {
  it.each(['linear', 'four-point'])(
    'with the page’s functions gives the page’s %s path to rounding',
    (scheme) => {
      for (const closed of [false, true]) {
        const mine = densifyWith(keyframes, { scheme, levels: 4, closed }, { phiToR, RToPhi });
        const page = densify(keyframes, { scheme, levels: 4, closed });
        expect(mine.rotations.length).toBe(page.count);
        // densify keeps each frame's φ from level to level instead of converting R → φ again
        // (the same φ to rounding, src/math/path.js): measured 1.2e-15 at most here.
        expect(largestDeviation(mine, page).deviation).toBeLessThan(1e-14);
      }
    },
  );

  it('with a careful student’s functions stays within 1e-12 of the page’s 4-point path', () => {
    const mine = densifyWith(keyframes, { scheme: 'four-point', levels: 6 }, studentFrom(CORRECT));
    const page = densify(keyframes, { scheme: 'four-point', levels: 6 });
    expect(largestDeviation(mine, page).deviation).toBeLessThan(1e-12);
  });

  it('shows a wrong phiToR as a large deviation at an inserted frame', () => {
    const mine = densifyWith(keyframes, { scheme: 'linear', levels: 3 }, studentFrom(TRANSPOSED));
    const page = densify(keyframes, { scheme: 'linear', levels: 3 });
    const { deviation, frame } = largestDeviation(mine, page);
    expect(deviation).toBeGreaterThan(0.1);
    expect(frame % 8).not.toBe(0);
  });

  it('keeps the keyframes at indices k·2^levels', () => {
    const mine = densifyWith(keyframes, { scheme: 'four-point', levels: 3 }, studentFrom(NAIVE));
    keyframes.forEach((k, i) => {
      expect(Array.from(mine.rotations[8 * i])).toEqual(Array.from(k.rotation));
      expect(Array.from(mine.positions[8 * i])).toEqual(k.position);
    });
  });

  it('refuses the schemes that do not use phiToR and RTophi', () => {
    expect(() =>
      densifyWith(keyframes, { scheme: 'slerp', levels: 1 }, { phiToR, RToPhi }),
    ).toThrow(/"slerp" cannot run on your functions/);
  });
});

describe('packFrames and unpackFrames', () => {
  it('round-trip the frames exactly', () => {
    const frames = densifyWith(keyframes, { scheme: 'linear', levels: 2 }, { phiToR, RToPhi });
    const back = unpackFrames(packFrames(frames));
    expect(back.positions.length).toBe(13);
    expect(largestDeviation(back, frames).deviation).toBe(0);
  });

  it('refuse a NaN or a size that does not match the count', () => {
    const packed = packFrames({ positions: [[0, 0, 0]], rotations: [phiToR([0, 0, 0])] });
    expect(() => unpackFrames({ ...packed, count: 2 })).toThrow(/expected 6 position numbers/);
    packed.rotations[4] = NaN;
    expect(() => unpackFrames(packed)).toThrow(/non-finite number at 4/);
  });
});
