// The limits of the math, in one place, with the reason for each value: how many keyframes
// and levels densify takes, how far from a rotation a given matrix may be, and the range of
// the 4-point tension. The page's own limits (positions, speeds, file sizes, undo, the
// self-check's time and memory) are policy, in src/state/limits.js.

/** Fewest keyframes of an open path: one interval needs two ends. */
export const MIN_KEYFRAMES = 2;

/** Fewest keyframes of a closed path: with two, the loop would go there and back. */
export const MIN_KEYFRAMES_CLOSED = 3;

/**
 * Most keyframes: 32, so 7,937 frames at MAX_LEVELS. A drag recomputes and rewrites only the
 * frames the dragged keyframe reaches (densifyUpdate, path.js), so its cost no longer grows
 * with the count: measured by bench/drag.js under 4× CPU throttling (a mid-range phone), a
 * drag move's update and draw() at 32 × 8 stay within 10 ms of a 60 Hz frame for every scheme,
 * well under the full recompute (docs/benchmarks.json: drag, 32x8.SCHEME.sum). The limit had
 * been 24 while
 * every move densified the whole path. The write-up's refresh and its slower figures wait for
 * the end of a drag (src/ui/page/scheduler.js), so they never stall one, and the self-check's
 * "Animate" at 32 × 8 with three subdivide functions is stopped only by a call that does not
 * return (STUDENT_CALL_BUDGET, src/state/limits.js), not by its length. A class example needs far fewer: the
 * presets use 4 to 6.
 */
export const MAX_KEYFRAMES = 32;

/**
 * Most subdivision levels: each level doubles the frames; 8 levels put 256 frames in each
 * interval, finer than the eye can follow, and a ninth would double every cost above.
 */
export const MAX_LEVELS = 8;

/**
 * ‖RᵀR − I‖_F and |det R − 1| allowed in a rotation given from outside: about what 7 typed
 * significant digits leave, while any real mistake (a sign, a swapped entry) is far larger.
 */
export const ROTATION_TOLERANCE = 1e-6;

/**
 * Range of the 4-point tension w, weights (−w, ½ + w, ½ + w, −w): w = 0 is linear; the limit
 * curves are C¹ for 0 < w < (√5 − 1)/8 (Dyn, Levin & Gregory 1987). That bound is sufficient
 * only, the one the proof gives: the difference scheme's contraction reaches 1 near w ≈ 0.1927,
 * so the curves stay C¹ a little beyond it. The page stops at the proven bound; the
 * assignment's w = 1/16 lies well inside.
 */
export const TENSION_RANGE = Object.freeze([0, (Math.sqrt(5) - 1) / 8]);
