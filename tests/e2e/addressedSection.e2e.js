// The page opened at an address in it (a link to section 5 sent to the class): the section is
// not in the page when the browser looks for it (the write-up goes in after the page's code
// starts), or is pushed down by the write-up, so the page goes to it once it is in place.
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

describe('the page opened at an address in it', () => {
  // A section (not in the page when it opens), the live views (neither), the self-check
  // (pushed down by the write-up going in above it).
  it.each(['strange-movements', 'live', 'self-check'])(
    'lands on #%s once it is in its place',
    async (id) => {
      const browser = await launchBrowser();
      try {
        const { page } = await openPage(browser, `${inject('baseURL')}#${id}`);
        page.setDefaultTimeout(90_000);
        await page.waitForFunction(() => document.getElementById('writeup').dataset.loaded);
        // A section's scroll-margin-top is 1rem: its top sits 16 px below the viewport's.
        await expect.poll(() => topOf(page, id), { timeout: 30_000 }).toBeLessThan(40);
        expect(await topOf(page, id)).toBeGreaterThanOrEqual(-1);
        expect(await page.evaluate(() => window.scrollY)).toBeGreaterThan(500);
      } finally {
        await browser.close();
      }
    },
    180_000,
  );
});
