// Time to the sketch's first frame, beside a bare p5 WEBGL page drawing one box (bench/bare),
// both built by Vite and served from 127.0.0.1, each load in a fresh browser context, the two
// pages alternating in the same run. Both pages mark 'first-sketch-frame' at the end of their
// first draw(); the figure is that mark's time from the start of navigation. Also prints the
// bundle: what the page loaded before its first frame (the files of dist/assets the browser
// asked for before the mark: the HTML's own and those src/boot.js imports after the first
// paint) and what comes later as chunks.
// Usage: node bench/firstFrame.js [--no-build] [--runs N] [--dir DIR]   (DIR: another build
// of the page to time instead of dist/, e.g. one of an older commit)
import { readdir, readFile, rm, stat } from 'node:fs/promises';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';
import { buildBarePage } from './barePage.js';
import { recordFigures } from './record.js';
import { launchBrowser } from '../tests/e2e/browser.js';
import { startStaticServer } from '../tests/e2e/static-server.js';

const runsArg = process.argv.indexOf('--runs');
const RUNS = runsArg > 0 ? Number(process.argv[runsArg + 1]) : 7;
const dirArg = process.argv.indexOf('--dir');
const DIST = dirArg > 0 ? process.argv[dirArg + 1] : 'dist';

if (!process.argv.includes('--no-build') && dirArg < 0) await build({ logLevel: 'warn' });
const bareDir = await buildBarePage();

const page = await startStaticServer(DIST);
const bare = await startStaticServer(bareDir);
const browser = await launchBrowser();

/** The files of dist/assets asked for before the page's first frame, in the last load. */
let beforeFirstFrame = new Set();

/** Milliseconds from navigation start to the first frame, in a fresh context. */
async function firstFrame(url) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  // A build without the mark (one from before app.fitView, --dir): the first animation frame
  // in which window.app exists, the frame of p5's first draw() there, to within one frame.
  await context.addInitScript(() => {
    const watch = () => {
      if (window.app?.canvas) window.__firstFrameFallback = performance.now();
      else requestAnimationFrame(watch);
    };
    requestAnimationFrame(watch);
  });
  const tab = await context.newPage();
  await tab.goto(url, { timeout: 90_000 });
  const { ms, assets } = await tab.evaluate(
    () =>
      new Promise((resolve) => {
        const done = (/** @type {number} */ ms) => {
          const assets = performance
            .getEntriesByType('resource')
            .filter((e) => e.startTime <= ms && new URL(e.name).pathname.includes('/assets/'))
            .map((e) => new URL(e.name).pathname.split('/').pop());
          resolve({ ms, assets });
        };
        const read = () => {
          const [mark] = performance.getEntriesByName('first-sketch-frame');
          if (mark) done(mark.startTime);
          else if (window.__firstFrameFallback && !window.app.fitView) {
            done(window.__firstFrameFallback);
          } else requestAnimationFrame(read);
        };
        read();
      }),
  );
  await context.close();
  if (url === page.url) beforeFirstFrame = new Set(assets);
  return ms;
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
await firstFrame(page.url); // warm the server's file cache and the browser's compile cache
await firstFrame(bare.url);
const times = { page: [], bare: [] };
for (let r = 0; r < RUNS; r++) {
  // Alternate the order so that neither page always runs on a machine just warmed up.
  const order = r % 2 ? ['bare', 'page'] : ['page', 'bare'];
  for (const which of order)
    times[which].push(await firstFrame((which === 'page' ? page : bare).url));
}
await browser.close();
await page.close();
await bare.close();

const p = median(times.page);
const b = median(times.bare);
console.log(`first sketch frame, median of ${RUNS} fresh contexts each (ms from navigation start)`);
console.log(`  page (${DIST})`.padEnd(28) + `${p.toFixed(0).padStart(6)} ms`);
console.log(`  bare p5 WEBGL, one box    ${b.toFixed(0).padStart(6)} ms`);
console.log(`  ratio                     ${(p / b).toFixed(2).padStart(6)}×   (goal ≤ 1.2×)`);

/** Sizes of the files in dist/assets, split by whether the page asked for them before its first frame. */
async function bundleSizes(dir, eager = beforeFirstFrame) {
  const rows = { eager: { raw: 0, gzip: 0 }, lazy: { raw: 0, gzip: 0 } };
  for (const name of await readdir(join(dir, 'assets'))) {
    if (!/\.(js|css)$/.test(name) || name.startsWith('worker-')) continue;
    const data = await readFile(join(dir, 'assets', name));
    const row = rows[eager.has(name) ? 'eager' : 'lazy'];
    row.raw += (await stat(join(dir, 'assets', name))).size;
    row.gzip += gzipSync(data).length;
  }
  return rows;
}
const kb = (n) => `${(n / 1000).toFixed(1)} kB`;
const sizes = await bundleSizes(DIST);
console.log('bundle (JS and CSS in dist/assets, not counting the self-check worker and fonts)');
for (const [name, what] of [
  ['eager', 'before the first frame'],
  ['lazy', 'chunks loaded after it'],
]) {
  console.log(
    `  ${what.padEnd(24)} ${kb(sizes[name].raw).padStart(10)}  (gzip ${kb(sizes[name].gzip)})`,
  );
}
await rm(bareDir, { recursive: true, force: true });
// Another build's figures (--dir) are a comparison, not the record of this commit.
if (dirArg < 0) {
  await recordFigures('firstFrame', {
    firstFrame: [p, b],
    'eager.kB': sizes.eager.raw / 1000,
    'eager.gzipKB': sizes.eager.gzip / 1000,
    'lazy.kB': sizes.lazy.raw / 1000,
    'lazy.gzipKB': sizes.lazy.gzip / 1000,
  });
}
