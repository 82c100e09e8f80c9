// The step-through's explainFrame with the earlier passes taken from a real store, one store
// per keyframes and settings.
import { explainFrame } from '../../src/ui/page/figures/stepThrough.js';
import { createTestApp } from './app.js';

const apps = new Map();

/** explainFrame of frame `index` for a store holding `list` with `settings`. */
export function explain(list, settings, index) {
  const key = JSON.stringify([list, settings]);
  if (!apps.has(key)) apps.set(key, createTestApp({ keyframes: list, ...settings }));
  const app = apps.get(key);
  return explainFrame(settings, index, (level) => app.framesOf(settings.scheme, level));
}
