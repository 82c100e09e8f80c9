import { describe, expect, it } from 'vitest';
import { formatBytes } from '../../../src/ui/recorder/recorder.js';
import { GIF_FPS, GIF_MAX_FRAMES, gifTiming } from '../../../src/ui/recorder/gif.js';
import { loopSeconds, loopSegments } from '../../../src/ui/recorder/playback.js';

const app = (n, closed, speed) => ({ keyframes: Array(n).fill({}), closed, speed });

describe('loopSegments and loopSeconds', () => {
  it('count n − 1 intervals on an open path and n on a closed one', () => {
    expect(loopSegments(app(4, false, 1))).toBe(3);
    expect(loopSegments(app(4, true, 1))).toBe(4);
  });

  it('divide the intervals by the speed in intervals per second', () => {
    expect(loopSeconds(app(4, false, 0.5))).toBe(6);
    expect(loopSeconds(app(5, true, 2))).toBe(2.5);
  });
});

describe('gifTiming', () => {
  it('gives GIF_FPS frames a second with the delay that keeps the loop’s length', () => {
    const { frames, delayMs } = gifTiming(3);
    expect(frames).toBe(3 * GIF_FPS);
    expect(frames * delayMs).toBe(3000);
  });

  it('caps long loops at GIF_MAX_FRAMES with longer delays, and keeps at least 2 frames', () => {
    const long = gifTiming(60);
    expect(long.frames).toBe(GIF_MAX_FRAMES);
    expect(long.delayMs).toBe(400);
    expect(gifTiming(0.01).frames).toBe(2);
    expect(gifTiming(0.01).delayMs).toBe(20);
  });
});

describe('formatBytes', () => {
  it('writes kB below a megabyte and MB above', () => {
    expect(formatBytes(830_400)).toBe('830 kB');
    expect(formatBytes(1_234_567)).toBe('1.2 MB');
    expect(formatBytes(12)).toBe('1 kB');
  });
});
