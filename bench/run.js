// npm run bench: densify 20 keyframes × 8 levels (4,865 frames) with each scheme, timed beside
// the straightforward baseline of bench/baseline.js in the same run. Prints medians.
import { densify, SCHEMES } from '../src/math/path.js';
import { phiToR, toRows } from '../src/math/rotation.js';
import { densifyBaseline } from './baseline.js';

const N = 20;
const LEVELS = 8;
const keyframes = Array.from({ length: N }, (_, i) => ({
  position: [i, Math.sin(i), Math.cos(0.7 * i)],
  rotation: phiToR([Math.sin(i) * 1.4, Math.cos(1.3 * i) * 1.1, 0.15 * i - 1]),
}));
const baselineKeyframes = keyframes.map((k) => ({
  position: k.position,
  rotation: toRows(k.rotation),
}));

/** Median milliseconds of fn over repeated runs after a warm-up, for about `budgetMs`. */
function time(fn, budgetMs = 600) {
  for (let k = 0; k < 5; k++) fn();
  const samples = [];
  const start = performance.now();
  while (performance.now() - start < budgetMs || samples.length < 10) {
    const t0 = performance.now();
    fn();
    samples.push(performance.now() - t0);
  }
  samples.sort((a, b) => a - b);
  return samples[Math.floor(samples.length / 2)];
}

const frames = (N - 1) * 2 ** LEVELS + 1;
console.log(
  `densify: ${N} keyframes × ${LEVELS} levels = ${frames} frames (median of repeated runs)\n`,
);
const rows = SCHEMES.map(({ id }) => {
  const ours = time(() => densify(keyframes, { scheme: id, levels: LEVELS }));
  const base = time(() => densifyBaseline(baselineKeyframes, { scheme: id, levels: LEVELS }));
  return {
    scheme: id,
    ms: ours.toFixed(3),
    'ns/frame': ((ours * 1e6) / frames).toFixed(0),
    'baseline ms': base.toFixed(3),
    'baseline ns/frame': ((base * 1e6) / frames).toFixed(0),
    'speed-up': `${(base / ours).toFixed(1)}×`,
  };
});
console.table(rows);

const before = process.memoryUsage().heapUsed;
const kept = densify(keyframes, { scheme: 'four-point', levels: LEVELS });
const after = process.memoryUsage().heapUsed;
console.log(
  `four-point output: ${(kept.positionData.byteLength + kept.rotationData.byteLength) / 1024} KiB of frame data` +
    ` (heap grew by ~${Math.round((after - before) / 1024)} KiB including views)`,
);
