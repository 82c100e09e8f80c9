import { describe, expect, it } from 'vitest';
import { densify } from '../../../src/math/path.js';
import { downloadName, framesToCsv, framesToJson } from '../../../src/ui/sharing/formats.js';
import { defaultKeyframes } from '../../helpers/app.js';

const frames = densify(defaultKeyframes(), { scheme: 'direct-r', levels: 2 });

describe('framesToCsv', () => {
  it('writes a header and one row a frame with every digit', () => {
    const lines = framesToCsv(frames).trim().split('\n');
    expect(lines[0]).toBe('index,t,x,y,z,r00,r01,r02,r10,r11,r12,r20,r21,r22,detR');
    expect(lines).toHaveLength(frames.count + 1);
    const row = lines[5].split(',').map(Number);
    expect(row[0]).toBe(4);
    expect(row[1]).toBe(1);
    expect(row.slice(2, 5)).toEqual(Array.from(frames.positions[4]));
    const R = frames.rotations[3];
    const entries = lines[4].split(',').map(Number).slice(5, 14);
    // r01 is row 0, column 1: R[1 * 3 + 0] in column-major storage.
    expect(entries[1]).toBe(R[3]);
    expect(entries[3]).toBe(R[1]);
  });

  it('records det R, which is not 1 for direct-R', () => {
    const dets = framesToCsv(frames)
      .trim()
      .split('\n')
      .slice(1)
      .map((l) => Number(l.split(',')[14]));
    expect(Math.min(...dets)).toBeLessThan(0.9);
  });
});

describe('framesToJson', () => {
  it('writes the settings and the frames with rotations as rows', () => {
    const data = JSON.parse(framesToJson(frames, { scheme: 'direct-r', levels: 2 }));
    expect(data).toMatchObject({ scheme: 'direct-r', levels: 2, closed: false, step: 0.25 });
    expect(data.frames).toHaveLength(frames.count);
    expect(data.frames[2].rotationRows[0][1]).toBe(frames.rotations[2][3]);
    expect(data.frames[2].t).toBe(0.5);
  });
});

describe('downloadName', () => {
  it('names the scheme and levels', () => {
    expect(downloadName({ scheme: 'slerp', levels: 5 }, 'frames', 'csv')).toBe(
      'pose-frames-slerp-5levels.csv',
    );
  });
});
