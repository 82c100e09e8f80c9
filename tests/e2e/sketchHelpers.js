// Helpers of the sketch's browser tests: waiting for the app, freezing playback, reading the
// canvas's pixels and comparing two readings.

/** Waits until window.app exists and the sketch has drawn a few frames. */
export async function waitForApp(page) {
  await page.waitForFunction(
    () => window.app && window.app.canvas && window.app.stats.drawMs >= 0,
    null,
    {
      timeout: 30_000,
    },
  );
  await nextFrames(page, 3);
}

/** Resolves after `n` animation frames (so p5 has drawn the latest state). */
export function nextFrames(page, n = 2) {
  return page.evaluate(
    (count) =>
      new Promise((resolve) => {
        const step = (k) => (k === 0 ? resolve() : requestAnimationFrame(() => step(k - 1)));
        step(count);
      }),
    n,
  );
}

/** Pauses playback at time t so that pictures only change when the state does. */
export async function freeze(page, t = 0.37) {
  await page.evaluate((time) => {
    window.app.pause();
    window.app.setTime(time);
  }, t);
  await nextFrames(page, 2);
}

/** The canvas as a grey-level array at a quarter of its size: { width, height, data }. */
export async function readPixels(page) {
  return page.evaluate(() => {
    const source = window.app.canvas;
    const width = Math.floor(source.clientWidth / 4);
    const height = Math.floor(source.clientHeight / 4);
    const c = document.createElement('canvas');
    c.width = width;
    c.height = height;
    const ctx = c.getContext('2d', { willReadFrequently: true });
    ctx.drawImage(source, 0, 0, width, height);
    const rgba = ctx.getImageData(0, 0, width, height).data;
    const data = [];
    const colours = new Set();
    for (let k = 0; k < rgba.length; k += 4) {
      data.push(Math.round((rgba[k] + rgba[k + 1] + rgba[k + 2]) / 3));
      colours.add(`${rgba[k] >> 4},${rgba[k + 1] >> 4},${rgba[k + 2] >> 4}`);
    }
    return { width, height, data, colours: colours.size };
  });
}

/** How many pixels differ by more than `threshold` grey levels. */
export function changedPixels(a, b, threshold = 24) {
  let n = 0;
  for (let k = 0; k < a.data.length; k++) if (Math.abs(a.data[k] - b.data[k]) > threshold) n++;
  return n;
}

/** The pixels that differ from the background colour by more than `threshold`. */
export function drawnPixels(a, background = 249, threshold = 24) {
  return a.data.filter((v) => Math.abs(v - background) > threshold).length;
}

/** The canvas's top-left corner in page (viewport) coordinates. */
export async function canvasOrigin(page) {
  const box = await page.locator('#sketch canvas').boundingBox();
  return { x: box.x, y: box.y };
}

/** Drags with the real mouse from `from` to `to` (canvas CSS pixels) in `steps` moves. */
export async function dragOnCanvas(page, from, to, { steps = 12, shift = false } = {}) {
  const o = await canvasOrigin(page);
  await page.mouse.move(o.x + from.x, o.y + from.y);
  if (shift) await page.keyboard.down('Shift');
  await page.mouse.down();
  for (let k = 1; k <= steps; k++) {
    const t = k / steps;
    await page.mouse.move(o.x + from.x + (to.x - from.x) * t, o.y + from.y + (to.y - from.y) * t);
  }
  await page.mouse.up();
  if (shift) await page.keyboard.up('Shift');
  await nextFrames(page, 2);
}

/** Waits until the parts loaded after the first frame (write-up, plots, self-check, recorder) are built. */
export async function waitForParts(page) {
  await page.waitForFunction(
    () =>
      ['#writeup', '#plots-slot', '#self-check', '#record'].every(
        (s) => document.querySelector(s)?.dataset.loaded === 'true',
      ),
    null,
    { timeout: 60_000 },
  );
}

/**
 * What `resetPage` puts back: the setup, the selection and the camera as the page has them now
 * (call it once the page has loaded).
 */
export function startingState(page) {
  return page.evaluate(() => ({
    snapshot: window.app.getSnapshot(),
    selected: window.app.selected,
    camera: window.app.camera,
  }));
}

/**
 * Puts a page shared by several tests back to `start` (from startingState): the setup
 * (scheme, levels, compare, view, keyframes), the selection, the camera, the drag mode,
 * paused at t = 0.37, scrolled to the top, with the pointer off the canvas, no focus and no
 * message. The undo
 * history keeps the earlier tests' steps: a test undoes only what it did.
 */
export async function resetPage(page, start) {
  await page.mouse.move(0, 0);
  await page.evaluate(({ snapshot, selected, camera }) => {
    const { app } = window;
    app.loadSnapshot(snapshot);
    app.select(selected);
    app.setCamera(camera);
    app.setDragMode('move');
    app.pause();
    app.setTime(0.37);
    document.activeElement?.blur();
    document.getElementById('app-message').textContent = '';
    window.scrollTo(0, 0);
  }, start);
  await nextFrames(page, 2);
}
