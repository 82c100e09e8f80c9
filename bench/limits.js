// What the page can hold: for a growing number of keyframes at the most levels, the time of
// one draw(), of one drag move (densify + buffers), the gaps between animation frames while
// dragging, the write-up's refresh (#writeup[data-update-ms]) and its slower figures
// (#writeup[data-slow-ms]), and the longest main-thread task. The baseline row is the
// default setup (6 keyframes × 4 levels) measured the same way in the same page.
// Usage: node bench/limits.js [--no-build] [--dist=DIR] [counts…]   (prints a table; not a test)
import { build } from 'vite';
import { launchBrowser, openPage } from '../tests/e2e/browser.js';
import { nextFrames } from '../tests/e2e/sketchHelpers.js';
import { startStaticServer } from '../tests/e2e/static-server.js';
import { MAX_LEVELS } from '../src/math/limits.js';
import { LIMIT_COUNTS } from './figures.js';
import { showHelix } from './helix.js';
import { recordFigures } from './record.js';

const args = process.argv.slice(2);
const dist = args.find((a) => a.startsWith('--dist='))?.slice('--dist='.length) ?? 'dist';
if (!args.includes('--no-build')) await build({ logLevel: 'warn', build: { outDir: dist } });
const asked = args.filter((a) => /^\d+$/.test(a)).map(Number);
const counts = asked.length ? asked : LIMIT_COUNTS;

const server = await startStaticServer(dist);
const browser = await launchBrowser();
const { page, consoleErrors } = await openPage(browser, server.url);
await page.waitForFunction(() => window.app && window.app.canvas, null, { timeout: 60_000 });
await page.evaluate(() => {
  window.__longest = 0;
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__longest = Math.max(window.__longest, e.duration);
  }).observe({ type: 'longtask', buffered: false });
});

const frames = (n) => nextFrames(page, n);

/** Waits until the write-up's slower figures have been refreshed once more. */
async function writeupSettled() {
  const before = await page.evaluate(() => Number(document.querySelector('#writeup').dataset.updated ?? 0)); // prettier-ignore
  await page.waitForFunction(
    (n) => Number(document.querySelector('#writeup').dataset.updated ?? 0) > n,
    before,
    { timeout: 300_000 },
  );
}

/** n keyframes × levels on the benchmarks' helix (bench/helix.js). */
async function setUp(n, levels) {
  const done = writeupSettled();
  await showHelix(page, n, levels);
  await done;
}

async function measure(n, levels) {
  process.stderr.write(`measuring ${n} × ${levels}…\n`);
  await setUp(n, levels);
  await frames(3);
  await page.evaluate(() => {
    window.app.resetStats();
    window.__longest = 0;
    window.__gaps = [];
    let last = performance.now();
    window.__gapRun = true;
    const tick = (t) => {
      window.__gaps.push(t - last);
      last = t;
      if (window.__gapRun) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const box = await page.locator('#sketch canvas').boundingBox();
  const at = await page.evaluate(() => window.app.screenPositionOf(1));
  await page.mouse.move(box.x + at.x, box.y + at.y);
  await page.mouse.down();
  for (let k = 1; k <= 30; k++) {
    await page.mouse.move(box.x + at.x + 40 * Math.sin(k / 9), box.y + at.y + 25 * Math.cos(k / 7));
    await frames(1);
  }
  await page.mouse.up();
  // One more small edit, so the write-up refreshes once after the drag whatever it did during it.
  const settled = writeupSettled();
  await page.evaluate(() => {
    const p = window.app.keyframes[1].position;
    window.app.updateKeyframe(1, { position: [p[0] + 1e-3, p[1], p[2]] });
  });
  const drag = await page.evaluate(() => {
    window.__gapRun = false;
    const gaps = window.__gaps.slice(1).sort((a, b) => a - b);
    return {
      stats: window.app.stats,
      frames: window.app.frames.positions.length,
      gapMedian: gaps[Math.floor(gaps.length / 2)],
      gapMax: gaps[gaps.length - 1],
    };
  });
  await settled;
  const after = await page.evaluate(() => ({
    updateMs: Number(document.querySelector('#writeup').dataset.updateMs),
    slowMs: Number(document.querySelector('#writeup').dataset.slowMs),
    longest: window.__longest,
  }));
  return { n, levels, ...drag, ...after };
}

const f = (x, w = 9) => (Number.isFinite(x) ? x.toFixed(1) : '—').padStart(w);
console.log('medians over a 30-move drag of keyframe 2; write-up figures after the drag');
console.log(
  'keyframes × levels'.padEnd(20),
  'frames'.padStart(7),
  'draw ms'.padStart(9),
  'move ms'.padStart(9),
  'gap med'.padStart(9),
  'gap max'.padStart(9),
  'write-up'.padStart(9),
  'slow figs'.padStart(9),
  'longest'.padStart(9),
);
const cases = [[6, 4], ...counts.map((n) => [n, MAX_LEVELS])];
const results = [];
for (const [i, [n, levels]] of cases.entries()) {
  const r = await measure(n, levels);
  results.push(r);
  console.log(
    `${r.n} × ${r.levels}${i === 0 ? ' (baseline)' : ''}`.padEnd(20),
    String(r.frames).padStart(7),
    f(r.stats.drawMs),
    f(r.stats.updateMs),
    f(r.gapMedian),
    f(r.gapMax),
    f(r.updateMs),
    f(r.slowMs),
    f(r.longest),
  );
}
if (consoleErrors.length) console.log('console errors:', consoleErrors);
await browser.close();
await server.close();

/** The figures of one row, as bench/figures.js names them (LIMIT_FIGURES). */
const values = (r) => ({
  frames: r.frames,
  draw: r.stats.drawMs,
  move: r.stats.updateMs,
  gapMedian: r.gapMedian,
  gapMax: r.gapMax,
  writeup: r.updateMs,
  slowFigures: r.slowMs,
  longest: r.longest,
});
// Only the default setups of this build make the record; asked counts or another build are a
// comparison.
if (!asked.length && dist === 'dist') {
  const [base, ...rest] = results.map(values);
  await recordFigures(
    'limits',
    Object.fromEntries(
      rest.flatMap((row, i) =>
        Object.entries(row).map(([key, v]) => [
          `${counts[i]}x${MAX_LEVELS}.${key}`,
          [v, base[key]],
        ]),
      ),
    ),
  );
}
