import { describe, expect, it, vi } from 'vitest';
import { COMPARE_OVERLAY, createStore } from '../../src/state/store.js';
import { InputError } from '../../src/state/messages.js';
import { POSITION_LIMIT } from '../../src/state/limits.js';
import { PRESETS } from '../../src/state/presets.js';
import { diagnose, keyframeDetours } from '../../src/math/diagnostics.js';
import { densify } from '../../src/math/path.js';
import { isRotation } from '../helpers/rotations.js';
import { expectClose } from '../helpers/close.js';

const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];

describe('createStore', () => {
  it('starts from the default preset with frames for its scheme and levels', () => {
    const store = createStore();
    expect(store.keyframeCount).toBe(4);
    expect(store.frames.positions.length).toBe(3 * 2 ** store.levels + 1);
    expect(store.scheme).toBe('four-point');
  });

  it('keeps the keyframes exactly at multiples of 2^levels', () => {
    const store = createStore();
    const span = 2 ** store.levels;
    store.keyframes.forEach((kf, i) => {
      expectClose(store.frames.positions[i * span], kf.position, 0);
      expectClose(store.frames.rotations[i * span], kf.rotation, 1e-15);
    });
  });

  it('hands out copies of the keyframes that cannot change the state', () => {
    const store = createStore();
    store.keyframes[0].position[0] = 99;
    expect(store.keyframes[0].position[0]).not.toBe(99);
  });
});

describe('settings', () => {
  it('recomputes the frames when the scheme changes, and only then', () => {
    const store = createStore();
    const version = store.framesVersion;
    store.setScheme('four-point');
    expect(store.framesVersion).toBe(version);
    store.setScheme('direct-r');
    expect(store.framesVersion).toBe(version + 1);
    const dets = store.frames.rotations.map((R) => isRotation(R));
    expect(dets).toContain(false);
  });

  it.each(['six-point', 'log-exp-6', 'b-spline'])(
    'takes the scheme %s, compares with it, and carries it through a snapshot',
    (id) => {
      const store = createStore();
      store.setScheme(id);
      expect(store.frames.scheme).toBe(id);
      store.setCompare(id);
      expect(store.overlays.find(([key]) => key === COMPARE_OVERLAY)[1].frames.scheme).toBe(id);
      const snap = JSON.parse(JSON.stringify(store.getSnapshot()));
      const other = createStore();
      other.loadSnapshot(snap);
      expect([other.scheme, other.compare]).toEqual([id, id]);
    },
  );

  it('refuses an unknown scheme and keeps the old one', () => {
    const store = createStore();
    expect(() => store.setScheme('cubic')).toThrow(/Unknown scheme “cubic”; known schemes: linear/);
    expect(store.scheme).toBe('four-point');
  });

  it('accepts levels 0 and 8 and refuses 9 with a message', () => {
    const store = createStore();
    store.setLevels(0);
    expect(store.frames.positions.length).toBe(4);
    store.setLevels(8);
    expect(store.frames.positions.length).toBe(3 * 256 + 1);
    expect(() => store.setLevels(9)).toThrow(/from 0 to 8/);
    expect(() => store.setLevels(2.5)).toThrow(InputError);
    expect(store.levels).toBe(8);
  });

  it('notifies subscribers with the kind of change, and stops after unsubscribing', () => {
    const store = createStore();
    const seen = [];
    const stop = store.subscribe((_, change) => seen.push(change.kind));
    store.setScheme('slerp');
    store.setView('ghosts', false);
    store.updateKeyframe(1, { position: [0, 0, 1] });
    stop();
    store.setScheme('linear');
    expect(seen).toEqual(['settings', 'view', 'keyframes']);
  });

  it('computes the compare overlay with the second scheme and removes it again', () => {
    const store = createStore();
    store.setCompare('linear');
    const [[id, overlay]] = store.overlays;
    expect(id).toBe(COMPARE_OVERLAY);
    expect(overlay.frames.scheme).toBe('linear');
    expect(overlay.frames.positions.length).toBe(store.frames.positions.length);
    store.setCompare(null);
    expect(store.overlays).toEqual([]);
  });
});

describe('editing keyframes', () => {
  it('undoes and redoes a position edit', () => {
    const store = createStore();
    const before = store.keyframes[1].position;
    store.updateKeyframe(1, { position: [0, 0, 2] });
    expect(store.keyframes[1].position).toEqual([0, 0, 2]);
    expect(store.undo()).toBe(true);
    expect(store.keyframes[1].position).toEqual(before);
    expect(store.redo()).toBe(true);
    expect(store.keyframes[1].position).toEqual([0, 0, 2]);
  });

  it('makes a whole gesture one undo step', () => {
    const store = createStore();
    const before = store.keyframes[2].position;
    store.beginGesture();
    for (let k = 1; k <= 10; k++) store.updateKeyframe(2, { position: [k / 10, 0, 1] });
    store.endGesture();
    expect(store.keyframes[2].position).toEqual([1, 0, 1]);
    store.undo();
    expect(store.keyframes[2].position).toEqual(before);
    expect(store.canUndo).toBe(false);
  });

  it('records no step for a gesture that changed nothing', () => {
    const store = createStore();
    store.beginGesture();
    store.endGesture();
    expect(store.canUndo).toBe(false);
  });

  it('refuses a bad rotation without changing anything', () => {
    const store = createStore();
    const before = store.keyframes;
    const version = store.framesVersion;
    expect(() => store.updateKeyframe(0, { rotation: [1, 0, 0, 0, 1, 0, 0, 0, -1] })).toThrow(
      /not a rotation/,
    );
    expect(store.keyframes).toEqual(before);
    expect(store.framesVersion).toBe(version);
    expect(store.canUndo).toBe(false);
  });

  it('inserts a keyframe after the selected one on the path and selects it', () => {
    const store = createStore();
    store.select(1);
    const k = 1.5 * 2 ** store.levels;
    const middle = store.frames.positions[k];
    const turn = store.frames.rotations[k];
    store.insertKeyframe();
    expect(store.keyframeCount).toBe(5);
    expect(store.selected).toBe(2);
    expectClose(store.keyframes[2].position, middle, 0);
    expectClose(store.keyframes[2].rotation, turn, 1e-12);
  });

  it('adds a keyframe past the last one a step further on, kept inside the scene', () => {
    // Edge: the step 2b − a would leave the scene (|x| > POSITION_LIMIT) on one axis only.
    const store = createStore();
    const last = store.keyframeCount - 1;
    store.updateKeyframe(last - 1, { position: [POSITION_LIMIT - 10, 1, -2] });
    store.updateKeyframe(last, { position: [POSITION_LIMIT - 1, 2, -3] });
    store.select(last);
    store.insertKeyframe();
    expect(store.keyframeCount).toBe(last + 2);
    expect(store.keyframes[last + 1].position).toEqual([POSITION_LIMIT, 3, -4]);
    expect(store.keyframes[last + 1].rotation).toEqual(store.keyframes[last].rotation);
  });

  it('inserts a true rotation even on a direct-R path', () => {
    const store = createStore({ preset: 'large-turns' });
    store.setScheme('direct-r');
    store.select(1);
    store.insertKeyframe();
    expect(isRotation(store.keyframes[2].rotation)).toBe(true);
  });

  it('deletes the selected keyframe but never goes below two', () => {
    const store = createStore();
    store.deleteKeyframe();
    store.deleteKeyframe();
    expect(store.keyframeCount).toBe(2);
    expect(() => store.deleteKeyframe()).toThrow(
      /An open path needs at least 2 keyframes, so none was deleted\./,
    );
    expect(store.keyframeCount).toBe(2);
  });

  it('keeps three keyframes on a closed path', () => {
    const store = createStore({ preset: 'closed-loop' });
    while (store.keyframeCount > 3) store.deleteKeyframe(0);
    expect(() => store.deleteKeyframe(0)).toThrow(
      /A closed path needs at least 3 keyframes, so none was deleted\./,
    );
  });

  it('refuses setKeyframes with a hole, so a save never holds null', () => {
    const store = createStore();
    const before = store.getSnapshot();
    // eslint-disable-next-line no-sparse-arrays
    expect(() => store.setKeyframes([, store.keyframes[0]])).toThrow(/^Keyframe 1 is missing/);
    expect(() => store.setKeyframes(new Array(3))).toThrow(/^Keyframe 1 is missing/);
    expect(store.getSnapshot()).toEqual(before);
    expect(JSON.stringify(store.keyframes)).not.toContain('null');
  });

  it('refuses setKeyframes with a single keyframe and keeps the old ones', () => {
    const store = createStore();
    const before = store.keyframes;
    expect(() => store.setKeyframes([{ position: [0, 0, 0], rotation: I }])).toThrow(
      /At least 2 keyframes are needed, not 1\./,
    );
    expect(store.keyframes).toEqual(before);
  });
});

describe('presets', () => {
  it.each(PRESETS.map((p) => [p.id, p]))('loads %s with valid keyframes', (id, preset) => {
    const store = createStore();
    store.loadPreset(id);
    expect(store.closed).toBe(preset.closed);
    expect(store.keyframes.every((kf) => isRotation(kf.rotation))).toBe(true);
    store.undo();
    expect(store.keyframeCount).toBe(4);
  });

  it('has a θ = π crossing whose φ flips sign between two keyframes', () => {
    const store = createStore({ preset: 'crossing-pi' });
    // 170° and 190° about z: the stored matrices' z-turns are ±170°.
    const R2 = store.keyframes[2].rotation;
    const R3 = store.keyframes[3].rotation;
    expectClose(Math.atan2(R2[1], R2[0]), (170 * Math.PI) / 180, 1e-12);
    expectClose(Math.atan2(R3[1], R3[0]), (-170 * Math.PI) / 180, 1e-12);
  });
});

describe('overlays', () => {
  it('stores an overlay with its colour parsed and removes it with null', () => {
    const store = createStore();
    const listener = vi.fn();
    store.subscribe(listener);
    const frames = { positions: [[0, 0, 0]], rotations: [I] };
    store.setOverlay('check', frames, { color: '#ff8000', label: 'Your answer' });
    expect(store.overlays).toEqual([
      ['check', { frames, color: [1, 128 / 255, 0], label: 'Your answer', closed: false }],
    ]);
    store.setOverlay('check', null);
    expect(store.overlays).toEqual([]);
    expect(listener).toHaveBeenCalledTimes(2);
  });

  it('refuses frames of unequal lengths and bad colours', () => {
    const store = createStore();
    expect(() => store.setOverlay('x', { positions: [[0, 0, 0]], rotations: [] })).toThrow(
      /equal length/,
    );
    expect(() =>
      store.setOverlay('x', { positions: [[0, 0, 0]], rotations: [I] }, { color: 'blue' }),
    ).toThrow(/colour/);
    expect(store.overlays).toEqual([]);
  });
});

describe('snapshots', () => {
  it('restores everything the user set', () => {
    const a = createStore();
    a.setScheme('log-exp');
    a.setLevels(6);
    a.setCompare('slerp');
    a.setView('path', false);
    a.updateKeyframe(0, { position: [1, 2, 3] });
    const snapshot = JSON.parse(JSON.stringify(a.getSnapshot()));
    const b = createStore();
    b.loadSnapshot(snapshot);
    expect(b.getSnapshot()).toEqual(a.getSnapshot());
    expect(b.frames.positions.length).toBe(a.frames.positions.length);
  });

  /** A snapshot unlike the default in every field a file can set. */
  function importedSetup() {
    const other = createStore({ preset: 'closed-loop' });
    other.setScheme('slerp');
    other.setLevels(2);
    other.setCompare('linear');
    other.setView('ghosts', false);
    other.setSpeed(1.25);
    other.setLoop(false);
    return other.getSnapshot();
  }

  it('takes back everything a loaded snapshot set with one undo, and redoes it', () => {
    const store = createStore();
    store.updateKeyframe(0, { position: [1, 2, 3] });
    const before = store.getSnapshot();
    store.loadSnapshot(importedSetup());
    expect(store.getSnapshot()).toEqual(importedSetup());
    expect(store.undo()).toBe(true);
    expect(store.getSnapshot()).toEqual(before);
    expect(store.redo()).toBe(true);
    expect(store.getSnapshot()).toEqual(importedSetup());
    // The step before the import is a keyframe edit: it takes back the keyframe only.
    store.undo();
    store.setLevels(5);
    store.undo();
    expect(store.keyframes).toEqual(createStore().keyframes);
    expect(store.levels).toBe(5);
  });

  it('tells its listeners of a loaded snapshot once its undo step is there', () => {
    const store = createStore();
    const seen = [];
    store.subscribe((app) => seen.push(app.canUndo));
    store.loadSnapshot(importedSetup());
    expect(seen).toEqual([true, true, true]);
    seen.length = 0;
    store.restoreSnapshot(importedSetup());
    expect(seen).toEqual([false, false, false]);
  });

  it('shows a restored snapshot as a new start: no undo step, and the history is cleared', () => {
    const store = createStore();
    store.updateKeyframe(0, { position: [1, 2, 3] });
    store.restoreSnapshot(importedSetup());
    expect(store.getSnapshot()).toEqual(importedSetup());
    expect(store.canUndo).toBe(false);
    expect(store.undo()).toBe(false);
    expect(store.getSnapshot()).toEqual(importedSetup());
  });

  it('drops a gesture under way when a snapshot is restored, so its edits go no further', () => {
    const store = createStore();
    store.beginGesture();
    store.updateKeyframe(3, { position: [1, 2, 3] });
    const other = importedSetup();
    other.keyframes = other.keyframes.slice(0, 3);
    store.restoreSnapshot(other);
    expect(store.inGesture).toBe(false);
    store.endGesture();
    expect(store.canUndo).toBe(false);
    expect(store.keyframes).toEqual(other.keyframes);
  });

  it('refuses a bad snapshot and changes nothing', () => {
    const store = createStore();
    const before = store.getSnapshot();
    const bad = { ...before, levels: 12 };
    expect(() => store.loadSnapshot(bad)).toThrow(/from 0 to 8/);
    expect(() => store.loadSnapshot({ ...before, view: { fog: true } })).toThrow(
      /Unknown layer “fog”; the layers are keyframes, ghosts, path and object\./,
    );
    expect(store.getSnapshot()).toEqual(before);
  });
});

describe('playback', () => {
  it('advances time while playing and not while paused', () => {
    const store = createStore();
    store.advance(0.2);
    expectClose(store.time, (0.2 * store.speed) / 3, 1e-15);
    store.pause();
    store.advance(0.2);
    expectClose(store.time, (0.2 * store.speed) / 3, 1e-15);
  });

  it('maps time to the frame index', () => {
    const store = createStore();
    store.setTime(1);
    expect(store.frameIndex).toBe(store.frames.positions.length - 1);
    expect(() => store.setTime(2)).toThrow(/from 0 to 1/);
  });
});

describe('derived data', () => {
  it('gives the frames of any scheme and earlier pass as densify makes them', () => {
    const store = createStore();
    const options = { levels: store.levels, closed: store.closed };
    for (const scheme of ['linear', 'direct-r', 'log-exp']) {
      const expected = densify(store.keyframes, { ...options, scheme });
      expect(Array.from(store.framesOf(scheme).rotationData)).toEqual(
        Array.from(expected.rotationData),
      );
    }
    const previous = densify(store.keyframes, { ...options, scheme: 'slerp', levels: 2 });
    expect(store.framesOf('slerp', 2).count).toBe(previous.count);
    expect(Array.from(store.framesOf('slerp', 2).positionData)).toEqual(
      Array.from(previous.positionData),
    );
  });

  it('computes each thing once per change: the shown and compared frames are the ones drawn', () => {
    const store = createStore();
    store.setCompare('slerp');
    expect(store.framesOf(store.scheme)).toBe(store.frames);
    const compare = store.overlays.find(([id]) => id === COMPARE_OVERLAY)[1];
    expect(store.framesOf('slerp')).toBe(compare.frames);
    const diagnostics = store.diagnosticsOf('direct-r');
    expect(store.diagnosticsOf('direct-r')).toBe(diagnostics);
    expect(diagnostics).toEqual(diagnose(store.framesOf('direct-r')));
    expect(store.framesOf('log-exp', 3)).toBe(store.framesOf('log-exp', 3));
  });

  it('forgets everything derived from the old setup on a change', () => {
    const store = createStore();
    const before = store.framesOf('log-exp');
    const diagnostics = store.diagnosticsOf();
    store.updateKeyframe(1, { position: [0, 2, 0] });
    expect(store.framesOf('log-exp')).not.toBe(before);
    expect(store.diagnosticsOf()).not.toBe(diagnostics);
    expect(Array.from(store.framesOf('log-exp').positions[2 ** store.levels])).toEqual([0, 2, 0]);
  });

  it('refuses an unknown scheme or level with a message', () => {
    const store = createStore();
    expect(() => store.framesOf('cubic')).toThrow(/unknown scheme/i);
    expect(() => store.framesOf('linear', 9)).toThrow(RangeError);
  });
});

describe('keyframeDetours', () => {
  it('says where φ takes the long way, once per change of the keyframes', () => {
    const store = createStore();
    const detours = store.keyframeDetours;
    expect(store.keyframeDetours).toBe(detours);
    expect(detours).toEqual(keyframeDetours(store.keyframes.map((k) => k.rotation)));
    store.loadPreset('crossing-pi');
    expect(store.keyframeDetours.some((d) => d.longWay)).toBe(true);
  });
});

describe('endGesture', () => {
  it('tells subscribers once that a gesture ended, and nothing when none was under way', () => {
    const store = createStore();
    const kinds = [];
    store.subscribe((_app, { kind }) => kinds.push(kind));
    store.endGesture();
    expect(kinds).toEqual([]);
    store.beginGesture();
    expect(store.inGesture).toBe(true);
    store.endGesture();
    store.endGesture();
    expect(kinds).toEqual(['gesture']);
    expect(store.inGesture).toBe(false);
  });
});
