/**
 * @typedef {ReturnType<typeof import('./store.js').createStore>} Store
 * @typedef {{ canvas: HTMLCanvasElement | null, stats: object, camera: object | null,
 *   hovered: number, dragMode: string, p5: object | null,
 *   screenPositionOf(i: number): { x: number, y: number } | null,
 *   screenPositionOfPoint(point: ArrayLike<number>): { x: number, y: number } | null,
 *   setDragMode(mode: string): void, setCamera(orbit: object): void, resetStats(): void,
 *   fitView(): void }} SketchView what the sketch adds to the store (sketch.js)
 * @typedef {Store & SketchView} App window.app: the store's state and methods and the sketch's view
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
 * @returns {App}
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
  app.setDragMode = (/** @type {string} */ mode) => view.setDragMode(mode);
  app.setCamera = (/** @type {object} */ orbit) => view.setCamera(orbit);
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
  return app;
}
