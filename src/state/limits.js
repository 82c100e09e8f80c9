// The page's limits, in one place, with the reason for each value: the scene's extent, the
// playback speeds, the sizes of links and files, the undo depth and the self-check's time,
// memory and output. Each layer reads them from here; the limits of the math itself (how many
// keyframes and levels densify takes, the rotation tolerance, the tension) are in
// src/math/limits.js.
/**
 * Largest |coordinate| of a keyframe position, in world units, on every axis. The sketch's
 * grid is 20 units across and the camera fits about ±40; beyond ±50 a keyframe leaves the
 * view and cannot be dragged back.
 */
export const POSITION_LIMIT = 50;

/** Playback speeds, in keyframe intervals per second: from a slow study to a quick preview. */
export const SPEED_RANGE = Object.freeze([0.05, 8]);

/**
 * Longest link or file text read, in characters. A setup at MAX_KEYFRAMES is about 10 kB of
 * JSON (14 kB as a link); this leaves room for hand-formatted files and refuses anything that
 * could only be a mistake or an attack before it is parsed.
 */
export const MAX_TEXT_LENGTH = 200_000;

/** Largest file read from disk, in bytes (UTF-8 may take up to 4 bytes a character). */
export const MAX_FILE_BYTES = 4 * MAX_TEXT_LENGTH;

/** Undo steps kept: a long session of edits, at a few kB each. */
export const UNDO_LIMIT = 200;

/**
 * Longest self-check source, in characters: the two functions take 2–5 kB; 100,000 leaves
 * room for comments and helpers and keeps compiling instant.
 */
export const MAX_SOURCE_LENGTH = 100_000;

/**
 * How long a student's code may run for "Run checks", in ms. In the engine (QuickJS in
 * WebAssembly, src/selfcheck/engine.js) a careful implementation passes the conversion checks
 * in 0.2 s here and, with its three subdivide functions, every check in 0.5–1.2 s (Chromium,
 * bench/selfcheck.js), so 2 s stops code that loops or hangs.
 */
export const TIME_LIMIT_MS = 2000;

/**
 * How long a student's code may run for "Animate with my functions", per dense frame of the
 * page's path, in ms, and never less than TIME_LIMIT_MS (animateTimeLimitMs). Animate runs
 * their conversions along two paths and each of their subdivide functions `levels` times: at
 * 24 keyframes × MAX_LEVELS (5,889 frames, the keyframe limit then) that took 1.2–1.6 s here,
 * near a fixed 2 s limit (a run in three timed out), and at MAX_KEYFRAMES × MAX_LEVELS (32 × 8,
 * 7,937 frames, 8,192 closed) 1.7–1.8 s (src/math/limits.js); a phone is about 4× slower. One
 * ms a frame gives that setup 7.9 s (8.2 s closed); the default 6 × 4 setup (81 frames) keeps
 * 2 s. It runs in a worker, so the page stays fluid meanwhile, and a newer keyframe change
 * cancels it.
 */
export const ANIMATE_TIME_PER_FRAME_MS = 1;

/**
 * The time limit of "Animate with my functions" for a path of `frames` dense frames, in ms.
 * @param {number} frames
 */
export function animateTimeLimitMs(frames) {
  return Math.max(TIME_LIMIT_MS, Math.ceil(frames * ANIMATE_TIME_PER_FRAME_MS));
}

/** Random rotations per self-check round trip: enough to hit every branch of a logarithm. */
export const SELF_CHECK_RANDOM_COUNT = 200;

/**
 * Memory the engine running a student's code may use in all, in bytes (src/selfcheck/engine.js):
 * the checks and "Animate" at MAX_KEYFRAMES × MAX_LEVELS need under 10 MB; 256 MB leaves room
 * for any honest helper, and a string or array that keeps growing stops at it with "out of
 * memory" in milliseconds, inside the engine's own WebAssembly memory, far from the browser's
 * limits that take the tab down.
 */
export const STUDENT_MEMORY_LIMIT = 256 * 2 ** 20;

/**
 * Largest WebAssembly memory of that engine, in bytes. The engine does not count the bytes of
 * ArrayBuffers and typed arrays against STUDENT_MEMORY_LIMIT (measured: a loop keeping 64 MB
 * buffers reached 31 of them, 2 GB, the module's own maximum); a memory of this size bounds
 * them too, so the worker never holds more than 512 MB, and the loop stops with "out of
 * memory" after 7 buffers.
 */
export const STUDENT_ENGINE_MEMORY = 512 * 2 ** 20;

/**
 * Stack of the engine running a student's code, in bytes: recursion deeper than about 650
 * calls of a small function becomes "stack overflow", far beyond what phiToR and RTophi need.
 * The browser's own stack must outlast it, as the engine's frames use both: measured, 512 KB
 * overflowed Node's stack first and 256 KB that of a Chromium worker; 128 KB stops in the engine.
 */
export const STUDENT_STACK_SIZE = 128 * 1024;

/**
 * console.log messages of a student's code passed on, and the characters kept of each: every
 * message a worker logs is a task on the page's main thread (measured: 100,000 calls kept the
 * page from answering for 45 s; 50 messages of 128 MB paused it 0.6–0.8 s each).
 */
export const CONSOLE_MESSAGE_LIMIT = 50;
export const CONSOLE_MESSAGE_LENGTH = 1000;

/**
 * Most entries of one list a student's function may return (a subdivide of MAX_KEYFRAMES at
 * MAX_LEVELS returns 7,937 frames, 8,192 closed), and most values in all of one answer or
 * argument list (8,192 frames of 3 + 12 values, 122,880): what comes back beyond is described,
 * not copied.
 */
export const MAX_RESULT_LENGTH = 16_384;
export const MAX_RESULT_VALUES = 250_000;
