// The live views (plots, φ-ball) on a 390 × 844 phone, where they are two screens below the
// first and the browser skips them until the reader comes near (content-visibility: auto;
// src/ui/page/shownSections.js): printed before the reader came near them, and the plots'
// chunk missing from the site. One page, opened for this file, and one of its own per test
// whose chunk does not come.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { contextOptions, launchBrowser, openPage, renderAllSections } from './browser.js';
import { waitForApp } from './sketchHelpers.js';

const PHONE = { width: 390, height: 844 };
const TOUCH = { isMobile: true, hasTouch: true };

describe('the live views on a 390 × 844 phone', () => {
  let browser;
  let page;
  let consoleErrors;
  beforeAll(async () => {
    browser = await launchBrowser();
    ({ page, consoleErrors } = await openPage(browser, inject('baseURL'), {
      viewport: PHONE,
      device: TOUCH,
    }));
    page.setDefaultTimeout(90_000);
    await waitForApp(page);
    await page.waitForFunction(
      () => Number(document.getElementById('writeup').dataset.updated) > 0,
    );
  }, 180_000);
  afterAll(() => browser?.close());

  it('prints the plots and the φ-ball before the reader has come near them', async () => {
    // The plots' chunk is in (loaded when the browser is idle), their making still owed.
    await page.waitForFunction(() => document.getElementById('plots-slot').dataset.chunk === 'loaded'); // prettier-ignore
    // The browser prints what `beforeprint`'s handlers leave: nothing may wait for a frame.
    const printed = await page.evaluate(async () => {
      const live = document.getElementById('live');
      const slot = document.getElementById('plots-slot');
      const before = {
        scrollY: window.scrollY,
        rendered: live.firstElementChild.checkVisibility({ contentVisibilityAuto: true }),
        made: Boolean(slot.dataset.loaded),
      };
      window.dispatchEvent(new Event('beforeprint'));
      // (Microtasks, which uPlot commits its sizes in, run before the browser prints.)
      for (let k = 0; k < 20; k++) await Promise.resolve();
      const plots = [...live.querySelectorAll('.plot')];
      return {
        before,
        plots: plots.map((p) => p.querySelectorAll('.uplot canvas').length),
        widths: plots.map((p) => Math.round(p.querySelector('.uplot').getBoundingClientRect().width)), // prettier-ignore
        speed: document.querySelector('#plot-speed figcaption')?.textContent ?? null,
        ball: document.querySelector('#phi-ball figcaption').textContent,
        loaded: slot.dataset.loaded,
      };
    });
    // Not yet seen: two screens down, skipped, the plots not made.
    expect(printed.before).toEqual({ scrollY: 0, rendered: false, made: false });
    expect(printed.plots).toEqual([1, 1]);
    expect(printed.loaded).toBe('true');
    // As wide as the live views' column (390 px less the page's and the box's room), no wider.
    for (const width of printed.widths) {
      expect(width).toBeGreaterThan(250);
      expect(width).toBeLessThanOrEqual(PHONE.width - 32);
    }
    expect(printed.speed).toMatch(/^Angular speed of 4-point against t; largest \d+\.\d° per interval/); // prettier-ignore
    expect(printed.ball).toMatch(/^The φ-ball for 4-point: 4 keyframes/);
    // Made once, and they follow the changes from then on: near, after a change of levels.
    await page.locator('#live').scrollIntoViewIfNeeded();
    const levels = await page.evaluate(() => window.app.levels);
    const before = await page.evaluate(() => Number(document.getElementById('writeup').dataset.updated)); // prettier-ignore
    await page.evaluate((n) => window.app.setLevels(n), levels === 3 ? 4 : 3);
    await page.waitForFunction((n) => Number(document.getElementById('writeup').dataset.updated) > n, before); // prettier-ignore
    expect(await page.locator('#live .uplot').count()).toBe(2);
    expect(await page.locator('#plot-speed figcaption').textContent()).not.toBe(printed.speed);
    expect(consoleErrors.filter((e) => !/GL Driver/.test(e))).toEqual([]);
  });

  it('says in the printout that the plots were still loading when their chunk has not come', async () => {
    const context = await browser.newContext(contextOptions({ viewport: PHONE, ...TOUCH }));
    try {
      // The plots' chunk is asked for and never comes.
      await context.route(/\/assets\/plots-[^/]+\.js$/, () => {});
      const held = await context.newPage();
      held.setDefaultTimeout(90_000);
      await held.goto(inject('baseURL'), { timeout: 90_000 });
      await waitForApp(held);
      await held.waitForFunction(() => Number(document.getElementById('writeup').dataset.updated) > 0); // prettier-ignore
      const note = () =>
        held.evaluate(() => {
          const slot = document.getElementById('plots-slot');
          return {
            note: getComputedStyle(slot, '::before').content,
            height: slot.getBoundingClientRect().height,
          };
        });
      // On the screen the room is kept, without a word.
      expect((await note()).note).toBe('none');
      await held.emulateMedia({ media: 'print' });
      await held.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
      const printed = await note();
      expect(printed.note).toMatch(/^"The plots were still loading when this page was printed/);
      // The sentence's height, not the plots' room (34rem).
      expect(printed.height).toBeLessThan(200);
      expect(await held.locator('#live .uplot').count()).toBe(0);
    } finally {
      await context.close();
    }
  });

  it('says where the plots would be when the site has no plots chunk (404), with no unhandled error', async () => {
    const context = await browser.newContext(contextOptions({ viewport: PHONE, ...TOUCH }));
    try {
      await context.route(/\/assets\/plots-[^/]+\.js$/, (route) =>
        route.fulfill({ status: 404, contentType: 'text/plain', body: 'Not found' }),
      );
      const missing = await context.newPage();
      missing.setDefaultTimeout(90_000);
      const pageErrors = [];
      missing.on('pageerror', (err) => pageErrors.push(String(err)));
      await missing.goto(inject('baseURL'), { timeout: 90_000 });
      await waitForApp(missing);
      await missing.waitForFunction(() => Number(document.getElementById('writeup').dataset.updated) > 0); // prettier-ignore
      // The write-up's acceleration plot (made when its section is shown) and the live plots
      // (made when the reader nears them).
      await renderAllSections(missing);
      await missing.locator('#live').scrollIntoViewIfNeeded();
      await missing.waitForFunction(() =>
        ['#plot-acceleration .plot-host', '#plots-slot'].every(
          (selector) => document.querySelector(selector)?.dataset.loadError,
        ),
      );
      const said = await missing.evaluate(() =>
        ['#plot-acceleration', '#plots-slot'].map(
          (selector) => document.querySelector(`${selector} .part-error`)?.textContent ?? null,
        ),
      );
      for (const sentence of said) {
        expect(sentence).toMatch(
          /^The plots could not be loaded \(.+\)\. Reload the page to try again\.$/,
        );
      }
      // The figure keeps what needs no plot: its slider and the largest |ω̇|.
      expect(await missing.locator('#acceleration-largest').textContent()).toMatch(
        /^largest \|ω̇\| = \d/,
      );
      expect(await missing.locator('#plot-acceleration .uplot').count()).toBe(0);
      expect(pageErrors).toEqual([]);
    } finally {
      await context.close();
    }
  }, 180_000);
});
