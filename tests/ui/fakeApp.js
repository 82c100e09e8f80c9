// A small stand-in for `window.app` (docs/ARCHITECTURE.md) built on the real math core, for
// testing the page's parts without the sketch.
import { densify, validateKeyframes, validateLevels, validateScheme } from '../../src/math/path.js';
import { phiToR } from '../../src/math/rotation.js';

/** Four keyframes with large, non-commuting turns. */
export function defaultKeyframes() {
  return [
    { position: [-3, 0, 0], rotation: Array.from(phiToR([0, 0, 0])) },
    { position: [-1, 1, 0.5], rotation: Array.from(phiToR([0, 0, 2.2])) },
    { position: [1, -1, 0], rotation: Array.from(phiToR([2.0, 0.5, 0])) },
    { position: [3, 0, 1], rotation: Array.from(phiToR([0.3, 2.6, 0.4])) },
  ];
}

const copyKeyframes = (list) =>
  list.map((k) => ({ position: Array.from(k.position), rotation: Array.from(k.rotation) }));

/** Creates the fake app. `canvas` (optional) becomes app.canvas. */
export function createFakeApp({ canvas = null, keyframes = defaultKeyframes() } = {}) {
  const listeners = new Set();
  const state = {
    keyframes: copyKeyframes(keyframes),
    scheme: 'four-point',
    levels: 4,
    compare: null,
    closed: false,
    view: { ghosts: true },
  };
  let frames = null;
  const recompute = () => {
    frames = densify(state.keyframes, state);
  };
  recompute();
  const emit = (kind) => listeners.forEach((fn) => fn(app, { kind }));
  const app = {
    overlays: new Map(),
    time: 0,
    frameIndex: 0,
    canvas,
    get keyframes() {
      return copyKeyframes(state.keyframes);
    },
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
    setScheme(id) {
      validateScheme(id);
      state.scheme = id;
      recompute();
      emit('settings');
    },
    setLevels(n) {
      validateLevels(n);
      state.levels = n;
      recompute();
      emit('settings');
    },
    setCompare(id) {
      if (id !== null) validateScheme(id);
      state.compare = id;
      emit('settings');
    },
    setKeyframes(list) {
      validateKeyframes(list, state);
      state.keyframes = copyKeyframes(list);
      recompute();
      emit('keyframes');
    },
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
    setOverlay(id, overlayFrames, options = {}) {
      if (overlayFrames === null) app.overlays.delete(id);
      else app.overlays.set(id, { frames: overlayFrames, ...options });
    },
    getSnapshot() {
      return JSON.parse(JSON.stringify({ ...state, keyframes: copyKeyframes(state.keyframes) }));
    },
    loadSnapshot(snapshot) {
      validateKeyframes(snapshot.keyframes, snapshot);
      validateScheme(snapshot.scheme ?? state.scheme);
      validateLevels(snapshot.levels ?? state.levels);
      Object.assign(state, snapshot, { keyframes: copyKeyframes(snapshot.keyframes) });
      recompute();
      emit('keyframes');
    },
    setFrameIndex(i) {
      app.frameIndex = i;
      app.time = i / (frames.count - 1);
    },
  };
  return app;
}
