// npm run bench: the self-check's own time in Node, what the worker spends inside its 2 s
// limit. The subdivide checks (three written functions, levels 1–6) are timed beside the
// conversion checks of the same run, the baseline the worker has always had to fit; and the
// "Animate" pipeline (the student's subdivide applied 8 times to 20 keyframes) beside the
// page's densify of the same path. Student code here is the careful implementation of the
// tests, compiled with the Function constructor as in the worker. Prints medians.
import { densify } from '../src/math/path.js';
import { phiToR } from '../src/math/rotation.js';
import { wrapStudentFunctions } from '../src/selfcheck/bridge.js';
import { runChecks } from '../src/selfcheck/checks.js';
import { compileStudentCode, sourceLineOf } from '../src/selfcheck/compile.js';
import { wrapStudentSubdivides } from '../src/selfcheck/subdivideBridge.js';
import { runSubdivideChecks } from '../src/selfcheck/subdivideChecks.js';
import { subdivideTimes } from '../src/selfcheck/subdividePaths.js';
import { ALL_CORRECT } from '../tests/selfcheck/subdivideStudents.js';

/**
 * Median wall milliseconds of fn over repeated runs after a warm-up, for about `budgetMs`, its
 * worst, and the mean CPU milliseconds of the process per run (less swayed by a busy machine).
 */
function time(fn, budgetMs = 1500) {
  for (let k = 0; k < 3; k++) fn();
  const samples = [];
  const start = performance.now();
  const cpu0 = process.cpuUsage();
  while (performance.now() - start < budgetMs || samples.length < 5) {
    const t0 = performance.now();
    fn();
    samples.push(performance.now() - t0);
  }
  const cpu = process.cpuUsage(cpu0);
  samples.sort((a, b) => a - b);
  return {
    median: samples[Math.floor(samples.length / 2)],
    worst: samples.at(-1),
    cpu: (cpu.user + cpu.system) / 1000 / samples.length,
  };
}

const compiled = compileStudentCode(ALL_CORRECT);
const student = wrapStudentFunctions(compiled, { locate: sourceLineOf });
const subdivides = wrapStudentSubdivides(compiled, { locate: sourceLineOf });

const conversions = time(() => runChecks(student));
const subdivide = time(() => runSubdivideChecks(student, subdivides));
console.log('self-check, one "Run checks" (median and worst of repeated runs, ms)\n');
console.table([
  { part: 'conversion checks (baseline)', ms: conversions.median.toFixed(1), 'worst ms': conversions.worst.toFixed(1), 'cpu ms': conversions.cpu.toFixed(1) }, // prettier-ignore
  { part: 'subdivide checks, 3 functions', ms: subdivide.median.toFixed(1), 'worst ms': subdivide.worst.toFixed(1), 'cpu ms': subdivide.cpu.toFixed(1), 'vs baseline (cpu)': `${(subdivide.cpu / conversions.cpu).toFixed(1)}×`, 'vs baseline': `${(subdivide.median / conversions.median).toFixed(1)}×` }, // prettier-ignore
]);

const N = 20;
const LEVELS = 8;
const keyframes = Array.from({ length: N }, (_, i) => ({
  position: [i, Math.sin(i), Math.cos(0.7 * i)],
  rotation: Array.from(phiToR([Math.sin(i) * 1.4, Math.cos(1.3 * i) * 1.1, 0.15 * i - 1])),
}));
const page = time(() => densify(keyframes, { scheme: 'four-point', levels: LEVELS }), 800);
const theirs = time(
  () => subdivideTimes(subdivides.subdivide, 'subdivide', keyframes, LEVELS),
  1500,
);
const frames = (N - 1) * 2 ** LEVELS + 1;
console.log(`\n"Animate": ${N} keyframes × ${LEVELS} levels = ${frames} frames, 4-point (ms)\n`);
console.table([
  { path: 'page densify (baseline)', ms: page.median.toFixed(2) },
  { path: 'student subdivide × 8, through the bridge', ms: theirs.median.toFixed(1), 'vs baseline': `${(theirs.median / page.median).toFixed(0)}×` }, // prettier-ignore
]);
