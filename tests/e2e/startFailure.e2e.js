// The page's code that cannot be fetched after the first paint (src/boot.js loads it): the
// first screen's words, written in the HTML, no longer tell the visitor to drag keyframes of a
// sketch that is not there; the page says its code could not start.
import { describe, expect, inject, it } from 'vitest';
import { contextOptions, launchBrowser } from './browser.js';

describe('the page’s code not fetched', () => {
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
});
