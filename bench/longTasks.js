// The main thread during a page load, beside a bare p5 WEBGL page drawing one box
// (bench/bare), both built by Vite and served from 127.0.0.1, each load in a fresh browser
// context, the pages alternating in the same run. A PerformanceObserver on `longtask`
// (buffered, installed before the page's scripts) records every task over 50 ms from
// navigation until the page is ready (the page: the sketch's first frame and the write-up
// built and refreshed, `#writeup[data-updated]`; the bare page: its first frame) and AFTER ms
// more. Two like-for-like pairs: the page playing its animation, as a visitor sees it, beside
// the bare page turning its box every frame (p5's default loop); and the page paused (reduced
// motion) beside the bare page drawing its one frame. A fifth load, the page with its
// write-up's chunk refused (the rest of the page works without it), gives the write-up's own
// share: the page's figures less that one's. Printed: the longest task and the total blocking
// time (Σ of each long task's time beyond 50 ms), medians over the runs, under CDP's 4× CPU
// throttling (a mid-range phone); then the page unthrottled and paused: its longest task from
// the write-up's first section to its first refresh.
// The browser composites on the GPU (SwiftShader's GL here), as a phone does. With
// --software-compositing (the tests' default: it costs the two cores less), the main thread
// reads each WebGL frame back when it commits it: a cost a phone does not have, larger for
// the page's antialiased (multisampled) canvas than for the bare page's.
// Usage: node bench/longTasks.js [--no-build] [--runs N] [--dir DIR] [--software-compositing]
// (DIR: another build of the page to measure instead of dist/, e.g. one of an older commit)
import { rm } from 'node:fs/promises';
import { build } from 'vite';
import { buildBarePage } from './barePage.js';
import { recordFigures } from './record.js';
import { launchBrowser } from '../tests/e2e/browser.js';
import { startStaticServer } from '../tests/e2e/static-server.js';

const runsArg = process.argv.indexOf('--runs');
const RUNS = runsArg > 0 ? Number(process.argv[runsArg + 1]) : 5;
const dirArg = process.argv.indexOf('--dir');
const DIST = dirArg > 0 ? process.argv[dirArg + 1] : 'dist';
const COMPOSITING = process.argv.includes('--software-compositing') ? 'software' : 'gpu';
/** Milliseconds measured after the page is ready. */
const AFTER = 2000;
/** The longest a load may take (ms). */
const LIMIT = 60_000;

if (!process.argv.includes('--no-build') && dirArg < 0) await build({ logLevel: 'warn' });
const bareDir = await buildBarePage();

const page = await startStaticServer(DIST);
const bare = await startStaticServer(bareDir);
const browser = await launchBrowser({ compositing: COMPOSITING });

/**
 * Loads `url` in a fresh context at `rate`× CPU throttling and returns the long tasks
 * ({ start, duration } in ms from navigation) and the first sketch frame's time.
 * @param {string} url
 * @param {number} rate
 * @param {boolean} isPage whether to wait for the write-up too
 * @param {{ withoutWriteup?: boolean, reducedMotion?: 'reduce' | 'no-preference' }} [options]
 */
async function load(
  url,
  rate,
  isPage,
  { withoutWriteup = false, reducedMotion = 'no-preference' } = {},
) {
  const context = await browser.newContext({
    viewport: { width: 1280, height: 900 },
    reducedMotion,
  });
  if (withoutWriteup) await context.route(/\/assets\/page-[^/]*\.js$/, (route) => route.abort());
  await context.addInitScript(() => {
    window.__longTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        window.__longTasks.push({ start: e.startTime, duration: e.duration });
      }
    }).observe({ type: 'longtask', buffered: true });
  });
  const tab = await context.newPage();
  const cdp = await context.newCDPSession(tab);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate });
  await tab.goto(url, { timeout: LIMIT });
  await tab.waitForFunction(
    (needWriteup) =>
      performance.getEntriesByName('first-sketch-frame').length > 0 &&
      (!needWriteup ||
        Number(document.getElementById('writeup')?.dataset.updated ?? 0) > 0 ||
        document.getElementById('writeup')?.dataset.loadError !== undefined),
    isPage,
    { timeout: LIMIT, polling: 100 },
  );
  // Then AFTER ms more of the page's own clock, for what the page does once it is ready.
  await tab.evaluate((after) => {
    window.__readyAt = performance.now();
    return new Promise((resolve) => setTimeout(resolve, after));
  }, AFTER);
  const result = await tab.evaluate(() => ({
    tasks: window.__longTasks,
    readyAt: window.__readyAt,
    writeupStart: performance.getEntriesByName('writeup-sections')[0]?.startTime ?? NaN,
    firstFrame: performance.getEntriesByName('first-sketch-frame')[0].startTime,
  }));
  await context.close();
  return result;
}

/** { longest, blocking } of a load's long tasks. */
const summary = ({ tasks }) => ({
  longest: Math.max(0, ...tasks.map((t) => t.duration)),
  blocking: tasks.reduce((s, t) => s + Math.max(0, t.duration - 50), 0),
});
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

await load(page.url, 1, true); // warm the server's file cache and the browser's compile cache
await load(bare.url, 1, false);
// Two like-for-like pairs: the page playing beside the bare page turning its box every frame
// (?loop), and the page paused (reduced motion: it draws when something changes) beside the
// bare page drawing one frame.
const KINDS = ['page', 'without', 'paused', 'bareLoop', 'bare'];
const runs = Object.fromEntries(KINDS.map((k) => [k, []]));
for (let r = 0; r < RUNS; r++) {
  const order = r % 2 ? [...KINDS].reverse() : KINDS;
  for (const which of order) {
    const isPage = !which.startsWith('bare');
    const url = isPage ? page.url : `${bare.url}${which === 'bareLoop' ? '?loop' : ''}`;
    const options = {
      withoutWriteup: which === 'without',
      reducedMotion: /** @type {const} */ (which === 'paused' ? 'reduce' : 'no-preference'),
    };
    runs[which].push(summary(await load(url, 4, isPage, options)));
  }
}
const writeupTasks = [];
for (let r = 0; r < RUNS; r++) {
  const { tasks, writeupStart, firstFrame, readyAt } = await load(page.url, 1, true, { reducedMotion: 'reduce' }); // prettier-ignore
  // A build without the mark (an older one, --dir): from the sketch's first frame.
  const start = Number.isNaN(writeupStart) ? firstFrame : writeupStart;
  const its = tasks.filter((t) => t.start + t.duration > start && t.start < readyAt);
  writeupTasks.push(Math.max(0, ...its.map((t) => t.duration)));
}
await browser.close();
await page.close();
await bare.close();
await rm(bareDir, { recursive: true, force: true });

const ms = (x) => `${x.toFixed(0).padStart(6)} ms`;
const med = (which, key) => median(runs[which].map((s) => s[key]));
console.log(
  `main thread during load, 4× CPU throttling, compositing on the ${COMPOSITING === 'gpu' ? 'GPU' : 'CPU (software)'}, ` +
    `median of ${RUNS} fresh contexts each`,
);
console.log('                             longest task   total blocking time');
for (const [which, name] of [
  ['page', `page (${DIST}), playing`],
  ['without', 'page, write-up refused'],
  ['bareLoop', 'bare p5, box every frame'],
  ['paused', 'page, paused'],
  ['bare', 'bare p5, one frame'],
]) {
  console.log(`  ${name.padEnd(26)} ${ms(med(which, 'longest'))}   ${ms(med(which, 'blocking'))}`);
  console.log(
    `    each run: ${runs[which].map((s) => `${s.longest.toFixed(0)}/${s.blocking.toFixed(0)}`).join(', ')}`,
  );
}
for (const [a, b, name] of [
  ['page', 'bareLoop', 'playing / bare, every frame'],
  ['paused', 'bare', 'paused / bare, one frame'],
]) {
  console.log(
    `  ratio ${name.padEnd(28)} ${(med(a, 'longest') / med(b, 'longest')).toFixed(2).padStart(5)}×      ` +
      `${(med(a, 'blocking') / med(b, 'blocking')).toFixed(2).padStart(6)}×   (goals ≤ 1×, ≤ 1.2×)`,
  );
}
console.log(
  `  the write-up's share        ${ms(med('page', 'longest') - med('without', 'longest'))}   ` +
    `${ms(med('page', 'blocking') - med('without', 'blocking'))}   (page less page without it)`,
);
console.log(
  `unthrottled and paused, the longest task from the write-up's first section to its first ` +
    `refresh: ${median(writeupTasks).toFixed(0)} ms (each run: ${writeupTasks.map((x) => x.toFixed(0)).join(', ')}; goal ≤ 50 ms)`,
);
// Another build's figures (--dir) are a comparison, not the record of this commit.
if (dirArg < 0) {
  const kinds = { page: 'bareLoop', without: 'bareLoop', paused: 'bare' };
  await recordFigures(COMPOSITING === 'gpu' ? 'longTasks' : 'longTasksSoftware', {
    ...Object.fromEntries(
      Object.entries(kinds).flatMap(([kind, bareKind]) =>
        ['longest', 'blocking'].map((key) => [
          `${kind}.${key}`,
          [med(kind, key), med(bareKind, key)],
        ]),
      ),
    ),
    'writeupShare.longest': med('page', 'longest') - med('without', 'longest'),
    'writeupShare.blocking': med('page', 'blocking') - med('without', 'blocking'),
    writeupTask: median(writeupTasks),
  });
}
