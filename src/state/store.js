// The one state object of the page and everything derived from it. Controls and the sketch
// change it only through these methods; every change notifies the subscribers once.
// Derived data (the dense frames of the shown and compared schemes, other schemes' frames,
// earlier passes, diagnostics) comes from derived.js, computed when the keyframes or a
// setting change and read by the views; the playback clock is playback.js's.
import { schemeLabel } from '../math/schemes.js';
import { nearestRotation } from '../math/rotation.js';
import { createDerived } from './derived.js';
import { MAX_KEYFRAMES, MIN_KEYFRAMES, MIN_KEYFRAMES_CLOSED } from '../math/limits.js';
import { copyKeyframes, stepBeyond, validateKeyframes, validateKeyframe } from './keyframes.js';
import { listWords, MESSAGES, quote, refuse } from './messages.js';
import { MAX_OVERLAY_LABEL, parseColor, validateFrames } from './overlays.js';
import { isPlainObject } from './objects.js';
import { LIGHT, SKETCH } from '../styles/palette.js';
import { createClock, frameIndexAt } from './playback.js';
import { findPreset, PRESETS } from './presets.js';
import { validateKeyframeCount, validateLevels } from '../math/path.js';
import { validateScheme } from '../math/schemes.js';
import { validateBoolean, validateLayer } from './settings.js';
import { SNAPSHOT_VERSION, validateSnapshot } from './snapshot.js';
import { createUndoStack } from './undoStack.js';

/**
 * @typedef {import('../math/types.js').Keyframe} Keyframe
 * @typedef {Omit<import('./snapshot.js').SnapshotDefaults, 'closed'>} SnapshotSettings the settings a
 *   loaded snapshot sets besides the keyframes and `closed`
 * @typedef {{ keyframes: Keyframe[], closed: boolean, selected: number, settings?: SnapshotSettings }}
 *   UndoValue what an undo step holds: the keyframes, `closed` and the selection (and the
 *   settings a loaded snapshot replaced)
 */

/** Overlay id used by compare mode. */
export const COMPARE_OVERLAY = 'compare';

/** @type {import('./snapshot.js').SnapshotDefaults} */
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
 * @param {{ preset?: string }} [options]
 */
export function createStore({ preset = 'default' } = {}) {
  const start = findPreset(preset) ?? PRESETS[0];
  /** @type {{ keyframes: Keyframe[], scheme: string, levels: number, closed: boolean,
   *   compare: string | null, view: import('../app.js').Layers, selected: number }} */
  const state = {
    keyframes: validateKeyframes(start.keyframes()),
    scheme: DEFAULTS.scheme,
    levels: DEFAULTS.levels,
    closed: start.closed,
    compare: DEFAULTS.compare,
    view: { ...DEFAULTS.view },
    selected: 0,
  };
  const clock = createClock({ speed: DEFAULTS.speed, loop: DEFAULTS.loop });
  const derived = createDerived();
  /** @type {Map<string, import('../app.js').Overlay>} */
  const overlays = new Map();
  /** @type {Set<(app: object, change: import('../app.js').Change) => void>} */
  const listeners = new Set();
  /** @type {ReturnType<typeof createUndoStack<UndoValue>>} */
  const history = createUndoStack();
  /** @type {import('../math/path.js').Frames} */
  let frames = /** @type {import('../math/path.js').Frames} */ (/** @type {unknown} */ (null)); // set by the first commit, below
  let framesVersion = 0;
  let overlaysVersion = 0;
  /** @type {{ before: ReturnType<typeof editValue>, changed: boolean } | null} */
  let gesture = null;
  /** @type {object | null} */
  let app = null;

  /**
   * Applies `changes` (checked by the caller) to the state once their frames are computed
   * (all or nothing).
   * @param {Partial<typeof state>} changes
   */
  function apply(changes) {
    const next = { ...state, ...changes };
    const computed = derived.compute({
      keyframes: next.keyframes,
      scheme: next.scheme,
      levels: next.levels,
      closed: next.closed,
      compare: next.compare,
    });
    Object.assign(state, changes);
    derived.accept(computed);
    frames = computed.frames;
    if (computed.compareFrames) {
      overlays.set(COMPARE_OVERLAY, {
        frames: computed.compareFrames,
        color: parseColor(LIGHT.compare),
        label: `Compare: ${schemeLabel(computed.setup.compare ?? '')}`,
        closed: state.closed,
      });
      overlaysVersion++;
    } else if (overlays.delete(COMPARE_OVERLAY)) {
      overlaysVersion++;
    }
    framesVersion++;
  }

  /**
   * @param {import('../app.js').Change['kind']} kind
   */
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

  /**
   * What an undo step of the keyframes holds: the keyframes, `closed` and the selection.
   * @returns {UndoValue}
   */
  function editValue() {
    return {
      keyframes: copyKeyframes(state.keyframes),
      closed: state.closed,
      selected: state.selected,
    };
  }

  /**
   * The settings a snapshot sets besides the keyframes and `closed`.
   * @returns {SnapshotSettings}
   */
  function settingsValue() {
    return {
      scheme: state.scheme,
      levels: state.levels,
      compare: state.compare,
      view: { ...state.view },
      speed: clock.speed,
      loop: clock.loop,
    };
  }

  /**
   * The value an undo or redo of `entry` swaps in for: an entry that holds settings (a
   * loaded snapshot) is swapped with the current settings too.
   * @param {UndoValue} entry
   * @returns {UndoValue}
   */
  function valueLike(entry) {
    return entry.settings ? { ...editValue(), settings: settingsValue() } : editValue();
  }

  /**
   * Applies a whole snapshot (validated), with the selection kept where it can be, and
   * notifies once `record` (the undo history's part) has run, so listeners see canUndo.
   * @param {Omit<import('./snapshot.js').Snapshot, 'version'>} s
   */
  function applySnapshot(s, { selected = Math.max(state.selected, 0), record = () => {} } = {}) {
    apply({
      keyframes: s.keyframes,
      closed: s.closed,
      selected: Math.min(selected, s.keyframes.length - 1),
      scheme: s.scheme,
      levels: s.levels,
      compare: s.compare,
      view: { ...s.view },
    });
    clock.setSpeed(s.speed);
    clock.setLoop(s.loop);
    record();
    notify('keyframes');
    notify('settings');
    notify('view');
  }

  /**
   * Restores an undo or redo step's value (editValue, and for a loaded snapshot its settings).
   * @param {UndoValue} value
   */
  function restore(value) {
    const { settings } = value;
    if (settings) {
      const { keyframes, closed, selected } = value;
      applySnapshot({ ...settings, keyframes: copyKeyframes(keyframes), closed }, { selected });
      return;
    }
    apply({
      keyframes: copyKeyframes(value.keyframes),
      closed: value.closed,
      selected: Math.min(value.selected, value.keyframes.length - 1),
    });
    notify('keyframes');
  }

  /**
   * Applies an edit of the keyframes, recording one undo step unless inside a gesture.
   * @param {import('../math/types.js').Keyframe[]} keyframes
   */
  function commitKeyframes(keyframes, { closed = state.closed, selected = state.selected } = {}) {
    const before = editValue();
    apply({ keyframes, closed, selected: Math.max(-1, Math.min(selected, keyframes.length - 1)) });
    if (!gesture) history.record(before);
    else gesture.changed = true;
    notify('keyframes');
  }

  /**
   * @param {number} i
   */
  function checkIndex(i) {
    if (!Number.isInteger(i) || i < 0 || i >= state.keyframes.length) {
      refuse(MESSAGES.noKeyframe(i, state.keyframes.length));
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
      return clock.speed;
    },
    get loop() {
      return clock.loop;
    },
    get playing() {
      return clock.playing;
    },
    get time() {
      return clock.time;
    },
    get frameIndex() {
      return frameIndexAt(clock.time, frames.count, state.closed);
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
    /**
     * The ranges [[from, to], …] of the shown frames changed since framesVersion was
     * `version` (a local update of one keyframe names them), or null: all may have changed.
     * @param {number} version
     */
    framesChangedSince(version) {
      return derived.changedSince(framesVersion - version);
    },
    /** Increases whenever an overlay is set, changed or removed. */
    get overlaysVersion() {
      return overlaysVersion;
    },
    /**
     * The dense frames of `scheme` for the current keyframes, at `levels` passes (default the
     * current level; `levels − 1` is the previous pass). Computed once per change (read-only).
     * @param {string} scheme
     * @param {number} [levels]
     */
    framesOf(scheme, levels = state.levels) {
      validateScheme(scheme);
      validateLevels(levels);
      return derived.framesOf(scheme, levels);
    },
    /**
     * The diagnostics (src/math/diagnostics.js) of `framesOf(scheme)`, once per change.
     * @param {string} [scheme]
     */
    diagnosticsOf(scheme = state.scheme) {
      validateScheme(scheme);
      return derived.diagnosticsOf(scheme);
    },
    /** For each two consecutive keyframes, whether φ takes the long way (diagnostics.js). */
    get keyframeDetours() {
      return derived.keyframeDetours();
    },
    /**
     * How far the B-spline path (shown or compared) misses each keyframe, or null when
     * neither scheme is approximating (derived.js).
     */
    get keyframeDistances() {
      return derived.keyframeDistances();
    },
    /** Milliseconds of the last recomputation of the frames (and compare overlay). */
    get lastComputeMs() {
      return derived.lastComputeMs;
    },
    /** Median over the last 60 recomputations, in milliseconds. */
    get computeMs() {
      return derived.computeMs;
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
      derived.clearComputeTimes();
    },
    /**
     * Local updates of a drag on (the default) or off: every change then densifies the whole
     * path again and the sketch rewrites every segment (for benchmarks, bench/drag.js).
     * @param {boolean} on
     */
    setLocalUpdates(on) {
      derived.setLocalUpdates(on);
    },
    /**
     * Sets the `this` the subscribers receive (window.app once main.js has built it).
     * @param {object} handle
     */
    bindHandle(handle) {
      app = handle;
    },

    /**
     * @param {(app: object, change: import('../app.js').Change) => void} fn
     * @returns {() => boolean} unsubscribes
     */
    subscribe(fn) {
      if (typeof fn !== 'function') throw new TypeError('subscribe needs a function');
      listeners.add(fn);
      return () => listeners.delete(fn);
    },

    /**
     * @param {string} id
     */
    setScheme(id) {
      validateScheme(id);
      if (id === state.scheme) return;
      apply({ scheme: id });
      notify('settings');
    },
    /**
     * @param {number} n
     */
    setLevels(n) {
      validateLevels(n);
      if (n === state.levels) return;
      apply({ levels: n });
      notify('settings');
    },
    /**
     * @param {string | null} id
     */
    setCompare(id) {
      if (id !== null) validateScheme(id, 'comparison scheme');
      if (id === state.compare) return;
      apply({ compare: id });
      notify('settings');
    },
    /**
     * @param {boolean} closed
     */
    setClosed(closed) {
      validateBoolean(closed, 'closed');
      if (closed === state.closed) return;
      if (closed) validateKeyframeCount(state.keyframes.length, true);
      commitKeyframes(state.keyframes, { closed });
    },
    /**
     * @param {string} layer
     * @param {boolean} on
     */
    setView(layer, on) {
      validateLayer(layer, on);
      if (state.view[layer] === on) return;
      state.view[layer] = on;
      notify('view');
    },

    /**
     * Replaces every keyframe (validated: throws and changes nothing on bad input).
     * @param {({ position: ArrayLike<number>, rotation?: ArrayLike<number>, phi?: ArrayLike<number> })[]} list
     */
    setKeyframes(list) {
      commitKeyframes(validateKeyframes(list, { closed: state.closed }));
    },
    /**
     * Changes keyframe i's position and/or rotation (or phi; validated). Inside a gesture (a
     * drag) the changes are one undo step together.
     * @param {number} i
     * @param {{ position?: ArrayLike<number>, rotation?: ArrayLike<number>, phi?: ArrayLike<number> }} change
     */
    updateKeyframe(i, change) {
      checkIndex(i);
      const what = `Keyframe ${i + 1}`;
      if (!isPlainObject(change)) refuse(MESSAGES.changeNotObject(what.toLowerCase()));
      const unknown = Object.keys(change).find((k) => !['position', 'rotation', 'phi'].includes(k)); // prettier-ignore
      if (unknown !== undefined) refuse(MESSAGES.changeUnknown(what.toLowerCase(), unknown));
      const current = state.keyframes[i];
      const turned = change.rotation !== undefined || change.phi !== undefined;
      const next = validateKeyframe(
        {
          position: change.position ?? current.position,
          ...(turned ? { rotation: change.rotation, phi: change.phi } : { rotation: current.rotation }), // prettier-ignore
        },
        what,
      );
      /** @type {(a: ArrayLike<number>, b: ArrayLike<number>) => boolean} */
      const same = (a, b) => Array.prototype.every.call(a, (x, k) => x === b[k]);
      if (same(next.position, current.position) && same(next.rotation, current.rotation)) return;
      const keyframes = state.keyframes.slice();
      keyframes[i] = next;
      commitKeyframes(keyframes);
    },
    /**
     * Inserts a keyframe after `after` (default: the selected one) and selects it.
     * @param {number} [after]
     * @param {{ position: ArrayLike<number>, rotation: ArrayLike<number> }} [keyframe]
     */
    insertKeyframe(after, keyframe) {
      const n = state.keyframes.length;
      // Given, `after` must be a keyframe; not given, it is the selected one (or the last).
      const valid = (/** @type {unknown} */ k) => Number.isInteger(k) && Number(k) >= 0 && Number(k) < n; // prettier-ignore
      if (after !== undefined && !valid(after)) refuse(MESSAGES.noKeyframeToInsertAfter(after, n));
      if (state.keyframes.length >= MAX_KEYFRAMES) refuse(MESSAGES.cannotInsert(MAX_KEYFRAMES));
      const i = after ?? (valid(state.selected) ? state.selected : n - 1);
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
          const position = stepBeyond(state.keyframes[n - 2].position, state.keyframes[n - 1].position); // prettier-ignore
          kf = { position, rotation: state.keyframes[n - 1].rotation };
        }
      }
      const next = validateKeyframe(kf, 'The new keyframe');
      const keyframes = state.keyframes.slice();
      keyframes.splice(i + 1, 0, next);
      commitKeyframes(keyframes, { selected: i + 1 });
    },
    /**
     * Deletes keyframe i (default: the selected one); refuses below MIN_KEYFRAMES.
     * @param {number} [i]
     */
    deleteKeyframe(i = state.selected) {
      const least = state.closed ? MIN_KEYFRAMES_CLOSED : MIN_KEYFRAMES;
      if (state.keyframes.length <= least) refuse(MESSAGES.cannotDelete(least, state.closed));
      checkIndex(i);
      const keyframes = state.keyframes.slice();
      keyframes.splice(i, 1);
      commitKeyframes(keyframes, { selected: Math.min(i, keyframes.length - 1) });
    },
    /**
     * Selects keyframe i (or none with -1).
     * @param {number} i
     */
    select(i) {
      if (i !== -1) checkIndex(i);
      if (i === state.selected) return;
      state.selected = i;
      notify('view');
    },
    /**
     * @param {string} id
     */
    loadPreset(id) {
      const preset = findPreset(id);
      if (!preset)
        refuse(
          `Unknown preset ${quote(id)}; the presets are ${listWords(PRESETS.map((p) => p.id))}.`,
        );
      clock.setTime(0);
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
      // The write-up's slower figures wait for this while a drag lasts.
      notify('gesture');
    },
    get inGesture() {
      return gesture !== null;
    },
    /**
     * @returns {boolean} whether anything changed
     */
    undo() {
      this.endGesture();
      const value = history.undo(valueLike);
      if (value) restore(value);
      return value !== null;
    },
    /**
     * @returns {boolean} whether anything changed
     */
    redo() {
      this.endGesture();
      const value = history.redo(valueLike);
      if (value) restore(value);
      return value !== null;
    },

    play() {
      if (clock.play()) notify('playback');
    },
    pause() {
      if (clock.pause()) notify('playback');
    },
    /**
     * @param {number} speed
     */
    setSpeed(speed) {
      clock.setSpeed(speed);
      notify('playback');
    },
    /**
     * @param {boolean} loop
     */
    setLoop(loop) {
      clock.setLoop(loop);
      notify('playback');
    },
    /**
     * Moves playback to time t in [0, 1].
     * @param {number} t
     */
    setTime(t) {
      clock.setTime(t);
      notify('playback');
    },
    /**
     * Advances playback by dtSeconds of wall time (called by the sketch once a frame).
     * @param {number} dtSeconds
     */
    advance(dtSeconds) {
      const segments = state.closed ? state.keyframes.length : state.keyframes.length - 1;
      if (clock.advance(dtSeconds, segments)) notify('playback');
    },

    /**
     * Sets (or with null removes) an extra path and object drawn in `color`. The frames are
     * checked, then kept as given (do not modify them afterwards; set them again instead).
     * @param {string} id
     * @param {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] } | null} overlayFrames
     * @param {{ color?: string | number[], label?: string, closed?: boolean }} [options]
     */
    setOverlay(
      id,
      overlayFrames,
      { color = SKETCH.overlay, label = String(id), closed = false } = {},
    ) {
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
      if (typeof label !== 'string' || label.length > MAX_OVERLAY_LABEL) {
        refuse(MESSAGES.overlayLabel(MAX_OVERLAY_LABEL));
      }
      const parsed = parseColor(color);
      overlays.set(id, { frames: overlayFrames, color: parsed, label: String(label), closed });
      overlaysVersion++;
      notify('view');
    },

    /**
     * @returns {import('./snapshot.js').Snapshot}
     */
    getSnapshot() {
      return {
        version: SNAPSHOT_VERSION,
        keyframes: copyKeyframes(state.keyframes),
        scheme: state.scheme,
        levels: state.levels,
        closed: state.closed,
        compare: state.compare,
        view: { ...state.view },
        speed: clock.speed,
        loop: clock.loop,
      };
    },
    /**
     * Applies a snapshot as the user's edit (an imported file, the console): one undo step
     * that takes back everything it set. Throws and changes nothing on bad input.
     * @param {unknown} snapshot any value (checked by validateSnapshot)
     */
    loadSnapshot(snapshot) {
      const s = validateSnapshot(snapshot, DEFAULTS);
      this.endGesture();
      const before = { ...editValue(), settings: settingsValue() };
      applySnapshot(s, { record: () => history.record(before) });
    },
    /**
     * Shows a snapshot as a new start, not as an edit: a restored save, another tab's change,
     * "Back to my setup". The undo history is cleared (undo must not take the page back to
     * what it showed before, which may be another tab's or the default setup) and a gesture
     * under way is dropped (its keyframe may no longer exist). Throws and changes nothing on
     * bad input.
     * @param {unknown} snapshot any value (checked by validateSnapshot)
     */
    restoreSnapshot(snapshot) {
      const s = validateSnapshot(snapshot, DEFAULTS);
      gesture = null;
      applySnapshot(s, { record: () => history.clear() });
    },
  };

  apply({});
  return store;
}
