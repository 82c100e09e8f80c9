// npm run bench: densify 20 keyframes × 8 levels (4,865 frames) with each scheme, timed beside
// the straightforward baseline of bench/baseline.js in the same run. Prints medians, and the
// largest entry difference between the two paths, to show that both compute the same frames.
import { densify, SCHEMES } from '../src/math/path.js';
import { phiToR, toRows } from '../src/math/rotation.js';
import { densifyBaseline } from './baseline.js';
import { cpuTime } from './cpuTime.js';
import { recordFigures } from './record.js';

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

const time = cpuTime;

const frames = (N - 1) * 2 ** LEVELS + 1;
console.log(
  `densify: ${N} keyframes × ${LEVELS} levels = ${frames} frames (median CPU time of repeated runs)\n`,
);
/** Largest entry difference between our rotations and the baseline's (its rows). */
function largestDifference(ours, base) {
  let worst = 0;
  ours.rotations.forEach((R, k) => {
    const rows = base.rotations[k];
    for (let i = 0; i < 3; i++)
      for (let j = 0; j < 3; j++) worst = Math.max(worst, Math.abs(R[j * 3 + i] - rows[i][j]));
  });
  return worst;
}

/** @type {Record<string, number | [number, number]>} */
const figures = {};
const rows = SCHEMES.map(({ id }) => {
  const ours = time(() => densify(keyframes, { scheme: id, levels: LEVELS }));
  const base = time(
    () => densifyBaseline(baselineKeyframes, { scheme: id, levels: LEVELS }),
    600,
    1,
  );
  const same = largestDifference(
    densify(keyframes, { scheme: id, levels: LEVELS }),
    densifyBaseline(baselineKeyframes, { scheme: id, levels: LEVELS }),
  );
  figures[`${id}.ms`] = [ours, base];
  figures[`${id}.maxDeltaR`] = same;
  return {
    scheme: id,
    ms: ours.toFixed(3),
    'ns/frame': ((ours * 1e6) / frames).toFixed(0),
    'baseline ms': base.toFixed(3),
    'baseline ns/frame': ((base * 1e6) / frames).toFixed(0),
    'speed-up': `${(base / ours).toFixed(1)}×`,
    // The two compute the same frames: only the textbook formulas' rounding differs.
    'max |ΔR|': same.toExponential(0),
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
await recordFigures('run', figures);
