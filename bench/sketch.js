// Speed figures of the sketch in headless Chromium: at 20 keyframes × 8 levels (4,865 frames),
// the time to recompute the path and rewrite the drawn buffers after a drag move, and the
// JavaScript time of one draw() with every layer shown (and with a compare overlay).
// update = densify (the store) + rewriting the line buffers (the sketch).
// Usage: node bench/sketch.js [--no-build]   (prints a small table; not a test)
import { loadavg } from 'node:os';
import { build } from 'vite';
import { SCHEMES } from '../src/math/path.js';
import { launchBrowser, openPage } from '../tests/e2e/browser.js';
import { nextFrames } from '../tests/e2e/sketchHelpers.js';
import { startStaticServer } from '../tests/e2e/static-server.js';
import { showHelix } from './helix.js';
import { recordFigures } from './record.js';

if (!process.argv.includes('--no-build')) await build({ logLevel: 'warn' });
const server = await startStaticServer('dist');
const browser = await launchBrowser();
const { page, consoleErrors } = await openPage(browser, server.url);
await page.waitForFunction(() => window.app && window.app.canvas, null, { timeout: 30_000 });
// Let the parts loaded after the first frame arrive, so that they do not land inside a timing.
await page.waitForFunction(() => document.getElementById('record')?.dataset.loaded, null, {
  timeout: 60_000,
});

const frames = (n) => nextFrames(page, n);

/** 20 keyframes × 8 levels on the benchmarks' helix, paused at t = 0.4. */
async function useSetup() {
  await showHelix(page, 20);
  await frames(5);
}
await useSetup();

async function dragMoves(scheme, moves = 40, local = true) {
  // The same keyframes and camera for every drag: the dragged keyframe is where it was.
  await useSetup();
  await page.evaluate(
    ([id, on]) => {
      window.app.setLocalUpdates(on);
      window.app.setScheme(id);
    },
    [scheme, local],
  );
  await frames(2);
  await page.evaluate(() => window.app.resetStats());
  const box = await page.locator('#sketch canvas').boundingBox();
  const at = await page.evaluate(() => window.app.screenPositionOf(7));
  await page.mouse.move(box.x + at.x, box.y + at.y);
  await page.mouse.down();
  for (let k = 1; k <= moves; k++) {
    await page.mouse.move(box.x + at.x + 40 * Math.sin(k / 9), box.y + at.y + 25 * Math.cos(k / 7));
    await frames(1);
  }
  await page.mouse.up();
  return page.evaluate(() => window.app.stats);
}

/**
 * `count` frames of playback: the sketch draws only when the picture changes, and a moving
 * object changes it at every frame, so each of these frames is one whole draw().
 */
async function idleDraws(count = 40) {
  const before = await page.evaluate(() => {
    window.app.resetStats();
    window.app.play();
    return window.app.stats.draws;
  });
  await frames(count);
  const stats = await page.evaluate(() => {
    window.app.pause();
    window.app.setTime(0.4);
    return window.app.stats;
  });
  if (stats.draws - before < count / 2) throw new Error(`only ${stats.draws - before} draws`);
  return stats;
}

// A first drag that is not timed: the first scheme's figures would otherwise include the
// compilation of the whole drag path.
await dragMoves('four-point', 20);
const rows = [];
/** @type {Record<string, number | [number, number]>} */
const figures = {};
for (const scheme of SCHEMES.map((s) => s.id)) {
  const s = await dragMoves(scheme);
  rows.push([`drag move, ${scheme}`, s.updateMs, s.computeMs, s.fillMs, null, s.ghostStride]);
  // The same drag with every move a full densify and a rewrite of every segment.
  const f = await dragMoves(scheme, 40, false);
  figures[`${scheme}.update`] = [s.updateMs, f.updateMs];
  figures[`${scheme}.buffers`] = [s.fillMs, f.fillMs];
  rows.push([`  same, full recompute`, f.updateMs, f.computeMs, f.fillMs, null, f.ghostStride]);
}
await page.evaluate(() => window.app.setLocalUpdates(true));
const idle = await idleDraws();
rows.push(['draw(), every layer', null, null, null, idle.drawMs, idle.ghostStride]);
await page.evaluate(() => window.app.setCompare('direct-r'));
const compare = await dragMoves('four-point');
const compareIdle = await idleDraws();
rows.push([
  'drag move + compare',
  compare.updateMs,
  compare.computeMs,
  compare.fillMs,
  null,
  compare.ghostStride,
]);
rows.push([
  'draw(), + compare overlay',
  null,
  null,
  null,
  compareIdle.drawMs,
  compareIdle.ghostStride,
]);

/**
 * Baseline in the same page: the same ghost triads and path drawn the straightforward way,
 * with p5's immediate-mode line() and beginShape()/vertex() calls (JavaScript time, median).
 */
async function immediateModeBaseline(runs = 15) {
  return page.evaluate((count) => {
    const { p5: p, frames, stats } = window.app;
    const pos = frames.positionData;
    const rot = frames.rotationData;
    const n = frames.count;
    const stride = stats.ghostStride;
    const times = [];
    for (let r = 0; r < count; r++) {
      const t0 = performance.now();
      p.push();
      p.strokeWeight(1);
      for (let i = 0; i < n; i += stride) {
        const x = pos[i * 3], y = pos[i * 3 + 1], z = pos[i * 3 + 2]; // prettier-ignore
        for (let axis = 0; axis < 3; axis++) {
          p.stroke(axis === 0 ? 230 : 90, axis === 1 ? 200 : 90, axis === 2 ? 230 : 90);
          const c = i * 9 + axis * 3;
          p.line(x, y, z, x + 0.3 * rot[c], y + 0.3 * rot[c + 1], z + 0.3 * rot[c + 2]);
        }
      }
      p.noFill();
      p.stroke(40);
      p.beginShape();
      for (let i = 0; i < n; i++) p.vertex(pos[i * 3], pos[i * 3 + 1], pos[i * 3 + 2]);
      p.endShape();
      p.pop();
      times.push(performance.now() - t0);
    }
    times.sort((a, b) => a - b);
    return times[Math.floor(times.length / 2)];
  }, runs);
}

await page.evaluate(() => window.app.setCompare(null));
const baselineMs = await immediateModeBaseline();
rows.push(['baseline: p5 line()/vertex()', null, null, null, baselineMs, idle.ghostStride]);

const fmt = (x) => (x === null ? '' : x.toFixed(2).padStart(8));
console.log('sketch at 20 keyframes × 8 levels (4,865 frames), medians over 40 frames per case');
// Wall-clock times in a page on a shared machine: the load says how much other work ran.
console.log(
  `load average ${loadavg()
    .map((x) => x.toFixed(2))
    .join(', ')} (1, 5, 15 min)`,
);
console.log(
  'case'.padEnd(28),
  'update ms'.padStart(10),
  'densify ms'.padStart(10),
  'buffers ms'.padStart(10),
  'draw ms'.padStart(9),
  'ghost stride'.padStart(13),
);
for (const [name, update, compute, fill, draw, stride] of rows) {
  console.log(
    name.padEnd(28),
    fmt(update).padStart(10),
    fmt(compute).padStart(10),
    fmt(fill).padStart(10),
    fmt(draw).padStart(9),
    String(stride).padStart(13),
  );
}
console.log(
  'goals: update ≤ 2 ms for every scheme and ≤ 0.35× the full recompute, draw() ≤ 0.6 ms of JavaScript with every layer',
);
if (consoleErrors.length) console.log('console errors:', consoleErrors);
await browser.close();
await server.close();
await recordFigures('sketch', {
  ...figures,
  draw: [idle.drawMs, baselineMs],
  drawCompare: [compareIdle.drawMs, baselineMs],
  compareUpdate: compare.updateMs,
});
