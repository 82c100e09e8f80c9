import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage } from './browser.js';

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
    await page.waitForTimeout(500);
    expect(consoleErrors).toEqual([]);
    expect(externalRequests).toEqual([]);
    await context.close();
  });
});
