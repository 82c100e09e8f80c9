// The page on phones and tablets, in Chromium emulating touch screens (isMobile, hasTouch):
// no sideways scrolling, a camera that frames every keyframe, real touches (CDP
// Input.dispatchTouchEvent) that drag, orbit, pinch and turn, and the parts loaded after the
// first frame still working.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage, renderAllSections } from './browser.js';
import { nextFrames, waitForApp, waitForParts } from './sketchHelpers.js';

const PHONE = { width: 390, height: 844 };
const TOUCH = { isMobile: true, hasTouch: true };

/** Opens the page as a touch device of `viewport` size, once every lazy part is built. */
async function openTouch(browser, viewport) {
  const opened = await openPage(browser, inject('baseURL'), { viewport, device: TOUCH });
  await waitForApp(opened.page);
  await waitForParts(opened.page);
  return opened;
}

/** Which keyframes are drawn inside the canvas (their centres, canvas CSS pixels). */
const keyframesOutside = (page) =>
  page.evaluate(() => {
    const { clientWidth: w, clientHeight: h } = window.app.canvas;
    return window.app.keyframes
      .map((_, i) => [i, window.app.screenPositionOf(i)])
      .filter(([, s]) => !s || s.x < 0 || s.y < 0 || s.x > w || s.y > h)
      .map(([i]) => i);
  });

/** Touch points in canvas CSS pixels → viewport touch points for CDP. */
async function viewportPoints(page) {
  await page.locator('#sketch canvas').scrollIntoViewIfNeeded();
  const box = await page.locator('#sketch canvas').boundingBox();
  return (points) =>
    points.map(({ x, y }, id) => ({ x: box.x + x, y: box.y + y, id, radiusX: 4, radiusY: 4 }));
}

/** The time stamp (s) of the last touch event sent, so that stamps never go backwards. */
let lastStamp = 0;

/**
 * Sends real touches: `steps` is a list of touch-point lists in canvas CSS pixels, 16 ms
 * apart in the events' own time stamps (all in the past), however long the busy machine
 * takes to deliver them: a quick drag stays quick. The fingers are lifted even if a step fails.
 */
async function touch(page, cdp, steps) {
  const toViewport = await viewportPoints(page);
  const start = Math.max(lastStamp + 0.001, Date.now() / 1000 - 0.016 * (steps.length + 1));
  const at = (k) => {
    lastStamp = start + 0.016 * k;
    return lastStamp;
  };
  try {
    for (let k = 0; k < steps.length; k++) {
      const type = k === 0 ? 'touchStart' : 'touchMove';
      const touchPoints = toViewport(steps[k]);
      await cdp.send('Input.dispatchTouchEvent', { type, touchPoints, timestamp: at(k) });
    }
  } finally {
    await cdp.send('Input.dispatchTouchEvent', {
      type: 'touchEnd',
      touchPoints: [],
      timestamp: at(steps.length),
    });
  }
  await nextFrames(page, 2);
}

/**
 * Taps the middle of `locator` with one finger: touchStart and touchEnd 50 ms apart in the
 * events' own time stamps. (Playwright's tap() leaves the stamps to the browser: on a busy
 * machine its touchEnd can come half a second late, which the browser reads as a long press
 * and turns into no click.)
 */
async function tap(cdp, locator) {
  await locator.scrollIntoViewIfNeeded();
  const box = await locator.boundingBox();
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  const send = (type, touchPoints) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints, timestamp: lastStamp });
  lastStamp = Math.max(lastStamp + 0.001, Date.now() / 1000 - 0.1);
  await send('touchStart', [{ x, y, id: 0, radiusX: 4, radiusY: 4 }]);
  lastStamp += 0.05;
  await send('touchEnd', []);
}

/** The "Dragging turns keyframes" checkbox (its Shift hint is hidden on a touch screen). */
const turnToggle = (page) =>
  page.getByRole('checkbox', { name: 'Dragging turns keyframes', exact: true });

/** A straight one-finger path from `from` to `to` in `n` moves. */
const line = (from, to, n = 10) =>
  Array.from({ length: n + 1 }, (_, k) => [
    { x: from.x + ((to.x - from.x) * k) / n, y: from.y + ((to.y - from.y) * k) / n },
  ]);

/** 20 keyframes spread over 76 units (well inside the ±50 limits). */
const WIDE = Array.from({ length: 20 }, (_, k) => ({
  position: [-38 + 4 * k, 6 * Math.sin(k), 1 + (k % 3)],
  phi: [0, 0, 0.3 * k],
}));

/**
 * Checks that a page `width` CSS pixels wide does not scroll sideways, that its canvas takes
 * nearly the whole width, and that every scheme's label is inside the (stacked) grid.
 */
async function expectNoSidewaysScroll(page, width) {
  const { scrollWidth, innerWidth, canvasWidth } = await page.evaluate(() => ({
    scrollWidth: document.documentElement.scrollWidth,
    innerWidth: window.innerWidth,
    canvasWidth: window.app.canvas.getBoundingClientRect().width,
  }));
  expect(innerWidth).toBe(width);
  expect(scrollWidth).toBeLessThanOrEqual(innerWidth);
  expect(canvasWidth).toBeGreaterThan(width * 0.9);
  // Every scheme is in sight, not behind a sideways scroll of the grid (stacked on a phone).
  const hidden = await page.evaluate(() => {
    const grid = document.querySelector('#app .scheme-grid');
    const box = grid.getBoundingClientRect();
    return [...grid.querySelectorAll('input[type=radio]')]
      .map((r) => [r.labels[0].textContent, r.labels[0].getBoundingClientRect()])
      .filter(([, b]) => b.left < box.left || b.right > box.right + 0.5 || b.width === 0)
      .map(([name]) => name);
  });
  expect(hidden).toEqual([]);
}

describe('the page on a touch screen', () => {
  let browser;
  beforeAll(async () => {
    browser = await launchBrowser();
  });
  afterAll(() => browser?.close());

  it.each([320, 768])('has no sideways scrolling at %i px', async (width) => {
    const { page, context, consoleErrors } = await openTouch(browser, { width, height: 844 });
    await expectNoSidewaysScroll(page, width);
    expect(consoleErrors).toEqual([]);
    await context.close();
  });

  it('writes each equation number of the write-up beside or under its formula, never over it, from 320 px to a desktop', async () => {
    const { page, context, consoleErrors } = await openTouch(browser, { width: 320, height: 700 });
    await page.waitForSelector('#writeup[data-loaded]');
    await renderAllSections(page);
    const overlaps = [];
    for (const width of [320, 390, 480, 560, 600, 640, 1400]) {
      await page.setViewportSize({ width, height: 700 });
      await nextFrames(page, 2);
      const found = await page.evaluate(() =>
        [...document.querySelectorAll('#writeup .katex-display .katex-tag')].flatMap((tag) => {
          const t = tag.getBoundingClientRect();
          // The display box clips what leaves it (it scrolls sideways only).
          const box = tag.closest('.katex-display').getBoundingClientRect();
          if (t.top < box.top - 0.5 || t.bottom > box.bottom + 0.5)
            return [`${tag.textContent} cut off`];
          const over = [...tag.parentElement.querySelectorAll(':scope > .katex-base')].some(
            (part) => {
              const b = part.getBoundingClientRect();
              return b.right > t.left + 0.5 && b.left < t.right - 0.5 && b.bottom > t.top + 0.5 && b.top < t.bottom - 0.5; // prettier-ignore
            },
          );
          return over ? [tag.textContent] : [];
        }),
      );
      if (found.length) overlaps.push(`${width} px: ${found.join(' ')}`);
    }
    expect(await page.locator('#writeup .katex-display .katex-tag').count()).toBeGreaterThan(5);
    expect(overlaps).toEqual([]);
    expect(consoleErrors).toEqual([]);
    await context.close();
  });

  it.each([
    ['a phone', PHONE, TOUCH],
    ['a desktop', { width: 1280, height: 900 }, {}],
  ])(
    "keeps the canvas's room on %s before the code comes, framed and as large as the canvas",
    async (_, viewport, device) => {
      const options = { viewport, ...device, reducedMotion: 'reduce', serviceWorkers: 'block' };
      const room = async (blockCode) => {
        const context = await browser.newContext(options);
        if (blockCode) await context.route(/\/assets\/main-[^/]*\.js$/, (route) => route.abort());
        const page = await context.newPage();
        await page.goto(inject('baseURL'), { waitUntil: 'load' });
        if (!blockCode) await waitForApp(page);
        const seen = await page.evaluate((blocked) => {
          const element = document.getElementById('sketch');
          const box = (blocked ? element : window.app.canvas).getBoundingClientRect();
          return {
            width: box.width,
            height: box.height,
            frame: getComputedStyle(element).boxShadow,
          };
        }, blockCode);
        await context.close();
        return seen;
      };
      const before = await room(true);
      const canvas = await room(false);
      expect(before.width).toBeCloseTo(canvas.width, 0);
      expect(before.height).toBeCloseTo(canvas.height, 0);
      expect(before.frame).not.toBe('none');
    },
  );

  it('paints the pointer hint with the first frame, and moves nothing of the first screen when the code comes', async () => {
    const { page, context, consoleErrors } = await openTouch(browser, PHONE);
    // One observer of both (buffered): its first call has every entry queued so far, and
    // there is always a largest contentful paint.
    const seen = await page.evaluate(
      () =>
        new Promise((resolve) => {
          const observer = new PerformanceObserver((list) => {
            observer.disconnect();
            const entries = list.getEntries();
            resolve({
              largest: entries
                .filter((e) => e.entryType === 'largest-contentful-paint')
                .map((e) => ({ id: e.element?.id, at: e.startTime })),
              shifted: entries
                .filter((e) => e.entryType === 'layout-shift')
                .flatMap((e) => e.sources.map((s) => s.node?.id || s.node?.nodeName || '?')),
              firstPaint: performance.getEntriesByName('first-contentful-paint')[0]?.startTime,
            });
          });
          observer.observe({ type: 'largest-contentful-paint', buffered: true });
          observer.observe({ type: 'layout-shift', buffered: true });
        }),
    );
    // The touch hint, written into the HTML at build, is the largest text and is painted
    // first; nothing larger comes after it.
    expect(seen.largest).toEqual([{ id: 'app-message', at: seen.firstPaint }]);
    expect(seen.shifted).toEqual([]);
    expect(await page.locator('#app-message').textContent()).toMatch(/^Drag an orange keyframe with one finger/); // prettier-ignore
    expect(await page.locator('#app-legend li').count()).toBe(4);
    expect(consoleErrors).toEqual([]);
    await context.close();
  });

  it.each([
    [1.75, 2],
    [3, 2],
  ])(
    "draws at a devicePixelRatio of %f with p5's density %i, and leaves devicePixelRatio as it was",
    async (ratio, density) => {
      const device = { ...TOUCH, deviceScaleFactor: ratio };
      const { page, context } = await openPage(browser, inject('baseURL'), { viewport: PHONE, device }); // prettier-ignore
      await waitForApp(page);
      const seen = await page.evaluate(() => {
        const canvas = window.app.canvas;
        return { width: canvas.width, css: canvas.clientWidth, ratio: window.devicePixelRatio };
      });
      expect(seen.width).toBe(Math.floor(seen.css * density));
      expect(seen.ratio).toBe(ratio);
      await context.close();
    },
  );

  it('keeps the desktop canvas and fits the view with the F key after a wheel zoom', async () => {
    const { page, context } = await openPage(browser, inject('baseURL'));
    await waitForApp(page);
    expect(await page.evaluate(() => window.app.canvas.clientHeight)).toBe(540);
    expect(await keyframesOutside(page)).toEqual([]);
    const box = await page.locator('#sketch canvas').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    for (let k = 0; k < 6; k++) await page.mouse.wheel(0, -400);
    await nextFrames(page, 2);
    expect((await keyframesOutside(page)).length).toBeGreaterThan(0);
    await page.locator('#sketch canvas').focus();
    await page.keyboard.press('f');
    await nextFrames(page, 2);
    expect(await keyframesOutside(page)).toEqual([]);
    await context.close();
  });

  describe('on a 390 × 844 phone', () => {
    let opened;
    let page;
    let cdp;
    beforeAll(async () => {
      opened = await openTouch(browser, PHONE);
      page = opened.page;
      cdp = await opened.context.newCDPSession(page);
      await page.evaluate(() => window.app.pause());
    });
    afterAll(() => opened?.context.close());

    it('has no sideways scrolling at 390 px', async () => {
      await expectNoSidewaysScroll(page, PHONE.width);
      expect(opened.consoleErrors).toEqual([]);
    });

    it('shows the keyframe table’s caption whole, inside the screen', async () => {
      const caption = await page.evaluate(() => {
        const element = document.querySelector('#app .keyframe-table caption');
        const range = document.createRange();
        range.selectNodeContents(element);
        const lines = [...range.getClientRects()];
        return {
          right: Math.max(...lines.map((r) => r.right)),
          left: Math.min(...lines.map((r) => r.left)),
          table: document.querySelector('#app .keyframe-table').scrollWidth,
          name: element.textContent,
        };
      });
      expect(caption.name).toMatch(/^Keyframes:/);
      expect(caption.table).toBeGreaterThan(PHONE.width);
      expect(caption.left).toBeGreaterThanOrEqual(0);
      expect(caption.right).toBeLessThanOrEqual(PHONE.width);
    });

    it('builds the write-up, plots, self-check and recorder after the first frame', async () => {
      const parts = await page.evaluate(() => ({
        katex: document.querySelectorAll('#writeup .katex').length,
        plots: document.querySelectorAll('#plot-speed canvas, #plot-det canvas').length,
        firstFrame: performance.getEntriesByName('first-sketch-frame').length,
      }));
      expect(parts.katex).toBeGreaterThan(10);
      expect(parts.plots).toBeGreaterThanOrEqual(2);
      expect(parts.firstFrame).toBe(1);
      await page.getByRole('button', { name: 'Run checks' }).tap();
      await page.waitForFunction(
        () => document.querySelectorAll('#self-check [data-check]').length > 5,
      );
      expect(await page.getByRole('button', { name: 'Record WebM video' }).isVisible()).toBe(true);
    });

    it('shows every keyframe inside the canvas, on a screen-suited canvas', async () => {
      expect(await keyframesOutside(page)).toEqual([]);
      const { width, height } = await page.evaluate(() => ({
        width: window.app.canvas.clientWidth,
        height: window.app.canvas.clientHeight,
      }));
      expect(height).toBeLessThan(844 * 0.65);
      expect(height).toBeGreaterThan(width * 0.6);
    });

    it('speaks of fingers, not of Shift or the wheel, and gives 44 px targets', async () => {
      const hint = await page.locator('#app-message').textContent();
      expect(hint).toMatch(/finger/);
      expect(hint).not.toMatch(/Shift|wheel/);
      expect(await turnToggle(page).count()).toBe(1);
      const small = await page.evaluate(() =>
        [...document.querySelectorAll('#app :is(button, select, .choice, .control-row)')]
          .filter((e) => e.getClientRects().length > 0)
          .map((e) => [e.textContent.trim().slice(0, 20), e.getBoundingClientRect().height])
          .filter(([, h]) => h < 44),
      );
      expect(small).toEqual([]);
    });

    it('frames every keyframe after a preset and after a wide setKeyframes', async () => {
      await page.getByLabel('Preset').selectOption({ label: 'Large turns' });
      await nextFrames(page, 2);
      expect(await keyframesOutside(page)).toEqual([]);
      await page.evaluate((list) => window.app.setKeyframes(list), WIDE);
      await nextFrames(page, 2);
      expect(await keyframesOutside(page)).toEqual([]);
      await page.getByLabel('Preset').selectOption({ label: 'Default' });
      await nextFrames(page, 2);
      expect(await keyframesOutside(page)).toEqual([]);
    });

    it('drags exactly the touched keyframe with one finger, and not the camera', async () => {
      const before = await page.evaluate(() => ({
        keyframes: window.app.keyframes,
        camera: window.app.camera,
        at: window.app.screenPositionOf(1),
      }));
      await touch(page, cdp, line(before.at, { x: before.at.x + 40, y: before.at.y + 30 }));
      const after = await page.evaluate(() => ({
        keyframes: window.app.keyframes,
        camera: window.app.camera,
        at: window.app.screenPositionOf(1),
      }));
      expect(after.camera).toEqual(before.camera);
      expect(Math.hypot(after.at.x - before.at.x - 40, after.at.y - before.at.y - 30)).toBeLessThan(
        3,
      );
      after.keyframes.forEach((kf, i) => {
        if (i === 1) expect(kf.position).not.toEqual(before.keyframes[i].position);
        else expect(kf).toEqual(before.keyframes[i]);
      });
      expect(after.keyframes[1].rotation).toEqual(before.keyframes[1].rotation);
      await page.evaluate(() => window.app.undo());
    });

    it('turns a keyframe after a long press, and with the toggle, without moving it', async () => {
      const before = await page.evaluate(() => ({
        kf: window.app.keyframes[2],
        at: window.app.screenPositionOf(2),
      }));
      // The finger rests until the page says it will turn the keyframe, then moves.
      const toViewport = await viewportPoints(page);
      const send = (type, points) =>
        cdp.send('Input.dispatchTouchEvent', { type, touchPoints: toViewport(points) });
      const steps = line(before.at, { x: before.at.x + 60, y: before.at.y });
      await send('touchStart', steps[0]);
      try {
        await page.waitForFunction(() => window.app.canvas.dataset.touchMode === 'turn');
        for (const points of steps.slice(1)) await send('touchMove', points);
      } finally {
        await send('touchEnd', []);
        lastStamp = Date.now() / 1000;
      }
      await nextFrames(page, 2);
      const turned = await page.evaluate(() => window.app.keyframes[2]);
      expect(turned.position).toEqual(before.kf.position);
      expect(turned.rotation).not.toEqual(before.kf.rotation);
      expect(await page.locator('#app-message').textContent()).toMatch(/Turning/);

      await turnToggle(page).tap();
      const start = await page.evaluate(() => window.app.keyframes[2]);
      await touch(page, cdp, line(before.at, { x: before.at.x, y: before.at.y + 50 }));
      const again = await page.evaluate(() => window.app.keyframes[2]);
      expect(again.position).toEqual(start.position);
      expect(again.rotation).not.toEqual(start.rotation);
      await turnToggle(page).tap();
      expect(await page.evaluate(() => window.app.dragMode)).toBe('move');
    });

    it('zooms and pans with a two-finger pinch, moving no keyframe', async () => {
      const before = await page.evaluate(() => ({
        keyframes: window.app.keyframes,
        camera: window.app.camera,
      }));
      const box = await page.locator('#sketch canvas').boundingBox();
      const c = { x: box.width / 2, y: box.height / 2 };
      // Fingers 60 px apart spread to 260 px while their midpoint moves 30 px to the right.
      const steps = Array.from({ length: 11 }, (_, k) => {
        const half = 30 + 10 * k;
        const mid = c.x + 3 * k;
        return [
          { x: mid - half, y: c.y + 20 },
          { x: mid + half, y: c.y - 20 },
        ];
      });
      await touch(page, cdp, steps);
      const after = await page.evaluate(() => ({
        keyframes: window.app.keyframes,
        camera: window.app.camera,
      }));
      expect(after.keyframes).toEqual(before.keyframes);
      expect(after.camera.distance).toBeLessThan(before.camera.distance * 0.5);
      expect(after.camera.target).not.toEqual(before.camera.target);
      expect(after.camera.yaw).toBe(before.camera.yaw);
    });

    it('orbits with one finger on empty space, and Fit view brings every keyframe back', async () => {
      const yaw = await page.evaluate(() => window.app.camera.yaw);
      // The pinch above zoomed in: some keyframes are off the canvas. Orbit from a corner.
      await touch(page, cdp, line({ x: 8, y: 8 }, { x: 150, y: 60 }));
      expect(await page.evaluate(() => window.app.camera.yaw)).not.toBe(yaw);
      expect((await keyframesOutside(page)).length).toBeGreaterThan(0);
      const orbited = JSON.stringify(await page.evaluate(() => window.app.camera));
      await tap(cdp, page.getByRole('button', { name: 'Fit view' }));
      // The signal that the tap has landed: the camera moves.
      await page.waitForFunction((before) => JSON.stringify(window.app.camera) !== before, orbited);
      await nextFrames(page, 2);
      expect(await keyframesOutside(page)).toEqual([]);
    });

    it('keeps the moved camera when the canvas is resized, and refits a new scene', async () => {
      await touch(page, cdp, line({ x: 8, y: 8 }, { x: 60, y: 8 }));
      const moved = await page.evaluate(() => window.app.camera);
      await page.setViewportSize({ width: 600, height: 844 });
      await page.waitForFunction(() => window.app.canvas.clientWidth > 500);
      await nextFrames(page, 2);
      expect(await page.evaluate(() => window.app.camera)).toEqual(moved);
      await page.evaluate((list) => window.app.setKeyframes(list), WIDE);
      await page.setViewportSize(PHONE);
      await page.waitForFunction(() => window.app.canvas.clientWidth < 400);
      await nextFrames(page, 2);
      expect(await keyframesOutside(page)).toEqual([]);
    });

    // On a phone a section is about 3,500 px tall and holds 2,000 px until it is rendered: a
    // jump by the estimates lands sections away (the second and later jumps, mostly).
    it('lands on the section of a #fragment typed into the address, and of each tapped link', async () => {
      const offset = (id) =>
        page.evaluate(
          (sel) => Math.abs(document.getElementById(sel).getBoundingClientRect().top - 16),
          id,
        );
      await page.evaluate(() => (window.location.hash = '#smoothness'));
      await expect.poll(() => offset('smoothness'), { timeout: 20_000 }).toBeLessThan(1);
      for (const id of ['strange-movements', 'direct-r', 'rodrigues']) {
        await tap(cdp, page.locator(`nav.contents a[href="#${id}"]`));
        await expect.poll(() => offset(id), { timeout: 20_000 }).toBeLessThan(1);
      }
      await page.evaluate(() => window.scrollTo(0, 0));
    });
  });
});
