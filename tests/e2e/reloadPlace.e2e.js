// A reader who reloads the page, or comes back to it, is back where they were: the same block
// at the same offset from the top of the view (src/ui/page/place.js), though the write-up
// arrives after the first paint and its far sections hold estimated heights.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage } from './browser.js';

const PHONE = { viewport: { width: 390, height: 844 }, device: { isMobile: true, hasTouch: true } };
/** How far (CSS px) the block may be from where it was. */
const TOLERANCE = 3;

/**
 * The top in the view (CSS px) of child `index` of `#id` and the page's scrollY, read after an
 * animation frame.
 */
const topOf = (page, id, index) =>
  page.evaluate(
    ([id, index]) =>
      new Promise((resolve) =>
        requestAnimationFrame(() =>
          resolve(document.getElementById(id).children[index].getBoundingClientRect().top),
        ),
      ),
    [id, index],
  );

/** Scrolls child `index` of `#id` to `offset` px from the top of the view, as it stays once laid out. */
async function scrollTo(page, id, index, offset) {
  const place = () =>
    page.evaluate(
      ([id, index, offset]) => {
        const child = document.getElementById(id).children[index];
        window.scrollBy({ top: child.getBoundingClientRect().top - offset, behavior: 'instant' });
      },
      [id, index, offset],
    );
  // The sections brought near by the scroll take their real heights: scroll again until the
  // block stays.
  await expect
    .poll(async () => {
      await place();
      return Math.abs((await topOf(page, id, index)) - offset);
    })
    .toBeLessThan(1);
}

const loaded = (page, id) =>
  page.waitForFunction((id) => document.getElementById(id).dataset.loaded, id);

/** Waits until child `index` of `#id` is `top` px (± TOLERANCE) from the top of the view. */
const expectBack = (page, id, index, top) =>
  expect
    .poll(async () => Math.abs((await topOf(page, id, index)) - top), { timeout: 30_000 })
    .toBeLessThanOrEqual(TOLERANCE);

/**
 * Scrolls child `index` of `#id` to `offset`, has the reader leave the page and come back
 * (`leave`, by default a reload), waits for the write-up (and `#wait`), and then until the
 * child is back where it was.
 */
async function leaveAndComeBack(
  page,
  id,
  index,
  offset,
  { leave = () => page.reload(), wait } = {},
) {
  await scrollTo(page, id, index, offset);
  const top = await topOf(page, id, index);
  await leave();
  await loaded(page, 'writeup');
  if (wait) await loaded(page, wait);
  await expectBack(page, id, index, top);
}

describe('the reader reloading the page or coming back to it', () => {
  let browser;
  beforeAll(async () => {
    browser = await launchBrowser();
  });
  afterAll(() => browser?.close());

  /** Opens the page (`device`: PHONE or desktop) at `hash`, its write-up in. */
  async function open(device = {}, hash = '') {
    const opened = await openPage(browser, `${inject('baseURL')}${hash}`, device);
    opened.page.setDefaultTimeout(90_000);
    await loaded(opened.page, 'writeup');
    return opened;
  }

  it.each([
    ['on a desktop', {}],
    ['on a phone', PHONE],
  ])(
    'is back at the same block of a section far down after a reload %s',
    async (_, device) => {
      const { context, page } = await open(device);
      try {
        const index = await page.evaluate(() =>
          Math.floor(document.getElementById('smoothness').children.length / 2),
        );
        await leaveAndComeBack(page, 'smoothness', index, -40);
        // The page shows the write-up's real heights there, not the estimates.
        expect(await page.evaluate(() => window.scrollY)).toBeGreaterThan(5000);
      } finally {
        await context.close();
      }
    },
    180_000,
  );

  it('is back at the same block after following a link away and coming back', async () => {
    const { context, page } = await open(PHONE);
    try {
      await leaveAndComeBack(page, 'direct-r', 3, 12, {
        leave: async () => {
          await page.goto(new URL('grade.html', inject('baseURL')).href);
          await page.goBack();
        },
      });
    } finally {
      await context.close();
    }
  }, 180_000);

  it('is back at the same place of the sketch’s controls after a reload on a phone', async () => {
    // The controls are made after the first paint: the browser's own restoration put them
    // 1,450 px off.
    const { context, page } = await open(PHONE);
    try {
      await leaveAndComeBack(page, 'app', 1, -375);
    } finally {
      await context.close();
    }
  }, 180_000);

  it('is back where the reader scrolled to, not at the address’s section, after a reload', async () => {
    // Opened at the self-check's address (in the page from the start, so the browser could
    // scroll to it again), then scrolled up to section 2.
    const { context, page } = await open(PHONE, '#self-check');
    try {
      await leaveAndComeBack(page, 'rodrigues', 4, -10);
      expect(await page.evaluate(() => location.hash)).toBe('#self-check');
    } finally {
      await context.close();
    }
  }, 180_000);

  it('stays at the top of the page when reloaded there', async () => {
    const { context, page } = await open(PHONE);
    try {
      expect(await page.evaluate(() => window.scrollY)).toBe(0);
      await page.reload();
      await loaded(page, 'writeup');
      await loaded(page, 'self-check');
      const after = await page.evaluate(() => ({
        y: window.scrollY,
        restoration: history.scrollRestoration,
      }));
      // Left to the browser, which puts the top back.
      expect(after).toEqual({ y: 0, restoration: 'auto' });
    } finally {
      await context.close();
    }
  }, 180_000);

  it.each([
    ['on a desktop', {}],
    ['on a phone', PHONE],
  ])(
    'is back on the self-check below the write-up after a reload %s',
    async (_, device) => {
      const { context, page } = await open(device);
      try {
        await page.locator('#self-check').scrollIntoViewIfNeeded();
        await loaded(page, 'self-check');
        await leaveAndComeBack(page, 'self-check', 1, -20, { wait: 'self-check' });
      } finally {
        await context.close();
      }
    },
    180_000,
  );
});
