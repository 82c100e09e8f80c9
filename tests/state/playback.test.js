import { describe, expect, it } from 'vitest';
import { advanceTime, createClock, frameIndexAt } from '../../src/state/playback.js';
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

describe('createClock', () => {
  it('plays, pauses and reports whether anything changed', () => {
    const clock = createClock({ speed: 1, loop: true });
    expect(clock.playing).toBe(true);
    expect(clock.play()).toBe(false);
    expect(clock.pause()).toBe(true);
    expect(clock.pause()).toBe(false);
    expect(clock.advance(0.1, 4)).toBe(false);
    expect(clock.time).toBe(0);
  });

  it('advances by wall time, at most a quarter second at once', () => {
    const clock = createClock({ speed: 1, loop: true });
    expect(clock.advance(0.1, 4)).toBe(true);
    expectClose(clock.time, 0.025, 1e-15);
    clock.advance(10, 4);
    expectClose(clock.time, 0.025 + 0.25 / 4, 1e-15);
  });

  it('stops at the end without loop and starts over on play', () => {
    const clock = createClock({ speed: 8, loop: false });
    clock.setTime(0.99);
    clock.advance(0.25, 1);
    expect(clock.time).toBe(1);
    expect(clock.playing).toBe(false);
    clock.play();
    expect(clock.time).toBe(0);
  });

  it('refuses bad values with a message and keeps the old ones', () => {
    const clock = createClock({ speed: 1, loop: true });
    expect(() => clock.setSpeed(100)).toThrow(/speed must be a number from/i);
    expect(() => clock.setTime(1.5)).toThrow(/time must be a number from 0 to 1/i);
    expect(() => clock.setLoop('yes')).toThrow(/loop/i);
    expect([clock.speed, clock.time, clock.loop]).toEqual([1, 0, true]);
  });
});
