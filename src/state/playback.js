// The playback clock: a parameter time in [0, 1] along the dense frames, advanced by wall time.

/**
 * Advances `time` by `dtSeconds` at `speed` keyframe intervals per second over `segments`
 * intervals. With `loop` it wraps to [0, 1); otherwise it stops at 1.
 * @returns {{ time: number, ended: boolean }}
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
 */
export function frameIndexAt(time, count, closed) {
  if (count <= 1) return 0;
  if (closed) return Math.round(time * count) % count;
  return Math.min(count - 1, Math.max(0, Math.round(time * (count - 1))));
}
