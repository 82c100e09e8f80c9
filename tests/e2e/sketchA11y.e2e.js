import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage } from './browser.js';
import { waitForApp } from './sketchHelpers.js';
import { axeOn } from './axe.js';

describe('the sketch section', () => {
  let browser;
  let page;
  // One page for both tests: axe only reads it, and the Tab walk starts from the top.
  beforeAll(async () => {
    browser = await launchBrowser();
    ({ page } = await openPage(browser, inject('baseURL')));
    await waitForApp(page);
  });
  afterAll(() => browser?.close());

  it('has no accessibility violations found by axe', async () => {
    const results = await axeOn(page).include('#app').analyze();
    const summary = results.violations.map(
      (v) => `${v.id}: ${v.nodes.map((n) => n.target).join(' ')}`,
    );
    expect(summary).toEqual([]);
  }, 120_000);

  it('reaches the controls and the canvas with the Tab key', async () => {
    await page.evaluate(() => document.activeElement?.blur());
    const reached = new Set();
    for (let k = 0; k < 40; k++) {
      await page.keyboard.press('Tab');
      reached.add(
        await page.evaluate(() => {
          const a = document.activeElement;
          return a.tagName === 'CANVAS'
            ? 'canvas'
            : a.getAttribute('aria-label') || a.labels?.[0]?.textContent || a.textContent;
        }),
      );
    }
    // A radio group is one tab stop, on its checked radio.
    for (const name of [
      'canvas',
      '4-point',
      'Subdivision levels',
      'Add keyframe',
      'Keyframe 1 x',
    ]) {
      expect(reached).toContain(name);
    }
  }, 120_000);
});
