// The playback clock: a parameter time in [0, 1] along the dense frames, advanced by wall time.
import { InputError } from '../math/errors.js';
import { validateBoolean, validateSpeed } from './settings.js';

/**
 * Advances `time` by `dtSeconds` at `speed` keyframe intervals per second over `segments`
 * intervals. With `loop` it wraps to [0, 1); otherwise it stops at 1.
 * @returns {{ time: number, ended: boolean }}
 * @param {number} time
 * @param {number} dtSeconds
 * @param {{ speed: number, segments: number, loop: boolean }} options
 */
export function advanceTime(time, dtSeconds, { speed, segments, loop }) {
  const next = time + (dtSeconds * speed) / Math.max(1, segments);
  if (loop) return { time: next - Math.floor(next), ended: false };
  if (next >= 1) return { time: 1, ended: true };
  return { time: next, ended: false };
}

/**
 * The index into `count` dense frames shown at `time`: open paths run from frame 0 (time 0) to
 * the last frame (time 1); closed paths wrap, so time 1 is frame 0 again.
 * @param {number} time
 * @param {number} count
 * @param {boolean} closed
 * @returns {number}
 */
export function frameIndexAt(time, count, closed) {
  if (count <= 1) return 0;
  if (closed) return Math.round(time * count) % count;
  return Math.min(count - 1, Math.max(0, Math.round(time * (count - 1))));
}

/**
 * The playback clock: `time` in [0, 1], `playing`, `speed` and `loop`. Each setter validates
 * (throws and changes nothing on bad input); play, pause and advance return whether anything
 * changed, so the store knows when to notify.
 * @param {{ speed: number, loop: boolean, playing?: boolean, time?: number }} start
 */
export function createClock({ speed, loop, playing = true, time = 0 }) {
  const clock = { speed: validateSpeed(speed), loop, playing, time };
  return {
    get time() {
      return clock.time;
    },
    get playing() {
      return clock.playing;
    },
    get speed() {
      return clock.speed;
    },
    get loop() {
      return clock.loop;
    },
    /** Starts playing (from the start when a non-looping pass had ended). */
    play() {
      if (clock.playing) return false;
      if (!clock.loop && clock.time >= 1) clock.time = 0;
      clock.playing = true;
      return true;
    },
    pause() {
      if (!clock.playing) return false;
      clock.playing = false;
      return true;
    },
    /** @param {number} next keyframe intervals per second, within SPEED_RANGE */
    setSpeed(next) {
      clock.speed = validateSpeed(next);
    },
    /** @param {boolean} next */
    setLoop(next) {
      validateBoolean(next, 'loop');
      clock.loop = next;
    },
    /** @param {number} t the time in [0, 1] */
    setTime(t) {
      if (typeof t !== 'number' || !(t >= 0 && t <= 1)) {
        throw new InputError(`time must be a number from 0 to 1 (got ${t})`);
      }
      clock.time = t;
    },
    /**
     * Advances by dtSeconds of wall time (at most 0.25 s, so a stalled tab does not jump) over
     * `segments` keyframe intervals; stops at the end of a non-looping pass.
     * @param {number} dtSeconds
     * @param {number} segments
     */
    advance(dtSeconds, segments) {
      if (!clock.playing || !(dtSeconds > 0)) return false;
      const { time, ended } = advanceTime(clock.time, Math.min(dtSeconds, 0.25), {
        speed: clock.speed,
        segments,
        loop: clock.loop,
      });
      clock.time = time;
      if (ended) clock.playing = false;
      return true;
    },
  };
}
