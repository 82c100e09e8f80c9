// A drag on a phone-class CPU: headless Chromium with CDP's 4× CPU throttling, a real mouse
// drag of keyframe 10 at 20, 24 and 32 keyframes × 8 levels (DRAG_SETUPS), for every scheme, with local updates
// (densifyUpdate and the sketch's in-place rewrites) and, in the same page, without them
// (every move densifies the whole path and rewrites every segment). Prints the medians of
// app.stats over the moves — update (densify + buffers) and draw() — their sum, and the
// longest main-thread task seen during the drag (PerformanceObserver, 'longtask'). Here that
// task is the compositor's commit waiting for SwiftShader, the software WebGL of a machine
// without a GPU ('Commit' and 'GPUTask' in a trace, the same with and without local updates:
// docs/benchmarks.json: drag, SETUP.SCHEME.longest): a phone's GPU draws the same segments
// without it.
// Usage: node bench/drag.js [--no-build]   (prints a table; not a test)
import { loadavg } from 'node:os';
import { build } from 'vite';
import { SCHEMES } from '../src/math/path.js';
import { launchBrowser, openPage } from '../tests/e2e/browser.js';
import { nextFrames } from '../tests/e2e/sketchHelpers.js';
import { startStaticServer } from '../tests/e2e/static-server.js';
import { DRAG_SETUPS } from './figures.js';
import { helixKeyframes } from './helix.js';
import { recordFigures } from './record.js';

const THROTTLE = 4;
const MOVES = 40;
const DRAGGED = 10;

if (!process.argv.includes('--no-build')) await build({ logLevel: 'warn' });
const server = await startStaticServer('dist');
const browser = await launchBrowser();
const { page, context, consoleErrors } = await openPage(browser, server.url);
await page.waitForFunction(() => window.app && window.app.canvas, null, { timeout: 60_000 });
await page.waitForFunction(() => document.getElementById('record')?.dataset.loaded, null, {
  timeout: 90_000,
});
await page.evaluate(() => {
  window.longTasks = [];
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) window.longTasks.push(entry.duration);
  }).observe({ type: 'longtask', buffered: false });
});
const cdp = await context.newCDPSession(page);
await cdp.send('Emulation.setCPUThrottlingRate', { rate: THROTTLE });

async function useSetup(n) {
  await settled(
    ({ list }) => {
      window.app.setKeyframes(list);
      window.app.setLevels(8);
      window.app.pause();
      window.app.setTime(0.4);
    },
    { list: helixKeyframes(n) },
  );
}

/** Runs `action` in the page and waits until the write-up has refreshed after it and is idle. */
async function settled(action, arg) {
  const before = await page.evaluate(() => Number(document.getElementById('writeup').dataset.updated ?? 0)); // prettier-ignore
  await page.evaluate(action, arg);
  await page.waitForFunction(
    (n) => Number(document.getElementById('writeup').dataset.updated ?? 0) > n,
    before,
    { timeout: 60_000 },
  );
  await page.evaluate(() => new Promise((done) => requestIdleCallback(() => requestIdleCallback(done)))); // prettier-ignore
  await nextFrames(page, 2);
}

async function drag(scheme, local) {
  await settled(
    ([id, on]) => {
      window.app.setLocalUpdates(on);
      window.app.setScheme(id === 'linear' ? 'slerp' : 'linear');
      window.app.setScheme(id);
    },
    [scheme, local],
  );
  const box = await page.locator('#sketch canvas').boundingBox();
  const at = await page.evaluate((i) => window.app.screenPositionOf(i), DRAGGED);
  await page.mouse.move(box.x + at.x, box.y + at.y);
  await page.mouse.down();
  if (!(await page.evaluate(() => window.app.inGesture)))
    throw new Error(`${scheme}: keyframe ${DRAGGED} was not picked`);
  await page.evaluate(() => {
    window.app.resetStats();
    window.longTasks.length = 0;
  });
  for (let k = 1; k <= MOVES; k++) {
    await page.mouse.move(box.x + at.x + 30 * Math.sin(k / 9), box.y + at.y + 20 * Math.cos(k / 7)); // prettier-ignore
    await nextFrames(page, 1);
  }
  const result = await page.evaluate(() => ({
    ...window.app.stats,
    longest: Math.max(0, ...window.longTasks),
  }));
  // The write-up follows after the gesture: its refresh is not part of the drag.
  const before = await page.evaluate(() => Number(document.getElementById('writeup').dataset.updated ?? 0)); // prettier-ignore
  await page.mouse.up();
  await page.waitForFunction(
    (n) => Number(document.getElementById('writeup').dataset.updated ?? 0) > n,
    before,
    { timeout: 60_000 },
  );
  await nextFrames(page, 2);
  return result;
}

const rows = [];
// Not timed: the first drag compiles the whole drag path.
await useSetup(20);
await drag('four-point', true);
for (const n of DRAG_SETUPS) {
  for (const { id } of SCHEMES) {
    process.stderr.write(`dragging at ${n} × 8, ${id}…\n`);
    // The same keyframes, camera and place on screen for every drag.
    await useSetup(n);
    const local = await drag(id, true);
    await useSetup(n);
    const full = await drag(id, false);
    rows.push({ setup: `${n} × 8`, scheme: id, local, full });
  }
}
await page.evaluate(() => window.app.setLocalUpdates(true));

const f = (x) => x.toFixed(2).padStart(7);
console.log(
  `A drag of keyframe ${DRAGGED} under ${THROTTLE}× CPU throttling, medians over ${MOVES} moves, ms ` +
    `(load average ${loadavg()
      .map((x) => x.toFixed(2))
      .join(', ')})`,
);
console.log(
  'setup    scheme       | local: update   draw    sum longest | full: update   draw    sum longest | update ratio',
);
for (const { setup, scheme, local, full } of rows) {
  const sum = (s) => s.updateMs + s.drawMs;
  console.log(
    `${setup.padEnd(8)} ${scheme.padEnd(12)} |       ${f(local.updateMs)}${f(local.drawMs)}${f(sum(local))} ${f(local.longest)} |      ${f(full.updateMs)}${f(full.drawMs)}${f(sum(full))} ${f(full.longest)} | ${(local.updateMs / full.updateMs).toFixed(2)}×`, // prettier-ignore
  );
}
console.log(
  'goals under 4× throttling: update + draw ≤ 8 ms at 20 × 8, ≤ 10 ms at 24 × 8 and 32 × 8',
);
if (consoleErrors.length) console.log('console errors:', consoleErrors);
await browser.close();
await server.close();
await recordFigures(
  'drag',
  Object.fromEntries(
    rows.flatMap(({ setup, scheme, local, full }) => {
      const name = `${setup.replace(' × ', 'x')}.${scheme}`;
      return [
        [`${name}.sum`, [local.updateMs + local.drawMs, full.updateMs + full.drawMs]],
        [`${name}.longest`, [local.longest, full.longest]],
      ];
    }),
  ),
);
