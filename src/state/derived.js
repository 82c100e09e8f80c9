// Everything the page shows that follows from the keyframes and settings, in one place: the
// dense frames of any scheme (at the current level or an earlier pass) and their diagnostics.
// The store computes the shown and compared frames at once on every change (so bad input
// throws before anything changes) and the rest on first use; each lives until the next change.
// A change of one keyframe (a drag) recomputes only the frames it reaches (densifyUpdate),
// and the frames say which ones changed, so that the sketch rewrites only those.
import { diagnose, keyframeDetours } from '../math/diagnostics.js';
import { densify, densifyUpdate, INTERPOLATING, joinRanges } from '../math/path.js';
import { keyframeMisses } from '../math/smoothness.js';
import { createRollingMedian } from './rollingMedian.js';

/**
 * @typedef {import('../math/path.js').Frames} Frames
 * @typedef {ReturnType<typeof diagnose>} Diagnostics
 * @typedef {{ keyframes: import('../math/types.js').Keyframe[], scheme: string, levels: number,
 *   closed: boolean, compare: string | null }} Setup
 * @typedef {{ setup: Setup, frames: Frames, compareFrames: Frames | null, ms: number }} Computed
 */

/**
 * @typedef {{ scheme: string, levels: number, misses: import('../math/smoothness.js').KeyframeMiss[],
 *   largestDistance: number, largestAngle: number, largestNearest: number }} KeyframeDistances
 */

/** How many recomputations back `changedSince` can tell which frames changed. */
const CHANGE_LOG = 8;

/** Creates the cache of derived data, with the timings of its eager recomputations. */
export function createDerived() {
  const computeTimes = createRollingMedian(60);
  let lastComputeMs = 0;
  // The current setup, set by the first accept: the store accepts one before any read.
  let setup = /** @type {Setup} */ (/** @type {unknown} */ (null));
  /** @type {Map<string, Frames>} */
  let frames = new Map();
  /** @type {Map<string, Diagnostics>} */
  let diagnostics = new Map();
  /** @type {ReturnType<typeof keyframeDetours> | null} */
  let detours = null;
  /** @type {KeyframeDistances | null | undefined} */
  let distances;
  /** The shown and compared frames of the current setup, kept for local updates. */
  /** @type {Frames | null} */
  let shownFrames = null;
  /** @type {Frames | null} */
  let comparedFrames = null;
  /** @type {(number[][] | null)[]} The changed frame ranges of the latest recomputations, latest last (null: all). */
  const changes = [];
  /** Whether a change of one keyframe is a local update (off: every change a full densify). */
  let local = true;

  const key = (/** @type {string} */ scheme, /** @type {number} */ levels) => `${scheme}@${levels}`;

  /**
   * Densifies `next` with its scheme and compare scheme; throws a clear error for bad input
   * and changes nothing. Pass the result to `accept`.
   * @param {Setup} next
   * @returns {Computed}
   */
  function compute(next) {
    const t0 = performance.now();
    const options = { levels: next.levels, closed: next.closed };
    const shown = framesFor(shownFrames, next.keyframes, { ...options, scheme: next.scheme });
    const compareFrames = next.compare
      ? framesFor(comparedFrames, next.keyframes, { ...options, scheme: next.compare })
      : null;
    return { setup: next, frames: shown, compareFrames, ms: performance.now() - t0 };
  }

  /**
   * The frames of `keyframes`: updated from `previous` where only one keyframe changed.
   * @param {Frames | null} previous
   * @param {import('../math/types.js').Keyframe[]} keyframes
   * @param {{ scheme: string, levels: number, closed: boolean }} options
   */
  function framesFor(previous, keyframes, options) {
    const updated = local && previous ? densifyUpdate(previous, keyframes, options) : null;
    return updated ?? densify(keyframes, { ...options, keep: true });
  }

  /**
   * Makes `computed` the current data and forgets everything derived from the old setup.
   * @param {Computed} computed
   */
  function accept(computed) {
    setup = computed.setup;
    shownFrames = computed.frames;
    comparedFrames = computed.compareFrames;
    changes.push(computed.frames.changed ?? null);
    if (changes.length > CHANGE_LOG) changes.shift();
    frames = new Map([[key(setup.scheme, setup.levels), computed.frames]]);
    if (computed.compareFrames) {
      frames.set(key(/** @type {string} */ (setup.compare), setup.levels), computed.compareFrames);
    }
    diagnostics = new Map();
    detours = null;
    distances = undefined;
    lastComputeMs = computed.ms;
    computeTimes.add(computed.ms);
  }

  /**
   * The frames of `scheme` for the current keyframes, at `levels` passes (default: the
   * current level; `levels − 1` is the previous pass). Read-only.
   * @param {string} scheme
   * @param {number} [levels]
   * @returns {Frames}
   */
  function framesOf(scheme, levels = setup.levels) {
    const k = key(scheme, levels);
    let f = frames.get(k);
    if (!f) {
      f = densify(setup.keyframes, { scheme, levels, closed: setup.closed });
      frames.set(k, f);
    }
    return f;
  }

  /**
   * The diagnostics of `framesOf(scheme)` (current level). Read-only.
   * @param {string} scheme
   * @returns {Diagnostics}
   */
  function diagnosticsOf(scheme) {
    let d = diagnostics.get(scheme);
    if (!d) {
      d = diagnose(framesOf(scheme));
      diagnostics.set(scheme, d);
    }
    return d;
  }

  /**
   * The frame ranges [[from, to], …] of the shown frames that the last `count` recomputations
   * changed, joined; null when they may all have changed (a new setup, too many to tell).
   * @param {number} count
   * @returns {number[][] | null}
   */
  function changedSince(count) {
    if (count > changes.length) return null;
    const parts = [];
    for (const part of changes.slice(changes.length - count)) {
      if (part === null) return null;
      parts.push(...part);
    }
    return joinRanges(parts);
  }

  return {
    compute,
    accept,
    changedSince,
    framesOf,
    diagnosticsOf,
    /** Where φ takes the long way between consecutive keyframes (diagnostics.js). */
    keyframeDetours() {
      detours ??= keyframeDetours(
        setup.keyframes.map((k) => k.rotation),
        { closed: setup.closed },
      );
      return detours;
    },
    /**
     * How far the path of an approximating scheme (the B-spline), shown or compared (the
     * shown one first), misses each keyframe (smoothness.js's keyframeMisses); null when both
     * schemes pass through the keyframes.
     * @returns {KeyframeDistances | null}
     */
    keyframeDistances() {
      if (distances !== undefined) return distances;
      const scheme = [setup.scheme, setup.compare].find((s) => s && !INTERPOLATING.includes(s));
      if (!scheme) return (distances = null);
      const misses = keyframeMisses(setup.keyframes, framesOf(scheme));
      distances = {
        scheme,
        levels: setup.levels,
        misses,
        largestDistance: Math.max(...misses.map((m) => m.distance)),
        largestAngle: Math.max(...misses.map((m) => m.angle)),
        largestNearest: Math.max(...misses.map((m) => m.nearest)),
      };
      return distances;
    },
    /** Milliseconds of the last eager recomputation (shown and compared frames). */
    get lastComputeMs() {
      return lastComputeMs;
    },
    /** Median over the last 60 eager recomputations, in milliseconds. */
    get computeMs() {
      return computeTimes.median();
    },
    /** Forgets the recomputation timings (for benchmarks). */
    clearComputeTimes() {
      computeTimes.clear();
    },
    /**
     * Turns local updates on (the default) or off, so that a benchmark times both in one page.
     * @param {boolean} on
     */
    setLocalUpdates(on) {
      local = Boolean(on);
    },
  };
}
