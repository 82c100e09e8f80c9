// Every picture of the page with role="img" has its accessible name from the moment it is in
// the page, not from its first drawing: a screen reader (or axe, 1.5 s into a load) may reach
// a figure before it is drawn.
import { describe, expect, it } from 'vitest';
import { newContext, openTab, useBrowser } from './savedWorkHelpers.js';

useBrowser();

/** Before the page's scripts: records every role="img" element put in without a name. */
function watchImages() {
  window.unnamedImages = [];
  window.imagesSeen = 0;
  const check = (el) => {
    if (el.getAttribute('role') !== 'img') return;
    window.imagesSeen++;
    if (!el.getAttribute('aria-label') && !el.getAttribute('aria-labelledby')) {
      window.unnamedImages.push(el.closest('[id]')?.id ?? el.className);
    }
  };
  new MutationObserver((records) => {
    for (const record of records) {
      if (record.type === 'attributes') check(record.target);
      for (const node of record.addedNodes) {
        if (node.nodeType !== 1) continue;
        check(node);
        node.querySelectorAll('[role="img"]').forEach(check);
      }
    }
  }).observe(document, { subtree: true, childList: true, attributes: true, attributeFilter: ['role'] }); // prettier-ignore
}

describe('pictures with role="img"', () => {
  it('are named when they come into the page', async () => {
    const { page, errors } = await openTab(await newContext(watchImages));
    // Every section and its figures in (the last section's figures are built with it).
    await page.locator('#smoother').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => document.querySelectorAll('#writeup figure canvas[role="img"]').length >= 5); // prettier-ignore
    const { unnamed, seen } = await page.evaluate(() => ({
      unnamed: window.unnamedImages,
      seen: window.imagesSeen,
    }));
    expect(seen).toBeGreaterThanOrEqual(5);
    expect(unnamed).toEqual([]);
    expect(errors).toEqual([]);
  }, 240_000);
});
