import { afterAll, beforeAll, beforeEach, describe, expect, inject, it } from 'vitest';
import { contextOptions, launchBrowser, openPage } from './browser.js';
import {
  changedPixels,
  dragOnCanvas,
  drawnPixels,
  freeze,
  nextFrames,
  readPixels,
  resetPage,
  startingState,
  waitForApp,
  waitForParts,
} from './sketchHelpers.js';
import { expectClose as expectCloseTo } from '../helpers/close.js';
import { cssProperty, DARK, LIGHT, SKETCH } from '../../src/styles/palette.js';

const SCHEMES = [
  ['Linear', 'linear'],
  ['Direct R', 'direct-r'],
  ['SLERP', 'slerp'],
  ['Log-exp 4-point', 'log-exp'],
  ['4-point', 'four-point'],
];

describe('the interactive sketch', () => {
  let browser;
  let opened;
  let page;
  beforeAll(async () => {
    browser = await launchBrowser();
  });
  afterAll(() => browser?.close());
  let start;
  // One page for every test: each starts from the page as it loaded (resetPage).
  beforeAll(async () => {
    opened = await openPage(browser, inject('baseURL'));
    page = opened.page;
    await waitForApp(page);
    await waitForParts(page);
    start = await startingState(page);
  });
  afterAll(() => opened?.context.close());
  beforeEach(() => resetPage(page, start));

  it('loads with no console error and no request off its origin, and exposes window.app', async () => {
    const members = await page.evaluate(() =>
      [
        'keyframes',
        'frames',
        'scheme',
        'levels',
        'setScheme',
        'setLevels',
        'setKeyframes',
        'screenPositionOf',
        'stats',
        'subscribe',
        'setOverlay',
        'getSnapshot',
        'loadSnapshot',
        'time',
        'frameIndex',
        'canvas',
      ].filter((name) => window.app[name] === undefined),
    );
    expect(members).toEqual([]);
    expect(await page.evaluate(() => window.app.canvas instanceof HTMLCanvasElement)).toBe(true);
    // The context was made with the page's attributes (src/sketch/sketch.js makes it on the
    // canvas it hands to createCanvas): WebGL 2, antialiased lines, a buffer kept between
    // pictures.
    const attributes = await page.evaluate(() => ({
      webgl2: window.app.canvas.getContext('webgl2') !== null,
      ...window.app.canvas.getContext('webgl2').getContextAttributes(),
    }));
    expect(attributes).toMatchObject({
      webgl2: true,
      antialias: true,
      preserveDrawingBuffer: true,
    });
    expect(opened.consoleErrors).toEqual([]);
    expect(opened.externalRequests).toEqual([]);
  });

  it("starts without p5's loading animation: no canvas laid over the sketch while it loads", async () => {
    const context = await browser.newContext(contextOptions());
    try {
      await context.addInitScript(() => {
        window.__canvasesAdded = [];
        new MutationObserver((records) => {
          for (const r of records)
            for (const node of r.addedNodes)
              if (node instanceof HTMLCanvasElement && node.closest('#sketch'))
                window.__canvasesAdded.push(node.className || node.id);
        }).observe(document, { childList: true, subtree: true });
      });
      const fresh = await context.newPage();
      await fresh.goto(inject('baseURL'));
      await fresh.waitForFunction(
        () => performance.getEntriesByName('first-sketch-frame').length > 0,
        null,
        { timeout: 90_000 },
      );
      const added = await fresh.evaluate(() => window.__canvasesAdded);
      // p5's own 2D canvas of setup (replaced at once) and the sketch's: no loading-indicator.
      expect(added.some((name) => /loading/i.test(name))).toBe(false);
      expect(added.length).toBeGreaterThan(0);
      expect(await fresh.locator('#sketch canvas').count()).toBe(
        await fresh.locator('#sketch canvas.p5Canvas').count(),
      );
    } finally {
      await context.close();
    }
  }, 120_000);

  it('moves the time slider with playback: exact when paused, less than a pixel behind while playing', async () => {
    const slider = () =>
      page.evaluate(() => {
        const input = document.querySelector('#controls .playback input[type=range]');
        return {
          value: Number(input.value),
          max: Number(input.max),
          at: window.app.time * Number(input.max),
          width: input.getBoundingClientRect().width,
        };
      });
    await page.evaluate(() => {
      window.app.pause();
      window.app.setTime(0.37);
    });
    await expect.poll(async () => (await slider()).value).toBe(370);
    await page.evaluate(() => window.app.play());
    const seen = new Set();
    for (let k = 0; k < 12; k++) {
      await nextFrames(page, 3);
      const { value, max, at, width } = await slider();
      seen.add(value);
      // The thumb is where the time puts it, to less than a pixel (max / width steps).
      expect(Math.abs(value - at)).toBeLessThan(max / width + 1);
    }
    expect(seen.size).toBeGreaterThan(1);
    await page.evaluate(() => {
      window.app.pause();
      window.app.setTime(0);
    });
    await expect.poll(async () => (await slider()).value).toBe(0);
  });

  it('rests while paused and untouched: no animation frame asked for, woken by a change or the pointer', async () => {
    /** Animation frames the whole page asks for in `ms` of page time, and the sketch's own. */
    const framesAsked = (ms) =>
      page.evaluate(
        (wait) =>
          new Promise((resolve) => {
            const own = window.requestAnimationFrame;
            let page = 0;
            window.requestAnimationFrame = (callback) => {
              page++;
              return own.call(window, callback);
            };
            const sketch = window.app.stats.frames;
            setTimeout(() => {
              window.requestAnimationFrame = own;
              resolve({ page, sketch: window.app.stats.frames - sketch });
            }, wait);
          }),
        ms,
      );
    // Let the pictures owed by resetPage be drawn, until a quiet half second.
    await expect.poll(async () => (await framesAsked(500)).sketch, { timeout: 20_000 }).toBe(0);
    const quiet = await framesAsked(2000);
    // The goal is at most 2 a second for the whole page; the sketch itself asks for none.
    expect(quiet.sketch).toBe(0);
    expect(quiet.page).toBeLessThanOrEqual(4);
    // A change of the store wakes it: the picture at the new time is drawn.
    const draws = await page.evaluate(() => window.app.stats.draws);
    await page.evaluate(() => window.app.setTime(0.6));
    await expect.poll(() => page.evaluate(() => window.app.stats.draws)).toBeGreaterThan(draws);
    // So does the pointer: hovering keyframe 0 draws it highlighted.
    const box = await page.locator('#sketch canvas.p5Canvas').boundingBox();
    const at = await page.evaluate(() => window.app.screenPositionOf(0));
    await page.mouse.move(box.x + at.x, box.y + at.y);
    await expect.poll(() => page.evaluate(() => window.app.hovered)).toBe(0);
    const hoverDraws = await page.evaluate(() => window.app.stats.draws);
    expect(hoverDraws).toBeGreaterThan(draws);
    // Playing runs the loop at every frame, and the clock does not jump by the rest it had.
    const before = await page.evaluate(() => window.app.time);
    await page.evaluate(() => window.app.play());
    await nextFrames(page, 6);
    const playing = await page.evaluate(() => ({
      time: window.app.time,
      frames: window.app.stats.frames,
    }));
    expect(playing.time).not.toBe(before);
    await nextFrames(page, 6);
    expect(await page.evaluate(() => window.app.stats.frames)).toBeGreaterThan(playing.frames);
    await page.evaluate(() => window.app.pause());
  });

  it('takes its colours from the palette: the CSS properties in both schemes, the legend', async () => {
    /** The page's custom property of each role, in the scheme the page shows now. */
    const properties = (roles) =>
      page.evaluate(
        (names) =>
          names.map((name) =>
            getComputedStyle(document.documentElement).getPropertyValue(name).trim(),
          ),
        roles.map(cssProperty),
      );
    const roles = Object.keys(LIGHT);
    try {
      expect(await properties(roles)).toEqual(roles.map((role) => LIGHT[role]));
      await page.emulateMedia({ colorScheme: 'dark' });
      expect(await properties(roles)).toEqual(roles.map((role) => DARK[role] ?? LIGHT[role]));
    } finally {
      await page.emulateMedia({ colorScheme: 'light' });
    }
    const swatches = await page.evaluate(() =>
      [...document.querySelectorAll('.app-legend .swatch')]
        .slice(0, 4)
        .map((s) => getComputedStyle(s).backgroundColor),
    );
    const rgb = (hex) =>
      `rgb(${[1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)).join(', ')})`;
    expect(swatches).toEqual([LIGHT.keyframe, SKETCH.path, SKETCH.object, SKETCH.ghosts].map(rgb));
  });

  it('draws a scene that is not blank, with the keyframes in their own colour', async () => {
    await freeze(page);
    const shot = await readPixels(page);
    expect(drawnPixels(shot)).toBeGreaterThan(shot.data.length * 0.01);
    const orange = await page.evaluate(() => {
      const c = document.createElement('canvas');
      const src = window.app.canvas;
      c.width = src.width;
      c.height = src.height;
      const ctx = c.getContext('2d');
      ctx.drawImage(src, 0, 0);
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let k = 0; k < d.length; k += 4)
        if (d[k] > 180 && d[k + 1] > 60 && d[k + 1] < 150 && d[k + 2] < 70) n++;
      return n;
    });
    expect(orange).toBeGreaterThan(200);
  });

  it('changes the picture for each scheme chosen in the labelled radio group', async () => {
    await freeze(page);
    const still = await readPixels(page);
    await nextFrames(page, 3);
    expect(changedPixels(still, await readPixels(page))).toBe(0);
    let before = still;
    for (const [name, id] of SCHEMES) {
      await page.locator('#app').getByRole('radio', { name, exact: true }).check();
      await nextFrames(page, 3);
      expect(await page.evaluate(() => window.app.scheme)).toBe(id);
      const after = await readPixels(page);
      expect(changedPixels(before, after), `pixels changed by ${name}`).toBeGreaterThan(20);
      before = after;
    }
  }, 150_000);

  it('moves keyframe i, and not the camera, when it is dragged with the mouse', async () => {
    await freeze(page);
    const i = 2;
    const start = await page.evaluate(
      (k) => ({
        keyframes: window.app.keyframes,
        camera: window.app.camera,
        at: window.app.screenPositionOf(k),
      }),
      i,
    );
    const before = await readPixels(page);
    await dragOnCanvas(page, start.at, { x: start.at.x + 90, y: start.at.y - 60 });
    const end = await page.evaluate(
      (k) => ({
        keyframes: window.app.keyframes,
        camera: window.app.camera,
        at: window.app.screenPositionOf(k),
      }),
      i,
    );
    expect(end.camera).toEqual(start.camera);
    expect(end.keyframes[i].position).not.toEqual(start.keyframes[i].position);
    expect(end.keyframes[i].rotation).toEqual(start.keyframes[i].rotation);
    end.keyframes.forEach((kf, k) => {
      if (k !== i) expect(kf).toEqual(start.keyframes[k]);
    });
    expect(Math.abs(end.at.x - (start.at.x + 90))).toBeLessThan(2);
    expect(Math.abs(end.at.y - (start.at.y - 60))).toBeLessThan(2);
    expect(changedPixels(before, await readPixels(page))).toBeGreaterThan(50);
    // The whole drag is one undo step.
    await page.keyboard.press('Control+z');
    expect(await page.evaluate(() => window.app.keyframes)).toEqual(start.keyframes);
  }, 150_000);

  it('orbits the camera, and moves no keyframe, when empty space is dragged', async () => {
    await freeze(page);
    const start = await page.evaluate(() => ({
      keyframes: window.app.keyframes,
      camera: window.app.camera,
    }));
    await dragOnCanvas(page, { x: 60, y: 480 }, { x: 200, y: 440 });
    const end = await page.evaluate(() => ({
      keyframes: window.app.keyframes,
      camera: window.app.camera,
    }));
    expect(end.keyframes).toEqual(start.keyframes);
    expect(end.camera.yaw).not.toBe(start.camera.yaw);
    // app.setCamera: an orbit past its ranges is brought inside them; a broken one is refused.
    const set = await page.evaluate(() => {
      window.app.setCamera({ yaw: 0, pitch: 9, distance: 1e6, target: [0, 0, 0] });
      const camera = window.app.camera;
      let refusal = null;
      try {
        window.app.setCamera({ yaw: NaN, pitch: 0, distance: 5, target: [0, 0, 0] });
      } catch (err) {
        refusal = `${err.name}: ${err.message}`;
      }
      return { camera, refusal, after: window.app.camera };
    });
    expect(set.camera.pitch).toBeLessThan(Math.PI / 2);
    expect(set.camera.distance).toBe(400);
    expect(set.refusal).toBe('InputError: A camera must be { yaw, pitch, distance, target: [x, y, z] }, each a finite number.'); // prettier-ignore
    expect(set.after).toEqual(set.camera);
  }, 150_000);

  it('turns a keyframe about its centre when it is dragged with Shift held', async () => {
    await freeze(page);
    const i = 1;
    const start = await page.evaluate(
      (k) => ({ kf: window.app.keyframes[k], at: window.app.screenPositionOf(k) }),
      i,
    );
    await dragOnCanvas(page, start.at, { x: start.at.x + 70, y: start.at.y + 10 }, { shift: true });
    const end = await page.evaluate((k) => window.app.keyframes[k], i);
    expect(end.position).toEqual(start.kf.position);
    const change = end.rotation.reduce((s, x, k) => s + Math.abs(x - start.kf.rotation[k]), 0);
    expect(change).toBeGreaterThan(0.3);
  }, 150_000);

  it('highlights the keyframe under the pointer and changes the cursor', async () => {
    await freeze(page);
    const at = await page.evaluate(() => window.app.screenPositionOf(0));
    const box = await page.locator('#sketch canvas').boundingBox();
    const before = await readPixels(page);
    await page.mouse.move(box.x + at.x, box.y + at.y);
    await nextFrames(page, 3);
    expect(await page.evaluate(() => window.app.hovered)).toBe(0);
    expect(await page.evaluate(() => window.app.canvas.style.cursor)).toBe('grab');
    expect(changedPixels(before, await readPixels(page))).toBeGreaterThan(3);
    await page.mouse.move(box.x + 5, box.y + 5);
    await nextFrames(page, 2);
    expect(await page.evaluate(() => window.app.canvas.style.cursor)).toBe('default');
  }, 150_000);

  it('adds, deletes, undoes and redoes keyframes with the buttons, never below two', async () => {
    await freeze(page);
    const count = () => page.evaluate(() => window.app.keyframeCount);
    await page.locator('#app').getByRole('button', { name: 'Add keyframe' }).click();
    expect(await count()).toBe(5);
    await page.locator('#app').getByRole('button', { name: 'Undo' }).click();
    expect(await count()).toBe(4);
    await page.locator('#app').getByRole('button', { name: 'Redo' }).click();
    expect(await count()).toBe(5);
    const remove = page.locator('#app').getByRole('button', { name: 'Delete keyframe' });
    for (let k = 0; k < 3; k++) await remove.click();
    expect(await count()).toBe(2);
    expect(await remove.isDisabled()).toBe(true);
    await page.keyboard.press('Delete');
    expect(await count()).toBe(2);
    await page.keyboard.press('Control+z');
    expect(await count()).toBe(3);
    await page.keyboard.press('Control+Shift+z');
    expect(await count()).toBe(2);
  }, 150_000);

  it('adds a keyframe where the path is double-clicked', async () => {
    await freeze(page);
    const target = await page.evaluate(() => {
      const k = 1.5 * 2 ** window.app.levels;
      const p = window.app.frames.positions[k];
      return { at: window.app.screenPositionOfPoint(Array.from(p)), position: Array.from(p) };
    });
    const box = await page.locator('#sketch canvas').boundingBox();
    await page.mouse.dblclick(box.x + target.at.x, box.y + target.at.y);
    await nextFrames(page, 2);
    const after = await page.evaluate(() => ({
      n: window.app.keyframeCount,
      kf: window.app.keyframes[2],
    }));
    expect(after.n).toBe(5);
    const offset = Math.hypot(...after.kf.position.map((x, k) => x - target.position[k]));
    expect(offset).toBeLessThan(0.2);
  }, 150_000);

  it('refuses a typed value that is not a number and keeps the old one', async () => {
    await freeze(page);
    const field = page.locator('#app').getByRole('textbox', { name: 'Keyframe 2 x', exact: true });
    const old = await field.inputValue();
    const before = await page.evaluate(() => window.app.keyframes[1]);
    await field.fill('abc');
    await field.press('Enter');
    await expect.poll(() => page.locator('#app-message').textContent()).toMatch(/not a number/);
    expect(await page.locator('#app-message').getAttribute('data-kind')).toBe('error');
    expect(await field.inputValue()).toBe(old);
    expect(await page.evaluate(() => window.app.keyframes[1])).toEqual(before);
  });

  it('refuses a zero rotation axis and accepts a good angle', async () => {
    await freeze(page);
    // Keyframe 1 is the identity, shown as 0° about (0, 0, 1): a zero z leaves no axis.
    const before = await page.evaluate(() => window.app.keyframes[0]);
    const z = page.locator('#app').getByRole('textbox', { name: 'Keyframe 1 axis z', exact: true });
    await z.fill('0');
    await z.press('Enter');
    expect(await page.locator('#app-message').textContent()).toMatch(/axis must not be zero/);
    expect(await z.inputValue()).toBe('1.000');
    expect(await page.evaluate(() => window.app.keyframes[0])).toEqual(before);
    const angle = page
      .locator('#app')
      .getByRole('textbox', { name: 'Keyframe 3 angle (degrees)', exact: true });
    await angle.fill('45');
    await angle.press('Enter');
    await nextFrames(page, 1);
    expect(await angle.inputValue()).toBe('45');
  });

  it('renders at subdivision levels 0 and 8 and refuses 9 with a message', async () => {
    await freeze(page);
    const slider = page.locator('#app').getByRole('slider', { name: 'Subdivision levels' });
    await slider.fill('0');
    await nextFrames(page, 3);
    expect(await page.evaluate(() => window.app.frames.positions.length)).toBe(4);
    const zero = await readPixels(page);
    expect(drawnPixels(zero)).toBeGreaterThan(zero.data.length * 0.005);
    await slider.fill('8');
    await nextFrames(page, 3);
    expect(await page.evaluate(() => window.app.frames.positions.length)).toBe(3 * 256 + 1);
    await expect.poll(() => page.locator('#controls').textContent()).toContain('8 (769 frames)');
    const eight = await readPixels(page);
    expect(changedPixels(zero, eight)).toBeGreaterThan(100);
    const refusal = await page.evaluate(() => {
      try {
        window.app.setLevels(9);
        return null;
      } catch (err) {
        return err.message;
      }
    });
    expect(refusal).toMatch(/from 0 to 8/);
    expect(await page.evaluate(() => window.app.levels)).toBe(8);
  }, 150_000);

  it('overlays a second scheme in compare mode', async () => {
    await freeze(page);
    const before = await readPixels(page);
    await page
      .locator('#app')
      .getByRole('combobox', { name: 'Compare with' })
      .selectOption('direct-r');
    await nextFrames(page, 3);
    const overlays = await page.evaluate(() =>
      window.app.overlays.map(([id, o]) => [id, o.frames.scheme]),
    );
    expect(overlays).toEqual([['compare', 'direct-r']]);
    expect(changedPixels(before, await readPixels(page))).toBeGreaterThan(50);
  }, 150_000);

  it('selects a keyframe with ] and moves it with the arrow keys once the canvas has focus', async () => {
    await freeze(page);
    const before = await page.evaluate(() => window.app.keyframes);
    await page.locator('#sketch canvas').focus();
    await page.keyboard.press(']');
    expect(await page.evaluate(() => window.app.selected)).toBe(1);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    const after = await page.evaluate(() => window.app.keyframes);
    const moved = Math.hypot(...after[1].position.map((x, k) => x - before[1].position[k]));
    // The camera axes come from p5's float32 view matrix.
    expectCloseTo(moved, 0.1 * Math.SQRT2, 1e-6);
    expect(after[0]).toEqual(before[0]);
  });
});
