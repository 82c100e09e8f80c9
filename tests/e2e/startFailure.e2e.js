// The page's code that cannot be fetched after the first paint (src/boot.js loads it), or a
// sketch that cannot start (no WebGL 2): the first screen's words, written in the HTML, no
// longer tell the visitor to drag keyframes of a sketch that is not there; the page says why.
import { describe, expect, inject, it } from 'vitest';
import { contextOptions, launchBrowser } from './browser.js';

describe('the page’s code that cannot start', () => {
  it('says so in place of the pointer hint, and in the notice', async () => {
    const browser = await launchBrowser();
    try {
      const context = await browser.newContext(contextOptions());
      await context.route(/\/assets\/main-[^/]*\.js$/, (route) =>
        route.fulfill({ status: 404, contentType: 'text/plain', body: 'not found' }),
      );
      const page = await context.newPage();
      page.setDefaultTimeout(90_000);
      await page.goto(inject('baseURL'), { timeout: 90_000 });
      const said = 'The page’s code could not be started. Reload the page to try again.';
      await expect.poll(() => page.locator('.cache-repair-notice').textContent(), { timeout: 60_000 }).toBe(said); // prettier-ignore
      expect((await page.locator('#app-message').textContent()).trim()).toBe(said);
      expect(await page.locator('#sketch canvas').count()).toBe(0);
    } finally {
      await browser.close();
    }
  }, 180_000);

  it('says why in place of the pointer hint when the browser offers no WebGL 2', async () => {
    const browser = await launchBrowser();
    try {
      const context = await browser.newContext(contextOptions());
      await context.addInitScript(() => {
        const getContext = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
          return /webgl/.test(type) ? null : getContext.call(this, type, ...rest);
        };
      });
      const page = await context.newPage();
      page.setDefaultTimeout(90_000);
      await page.goto(inject('baseURL'), { timeout: 90_000 });
      await expect
        .poll(() => page.locator('#app-message').textContent(), { timeout: 60_000 })
        .toBe('The sketch could not start: The sketch needs a WebGL2 context. This page cannot run in this browser; one with WebGL 2 turned on can run it.'); // prettier-ignore
      expect(await page.locator('#app-message').getAttribute('data-kind')).toBe('error');
    } finally {
      await browser.close();
    }
  }, 180_000);
});
