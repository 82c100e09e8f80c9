// The one state object of the page and everything derived from it. Controls and the sketch
// change it only through these methods; every change notifies the subscribers once.
// The dense frames (and the compare overlay) are recomputed here, and only here, when the
// keyframes or a setting change; drawing code only reads them.
import { densify, SCHEMES } from '../math/path.js';
import { nearestRotation } from '../math/rotation.js';
import {
  copyKeyframes,
  MIN_KEYFRAMES,
  MIN_KEYFRAMES_CLOSED,
  MAX_KEYFRAMES,
  validateKeyframes,
  validateKeyframe,
} from './keyframes.js';
import { listWords, MESSAGES, quote, refuse } from './messages.js';
import { parseColor, validateFrames } from './overlays.js';
import { advanceTime, frameIndexAt } from './playback.js';
import { findPreset, PRESETS } from './presets.js';
import { createRollingMedian } from './rollingMedian.js';
import {
  MAX_LEVELS,
  validateBoolean,
  validateLayer,
  validateLevels,
  validateScheme,
  validateSpeed,
} from './settings.js';
import { SNAPSHOT_VERSION, validateSnapshot } from './snapshot.js';
import { createUndoStack } from './undoStack.js';

/** Overlay id used by compare mode. */
export const COMPARE_OVERLAY = 'compare';
/** Colour of the compare overlay. */
export const COMPARE_COLOR = '#d6336c';

const DEFAULTS = {
  scheme: 'four-point',
  levels: 4,
  closed: false,
  compare: null,
  view: { keyframes: true, ghosts: true, path: true, object: true },
  speed: 0.5,
  loop: true,
};

/**
 * Creates the store. Options: `preset` (id of the starting keyframes, default 'default').
 * Returns the object that main.js extends into `window.app` (see docs/ARCHITECTURE.md).
 */
export function createStore({ preset = 'default' } = {}) {
  const start = findPreset(preset) ?? PRESETS[0];
  const state = {
    keyframes: validateKeyframes(start.keyframes()),
    scheme: DEFAULTS.scheme,
    levels: DEFAULTS.levels,
    closed: start.closed,
    compare: DEFAULTS.compare,
    view: { ...DEFAULTS.view },
    speed: DEFAULTS.speed,
    loop: DEFAULTS.loop,
    playing: true,
    time: 0,
    selected: 0,
  };
  const overlays = new Map();
  const listeners = new Set();
  const history = createUndoStack();
  const computeTimes = createRollingMedian(60);
  let frames = null;
  let framesVersion = 0;
  let overlaysVersion = 0;
  let lastComputeMs = 0;
  let gesture = null;
  let app = null;

  /** Computes the frames (and compare frames) for `next`; throws without touching state. */
  function derive(next) {
    const t0 = performance.now();
    const options = { levels: next.levels, closed: next.closed };
    const main = densify(next.keyframes, { ...options, scheme: next.scheme });
    const compare = next.compare
      ? densify(next.keyframes, { ...options, scheme: next.compare })
      : null;
    return { main, compare, ms: performance.now() - t0 };
  }

  /** Applies `changes` to the state once their frames are computed (all or nothing). */
  function apply(changes) {
    const derived = derive({ ...state, ...changes });
    Object.assign(state, changes);
    frames = derived.main;
    if (derived.compare) {
      overlays.set(COMPARE_OVERLAY, {
        frames: derived.compare,
        color: parseColor(COMPARE_COLOR),
        label: `Compare: ${SCHEMES.find((x) => x.id === state.compare).label}`,
        closed: state.closed,
      });
      overlaysVersion++;
    } else if (overlays.delete(COMPARE_OVERLAY)) {
      overlaysVersion++;
    }
    lastComputeMs = derived.ms;
    computeTimes.add(lastComputeMs);
    framesVersion++;
  }

  function notify(kind) {
    let failure = null;
    for (const fn of [...listeners]) {
      try {
        fn(app ?? store, { kind });
      } catch (err) {
        failure ??= err;
      }
    }
    if (failure) throw failure;
  }

  function editValue() {
    return {
      keyframes: copyKeyframes(state.keyframes),
      closed: state.closed,
      selected: state.selected,
    };
  }

  function restore(value) {
    apply({
      keyframes: copyKeyframes(value.keyframes),
      closed: value.closed,
      selected: Math.min(value.selected, value.keyframes.length - 1),
    });
    notify('keyframes');
  }

  /** Applies an edit of the keyframes, recording one undo step unless inside a gesture. */
  function commitKeyframes(keyframes, { closed = state.closed, selected = state.selected } = {}) {
    const before = editValue();
    apply({ keyframes, closed, selected: Math.max(-1, Math.min(selected, keyframes.length - 1)) });
    if (!gesture) history.record(before);
    else gesture.changed = true;
    notify('keyframes');
  }

  function checkIndex(i) {
    if (!Number.isInteger(i) || i < 0 || i >= state.keyframes.length) {
      refuse(`There is no keyframe ${i} (there are ${state.keyframes.length}, numbered from 0).`);
    }
  }

  const store = {
    get keyframes() {
      return copyKeyframes(state.keyframes);
    },
    get keyframeCount() {
      return state.keyframes.length;
    },
    /** The dense frames now drawn, `{ positions, rotations }` (read-only: do not modify). */
    get frames() {
      return frames;
    },
    get scheme() {
      return state.scheme;
    },
    get levels() {
      return state.levels;
    },
    get closed() {
      return state.closed;
    },
    get compare() {
      return state.compare;
    },
    get view() {
      return { ...state.view };
    },
    get speed() {
      return state.speed;
    },
    get loop() {
      return state.loop;
    },
    get playing() {
      return state.playing;
    },
    get time() {
      return state.time;
    },
    get frameIndex() {
      return frameIndexAt(state.time, frames.positions.length, state.closed);
    },
    get selected() {
      return state.selected;
    },
    get canUndo() {
      return history.canUndo;
    },
    get canRedo() {
      return history.canRedo;
    },
    /** Increases whenever `frames` is recomputed. */
    get framesVersion() {
      return framesVersion;
    },
    /** Increases whenever an overlay is set, changed or removed. */
    get overlaysVersion() {
      return overlaysVersion;
    },
    /** Milliseconds of the last recomputation of the frames (and compare overlay). */
    get lastComputeMs() {
      return lastComputeMs;
    },
    /** Median over the last 60 recomputations, in milliseconds. */
    get computeMs() {
      return computeTimes.median();
    },
    /** The overlays as [id, { frames, color: [r, g, b] in 0..1, label }] pairs. */
    get overlays() {
      return [...overlays.entries()];
    },
    get presets() {
      return PRESETS.map(({ id, label, note, closed }) => ({ id, label, note, closed }));
    },

    /** Forgets the recomputation timings (for benchmarks). */
    clearComputeTimes() {
      computeTimes.clear();
    },
    /** Sets the `this` the subscribers receive (window.app once main.js has built it). */
    bindHandle(handle) {
      app = handle;
    },

    subscribe(fn) {
      if (typeof fn !== 'function') throw new TypeError('subscribe needs a function');
      listeners.add(fn);
      return () => listeners.delete(fn);
    },

    setScheme(id) {
      validateScheme(id);
      if (id === state.scheme) return;
      apply({ scheme: id });
      notify('settings');
    },
    setLevels(n) {
      validateLevels(n);
      if (n === state.levels) return;
      apply({ levels: n });
      notify('settings');
    },
    setCompare(id) {
      if (id !== null) validateScheme(id, 'comparison scheme');
      if (id === state.compare) return;
      apply({ compare: id });
      notify('settings');
    },
    setClosed(closed) {
      validateBoolean(closed, 'closed');
      if (closed === state.closed) return;
      if (closed && state.keyframes.length < MIN_KEYFRAMES_CLOSED) {
        refuse(MESSAGES.tooFewKeyframes(MIN_KEYFRAMES_CLOSED, state.keyframes.length, true));
      }
      commitKeyframes(state.keyframes, { closed });
    },
    setView(layer, on) {
      validateLayer(layer, on);
      if (state.view[layer] === on) return;
      state.view[layer] = on;
      notify('view');
    },

    /** Replaces every keyframe (validated: throws and changes nothing on bad input). */
    setKeyframes(list) {
      commitKeyframes(validateKeyframes(list, { closed: state.closed }));
    },
    /**
     * Changes keyframe i's position and/or rotation (validated). Inside a gesture (a drag)
     * the changes are one undo step together.
     */
    updateKeyframe(i, { position, rotation }) {
      checkIndex(i);
      const current = state.keyframes[i];
      const next = validateKeyframe(
        { position: position ?? current.position, rotation: rotation ?? current.rotation },
        `Keyframe ${i + 1}`,
      );
      const same = (a, b) => a.every((x, k) => x === b[k]);
      if (same(next.position, current.position) && same(next.rotation, current.rotation)) return;
      const keyframes = state.keyframes.slice();
      keyframes[i] = next;
      commitKeyframes(keyframes);
    },
    /** Inserts a keyframe after `after` (default: the selected one) and selects it. */
    insertKeyframe(after = state.selected, keyframe) {
      if (state.keyframes.length >= MAX_KEYFRAMES) refuse(MESSAGES.cannotInsert(MAX_KEYFRAMES));
      const n = state.keyframes.length;
      const i = Number.isInteger(after) && after >= 0 && after < n ? after : n - 1;
      let kf = keyframe;
      if (kf === undefined) {
        // Between i and the next keyframe: the dense frame halfway along that interval;
        // after the last keyframe of an open path, one step further along its direction.
        const span = 2 ** state.levels;
        const at = (i + 0.5) * span;
        const count = frames.positions.length;
        if (i < n - 1 || state.closed) {
          const k = Math.round(at) % count;
          // Direct-R frames are not rotations: take the nearest one.
          kf = {
            position: Array.from(frames.positions[k]),
            rotation: Array.from(nearestRotation(frames.rotations[k])),
          };
        } else {
          const a = state.keyframes[n - 2].position;
          const b = state.keyframes[n - 1].position;
          const position = b.map((x, d) => Math.max(-40, Math.min(40, 2 * x - a[d])));
          kf = { position, rotation: state.keyframes[n - 1].rotation };
        }
      }
      const next = validateKeyframe(kf, 'The new keyframe');
      const keyframes = state.keyframes.slice();
      keyframes.splice(i + 1, 0, next);
      commitKeyframes(keyframes, { selected: i + 1 });
    },
    /** Deletes keyframe i (default: the selected one); refuses below MIN_KEYFRAMES. */
    deleteKeyframe(i = state.selected) {
      const least = state.closed ? MIN_KEYFRAMES_CLOSED : MIN_KEYFRAMES;
      if (state.keyframes.length <= least) refuse(MESSAGES.cannotDelete(least, state.closed));
      checkIndex(i);
      const keyframes = state.keyframes.slice();
      keyframes.splice(i, 1);
      commitKeyframes(keyframes, { selected: Math.min(i, keyframes.length - 1) });
    },
    /** Selects keyframe i (or none with -1). */
    select(i) {
      if (i !== -1) checkIndex(i);
      if (i === state.selected) return;
      state.selected = i;
      notify('view');
    },
    loadPreset(id) {
      const preset = findPreset(id);
      if (!preset)
        refuse(
          `Unknown preset ${quote(id)}; the presets are ${listWords(PRESETS.map((p) => p.id))}.`,
        );
      state.time = 0;
      commitKeyframes(validateKeyframes(preset.keyframes()), {
        closed: preset.closed,
        selected: 0,
      });
    },

    /** Starts a gesture: the keyframe edits until endGesture() are one undo step. */
    beginGesture() {
      if (gesture) return;
      gesture = { before: editValue(), changed: false };
    },
    endGesture() {
      if (!gesture) return;
      const { before, changed } = gesture;
      gesture = null;
      if (changed) history.record(before);
    },
    get inGesture() {
      return gesture !== null;
    },
    undo() {
      this.endGesture();
      const value = history.undo(editValue());
      if (value) restore(value);
      return value !== null;
    },
    redo() {
      this.endGesture();
      const value = history.redo(editValue());
      if (value) restore(value);
      return value !== null;
    },

    play() {
      if (state.playing) return;
      if (!state.loop && state.time >= 1) state.time = 0;
      state.playing = true;
      notify('playback');
    },
    pause() {
      if (!state.playing) return;
      state.playing = false;
      notify('playback');
    },
    setSpeed(speed) {
      validateSpeed(speed);
      state.speed = speed;
      notify('playback');
    },
    setLoop(loop) {
      validateBoolean(loop, 'loop');
      state.loop = loop;
      notify('playback');
    },
    /** Moves playback to time t in [0, 1]. */
    setTime(t) {
      if (typeof t !== 'number' || !(t >= 0 && t <= 1)) {
        refuse('The time must be a number from 0 to 1.');
      }
      state.time = t;
      notify('playback');
    },
    /** Advances playback by dtSeconds of wall time (called by the sketch once a frame). */
    advance(dtSeconds) {
      if (!state.playing || !(dtSeconds > 0)) return;
      const segments = state.closed ? state.keyframes.length : state.keyframes.length - 1;
      const { time, ended } = advanceTime(state.time, Math.min(dtSeconds, 0.25), {
        speed: state.speed,
        segments,
        loop: state.loop,
      });
      state.time = time;
      if (ended) state.playing = false;
      notify('playback');
    },

    /**
     * Sets (or with null removes) an extra path and object drawn in `color`. The frames are
     * checked, then kept as given (do not modify them afterwards; set them again instead).
     */
    setOverlay(id, overlayFrames, { color = '#7048e8', label = String(id), closed = false } = {}) {
      if (typeof id !== 'string' || id === '')
        refuse('An overlay needs a name (a string that is not empty).');
      if (overlayFrames === null) {
        if (overlays.delete(id)) {
          overlaysVersion++;
          notify('view');
        }
        return;
      }
      validateFrames(overlayFrames, `The overlay ${quote(id)}`);
      validateBoolean(closed, 'closed');
      const parsed = parseColor(color);
      overlays.set(id, { frames: overlayFrames, color: parsed, label: String(label), closed });
      overlaysVersion++;
      notify('view');
    },

    getSnapshot() {
      return {
        version: SNAPSHOT_VERSION,
        keyframes: copyKeyframes(state.keyframes),
        scheme: state.scheme,
        levels: state.levels,
        closed: state.closed,
        compare: state.compare,
        view: { ...state.view },
        speed: state.speed,
        loop: state.loop,
      };
    },
    /** Applies a snapshot (one undo step for its keyframes), or throws and changes nothing. */
    loadSnapshot(snapshot) {
      const s = validateSnapshot(snapshot, DEFAULTS);
      const before = editValue();
      apply({
        keyframes: s.keyframes,
        closed: s.closed,
        selected: Math.min(Math.max(state.selected, 0), s.keyframes.length - 1),
        scheme: s.scheme,
        levels: s.levels,
        compare: s.compare,
        view: { ...s.view },
        speed: s.speed,
        loop: s.loop,
      });
      history.record(before);
      notify('keyframes');
      notify('settings');
      notify('view');
    },
  };

  apply({});
  return store;
}

export { MAX_LEVELS };
