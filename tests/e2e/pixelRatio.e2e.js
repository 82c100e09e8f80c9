// The sketch's canvas follows the device pixel ratio after the page has started (a zoom, the
// window moved to another screen): it is made at p5's density for the ratio it starts with
// (src/sketch/sketch.js) and sized again when the ratio changes.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage } from './browser.js';

/** The canvas's drawing width, its CSS width, p5's density and the ratio. */
const seen = (page) =>
  page.evaluate(() => ({
    width: window.app.canvas.width,
    css: window.app.canvas.clientWidth,
    density: window.app.p5.pixelDensity(),
    ratio: window.devicePixelRatio,
  }));

describe('the sketch’s canvas after a change of the device pixel ratio', () => {
  let browser;
  beforeAll(async () => {
    browser = await launchBrowser();
  }, 60_000);
  afterAll(() => browser?.close());

  it.each([
    [1, 2, 2],
    [2, 1, 1],
    [1, 1.25, 2],
    [1.5, 3, 2],
  ])(
    'goes from a ratio of %f to %f at density %i',
    async (from, to, density) => {
      const viewport = { width: 1280, height: 900 };
      const { page, context } = await openPage(browser, inject('baseURL'), {
        viewport,
        device: { deviceScaleFactor: from },
      });
      page.setDefaultTimeout(90_000);
      await page.waitForFunction(() => window.app?.canvas && window.app.p5);
      const cdp = await context.newCDPSession(page);
      // As a zoom does: the CSS viewport shrinks as the ratio grows.
      const zoomed = { width: Math.round((viewport.width * from) / to), height: Math.round((viewport.height * from) / to) }; // prettier-ignore
      await cdp.send('Emulation.setDeviceMetricsOverride', { ...zoomed, deviceScaleFactor: to, mobile: false }); // prettier-ignore
      await expect.poll(() => seen(page).then((s) => s.density), { timeout: 30_000 }).toBe(density);
      const now = await seen(page);
      expect(now.ratio).toBe(to);
      expect(now.width).toBe(Math.floor(now.css * density));
      await context.close();
    },
    120_000,
  );
});
