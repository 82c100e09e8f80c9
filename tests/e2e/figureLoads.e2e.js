// A figure of the write-up whose module cannot be fetched (a file gone from the site after an
// update, a tab offline): the rest of the write-up goes in whole, the figure's place says what
// is missing, and the other figures follow the store.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { contextOptions, launchBrowser, renderAllSections } from './browser.js';

describe('a figure whose module cannot be loaded', () => {
  let browser;
  let page;
  beforeAll(async () => {
    browser = await launchBrowser();
    const context = await browser.newContext(contextOptions());
    // The columns figure's chunk (and the chunk it shares with the geodesic figure) gone.
    await context.route(/\/assets\/columnsFigure-[^/]*\.js$/, (route) =>
      route.fulfill({ status: 404, contentType: 'text/plain', body: 'not found' }),
    );
    page = await context.newPage();
    page.setDefaultTimeout(90_000);
    await page.goto(inject('baseURL'), { timeout: 90_000 });
    await page.waitForFunction(() => {
      const writeup = document.getElementById('writeup');
      return writeup?.dataset.loaded || writeup?.dataset.loadError;
    });
  }, 180_000);
  afterAll(() => browser?.close());

  it('puts every section of the write-up in, the figure’s place saying what is missing', async () => {
    const writeup = await page.evaluate(() => {
      const root = document.getElementById('writeup');
      return {
        loaded: root.dataset.loaded ?? null,
        loadError: root.dataset.loadError ?? null,
        links: root.querySelectorAll('nav.contents a').length,
        sections: root.querySelectorAll('article > section.writeup-section').length,
        missing: Array.from(root.querySelectorAll('[data-figure-error]'), (n) => [
          n.dataset.figureError,
          n.textContent,
        ]),
      };
    });
    expect(writeup.loadError).toBe(null);
    expect(writeup.loaded).toBe('true');
    expect(writeup.links).toBeGreaterThanOrEqual(7);
    expect(writeup.sections).toBe(writeup.links);
    const columns = writeup.missing.find(([name]) => name === 'columns');
    expect(columns?.[1]).toMatch(
      /^The figure “the columns of a keyframe’s R under G·R and R·G” could not be loaded \(.*columnsFigure.*\)\. Reload the page to try again\.$/,
    );
  });

  it('keeps the other figures following the keyframes', async () => {
    await renderAllSections(page);
    const updated = () =>
      page.evaluate(() => Number(document.getElementById('writeup').dataset.updated ?? 0));
    const before = await updated();
    await page.evaluate(() => {
      const k = window.app.keyframes[1];
      window.app.updateKeyframe(1, { position: [k.position[0] + 1, k.position[1], k.position[2]] });
    });
    await expect.poll(updated, { timeout: 30_000 }).toBeGreaterThan(before);
  });
});
