// A page at rest: the built page opened paused (reduced motion) and left untouched, once it is
// ready (the first frame, the write-up refreshed, the recorder in) and idle, beside the bare
// p5 WEBGL page drawing its one frame (bench/bare), each in a fresh context, the two
// alternating. Over WINDOW ms of each: the animation frames asked for a second (every
// requestAnimationFrame call, counted by a wrapper installed before the page's scripts) and
// the main thread's busy time as a share of one core (CDP's Performance.getMetrics
// TaskDuration over the wall time). Medians over the runs.
// Usage: node bench/rest.js [--no-build] [--runs N]
import { rm } from 'node:fs/promises';
import { build } from 'vite';
import { buildBarePage } from './barePage.js';
import { recordFigures } from './record.js';
import { contextOptions, launchBrowser } from '../tests/e2e/browser.js';
import { startStaticServer } from '../tests/e2e/static-server.js';

const runsArg = process.argv.indexOf('--runs');
const RUNS = runsArg > 0 ? Number(process.argv[runsArg + 1]) : 3;
/** Milliseconds measured at rest. */
const WINDOW = 5000;

if (!process.argv.includes('--no-build')) await build({ logLevel: 'warn' });
const bareDir = await buildBarePage();
const page = await startStaticServer('dist');
const bare = await startStaticServer(bareDir);
const browser = await launchBrowser();

/**
 * Opens `url` paused, waits until it is ready and idle, then measures WINDOW ms of it.
 * @param {string} url
 * @param {boolean} isPage whether to wait for the write-up and the recorder too
 */
async function atRest(url, isPage) {
  const context = await browser.newContext(contextOptions());
  await context.addInitScript(() => {
    window.__frameRequests = 0;
    const request = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (callback) => {
      window.__frameRequests++;
      return request(callback);
    };
  });
  const tab = await context.newPage();
  await tab.goto(url, { timeout: 90_000 });
  await tab.waitForFunction(
    (needPage) =>
      performance.getEntriesByName('first-sketch-frame').length > 0 &&
      (!needPage ||
        (Number(document.getElementById('writeup')?.dataset.updated ?? 0) > 0 &&
          document.getElementById('record')?.dataset.loaded !== undefined)),
    isPage,
    { timeout: 120_000, polling: 200 },
  );
  // Idle twice over: what the load scheduled for later has run.
  await tab.evaluate(() => new Promise((done) => requestIdleCallback(() => requestIdleCallback(done)))); // prettier-ignore
  const cdp = await context.newCDPSession(tab);
  await cdp.send('Performance.enable');
  const busy = async () => {
    const { metrics } = await cdp.send('Performance.getMetrics');
    return metrics.find((m) => m.name === 'TaskDuration')?.value ?? NaN;
  };
  const before = { busy: await busy(), frames: await tab.evaluate(() => window.__frameRequests) };
  const t0 = performance.now();
  // A fixed window on purpose: the figure is what the page does in it when nothing happens.
  await new Promise((resolve) => setTimeout(resolve, WINDOW));
  const seconds = (performance.now() - t0) / 1000;
  const frames = (await tab.evaluate(() => window.__frameRequests)) - before.frames;
  const busyShare = ((await busy()) - before.busy) / seconds;
  await context.close();
  return { framesPerSecond: frames / seconds, busyPercent: 100 * busyShare };
}

const median = (/** @type {number[]} */ xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]; // prettier-ignore
/** @type {Record<'page' | 'bare', { framesPerSecond: number, busyPercent: number }[]>} */
const runs = { page: [], bare: [] };
try {
  for (let r = 0; r < RUNS; r++) {
    const order = r % 2 ? ['bare', 'page'] : ['page', 'bare'];
    for (const which of /** @type {('page' | 'bare')[]} */ (order)) {
      runs[which].push(await atRest((which === 'page' ? page : bare).url, which === 'page'));
    }
  }
} finally {
  await browser.close();
  await page.close();
  await bare.close();
  await rm(bareDir, { recursive: true, force: true });
}

const med = (/** @type {'page' | 'bare'} */ which, /** @type {'framesPerSecond' | 'busyPercent'} */ key) => median(runs[which].map((r) => r[key])); // prettier-ignore
console.log(`a paused, untouched page over ${WINDOW / 1000} s, median of ${RUNS} fresh contexts each`); // prettier-ignore
console.log('                          frames asked a second   main thread busy (% of a core)');
for (const [which, name] of [
  ['page', 'page (dist), paused'],
  ['bare', 'bare p5, one frame'],
]) {
  const w = /** @type {'page' | 'bare'} */ (which);
  console.log(`  ${name.padEnd(24)} ${med(w, 'framesPerSecond').toFixed(1).padStart(8)}   ${med(w, 'busyPercent').toFixed(1).padStart(22)}`); // prettier-ignore
  console.log(`    each run: ${runs[w].map((r) => `${r.framesPerSecond.toFixed(1)}/${r.busyPercent.toFixed(1)}`).join(', ')}`); // prettier-ignore
}
console.log('goal: at most 2 frames a second asked by the paused page');
await recordFigures('rest', {
  framesPerSecond: [med('page', 'framesPerSecond'), med('bare', 'framesPerSecond')],
  busyPercent: [med('page', 'busyPercent'), med('bare', 'busyPercent')],
});
