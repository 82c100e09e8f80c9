// The figures each benchmark writes into docs/benchmarks.json (bench/record.js), by benchmark
// and figure name: what each measures, its unit and what its baseline (measured in the same
// run) is. A comment or a doc that relies on a measured figure names it as
// `docs/benchmarks.json: BENCHMARK.FIGURE`; tests/bench/figures.test.js checks that every such
// name is declared here, and bench/record.js that a benchmark writes exactly these.
import { MAX_KEYFRAMES, MAX_LEVELS } from '../src/math/limits.js';
import { SCHEMES } from '../src/math/schemes.js';

/**
 * @typedef {{ what: string, unit: string, baseline?: string }} Figure
 * @typedef {{ script: string, args?: string[], what: string, figures: Record<string, Figure> }} Benchmark
 */

const SCHEME_IDS = SCHEMES.map((s) => s.id);

/**
 * A figure in milliseconds.
 * @param {string} what
 * @param {string} [baseline]
 * @returns {Figure}
 */
const ms = (what, baseline) => ({ what, unit: 'ms', ...(baseline ? { baseline } : {}) });

/**
 * One figure for each of `names`, `name` put in the figure's name and description.
 * @param {string[]} names
 * @param {(name: string) => [string, Figure]} make
 */
const each = (names, make) => Object.fromEntries(names.map(make));

/** The setups (keyframes × levels) bench/drag.js and bench/update.js drag at. */
export const DRAG_SETUPS = [20, 24, MAX_KEYFRAMES];

/** The setups bench/limits.js measures by default, beside the default 6 × 4. */
export const LIMIT_COUNTS = [8, 16, MAX_KEYFRAMES];

const LIMIT_FIGURES = {
  frames: { what: 'frames of the path', unit: 'frames' },
  draw: ms('median JavaScript time of one draw()'),
  move: ms('median update of a drag move (densify + buffers)'),
  gapMedian: ms('median gap between animation frames while dragging'),
  gapMax: ms('longest gap between animation frames while dragging'),
  writeup: ms("the write-up's refresh after the drag (#writeup[data-update-ms])"),
  slowFigures: ms("the write-up's slower figures (#writeup[data-slow-ms])"),
  longest: ms('longest main-thread task seen'),
};

const LOAD_KINDS = {
  page: ['the page playing its animation', 'the bare p5 page turning its box every frame'],
  without: ["the page playing, its write-up's chunk refused", 'the bare p5 page, box every frame'],
  paused: ['the page paused (reduced motion)', 'the bare p5 page drawing one frame'],
};

/** The figures of bench/longTasks.js, either compositing. */
const longTasks = (compositing) => ({
  script: 'longTasks.js',
  ...(compositing === 'software' ? { args: ['--software-compositing'] } : {}),
  what:
    `The main thread during a page load under 4× CPU throttling, compositing ${compositing === 'gpu' ? 'on the GPU (as a phone)' : 'in software (the tests’ default)'}, ` +
    'beside a bare p5 WEBGL page; medians over fresh contexts.',
  figures: {
    ...Object.fromEntries(
      Object.entries(LOAD_KINDS).flatMap(([kind, [what, baseline]]) => [
        [`${kind}.longest`, { what: `longest task: ${what}`, unit: 'ms', baseline }],
        [`${kind}.blocking`, { what: `total blocking time: ${what}`, unit: 'ms', baseline }],
      ]),
    ),
    'writeupShare.longest': {
      what: "the write-up's share of the longest task (page less page without it)",
      unit: 'ms',
    },
    'writeupShare.blocking': {
      what: "the write-up's share of the total blocking time (page less page without it)",
      unit: 'ms',
    },
    writeupTask: {
      what: "unthrottled and paused, the longest task from the write-up's first section to its first refresh",
      unit: 'ms',
    },
  },
});

/** @type {Record<string, Benchmark>} */
export const BENCHMARKS = {
  run: {
    script: 'run.js',
    what: '`densify`, 20 keyframes × 8 levels (4,865 frames), each scheme, median CPU time in Node.',
    figures: {
      ...each(SCHEME_IDS, (id) => [
        `${id}.ms`,
        ms(`densify ${id}`, 'the straightforward float[][] code of bench/baseline.js'),
      ]),
      ...each(SCHEME_IDS, (id) => [
        `${id}.maxDeltaR`,
        { what: `${id}: largest entry difference of R from the baseline's`, unit: '' },
      ]),
    },
  },
  kernel: {
    script: 'kernel.js',
    what: '`densify` four-point at 20 × 8 beside a single-purpose kernel of the seed’s algorithm on Float64Arrays.',
    figures: {
      densify: ms('densify four-point, median', 'the single-purpose kernel'),
    },
  },
  update: {
    script: 'update.js',
    what: 'A drag of keyframe 10 in Node: `densifyUpdate` beside the full `densify` (keep) of the same keyframes, median CPU time.',
    figures: each(
      DRAG_SETUPS.flatMap((n) => SCHEME_IDS.flatMap((id) => ['move', 'turn'].map((d) => `${n}x8.${id}.${d}`))), // prettier-ignore
      (name) => [
        name,
        ms(`densifyUpdate, ${name.endsWith('turn') ? 'a move and turn' : 'a move'}`, 'the full densify'), // prettier-ignore
      ],
    ),
  },
  grade: {
    script: 'grade.js',
    what: '`npm run grade` on 100 project zips (a third each: all correct, conversions only, naive).',
    figures: {
      wall: { what: 'wall time with one worker a core', unit: 's', baseline: 'one worker' },
      perSubmission: ms('time a submission, one worker a core', 'one worker'),
    },
  },
  firstFrame: {
    script: 'firstFrame.js',
    what: 'Time from navigation start to the sketch’s first frame, fresh contexts, median; and the bundle.',
    figures: {
      firstFrame: ms('the page', 'the bare p5 WEBGL page drawing one box'),
      'eager.kB': { what: 'JS and CSS loaded before the first frame', unit: 'kB' },
      'eager.gzipKB': { what: 'the same, gzipped', unit: 'kB' },
      'lazy.kB': { what: 'JS and CSS chunks loaded after it', unit: 'kB' },
      'lazy.gzipKB': { what: 'the same, gzipped', unit: 'kB' },
    },
  },
  sketch: {
    script: 'sketch.js',
    what: 'The sketch in headless Chromium, unthrottled, 20 keyframes × 8 levels: medians over 40 frames.',
    figures: {
      ...each(SCHEME_IDS, (id) => [
        `${id}.update`,
        ms(`a drag move's update (densify + buffers), ${id}`, 'full recompute'),
      ]),
      ...each(SCHEME_IDS, (id) => [
        `${id}.buffers`,
        ms(`of which the buffers, ${id}`, 'full recompute'),
      ]),
      draw: ms('one draw() with every layer', "p5's immediate-mode line()/vertex()"),
      drawCompare: ms('one draw() with a compare overlay', "p5's immediate-mode line()/vertex()"), // prettier-ignore
      compareUpdate: ms("a drag move's update with a compare overlay"),
    },
  },
  drag: {
    script: 'drag.js',
    what: 'A mouse drag of keyframe 10 in Chromium under 4× CPU throttling (a mid-range phone), medians over 40 moves, local updates beside the full recompute in the same page.',
    figures: {
      ...each(
        DRAG_SETUPS.flatMap((n) => SCHEME_IDS.map((id) => `${n}x8.${id}`)),
        (name) => [`${name}.sum`, ms('update + draw()', 'full recompute')],
      ),
      ...each(
        DRAG_SETUPS.flatMap((n) => SCHEME_IDS.map((id) => `${n}x8.${id}`)),
        (name) => [`${name}.longest`, ms('longest main-thread task of the drag', 'full recompute')], // prettier-ignore
      ),
    },
  },
  longTasks: longTasks('gpu'),
  longTasksSoftware: longTasks('software'),
  rest: {
    script: 'rest.js',
    what: 'A paused, untouched page once ready and idle (reduced motion), over 5 s, beside the bare p5 page drawing its one frame; medians over fresh contexts.',
    figures: {
      framesPerSecond: { what: 'animation frames asked for a second', unit: '/s', baseline: 'the bare p5 page, one frame' }, // prettier-ignore
      busyPercent: { what: "the main thread's busy time (CDP TaskDuration)", unit: '% of a core', baseline: 'the bare p5 page, one frame' }, // prettier-ignore
    },
  },
  selfcheckPage: {
    script: 'selfcheckPage.js',
    what: 'The self-check on the built page, click to answer, the careful solution; median of the runs after the first.',
    figures: {
      check: ms('"Run checks" (conversions + 3 subdivides), warm workers', 'cold: a supervisor and a worker started for every run'), // prettier-ignore
      animate: ms('"Animate with my functions" at 32 × 8, warm workers', 'cold'),
      'check.first': ms('"Run checks", the page’s first run', 'cold, first run'),
      'animate.first': ms('"Animate", the page’s first run', 'cold, first run'),
    },
  },
  selfcheck: {
    script: 'selfcheck.js',
    what: `The self-check's own time in Node, the student's code in the engine (QuickJS), "Animate" at ${MAX_KEYFRAMES} × ${MAX_LEVELS}; medians.`,
    figures: {
      ...each(['conversionChecks', 'subdivideChecks', 'paths', 'subdivides'], (part) => [
        part,
        ms(`${part}, in the engine`, "the same code compiled by V8's Function"),
      ]),
      check: ms('"Run checks" (both check parts) in the engine', 'V8'),
      animate: ms('"Animate" (paths + subdivides) in the engine', 'V8'),
      'check.first': ms('"Run checks", first run in the engine', 'V8, first run'),
      'animate.first': ms('"Animate", first run in the engine', 'V8, first run'),
      engineStart: ms('starting the engine with the code'),
    },
  },
  lighthouse: {
    script: 'lighthouse.js',
    what: 'Lighthouse mobile audit (simulated 4× CPU, slow 4G), served gzipped; medians over the runs.',
    figures: {
      score: { what: 'performance score', unit: '', baseline: 'the bare p5 page, box every frame' },
      tbt: ms('total blocking time', 'the bare p5 page'),
      lcp: ms('largest contentful paint', 'the bare p5 page'),
      tti: ms('time to interactive', 'the bare p5 page'),
      bytes: { what: 'bytes transferred', unit: 'kB', baseline: 'the bare p5 page' },
      katexRequests: { what: "requests for KaTeX's JavaScript", unit: '' },
    },
  },
  limits: {
    script: 'limits.js',
    what: 'The page at its limits: a 30-move drag of keyframe 2 at the most levels, unthrottled; write-up figures after the drag.',
    figures: each(
      LIMIT_COUNTS.flatMap((n) => Object.keys(LIMIT_FIGURES).map((f) => `${n}x${MAX_LEVELS}.${f}`)),
      (name) => [
        name,
        { ...LIMIT_FIGURES[/** @type {keyof typeof LIMIT_FIGURES} */ (name.split('.')[1])], baseline: 'the default setup, 6 × 4' }, // prettier-ignore
      ],
    ),
  },
};

/** Every `BENCHMARK.FIGURE` name declared. */
export const FIGURE_KEYS = Object.entries(BENCHMARKS).flatMap(([bench, { figures }]) =>
  Object.keys(figures).map((name) => `${bench}.${name}`),
);

/**
 * A reference in a comment or a doc: `docs/benchmarks.json: BENCHMARK.FIGURE` for one figure,
 * `docs/benchmarks.json: BENCHMARK` for a benchmark's whole table.
 */
export const REFERENCE = /docs\/benchmarks\.json: ([a-z][\w-]*(?:\.[\w-]+)*)/g;
