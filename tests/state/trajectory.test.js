import { describe, expect, it } from 'vitest';
import { MAX_KEYFRAMES } from '../../src/math/limits.js';
import { densify } from '../../src/math/path.js';
import { phiToR } from '../../src/math/rotation.js';
import {
  framesToTrajectoryCsv,
  framesToTum,
  frameTimes,
  keyframesFromTrajectory,
  ordinal,
  parseTrajectory,
  quaternionXYZW,
  readTrajectoryKeyframes,
  rotationOfXYZW,
  SLICE_ROWS,
  fitToScene,
  normTolerance,
  strideToFit,
  trajectorySteps,
} from '../../src/state/trajectory.js';
import { expectClose } from '../helpers/close.js';
import { defaultKeyframes } from '../helpers/app.js';

/** Throws unless `fn` throws an InputError whose message matches `pattern`. */
function expectRefusal(fn, pattern) {
  let error = null;
  try {
    fn();
  } catch (err) {
    error = err;
  }
  expect(error?.name).toBe('InputError');
  expect(error.message).toMatch(pattern);
}

const keyframes = defaultKeyframes();
const frames = densify(keyframes, { scheme: 'four-point', levels: 4 });

describe('quaternionXYZW', () => {
  it('puts w last: the identity is [0, 0, 0, 1]', () => {
    expect(quaternionXYZW(phiToR([0, 0, 0]))).toEqual([0, 0, 0, 1]);
  });
  it('gives sin(θ/2)·u in x, y, z and cos(θ/2) in w (a quarter turn about z)', () => {
    expectClose(quaternionXYZW(phiToR([0, 0, Math.PI / 2])), [0, 0, Math.SQRT1_2, Math.SQRT1_2], 1e-15); // prettier-ignore
  });
  it('is inverted by rotationOfXYZW to 1e-15, also at a half turn', () => {
    for (const phi of [
      [0.3, -1.2, 0.7],
      [Math.PI, 0, 0],
      [0, 1e-12, 0],
      [1, 2, 2],
    ]) {
      const R = phiToR(phi);
      expectClose(rotationOfXYZW(quaternionXYZW(R)), R, 1e-15);
    }
  });
});

describe('frameTimes', () => {
  it('counts seconds at the page speed: 2^levels frames an interval, `speed` intervals a second', () => {
    const t = frameTimes(frames, 0.5);
    expect(t[0]).toBe(0);
    expect(t[16]).toBe(2);
    expect(t.at(-1)).toBe(6);
  });
});

describe('framesToTum', () => {
  const text = framesToTum(frames, { speed: 0.5, levels: 4, scheme: 'four-point' });
  const lines = text.trim().split('\n');
  it('writes one line of 8 values per frame after # comments', () => {
    const data = lines.filter((l) => !l.startsWith('#'));
    expect(data).toHaveLength(frames.positions.length);
    expect(data.every((l) => l.split(' ').length === 8)).toBe(true);
  });
  it('says every how many rows a keyframe is', () => {
    expect(lines).toContain('# keyframe every 16 rows');
  });
  it('writes t, the position, then qx qy qz qw of each frame', () => {
    const values = lines
      .filter((l) => !l.startsWith('#'))[20]
      .split(' ')
      .map(Number);
    expect(values[0]).toBe(40 / 16);
    expect(values.slice(1, 4)).toEqual(Array.from(frames.positions[20]));
    expect(values.slice(4)).toEqual(quaternionXYZW(frames.rotations[20]));
  });
});

describe('TUM export then import', () => {
  it('gives the keyframes back to 1e-12 from every 2^levels-th row', () => {
    const text = framesToTum(frames, { speed: 0.5, levels: 4 });
    const read = readTrajectoryKeyframes(text, 'The file');
    expect('tooMany' in read && read.tooMany.stride).toBe(16);
    const back = keyframesFromTrajectory(read.trajectory, 16);
    expect(back).toHaveLength(keyframes.length);
    back.forEach((kf, i) => {
      expectClose(kf.position, keyframes[i].position, 1e-12);
      expectClose(kf.rotation, keyframes[i].rotation, 1e-12);
    });
  });
  it('imports every row when there are at most MAX_KEYFRAMES (levels 0: the keyframes)', () => {
    const flat = densify(keyframes, { scheme: 'four-point', levels: 0 });
    const read = readTrajectoryKeyframes(framesToTum(flat, { speed: 1, levels: 0 }));
    expect('keyframes' in read).toBe(true);
    if (!('keyframes' in read)) return;
    read.keyframes.forEach((kf, i) => expectClose(kf.rotation, keyframes[i].rotation, 1e-12));
  });
  it('keeps a half turn a half turn', () => {
    const half = [
      { position: [0, 0, 0], rotation: Array.from(phiToR([Math.PI, 0, 0])) },
      { position: [1, 0, 0], rotation: Array.from(phiToR([0, 0, Math.PI])) },
    ];
    const flat = densify(half, { scheme: 'linear', levels: 0 });
    const read = readTrajectoryKeyframes(framesToTum(flat, { speed: 1, levels: 0 }));
    if (!('keyframes' in read)) throw new Error('expected keyframes');
    read.keyframes.forEach((kf, i) => expectClose(kf.rotation, half[i].rotation, 1e-15));
  });
});

describe('CSV export then import', () => {
  const text = framesToTrajectoryCsv(frames, { speed: 2 });
  it('starts with the header t,tx,ty,tz,qx,qy,qz,qw', () => {
    expect(text.split('\n')[0]).toBe('t,tx,ty,tz,qx,qy,qz,qw');
  });
  it('reads back every frame to 1e-12, with line numbers counting the header', () => {
    const read = parseTrajectory(text);
    expect(read.format).toBe('csv');
    expect(read.rows).toHaveLength(frames.positions.length);
    expect(read.rows[0].line).toBe(2);
    expect(read.rows[5].t).toBe(5 / 16 / 2);
    read.rows.forEach((row, i) => {
      expectClose(rotationOfXYZW(row.quaternion), frames.rotations[i], 1e-12);
      expectClose(row.position, frames.positions[i], 0);
    });
  });
  it('offers the smallest stride that fits when the file names none', () => {
    const read = readTrajectoryKeyframes(text);
    expect('tooMany' in read && read.tooMany).toMatchObject({ rows: 49, stride: 2, count: 25 });
  });
});

describe('parseTrajectory', () => {
  const q = '0 0 0 1';
  it('accepts # comments, blank lines and Windows line ends', () => {
    const read = parseTrajectory(
      `# a comment\r\n\r\n0 1 2 3 ${q}\r\n  \r\n# more\r\n1 4 5 6 ${q}\r\n`,
    );
    expect(read.format).toBe('tum');
    expect(read.rows.map((r) => r.line)).toEqual([3, 6]);
    expect(read.rows[1].position).toEqual([4, 5, 6]);
  });
  it('accepts tabs and repeated spaces between TUM values', () => {
    expect(parseTrajectory(`0\t1  2 3\t0 0 0 1`).rows[0].position).toEqual([1, 2, 3]);
  });
  it('names the line and the count for a wrong number of columns', () => {
    expectRefusal(() => parseTrajectory(`0 0 0 0 ${q}\n1 0 0 ${q}\n`, 'The file “a.txt”'), /^The file “a\.txt”, line 2 has 7 values, not 8/); // prettier-ignore
    expectRefusal(() => parseTrajectory('t,tx,ty,tz,qx,qy,qz,qw\n0,0,0,0,0,0,0,1,5\n'), /line 2 has 9 values, not 8/); // prettier-ignore
  });
  it('names the line and column of NaN, words and empty CSV cells', () => {
    expectRefusal(() => parseTrajectory(`0 0 0 0 ${q}\n1 NaN 0 0 ${q}`), /line 2: the tx value “NaN” is not a number/); // prettier-ignore
    expectRefusal(() => parseTrajectory(`0 0 0 0 0 0 0 one`), /line 1: the qw value “one” is not a number/); // prettier-ignore
    expectRefusal(() => parseTrajectory('t,tx,ty,tz,qx,qy,qz,qw\n0,0,,0,0,0,0,1'), /line 2: the ty value “” is not a number/); // prettier-ignore
    expectRefusal(
      () => parseTrajectory('0x10 0 0 0 0 0 0 1'),
      /the t value “0x10” is not a number/,
    );
    expectRefusal(() => parseTrajectory('1e999 0 0 0 0 0 0 1'), /the t value “1e999” is too large/);
  });
  it('refuses a quaternion whose length is off by more than 1e-6, and renormalises below', () => {
    expectRefusal(() => parseTrajectory('0 0 0 0 0 0 0 1.0000011'), /line 1: the quaternion .* has length 1\.0000011, not 1/); // prettier-ignore
    expectRefusal(() => parseTrajectory('0 0 0 0 0 0 0 0'), /has length 0\.0000000, not 1/);
    const read = parseTrajectory('0 0 0 0 0 0 0.6 0.8000009');
    const [x, y, z, w] = read.rows[0].quaternion;
    expect(Math.hypot(x, y, z, w)).toBeCloseTo(1, 15);
    expectClose(read.rows[0].quaternion, [0, 0, 0.6 / 1.00000072, 0.8000009 / 1.00000072], 1e-12);
  });
  it('refuses positions outside the scene, naming the line', () => {
    expectRefusal(() => parseTrajectory(`0 0 0 0 ${q}\n1 0 51 0 ${q}`), /line 2: the position is too far away/); // prettier-ignore
  });
  it('refuses a CSV file without its header, and a file with no poses', () => {
    expectRefusal(() => parseTrajectory('0,0,0,0,0,0,0,1\n'), /line 1: a CSV trajectory starts with the header t,tx,ty,tz,qx,qy,qz,qw/); // prettier-ignore
    expectRefusal(() => parseTrajectory('# only a comment\n\n'), /has no poses/);
    expectRefusal(() => parseTrajectory('  \n'), /is empty/);
  });
});

describe('strideToFit', () => {
  it('takes the file’s keyframe stride when it fits, else the smallest that does', () => {
    expect(strideToFit(81, 16)).toBe(16);
    expect(strideToFit(81, null)).toBe(3);
    expect(strideToFit(1000, 2)).toBe(Math.ceil(1000 / MAX_KEYFRAMES));
    expect(strideToFit(MAX_KEYFRAMES + 1, null)).toBe(2);
  });
  it('never takes a file’s stride that leaves fewer than 2 (or `least`) rows', () => {
    expect(strideToFit(100, 256)).toBe(4);
    expect(strideToFit(100, 50)).toBe(50);
    expect(strideToFit(100, 50, MAX_KEYFRAMES, 3)).toBe(4);
    expect(strideToFit(100, 1e300)).toBe(4);
  });
});

describe('a binary file given as a trajectory', () => {
  it('is refused as not text when it holds NUL bytes, and never quoted with raw control characters', () => {
    expectRefusal(() => parseTrajectory('\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR', 'The file “x.csv”'), /^The file “x\.csv” is not a text file \(it holds binary data\)/); // prettier-ignore
    let message = '';
    try {
      parseTrajectory('t,tx,ty,tz,qx,qy,qz,qw\n\x1b[2J,\x07,0,0,0,0,0,1');
    } catch (err) {
      message = err.message;
    }
    expect(message).toBe('The file, line 2: the t value “\\x1b[2J” is not a number.');
    expect(/\p{Cc}/u.test(message)).toBe(false);
  });
});

describe('normTolerance', () => {
  it('is 10⁻ᵈ for four numbers of d decimals, and whole numbers count as exact', () => {
    expect(normTolerance([4, 4, 4, 4])).toBeCloseTo(1e-4, 18);
    expect(normTolerance([null, null, null, 7])).toBe(1e-6);
    expect(normTolerance([null, null, null, null])).toBe(1e-6);
  });
  it('accepts a 4-decimal quaternion off by 10⁻⁴ exactly and refuses one off by 2·10⁻⁴', () => {
    const read = parseTrajectory('0 0 0 0 1.0001 0.0000 0.0000 0.0000');
    expect(read.renormalised.decimals).toBe(4);
    expect(Math.abs(read.renormalised.most - 1e-4)).toBeLessThan(1e-12);
    expectRefusal(() => parseTrajectory('0 0 0 0 1.0002 0.0000 0.0000 0.0000'), /has length 1\.0002000, not 1 \(within 0\.0001, what its written decimals allow\)/); // prettier-ignore
    expectRefusal(() => parseTrajectory('0 0 0 0 0.5001 0.5001 0.5001 0.5001'), /has length 1\.0002000/); // prettier-ignore
  });
  it('allows at most 10⁻² whatever the decimals, so that a zero or far-off quaternion is refused', () => {
    expect(normTolerance([0, 0, 0, 0])).toBe(1e-2);
    expect(normTolerance([-8, null, null, null])).toBe(1e-2);
    // 0.0e1 has no decimal: without the cap a zero quaternion passed and became NaN rotations.
    expectRefusal(() => parseTrajectory('0 0 0 0 0.0e1 0.0e1 0.0e1 0.0e1\n1 1 0 0 0 0 0 1'), /has length 0\.0000000, not 1 \(within 0\.01, what its written decimals allow\)/); // prettier-ignore
    expectRefusal(() => parseTrajectory('0 0 0 0 0.0e9 0 0 5\n1 1 0 0 0 0 0 1'), /has length 5\.0000000, not 1 \(within 0\.01/); // prettier-ignore
    expectRefusal(() => parseTrajectory('0 0 0 0 0.5 0.5 0.5 0.6\n1 1 0 0 0 0 0 1'), /has length 1\.0535654/); // prettier-ignore
    expect(parseTrajectory('0 0 0 0 0.00 0.00 0.00 1.01').renormalised.decimals).toBe(2);
  });
  it('says nothing was renormalised for quaternions within 10⁻⁶', () => {
    expect(parseTrajectory('0 0 0 0 0 0 0.6 0.8000001').renormalised).toBe(null);
  });
});

describe('trajectorySteps', () => {
  it('pauses after every SLICE_ROWS lines: 124 times for 250,000 rows', () => {
    const text = '0 0 0 0 0 0 0 1\n'.repeat(250_000).trimEnd();
    const steps = trajectorySteps(text);
    let pauses = 0;
    let step;
    while (!(step = steps.next()).done) pauses++;
    expect(SLICE_ROWS).toBe(2000);
    expect(pauses).toBe(124);
    expect(step.value.rows.length).toBe(250_000);
  });
});

describe('fitToScene', () => {
  const kf = (x) => ({ position: [x, 1, 2], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] });
  it('keeps a path 4 units across or more as it is', () => {
    const fit = fitToScene([kf(-2), kf(2)]);
    expect(fit.scale).toBe(1);
    expect(fit.keyframes[1].position).toEqual([2, 1, 2]);
  });
  it('scales a smaller one about its centre by a round factor to about 8 units', () => {
    const fit = fitToScene([kf(1), kf(1.5)]);
    expect(fit.scale).toBe(20);
    expect(fit.keyframes.map((k) => k.position[0])).toEqual([1.25 - 5, 1.25 + 5]);
  });
  it('keeps a single point, and a path that scaled would leave the scene', () => {
    expect(fitToScene([kf(1), kf(1)]).scale).toBe(1);
    expect(fitToScene([kf(49), kf(49.5)]).scale).toBe(1);
  });
});

describe('keyframesFromTrajectory', () => {
  it('refuses a single row: a path needs two keyframes', () => {
    expectRefusal(() => keyframesFromTrajectory(parseTrajectory('0 0 0 0 0 0 0 1')), /At least 2 keyframes/); // prettier-ignore
  });
  it('refuses more than MAX_KEYFRAMES rows at stride 1, and says so before that', () => {
    const text = Array.from({ length: MAX_KEYFRAMES + 1 }, (_, i) => `${i} ${i / 10} 0 0 0 0 0 1`).join('\n'); // prettier-ignore
    const read = readTrajectoryKeyframes(text);
    expect('tooMany' in read && read.tooMany.message).toMatch(/has 33 poses, more than the 32 keyframes the page takes\. Every 2nd row gives 17 keyframes/); // prettier-ignore
    expectRefusal(() => keyframesFromTrajectory(read.trajectory), /Too many keyframes: 33/);
  });
});

describe('ordinal', () => {
  it('names 1st, 2nd, 3rd, 4th, 11th, 12th, 13th, 16th, 21st', () => {
    expect([1, 2, 3, 4, 11, 12, 13, 16, 21].map(ordinal)).toEqual(['1st', '2nd', '3rd', '4th', '11th', '12th', '13th', '16th', '21st']); // prettier-ignore
  });
});
