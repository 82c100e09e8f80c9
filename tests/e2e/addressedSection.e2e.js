// The page opened at a section's address (a link to section 5 sent to the class): the section
// is not in the page when the browser looks for it (the write-up goes in after the page's
// code starts), so the page goes to it once it is in, and the reader lands on its heading.
import { describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage } from './browser.js';

/** The top of element `id` in the viewport (CSS px), read after an animation frame. */
const topOf = (page, id) =>
  page.evaluate(
    (sel) =>
      new Promise((resolve) =>
        requestAnimationFrame(() =>
          resolve(document.getElementById(sel).getBoundingClientRect().top),
        ),
      ),
    id,
  );

describe('the page opened at a section’s address', () => {
  it('lands on the section once it is in, though it was not when the page opened', async () => {
    const browser = await launchBrowser();
    try {
      const { page } = await openPage(browser, `${inject('baseURL')}#strange-movements`);
      page.setDefaultTimeout(90_000);
      await page.waitForFunction(() => document.getElementById('writeup').dataset.loaded);
      // The section's scroll-margin-top is 1rem: its top sits 16 px below the viewport's.
      await expect.poll(() => topOf(page, 'strange-movements'), { timeout: 30_000 }).toBeLessThan(40); // prettier-ignore
      expect(await topOf(page, 'strange-movements')).toBeGreaterThanOrEqual(0);
      expect(await page.evaluate(() => window.scrollY)).toBeGreaterThan(1000);
    } finally {
      await browser.close();
    }
  }, 180_000);
});
