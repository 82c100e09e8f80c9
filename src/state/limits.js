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
 * The work one trip into the engine running a student's code may do without returning, in the
 * engine's interrupt polls (QuickJS polls its interrupt handler every 10,000 steps: loop turns
 * and calls), src/selfcheck/engine.js. A trip is one call of a student's function, one list of
 * calls made at once (Animate's conversions of a level), or the definition of their code. A
 * count of work, not a time: the same code is stopped at the same point on a fast or a loaded
 * machine. The largest trip of a careful solution takes 112 times less
 * (LARGEST_CORRECT_TRIP_POLLS); an endless loop reaches the budget within seconds, sooner on a
 * faster machine.
 */
export const STUDENT_CALL_BUDGET = 20_000;

/**
 * Interrupt polls of the largest trip into the engine a careful solution makes: its subdivide
 * of 7,937 frames at 32 keyframes × 8 levels (tests/selfcheck/engine.test.js measures it).
 */
export const LARGEST_CORRECT_TRIP_POLLS = 178;

/**
 * The outer cap of one self-check run, in ms of the clock: code whose every call returns but
 * that never ends (each call slow) is stopped here. A careful solution's "Animate" at
 * 32 keyframes × 8 levels takes far less, on a phone too (here: docs/benchmarks.json:
 * selfcheckPage.animate).
 */
export const RUN_TIME_CAP_MS = 60_000;

/**
 * How long the worker running a student's code may stay silent, in ms, before the supervisor
 * stops it: the engine reports progress at least every PROGRESS_INTERVAL_MS while it runs, so
 * silence means the worker itself hangs (outside the engine's polls), not their code.
 */
export const WORKER_SILENCE_LIMIT_MS = 10_000;

/** Longest time between two progress reports of a running self-check, in ms. */
export const PROGRESS_INTERVAL_MS = 100;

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
 * page from answering for most of a minute; a message of 128 MB paused it for most of a second).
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
