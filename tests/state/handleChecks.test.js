// Every call of window.app checks its arguments as the others do: bad input gets one
// InputError with a sentence and changes nothing; sizes are bounded by the page's limits.
import { describe, expect, it } from 'vitest';
import { MAX_OVERLAY_FRAMES } from '../../src/state/overlays.js';
import { quote } from '../../src/state/messages.js';
import { createStore } from '../../src/state/store.js';
import { createSceneCamera } from '../../src/sketch/sceneCamera.js';
import { refusalOf } from './refusal.js';
import { createTestApp } from '../helpers/app.js';

/** Expects `fn` to throw an InputError matching `pattern` and to leave `app` as it was. */
function expectRefused(app, fn, pattern) {
  const before = JSON.stringify([app.getSnapshot(), app.overlays, app.selected]);
  const message = refusalOf(fn);
  expect(message).toMatch(pattern);
  expect(message).toMatch(/[.!]$/);
  expect(JSON.stringify([app.getSnapshot(), app.overlays, app.selected])).toBe(before);
}

const frames = (n) => ({
  positions: Array.from({ length: n }, () => [0, 0, 0]),
  rotations: Array.from({ length: n }, () => [1, 0, 0, 0, 1, 0, 0, 0, 1]),
});

describe('insertKeyframe', () => {
  it('refuses an `after` that is no keyframe (NaN, −5, 1e9, 1.5, text, null)', () => {
    const app = createStore();
    for (const after of [NaN, -5, 1e9, 1.5, '1', null]) {
      expectRefused(app, () => app.insertKeyframe(after), /^There is no keyframe “.*” to insert after \(there are 4, numbered from 0\)\.$/); // prettier-ignore
    }
  });
  it('still inserts after the selected keyframe, or the last, when `after` is not given', () => {
    const app = createStore();
    app.insertKeyframe();
    expect(app.keyframeCount).toBe(5);
    app.select(0);
    app.insertKeyframe();
    expect(app.selected).toBe(1);
  });
});

describe('updateKeyframe', () => {
  it('refuses a change that is not an object, or that has a field a keyframe has not', () => {
    const app = createStore();
    for (const change of [null, undefined, 3, 'x', [1, 2, 3]]) {
      expectRefused(app, () => app.updateKeyframe(0, change), /^The change of keyframe 1 must be an object/); // prettier-ignore
    }
    expectRefused(app, () => app.updateKeyframe(0, { pos: [1, 2, 3] }), /has “pos”, which a keyframe does not have/); // prettier-ignore
  });
  it('takes phi as setKeyframes does, and refuses phi and rotation given together', () => {
    const app = createStore();
    app.updateKeyframe(0, { phi: [0, 0, Math.PI / 2] });
    expect(app.keyframes[0].rotation.map((x) => Math.round(x * 1e12) / 1e12)).toEqual([0, 1, 0, -1, 0, 0, 0, 0, 1]); // prettier-ignore
    const both = { phi: [0, 0, 1], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] };
    expectRefused(app, () => app.updateKeyframe(1, both), /^Keyframe 2 gives both a rotation and phi: give one of them, not both\.$/); // prettier-ignore
    const list = app.keyframes.map((kf, i) => (i === 2 ? { ...kf, phi: [0, 0, 1] } : kf));
    expectRefused(app, () => app.setKeyframes(list), /^Keyframe 3 gives both a rotation and phi/);
  });
});

describe('setOverlay', () => {
  it('refuses more frames than the page’s longest path, before reading them', () => {
    const app = createStore();
    expect(MAX_OVERLAY_FRAMES).toBe(32 * 2 ** 8);
    app.setOverlay('mine', frames(MAX_OVERLAY_FRAMES));
    expect(app.overlays.length).toBe(1);
    expectRefused(app, () => app.setOverlay('mine', frames(MAX_OVERLAY_FRAMES + 1)), /at most 8192 frames \(the page's longest path\), not 8193\.$/); // prettier-ignore
    const huge = { positions: new Array(1e6), rotations: new Array(1e6) };
    expectRefused(app, () => app.setOverlay('big', huge), /not 1000000\.$/);
  });
  it('refuses a label that is not text, or longer than 80 characters', () => {
    const app = createStore();
    expectRefused(app, () => app.setOverlay('mine', frames(2), { label: 42 }), /label must be text of at most 80 characters/); // prettier-ignore
    expectRefused(app, () => app.setOverlay('x'.repeat(81), frames(2)), /label must be text/);
  });
});

describe('screenPositionOf and screenPositionOfPoint', () => {
  it('refuse what is no keyframe or no point with an InputError, as the store does', () => {
    const app = createTestApp();
    for (const i of [1e9, -1, 1.5, '1', NaN, null]) {
      expect(refusalOf(() => app.screenPositionOf(i))).toBe(`There is no keyframe ${String(i)} (there are 4, numbered from 0).`); // prettier-ignore
    }
    expect(refusalOf(() => app.screenPositionOfPoint(null))).toBe('The point must be a list of 3 numbers.'); // prettier-ignore
    expect(refusalOf(() => app.screenPositionOfPoint([NaN, 0, 0]))).toMatch(/^The point, entry 1, is not a finite number/); // prettier-ignore
    expect(app.screenPositionOf(3)).toBe(null);
    expect(app.screenPositionOfPoint([0, 0, 0])).toBe(null);
  });
});

describe('setCamera', () => {
  it('refuses what is not an orbit with an InputError and a sentence', () => {
    const camera = createSceneCamera({ width: 800, height: 500 });
    const before = camera.orbit;
    for (const junk of [
      null,
      'x',
      {},
      { yaw: 0, pitch: 0, distance: 10, target: 'abc' },
      { yaw: NaN, pitch: 0, distance: 1, target: [0, 0, 0] },
    ]) {
      // prettier-ignore
      expect(refusalOf(() => camera.set(junk))).toBe('A camera must be { yaw, pitch, distance, target: [x, y, z] }, each a finite number.'); // prettier-ignore
    }
    expect(camera.orbit).toEqual(before);
  });
});

describe('quote', () => {
  it('quotes what JSON cannot write (a BigInt, a cycle) instead of throwing', () => {
    const cycle = {};
    cycle.self = cycle;
    expect(quote(10n)).toBe('“10n”');
    expect(quote(cycle)).toBe('“[object Object]”');
  });
});
