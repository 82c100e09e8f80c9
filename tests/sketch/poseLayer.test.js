import { describe, expect, it } from 'vitest';
import { INSTANCE_FLOATS } from '../../src/sketch/meshLayer.js';
import { KEYFRAME_COLOR, writePoses } from '../../src/sketch/poseLayer.js';
import { MODEL_SCALE } from '../../src/sketch/poseModel.js';
import { createStore } from '../../src/state/store.js';

/** The keyframe instances written for `store`: [{ position, rotation }]. */
function keyframeInstances(store) {
  const { instances } = writePoses(new Float32Array(0), store, {
    hovered: -1,
    showKeyframes: true,
    showObjects: false,
  });
  return store.keyframes.map((_, i) => {
    const o = i * INSTANCE_FLOATS;
    const scale = (i === store.selected ? 1.08 : 1) * MODEL_SCALE;
    return {
      position: Array.from(instances.slice(o + 9, o + 12)),
      rotation: Array.from(instances.slice(o, o + 9), (x) => x / scale),
    };
  });
}

const close = (a, b) => a.every((x, k) => Math.abs(x - b[k]) < 1e-6);

describe('writePoses', () => {
  it.each(['four-point', 'log-exp', 'six-point', 'direct-r'])(
    'draws each keyframe where it is, for the interpolating scheme %s',
    (scheme) => {
      const store = createStore();
      store.setScheme(scheme);
      keyframeInstances(store).forEach((drawn, i) => {
        expect(close(drawn.position, store.keyframes[i].position)).toBe(true);
        expect(close(drawn.rotation, store.keyframes[i].rotation)).toBe(true);
      });
    },
  );

  it('draws the B-spline’s inner keyframes where they are, not at the path’s frame of their time', () => {
    const store = createStore();
    store.setScheme('b-spline');
    const stride = 2 ** store.levels;
    const drawn = keyframeInstances(store);
    const inner = store.keyframes.slice(1, -1);
    expect(inner.length).toBeGreaterThan(0);
    store.keyframes.forEach((kf, i) => {
      expect(close(drawn[i].position, kf.position)).toBe(true);
      expect(close(drawn[i].rotation, kf.rotation)).toBe(true);
    });
    // The path misses them: the frame at a keyframe's time is elsewhere.
    const frame = store.frames.positions[stride];
    expect(close(Array.from(frame), store.keyframes[1].position)).toBe(false);
  });

  it('colours the keyframes in their own colour', () => {
    const store = createStore();
    store.select(-1);
    const { instances } = writePoses(new Float32Array(0), store, {
      hovered: -1,
      showKeyframes: true,
      showObjects: false,
    });
    expect(Array.from(instances.slice(12, 15))).toEqual(
      Array.from(new Float32Array(KEYFRAME_COLOR)),
    );
  });
});
