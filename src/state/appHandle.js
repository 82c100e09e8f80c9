/**
 * @typedef {ReturnType<typeof import('./store.js').createStore>} Store
 * @typedef {import('../sketch/sketch.js').SketchView} SketchView what the sketch adds to the store
 * @typedef {import('../app.js').PoseApp} PoseApp
 */
import { checkNumbers } from './keyframes.js';
import { MESSAGES, refuse } from './messages.js';

// window.app: the store's methods plus what only the sketch knows (canvas, screen positions,
// timings). Documented in docs/ARCHITECTURE.md and docs/GUIDE.md.

/**
 * Builds the handle from the store and the sketch's view handle. Reading a property always
 * gives the current value (keyframes and snapshots as copies).
 * @param {Store} store
 * @param {SketchView} view
 * @returns {PoseApp}
 */
export function createAppHandle(store, view) {
  const app = Object.create(store);
  Object.defineProperties(app, {
    canvas: { get: () => view.canvas, enumerable: true },
    stats: { get: () => view.stats, enumerable: true },
    camera: { get: () => view.camera, enumerable: true },
    hovered: { get: () => view.hovered, enumerable: true },
    dragMode: { get: () => view.dragMode, enumerable: true },
  });
  // Checked here as the store checks its arguments: an InputError with a sentence.
  app.screenPositionOf = (/** @type {number} */ i) => {
    const n = store.keyframeCount;
    if (!Number.isInteger(i) || i < 0 || i >= n) refuse(MESSAGES.noKeyframe(i, n));
    return view.screenPositionOf(i);
  };
  app.screenPositionOfPoint = (/** @type {ArrayLike<number>} */ point) =>
    view.screenPositionOfPoint(checkNumbers(point, 3, 'The point'));
  app.p5 = view.p5;
  app.setDragMode = (/** @type {SketchView['dragMode']} */ mode) => view.setDragMode(mode);
  app.setCamera = (/** @type {SketchView['camera']} */ orbit) => view.setCamera(orbit);
  app.resetStats = () => view.resetStats();
  /** Frames every keyframe and the whole path (the "Fit view" control). */
  app.fitView = () => view.fitView();
  // A new scene (a preset, an imported file, a link, another tab's change, setKeyframes) is
  // framed at once.
  for (const name of /** @type {const} */ ([
    'setKeyframes',
    'loadPreset',
    'loadSnapshot',
    'restoreSnapshot',
  ])) {
    // Called on the store: its methods call each other through `this`.
    const methods = /** @type {Record<string, (...args: unknown[]) => unknown>} */ (
      /** @type {unknown} */ (store)
    );
    /** @type {Record<string, unknown>} */ (app)[name] = (/** @type {unknown[]} */ ...args) => {
      const result = methods[name](...args);
      view.fitView();
      return result;
    };
  }
  // What tsc checks against PoseApp: the store's state and methods and the sketch's view.
  /** @type {Store & Omit<SketchView, 'firstFrame'>} */
  const handle = app;
  return handle;
}
