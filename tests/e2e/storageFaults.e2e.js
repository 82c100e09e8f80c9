// The page starts and works in a browser whose storage throws on every call: what a strict
// privacy extension, a full disk or a broken profile can do. p5's own load-time reads of
// localStorage are removed at build time (build/p5-offline.js); the page's own go through
// src/state/storage.js, which says what cannot be kept.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { contextOptions, launchBrowser } from './browser.js';
import { nextFrames, waitForApp } from './sketchHelpers.js';

let browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(() => browser?.close());

/** Makes the methods `names` of Storage throw, as the page's first script sees it. */
function breakStorage(names) {
  for (const name of names) {
    Object.defineProperty(Storage.prototype, name, {
      configurable: true,
      value() {
        throw new DOMException(`${name} is broken here`, 'UnknownError');
      },
    });
  }
}

describe('a browser whose storage throws', () => {
  it.each([
    ['only on getItem (p5 read it unguarded at load)', ['getItem']],
    ['on every call', ['getItem', 'setItem', 'removeItem', 'key', 'clear']],
  ])(
    '%s: starts the page, draws the sketch, takes edits and says the setup is not kept',
    async (_, names) => {
      const context = await browser.newContext(contextOptions());
      try {
        await context.addInitScript(breakStorage, names);
        const page = await context.newPage();
        const errors = [];
        page.on('pageerror', (e) => errors.push(String(e)));
        await page.goto(inject('baseURL'), { timeout: 90_000 });
        await waitForApp(page);
        // The storage really is broken in the page.
        expect(
          await page.evaluate(() => {
            try { localStorage.getItem('x'); return 'read'; } catch (e) { return e.name; } // prettier-ignore
          }),
        ).toBe('UnknownError');
        const draws = await page.evaluate(() => window.app.stats.draws);
        await page.evaluate(() => window.app.setLevels(2));
        await nextFrames(page, 3);
        expect(await page.evaluate(() => window.app.stats.draws)).toBeGreaterThan(draws);
        expect(await page.evaluate(() => window.app.levels)).toBe(2);
        await page.waitForFunction(() => Number(document.getElementById('writeup').dataset.updated) > 0); // prettier-ignore
        // The page tells the person that their setup is not kept, instead of failing in silence.
        await expect
          .poll(() => page.evaluate(() => document.body.innerText), { timeout: 20_000 })
          .toMatch(/cannot be read|could not be saved|Saving is off/);
        expect(errors).toEqual([]);
      } finally {
        await context.close();
      }
    },
    150_000,
  );
});
