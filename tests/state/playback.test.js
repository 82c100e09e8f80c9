import { describe, expect, it } from 'vitest';
import { advanceTime, frameIndexAt } from '../../src/state/playback.js';
import { expectClose } from '../helpers/close.js';

describe('advanceTime', () => {
  it('moves one keyframe interval per second at speed 1', () => {
    const { time } = advanceTime(0, 1, { speed: 1, segments: 4, loop: true });
    expectClose(time, 0.25, 1e-15);
  });

  it('wraps around when looping', () => {
    const { time, ended } = advanceTime(0.9, 1, { speed: 1, segments: 5, loop: true });
    expectClose(time, 0.1, 1e-12);
    expect(ended).toBe(false);
  });

  it('stops at 1 and reports the end when not looping', () => {
    expect(advanceTime(0.9, 1, { speed: 1, segments: 5, loop: false })).toEqual({
      time: 1,
      ended: true,
    });
  });
});

describe('frameIndexAt', () => {
  it('runs from the first to the last frame of an open path', () => {
    expect(frameIndexAt(0, 49, false)).toBe(0);
    expect(frameIndexAt(1, 49, false)).toBe(48);
    expect(frameIndexAt(0.5, 49, false)).toBe(24);
  });

  it('wraps a closed path so time 1 is frame 0 again', () => {
    expect(frameIndexAt(1, 64, true)).toBe(0);
    expect(frameIndexAt(0.5, 64, true)).toBe(32);
  });

  it('is 0 for a single frame', () => {
    expect(frameIndexAt(0.7, 1, false)).toBe(0);
  });
});
