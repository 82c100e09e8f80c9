// The built page loads cleanly, starts paused for a system that asks for reduced motion (and
// then draws only what changes), and plays at once otherwise.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage } from './browser.js';
import { nextFrames, waitForApp, waitForParts } from './sketchHelpers.js';

let browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(() => browser?.close());

describe('the built page', () => {
  // One page, as a system that asks for reduced motion loads it; the tests run in order.
  let opened;
  beforeAll(async () => {
    opened = await openPage(browser, inject('baseURL'));
  }, 120_000);
  afterAll(() => opened?.context.close());

  it('loads with a canvas, no console error and no request off its origin', async () => {
    const { page, consoleErrors, externalRequests } = opened;
    await page.waitForSelector('canvas');
    // Every part of the page has run once: the write-up's first refresh and a few sketch frames.
    await page.waitForFunction(
      () => Number(document.getElementById('writeup').dataset.updated) > 0,
    );
    await nextFrames(page, 3);
    expect(consoleErrors).toEqual([]);
    expect(externalRequests).toEqual([]);
  });

  it('starts paused when the system asks for reduced motion, and then draws nothing new', async () => {
    const { page } = opened;
    await waitForApp(page);
    await waitForParts(page);
    expect(await page.evaluate(() => window.app.playing)).toBe(false);
    await expect
      .poll(() => page.getByRole('button', { name: 'Play', exact: true }).count())
      .toBe(1);
    const still = await page.evaluate(() => [window.app.time, window.app.stats.draws]);
    await nextFrames(page, 10);
    expect(await page.evaluate(() => [window.app.time, window.app.stats.draws])).toEqual(still);
    // A change is drawn at once, and only once.
    await page.evaluate(() => window.app.setLevels(2));
    await nextFrames(page, 5);
    expect(await page.evaluate(() => window.app.stats.draws)).toBe(still[1] + 1);
  });
});

describe('playback on load', () => {
  it('plays at once, and keeps drawing while it plays', async () => {
    const { page, context } = await openPage(browser, inject('baseURL'), {
      device: { reducedMotion: 'no-preference' },
    });
    await waitForApp(page);
    expect(await page.evaluate(() => window.app.playing)).toBe(true);
    const draws = await page.evaluate(() => window.app.stats.draws);
    await nextFrames(page, 10);
    expect(await page.evaluate(() => window.app.stats.draws)).toBeGreaterThan(draws + 5);
    await context.close();
  });
});
