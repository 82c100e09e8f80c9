import { describe, expect, it } from 'vitest';
import { createLineBatch, pushSegment, SEGMENT_BYTES } from '../../src/sketch/lineBatch.js';
import {
  ghostStride,
  writePath,
  writePathFlat,
  writeTriads,
  writeTriadsFlat,
} from '../../src/sketch/lineWriters.js';
import { expectClose } from '../helpers/close.js';

const segment = (batch, i) => Array.from(batch.f32.subarray(i * 8, i * 8 + 7));
const colour = (batch, i) =>
  Array.from(batch.u8.subarray(i * SEGMENT_BYTES + 28, i * SEGMENT_BYTES + 32));

describe('pushSegment', () => {
  it('stores end points, width and a premultiplied colour', () => {
    const batch = createLineBatch(1);
    pushSegment(batch, 1, 2, 3, 4, 5, 6, 2.5, 1, 0.5, 0, 0.5);
    expect(segment(batch, 0)).toEqual([1, 2, 3, 4, 5, 6, 2.5]);
    expect(colour(batch, 0)).toEqual([128, 64, 0, 128]);
  });

  it('grows and keeps what was written', () => {
    const batch = createLineBatch(1);
    for (let k = 0; k < 5; k++) pushSegment(batch, k, 0, 0, k, 1, 0, 1, 1, 1, 1, 1);
    expect(batch.count).toBe(5);
    expect(batch.capacity).toBeGreaterThanOrEqual(5);
    expect(segment(batch, 0).slice(0, 3)).toEqual([0, 0, 0]);
    expect(segment(batch, 4).slice(0, 3)).toEqual([4, 0, 0]);
  });
});

describe('writePath', () => {
  const positions = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
  ];
  it('joins consecutive positions', () => {
    const batch = createLineBatch();
    writePath(batch, positions, { color: [0, 0, 0, 1], width: 2 });
    expect(batch.count).toBe(2);
    expect(segment(batch, 1).slice(0, 6)).toEqual([1, 0, 0, 1, 1, 0]);
  });

  it('joins the last position to the first on a closed path', () => {
    const batch = createLineBatch();
    writePath(batch, positions, { color: [0, 0, 0, 1], width: 2, closed: true });
    expect(batch.count).toBe(3);
    expect(segment(batch, 2).slice(0, 6)).toEqual([1, 1, 0, 0, 0, 0]);
  });
});

describe('writeTriads', () => {
  it('draws the three columns of R from each position, scaled', () => {
    const batch = createLineBatch();
    const R = [0, 1, 0, -1, 0, 0, 0, 0, 1]; // 90° about z, column-major
    writeTriads(batch, [[1, 2, 3]], [R], { size: 0.5, width: 1, alpha: 1 });
    expect(batch.count).toBe(3);
    expectClose(segment(batch, 0).slice(3, 6), [1, 2.5, 3], 1e-7);
    expectClose(segment(batch, 1).slice(3, 6), [0.5, 2, 3], 1e-7);
    expectClose(segment(batch, 2).slice(3, 6), [1, 2, 3.5], 1e-7);
  });

  it('shows a shrunken matrix as shorter axes', () => {
    const batch = createLineBatch();
    writeTriads(batch, [[0, 0, 0]], [[0.5, 0, 0, 0, 1, 0, 0, 0, 1]], {
      size: 1,
      width: 1,
      alpha: 1,
    });
    expectClose(segment(batch, 0).slice(3, 6), [0.5, 0, 0], 1e-7);
  });

  it('draws every stride-th frame', () => {
    const batch = createLineBatch();
    const n = 9;
    const positions = Array.from({ length: n }, (_, k) => [k, 0, 0]);
    const rotations = positions.map(() => [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    writeTriads(batch, positions, rotations, { stride: 4, size: 1, width: 1, alpha: 1 });
    expect(batch.count).toBe(3 * 3);
    expect(segment(batch, 3)[0]).toBe(4);
  });
});

describe('ghostStride', () => {
  it('draws every frame when they fit', () => {
    expect(ghostStride(49, 520)).toBe(1);
  });

  it('is a power of two so keyframes (at multiples of 2^levels) keep their ghosts', () => {
    const stride = ghostStride(19 * 256 + 1, 520);
    expect(stride).toBe(16);
    expect(Math.ceil((19 * 256 + 1) / stride)).toBeLessThanOrEqual(520);
    expect(256 % stride).toBe(0);
  });
});

describe('writePathFlat and writeTriadsFlat', () => {
  const n = 17;
  const positionData = new Float64Array(3 * n).map((_, k) => Math.sin(k));
  const rotationData = new Float64Array(9 * n).map((_, k) => Math.cos(k));
  const positions = Array.from({ length: n }, (_, k) => positionData.subarray(3 * k, 3 * k + 3));
  const rotations = Array.from({ length: n }, (_, k) => rotationData.subarray(9 * k, 9 * k + 9));
  const bytes = (batch) => Array.from(batch.u8.subarray(0, batch.count * SEGMENT_BYTES));

  it.each([false, true])('write the same path as writePath (closed: %s)', (closed) => {
    const a = createLineBatch();
    const b = createLineBatch();
    const options = { color: [0.2, 0.4, 0.6, 0.9], width: 2.5, closed };
    writePath(a, positions, options);
    writePathFlat(b, positionData, n, options);
    expect(b.count).toBe(a.count);
    expect(bytes(b)).toEqual(bytes(a));
  });

  it('write the same triads as writeTriads', () => {
    const a = createLineBatch();
    const b = createLineBatch();
    const options = { stride: 4, size: 0.4, width: 1.6, alpha: 0.75, tint: 0.45 };
    writeTriads(a, positions, rotations, options);
    writeTriadsFlat(b, positionData, rotationData, n, options);
    expect(b.count).toBe(a.count);
    expect(bytes(b)).toEqual(bytes(a));
  });
});
