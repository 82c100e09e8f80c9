import { describe, expect, it } from 'vitest';
import { createLineBatch } from '../../src/sketch/lineBatch.js';
import { missText, writeKeyframeMisses } from '../../src/sketch/keyframeMisses.js';
import { createTestApp } from '../helpers/app.js';

const segment = (batch, i) => Array.from(batch.f32.subarray(i * 8, i * 8 + 6));

describe('writeKeyframeMisses', () => {
  it('draws a line from each missed keyframe to the B-spline frame at its time, and a dot there', () => {
    const app = createTestApp({ scheme: 'b-spline', levels: 4 });
    const batch = createLineBatch(1);
    const written = writeKeyframeMisses(batch, app.keyframeDistances, app.keyframes);
    // The open ends stay on their keyframes: only the two inner keyframes are missed.
    expect(written).toBe(2);
    expect(batch.count).toBe(4);
    [1, 2].forEach((k, i) => {
      const point = Array.from(app.frames.positions[k * 16]);
      const line = [...app.keyframes[k].position, ...point];
      segment(batch, 2 * i).forEach((x, c) => expect(Math.abs(x - line[c])).toBeLessThan(1e-6));
      // The dot: a segment of length 0 at the frame.
      const dot = [...point, ...point];
      segment(batch, 2 * i + 1).forEach((x, c) => expect(Math.abs(x - dot[c])).toBeLessThan(1e-6));
    });
  });

  it('writes nothing for an interpolating scheme', () => {
    const app = createTestApp({ scheme: 'six-point' });
    const batch = createLineBatch(1);
    expect(writeKeyframeMisses(batch, app.keyframeDistances, app.keyframes)).toBe(0);
    expect(batch.count).toBe(0);
  });
});

describe('missText', () => {
  it('gives the distance to 3 decimals and the angle in degrees to 1', () => {
    expect(missText({ distance: 0.31234, angle: Math.PI / 12 })).toBe('0.312 · 15.0°');
  });
});
