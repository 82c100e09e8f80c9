// The real store behind an app handle, for tests of the page's parts in Node: a stub stands
// in for the sketch's view (no canvas, no p5), everything else is what the page runs.
import { phiToR } from '../../src/math/rotation.js';
import { createAppHandle } from '../../src/state/appHandle.js';
import { createStore } from '../../src/state/store.js';

/** Four keyframes with large, non-commuting turns. */
export function defaultKeyframes() {
  return [
    { position: [-3, 0, 0], rotation: Array.from(phiToR([0, 0, 0])) },
    { position: [-1, 1, 0.5], rotation: Array.from(phiToR([0, 0, 2.2])) },
    { position: [1, -1, 0], rotation: Array.from(phiToR([2.0, 0.5, 0])) },
    { position: [3, 0, 1], rotation: Array.from(phiToR([0.3, 2.6, 0.4])) },
  ];
}

/** What the sketch adds to the handle, with nothing drawn. */
function stubView(canvas) {
  return {
    canvas,
    stats: {},
    camera: null,
    hovered: -1,
    dragMode: 'move',
    p5: null,
    screenPositionOf: () => null,
    screenPositionOfPoint: () => null,
    setDragMode() {},
    resetStats() {},
  };
}

/**
 * Creates the app handle on a new store holding `keyframes`, with `settings` ({ scheme,
 * levels, closed, compare }, each optional) applied.
 */
export function createTestApp({ keyframes = defaultKeyframes(), canvas = null, ...settings } = {}) {
  const store = createStore();
  const app = createAppHandle(store, stubView(canvas));
  store.bindHandle(app);
  if (settings.closed !== undefined) store.setClosed(settings.closed);
  store.setKeyframes(keyframes);
  if (settings.scheme !== undefined) store.setScheme(settings.scheme);
  if (settings.levels !== undefined) store.setLevels(settings.levels);
  if (settings.compare !== undefined) store.setCompare(settings.compare);
  return app;
}
