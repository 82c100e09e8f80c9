// densify 'four-point' beside a single-purpose kernel of the same algorithm (the seed's:
// at each level R → φ, the 4-point rule on positions and on φ, φ → R for the new frames),
// written straight on Float64Arrays: one pass per level, no generic dimension loop, no
// allocation per level beyond that level's output. Both use the same rotation conversions
// (src/math/rotation.js). densify also keeps each frame's φ from level to level instead of
// converting every R back to φ (the same φ to rounding, src/math/path.js), which the kernel,
// as the seed does, repeats at every level. Goal: within 1.2×.
// Usage: node bench/kernel.js
import { densify } from '../src/math/path.js';
import { phiToR, phiToRUnchecked, RToPhiUnchecked } from '../src/math/rotation.js';
import { FOUR_POINT_TENSION } from '../src/math/subdivision.js';
import { expectClose } from '../tests/helpers/close.js';
import { recordFigures } from './record.js';

const N = 20;
const LEVELS = 8;
const keyframes = Array.from({ length: N }, (_, i) => ({
  position: [i, Math.sin(i), Math.cos(0.7 * i)],
  rotation: phiToR([Math.sin(i) * 1.4, Math.cos(1.3 * i) * 1.1, 0.15 * i - 1]),
}));

/** The 4-point scheme on an open path, as one tight loop per level. */
function fourPointKernel(list, levels, w = FOUR_POINT_TENSION) {
  const a = -w;
  const b = 0.5 + w;
  let n = list.length;
  let pos = new Float64Array(n * 3);
  let rot = new Float64Array(n * 9);
  list.forEach((k, i) => {
    pos.set(k.position, i * 3);
    rot.set(k.rotation, i * 9);
  });
  const phi = new Float64Array(((n - 1) * 2 ** levels + 1) * 3);
  for (let level = 0; level < levels; level++) {
    const m = 2 * n - 1;
    const nextPos = new Float64Array(m * 3);
    const nextRot = new Float64Array(m * 9);
    for (let i = 0; i < n; i++) {
      RToPhiUnchecked(rot, phi, i * 9, i * 3);
      nextPos[6 * i] = pos[3 * i];
      nextPos[6 * i + 1] = pos[3 * i + 1];
      nextPos[6 * i + 2] = pos[3 * i + 2];
      for (let k = 0; k < 9; k++) nextRot[18 * i + k] = rot[9 * i + k];
    }
    for (let i = 0; i < n - 1; i++) {
      const p0 = 3 * (i > 0 ? i - 1 : 0), p1 = 3 * i, p2 = 3 * i + 3; // prettier-ignore
      const p3 = 3 * (i + 2 < n ? i + 2 : n - 1);
      const o = 6 * i + 3;
      nextPos[o] = a * (pos[p0] + pos[p3]) + b * (pos[p1] + pos[p2]);
      nextPos[o + 1] = a * (pos[p0 + 1] + pos[p3 + 1]) + b * (pos[p1 + 1] + pos[p2 + 1]);
      nextPos[o + 2] = a * (pos[p0 + 2] + pos[p3 + 2]) + b * (pos[p1 + 2] + pos[p2 + 2]);
      const x = a * (phi[p0] + phi[p3]) + b * (phi[p1] + phi[p2]);
      const y = a * (phi[p0 + 1] + phi[p3 + 1]) + b * (phi[p1 + 1] + phi[p2 + 1]);
      const z = a * (phi[p0 + 2] + phi[p3 + 2]) + b * (phi[p1 + 2] + phi[p2 + 2]);
      phiToRUnchecked(x, y, z, nextRot, (2 * i + 1) * 9);
    }
    pos = nextPos;
    rot = nextRot;
    n = m;
  }
  return { positionData: pos, rotationData: rot, count: n };
}

/** Median milliseconds of fn over interleaved runs, after a warm-up. */
function timeBoth(fns, budgetMs = 1500) {
  for (let k = 0; k < 10; k++) fns.forEach((fn) => fn());
  const samples = fns.map(() => []);
  const start = performance.now();
  while (performance.now() - start < budgetMs || samples[0].length < 20) {
    fns.forEach((fn, j) => {
      const t0 = performance.now();
      fn();
      samples[j].push(performance.now() - t0);
    });
  }
  return samples.map((s) => s.sort((x, y) => x - y)[Math.floor(s.length / 2)]);
}

// Same algorithm, same numbers (to rounding): otherwise the comparison would mean nothing.
const ours = densify(keyframes, { scheme: 'four-point', levels: LEVELS });
const kernel = fourPointKernel(keyframes, LEVELS);
expectClose(ours.positionData, kernel.positionData, 1e-12);
expectClose(ours.rotationData, kernel.rotationData, 1e-12);

const [densifyMs, kernelMs] = timeBoth([
  () => densify(keyframes, { scheme: 'four-point', levels: LEVELS }),
  () => fourPointKernel(keyframes, LEVELS),
]);
console.log(`four-point at ${N} keyframes × ${LEVELS} levels (${kernel.count} frames), medians`);
console.log(`  densify                         ${densifyMs.toFixed(3)} ms`);
console.log(`  baseline: single-purpose kernel ${kernelMs.toFixed(3)} ms`);
console.log(
  `  ratio                           ${(densifyMs / kernelMs).toFixed(2)}×   (goal ≤ 1.2×)`,
);
await recordFigures('kernel', { densify: [densifyMs, kernelMs] });
