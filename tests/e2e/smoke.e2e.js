import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage } from './browser.js';
import { nextFrames } from './sketchHelpers.js';

describe('the built page', () => {
  let browser;
  beforeAll(async () => {
    browser = await launchBrowser();
  });
  afterAll(() => browser?.close());

  it('loads with a canvas, no console error and no request off its origin', async () => {
    const { page, consoleErrors, externalRequests, context } = await openPage(
      browser,
      inject('baseURL'),
    );
    await page.waitForSelector('canvas');
    // Every part of the page has run once: the write-up's first refresh and a few sketch frames.
    await page.waitForFunction(
      () => Number(document.getElementById('writeup').dataset.updated) > 0,
    );
    await nextFrames(page, 3);
    expect(consoleErrors).toEqual([]);
    expect(externalRequests).toEqual([]);
    await context.close();
  });
});
