// node bench/selfcheck.js: the self-check's own time in Node, what the worker spends on a run,
// with the student's code in the engine (QuickJS in WebAssembly, engine.js) beside
// the same code compiled by V8's Function constructor, as the worker ran it before the engine
// (the baseline, measured in the same run). "Run checks" is the conversion checks and the
// subdivide checks (three written functions, levels 1–6); "Animate" at the largest setup,
// MAX_KEYFRAMES × MAX_LEVELS, is the linear and 4-point paths on the student's phiToR and
// RTophi, and each of their three subdivide functions applied MAX_LEVELS times. Student code is
// the careful implementation of the tests. Prints medians, the worst run, and the first run,
// which is what a fresh worker meets. Takes about 30 s, so it is not part of npm run bench.
// bench/selfcheckPage.js times the same on the built page, from the click to the answer.
import { MAX_KEYFRAMES, MAX_LEVELS } from '../src/math/limits.js';
import { phiToR } from '../src/math/rotation.js';
import { wrapStudentFunctions } from '../src/selfcheck/bridge.js';
import { runChecks } from '../src/selfcheck/checks.js';
import { compileStudentCode, OPTIONAL_FUNCTIONS, REQUIRED_FUNCTIONS } from '../src/selfcheck/compile.js'; // prettier-ignore
import { loadEngine } from '../src/selfcheck/engine.js';
import { densifyWith } from '../src/selfcheck/studentPath.js';
import { SUBDIVIDE_VARIANTS, wrapStudentSubdivides } from '../src/selfcheck/subdivideBridge.js';
import { runSubdivideChecks } from '../src/selfcheck/subdivideChecks.js';
import { subdivideTimes } from '../src/selfcheck/subdividePaths.js';
import { ALL_CORRECT } from '../tests/selfcheck/subdivideStudents.js';
import { recordFigures } from './record.js';

/**
 * Milliseconds of fn: its first run (as in the worker, which is fresh for every request, with
 * the engine's WebAssembly not yet optimised by V8), and the median and worst of repeated runs.
 */
function time(fn, budgetMs = 1500, least = 5) {
  const first0 = performance.now();
  fn();
  const first = performance.now() - first0;
  const samples = [];
  const start = performance.now();
  while (performance.now() - start < budgetMs || samples.length < least) {
    const t0 = performance.now();
    fn();
    samples.push(performance.now() - t0);
  }
  samples.sort((a, b) => a - b);
  return { first, median: samples[Math.floor(samples.length / 2)], worst: samples.at(-1) };
}

/** The student's functions compiled by V8, as the worker did before the engine. */
function compileInV8(source) {
  const names = [...REQUIRED_FUNCTIONS, ...OPTIONAL_FUNCTIONS];
  const list = names.map((name) => `${name}: typeof ${name} === 'function' ? ${name} : undefined`);
  return new Function(`"use strict";\n${source}\n;return { ${list.join(', ')} };`)();
}

const engine = await loadEngine();
const t0 = performance.now();
const inEngine = compileStudentCode(ALL_CORRECT, engine);
const startMs = performance.now() - t0;

const keyframes = Array.from({ length: MAX_KEYFRAMES }, (_, i) => ({
  position: [i, Math.sin(i), Math.cos(0.7 * i)],
  rotation: Array.from(phiToR([Math.sin(i) * 1.4, Math.cos(1.3 * i) * 1.1, 0.15 * i - 1])),
}));

function measure(compiled) {
  const student = wrapStudentFunctions(compiled);
  const subdivides = wrapStudentSubdivides(compiled);
  const paths = () => {
    for (const scheme of ['linear', 'four-point']) {
      densifyWith(keyframes, { scheme, levels: MAX_LEVELS }, student);
    }
  };
  const theirs = () => {
    for (const { fn } of SUBDIVIDE_VARIANTS) {
      subdivideTimes(subdivides[fn], fn, keyframes, MAX_LEVELS);
    }
  };
  return {
    'conversion checks': time(() => runChecks(student)),
    'subdivide checks': time(() => runSubdivideChecks(student, subdivides)),
    'paths on phiToR, RTophi': time(paths, 3000, 3),
    'their 3 subdivides': time(theirs, 3000, 3),
  };
}

const before = measure(compileInV8(ALL_CORRECT));
const after = measure(inEngine);
const frames = (MAX_KEYFRAMES - 1) * 2 ** MAX_LEVELS + 1;
console.log(
  `self-check in Node (ms, median and worst); "Animate" at ${MAX_KEYFRAMES} keyframes × ${MAX_LEVELS} levels = ${frames} frames\n`,
);
console.table(
  Object.keys(before).map((part) => ({
    part,
    'V8 (baseline)': before[part].median.toFixed(1),
    'V8 first': before[part].first.toFixed(1),
    engine: after[part].median.toFixed(1),
    'engine first': after[part].first.toFixed(1),
    'engine worst': after[part].worst.toFixed(1),
    'engine / V8': `${(after[part].median / before[part].median).toFixed(1)}×`,
  })),
);
const total = (m, parts, key = 'median') => parts.reduce((sum, part) => sum + m[part][key], 0);
const check = ['conversion checks', 'subdivide checks'];
const animate = ['paths on phiToR, RTophi', 'their 3 subdivides'];
console.log(
  `\n"Run checks": ${total(before, check).toFixed(0)} ms in V8, ${total(after, check).toFixed(0)} ms in the engine; ` +
    `"Animate": ${total(before, animate).toFixed(0)} ms in V8, ${total(after, animate).toFixed(0)} ms in the engine; ` +
    `starting the engine with the code: ${startMs.toFixed(1)} ms; first runs: ` +
    `"Run checks" ${total(after, check, 'first').toFixed(0)} ms, "Animate" ${total(after, animate, 'first').toFixed(0)} ms in the engine.`,
);
inEngine.dispose();
const PARTS = {
  conversionChecks: 'conversion checks',
  subdivideChecks: 'subdivide checks',
  paths: 'paths on phiToR, RTophi',
  subdivides: 'their 3 subdivides',
};
await recordFigures('selfcheck', {
  ...Object.fromEntries(
    Object.entries(PARTS).map(([name, part]) => [name, [after[part].median, before[part].median]]),
  ),
  check: [total(after, check), total(before, check)],
  animate: [total(after, animate), total(before, animate)],
  'check.first': [total(after, check, 'first'), total(before, check, 'first')],
  'animate.first': [total(after, animate, 'first'), total(before, animate, 'first')],
  engineStart: startMs,
});
