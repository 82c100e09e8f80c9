// Lighthouse 12.2.3's mobile audit (its defaults: a mid-range phone, simulated 4× CPU and slow
// 4G) of the built page beside a bare p5 WEBGL page (bench/bare with ?loop: p5.js, one turning
// box, a heading), both served gzipped from a sub-folder of 127.0.0.1 with no cache headers,
// as a course site serves them, the two alternating, each run in a fresh Chromium. Lighthouse
// simulates from each run's own trace, so single runs scatter widely here: the figures are
// medians over the runs, and only the ratios of one run mean anything. Each page is first
// opened once to check that it works (its canvas, no error): a broken sketch loads lighter.
// Printed for each page: the performance score, total blocking time, largest contentful paint,
// time to interactive, bytes transferred, and the requests for KaTeX's JavaScript (the
// write-up's formulas are typeset at build; none should be among the load's requests).
// Then, for each page, what its median run's report names: the LCP element and the LCP's
// phases, the long tasks, the main thread's work by kind and by script, unused JavaScript and
// render-blocking resources (--quiet leaves this out). With --save DIR each run's whole report
// is written there as JSON (page-1.json, bare-1.json, …), to be read in Lighthouse's viewer,
// with its trace beside it (page-1.trace.json, …: DevTools' Performance panel reads it).
// Usage: node bench/lighthouse.js [--no-build] [--runs N] [--dir DIR]… [--save DIR] [--quiet]
// (--dir: a build of the page to measure instead of dist/, e.g. one of an older commit; given
// more than once, the builds are measured side by side in the same run, each alternating with
// the bare page.) The LCP element is read from the trace (the largest-contentful-paint-element
// audit of 12.2.3 fails with this Chromium: its trace engine finds no frame_sequence).
import { mkdir, rm, writeFile } from 'node:fs/promises';
import { loadavg } from 'node:os';
import { join } from 'node:path';
import * as chromeLauncher from 'chrome-launcher';
import lighthouse from 'lighthouse';
import { build } from 'vite';
import { buildBarePage } from './barePage.js';
import { recordFigures } from './record.js';
import { CHROMIUM_FLAGS, launchBrowser } from '../tests/e2e/browser.js';
import { startStaticServer } from '../tests/e2e/static-server.js';

const runsArg = process.argv.indexOf('--runs');
const RUNS = runsArg > 0 ? Number(process.argv[runsArg + 1]) : 3;
/** Each --dir DIR (a build of the page; none: dist/, built first). */
const DIRS = process.argv.flatMap((arg, i) => (arg === '--dir' ? [process.argv[i + 1]] : []));
const saveArg = process.argv.indexOf('--save');
const SAVE = saveArg > 0 ? process.argv[saveArg + 1] : null;
const QUIET = process.argv.includes('--quiet');

/** Chromium's flags here (tests/e2e/browser.js): as root, offline, WebGL in SwiftShader. */
const FLAGS = ['--headless=new', ...CHROMIUM_FLAGS];

/**
 * @typedef {{ score: number, tbt: number, lcp: number, fcp: number, si: number, tti: number,
 *   bytes: number, katex: string[], lcpElement: string, lhr: import('lighthouse').Result }} Audit
 */

/**
 * The observed LCP element of a trace (the last candidate of the page's navigation): its
 * node, its kind and size, and when it was painted after the navigation's start, unthrottled.
 * @param {{ name: string, ts: number, args?: any }[]} events
 */
function lcpElementOf(events) {
  const start = events.find(
    (e) => e.name === 'navigationStart' && e.args?.data?.documentLoaderURL?.startsWith('http'),
  );
  const candidates = events.filter(
    (e) => e.name === 'largestContentfulPaint::Candidate' && e.args?.data?.isOutermostMainFrame,
  );
  const last = candidates.at(-1);
  if (!start || !last) return 'none in the trace';
  const { nodeName, type, size } = last.args.data;
  const at = ((last.ts - start.ts) / 1000).toFixed(0);
  return `${nodeName} (${type}, ${size} px², painted at ${at} ms unthrottled, candidate ${candidates.length})`;
}

/**
 * A static server of `dir` under `prefix`, gzipped, as a course site serves it.
 * @param {string} dir
 * @param {string} [prefix]
 */
function serve(dir, prefix = '/course/pose-interpolation/') {
  return startStaticServer(dir, { prefix, gzip: true });
}

/**
 * One Lighthouse mobile performance audit of `url` in a fresh Chromium; with `save`, the
 * report is written to that file.
 * @param {string} url
 * @param {string | null} save
 * @returns {Promise<Audit>}
 */
async function audit(url, save) {
  const chrome = await chromeLauncher.launch({
    chromePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    chromeFlags: FLAGS,
  });
  try {
    const result = await lighthouse(url, {
      port: chrome.port,
      output: 'json',
      logLevel: 'error',
      onlyCategories: ['performance'],
    });
    if (!result) throw new Error(`Lighthouse gave no result for ${url}`);
    const { lhr } = result;
    if (save) {
      await writeFile(save, JSON.stringify(lhr));
      const trace = /** @type {any} */ (result.artifacts).Trace;
      if (trace) await writeFile(save.replace(/\.json$/, '.trace.json'), JSON.stringify(trace));
    }
    if (lhr.runtimeError) throw new Error(`Lighthouse: ${lhr.runtimeError.message}`);
    const value = (/** @type {string} */ id) => {
      const v = lhr.audits[id]?.numericValue;
      if (typeof v !== 'number') throw new Error(`Lighthouse measured no ${id} for ${url}`);
      return v;
    };
    /** @type {{ url: string }[]} */
    const requests = /** @type {any} */ (lhr.audits['network-requests']?.details)?.items ?? [];
    return {
      score: Math.round((lhr.categories.performance.score ?? 0) * 100),
      tbt: value('total-blocking-time'),
      lcp: value('largest-contentful-paint'),
      fcp: value('first-contentful-paint'),
      si: value('speed-index'),
      tti: value('interactive'),
      bytes: value('total-byte-weight'),
      katex: requests.map((r) => r.url).filter((u) => /katex[^/]*\.js/i.test(u)),
      lcpElement: lcpElementOf(/** @type {any} */ (result.artifacts).Trace?.traceEvents ?? []),
      lhr,
    };
  } finally {
    await chrome.kill();
  }
}

/**
 * Throws unless the page at `url` works, so that no figure is of a broken build: within 20 s,
 * on Lighthouse's phone, its canvas is in the page (the page: its sketch's, `window.app`),
 * with no uncaught error and no error said under the sketch.
 * @param {string} url
 * @param {string} name
 */
async function checkWorks(url, name) {
  const browser = await launchBrowser({ compositing: 'gpu' });
  try {
    const context = await browser.newContext({
      viewport: { width: 412, height: 823 },
      deviceScaleFactor: 1.75,
      isMobile: true,
      hasTouch: true,
      serviceWorkers: 'block',
    });
    const page = await context.newPage();
    /** @type {string[]} */
    const errors = [];
    page.on('pageerror', (err) => errors.push(err.message));
    await page.goto(url);
    const said = await page
      .waitForFunction(
        () => {
          /** @type {any} */
          const w = window;
          const message = document.getElementById('app-message');
          if (message?.dataset.kind === 'error') return message.textContent;
          if (!message) return document.querySelector('canvas') ? 'ok' : null;
          return w.app?.canvas ? 'ok' : null;
        },
        null,
        { timeout: 20_000 },
      )
      .then((handle) => handle.jsonValue());
    if (said !== 'ok' || errors.length) {
      throw new Error(`${name} does not work: ${[said, ...errors].filter((e) => e !== 'ok').join('; ')}`); // prettier-ignore
    }
  } finally {
    await browser.close();
  }
}

/** @param {number[]} values */
function median(values) {
  const s = [...values].sort((a, b) => a - b);
  const mid = s.length >> 1;
  return s.length % 2 ? s[mid] : (s[mid - 1] + s[mid]) / 2;
}

/** The file name of a request's URL (the audits' tables name scripts by URL). */
const file = (/** @type {unknown} */ url) =>
  typeof url === 'string' ? url.replace(/^.*\/(?=[^/]+$)/, '').replace(/\?.*$/, '') : String(url);
const ms = (/** @type {unknown} */ v) => `${Math.round(Number(v))} ms`;
const kB = (/** @type {unknown} */ v) => `${(Number(v) / 1000).toFixed(0)} kB`;

/**
 * The rows of an audit's table (its details' items), or of the `index`-th table of a list.
 * @param {import('lighthouse').Result} lhr
 * @param {string} id
 * @param {number} [index]
 * @returns {Record<string, any>[]}
 */
function itemsOf(lhr, id, index) {
  /** @type {any} */
  const details = lhr.audits[id]?.details;
  if (!details) return [];
  const table = index === undefined ? details : details.items?.[index];
  return table?.items ?? [];
}

/**
 * What one run's report names about the load, as lines of text.
 * @param {Audit} run
 */
function diagnose({ lhr, lcpElement }) {
  const lines = [`  LCP element: ${lcpElement}`];
  const phases = itemsOf(lhr, 'largest-contentful-paint-element', 1);
  if (phases.length)
    lines.push(`  LCP phases: ${phases.map((p) => `${p.phase} ${ms(p.timing)}`).join(', ')}`);
  const metrics = itemsOf(lhr, 'metrics')[0];
  if (metrics)
    lines.push(
      `  simulated: TTFB ${ms(metrics.timeToFirstByte)}, FCP ${ms(metrics.firstContentfulPaint)}, ` +
        `LCP ${ms(metrics.largestContentfulPaint)}, speed index ${ms(metrics.speedIndex)}, ` +
        `max potential FID ${ms(metrics.maxPotentialFID)}`,
    );
  const tasks = itemsOf(lhr, 'long-tasks').slice(0, 6);
  lines.push(
    `  long tasks: ${tasks.map((t) => `${file(t.url)} ${ms(t.duration)} at ${ms(t.startTime)}`).join('; ')}`,
  );
  const work = itemsOf(lhr, 'mainthread-work-breakdown');
  lines.push(`  main thread: ${work.map((w) => `${w.groupLabel} ${ms(w.duration)}`).join(', ')}`);
  const scripts = itemsOf(lhr, 'bootup-time').slice(0, 5);
  lines.push(
    `  by script: ${scripts.map((b) => `${file(b.url)} ${ms(b.total)} (run ${ms(b.scripting)}, parse ${ms(b.scriptParseCompile)})`).join('; ')}`,
  );
  const unused = itemsOf(lhr, 'unused-javascript');
  lines.push(
    `  unused JavaScript: ${unused.map((u) => `${file(u.url)} ${kB(u.wastedBytes)} of ${kB(u.totalBytes)}`).join('; ') || 'none'}`,
  );
  const blocking = itemsOf(lhr, 'render-blocking-resources');
  lines.push(
    `  render-blocking: ${blocking.map((r) => `${file(r.url)} ${kB(r.totalBytes)} (${ms(r.wastedMs)})`).join('; ') || 'none'}`,
  );
  const cls = lhr.audits['cumulative-layout-shift']?.numericValue;
  const scores = [
    'first-contentful-paint',
    'speed-index',
    'largest-contentful-paint',
    'total-blocking-time',
    'cumulative-layout-shift',
  ].map((id) => `${id} ${Math.round((lhr.audits[id]?.score ?? 0) * 100)}`);
  lines.push(`  CLS ${Number(cls).toFixed(3)}; the score's parts: ${scores.join(', ')}`);
  return lines;
}

if (!process.argv.includes('--no-build') && DIRS.length === 0) await build({ logLevel: 'warn' });
if (SAVE) await mkdir(SAVE, { recursive: true });
const bareDir = await buildBarePage();
/** The pages measured: the bare p5 page first, then each build of the page. */
const pages = [
  { name: 'bare p5', file: 'bare', server: await serve(bareDir, '/course/bare/'), query: '?loop' },
];
for (const [i, dir] of (DIRS.length ? DIRS : ['dist']).entries()) {
  // A build's name: its folder's, or its parent's for a folder named dist.
  const parts = dir.split('/').filter((p) => p && p !== 'dist');
  const name = DIRS.length > 1 ? (parts.at(-1) ?? dir) : 'the page';
  pages.push({
    name,
    file: `page${DIRS.length > 1 ? i + 1 : ''}`,
    server: await serve(dir),
    query: '',
  });
}

/** @type {Audit[][]} */
const audits = pages.map(() => []);
try {
  for (const { name, server, query } of pages) await checkWorks(server.url + query, name);
  for (let run = 0; run < RUNS; run++) {
    // Each run in another order (rotated, and reversed every other run), so that no page
    // always runs on a warmer or a busier machine.
    const order = pages.map((_, i) => (i + run) % pages.length);
    if (run % 2) order.reverse();
    for (const i of order) {
      const { name, file, server, query } = pages[i];
      const a = await audit(server.url + query, SAVE && join(SAVE, `${file}-${run + 1}.json`));
      audits[i].push(a);
      console.log(
        `run ${run + 1} ${name}: score ${a.score}, TBT ${a.tbt.toFixed(0)} ms, ` +
          `LCP ${(a.lcp / 1000).toFixed(2)} s, TTI ${(a.tti / 1000).toFixed(2)} s, ` +
          `${(a.bytes / 1000).toFixed(0)} kB (load average ${loadavg()[0].toFixed(1)})`,
      );
    }
  }
} finally {
  for (const { server } of pages) await server.close();
  await rm(bareDir, { recursive: true, force: true });
}

/** @param {Audit[]} list @param {keyof Omit<Audit, 'katex' | 'lhr' | 'lcpElement'>} key */
const med = (list, key) => median(list.map((a) => a[key]));
/**
 * The page's median and the bare page's (the first of `pages`), as the record takes them.
 * @param {keyof Omit<Audit, 'katex' | 'lhr' | 'lcpElement'>} key
 */
const pair = (key, scale = 1) => /** @type {[number, number]} */ ([med(audits[1], key) / scale, med(audits[0], key) / scale]); // prettier-ignore
const rows = /** @type {const} */ ([
  ['performance score', 'score', (/** @type {number} */ v) => v.toFixed(0)],
  ['total blocking time', 'tbt', (/** @type {number} */ v) => `${v.toFixed(0)} ms`],
  ['largest contentful paint', 'lcp', (/** @type {number} */ v) => `${(v / 1000).toFixed(2)} s`],
  ['first contentful paint', 'fcp', (/** @type {number} */ v) => `${(v / 1000).toFixed(2)} s`],
  ['speed index', 'si', (/** @type {number} */ v) => `${(v / 1000).toFixed(2)} s`],
  ['time to interactive', 'tti', (/** @type {number} */ v) => `${(v / 1000).toFixed(2)} s`],
  ['bytes transferred', 'bytes', (/** @type {number} */ v) => `${(v / 1000).toFixed(0)} kB`],
]);
console.log(`\nLighthouse 12.2.3 mobile audit, medians of ${RUNS}:`);
console.log(
  `${''.padEnd(26)}${pages.map((p) => p.name.padStart(14)).join('')}   ${pages
    .slice(1)
    .map((p) => `${p.name} / bare`)
    .join(', ')}`,
);
for (const [label, key, show] of rows) {
  const values = audits.map((list) => med(list, key));
  const ratios = values.slice(1).map((v) => `${(v / values[0]).toFixed(2)}×`);
  console.log(
    `${label.padEnd(26)}${values.map((v) => show(v).padStart(14)).join('')}   ${ratios.join(', ')}`,
  );
}
// Each run's own ratio of total blocking times (the page's to the bare page's of the same
// run) and their spread: the simulated waits for the GPU process move from task to task and
// in and out of the blocking window, so runs of one build scatter by more than a change.
for (const [i, { name }] of pages.entries()) {
  if (i === 0) continue;
  const ratios = audits[i].map((a, run) => a.tbt / audits[0][run].tbt);
  const sorted = [...ratios].sort((a, b) => a - b);
  console.log(
    `${name}'s TBT / the bare page's, run by run: ${ratios.map((r) => `${r.toFixed(2)}×`).join(', ')} ` +
      `(median ${median(ratios).toFixed(2)}×, ${sorted[0].toFixed(2)}–${sorted.at(-1)?.toFixed(2)}×)`,
  );
}
for (const [i, { name }] of pages.entries()) {
  if (i === 0) continue;
  const katex = [...new Set(audits[i].flatMap((a) => a.katex))];
  console.log(
    `KaTeX JavaScript among ${name}'s requests: ${katex.length ? katex.join(', ') : 'none'}`,
  );
}
if (!QUIET) {
  for (const [i, { name }] of pages.entries()) {
    // The first run whose score is the median (with an even count, the first run).
    const list = audits[i];
    const m = med(list, 'score');
    const run = list.find((a) => a.score === m) ?? list[0];
    console.log(`\n${name}, its median run (score ${run.score}):`);
    for (const line of diagnose(run)) console.log(line);
  }
}
console.log('Goals: TBT ≤ 1.2× the bare page, score ≥ the bare page, no KaTeX JavaScript.');
// Another build's figures (--dir) are a comparison, not the record of this commit.
if (DIRS.length === 0) {
  await recordFigures('lighthouse', {
    score: pair('score'),
    tbt: pair('tbt'),
    lcp: pair('lcp'),
    tti: pair('tti'),
    bytes: pair('bytes', 1000),
    katexRequests: new Set(audits[1].flatMap((a) => a.katex)).size,
  });
}
