// Typing in the keyframe table as a person does: a value is committed by Enter, by Tab and by
// a click elsewhere, and each way shows and announces exactly what was typed.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage } from './browser.js';
import { waitForApp } from './sketchHelpers.js';

let browser;
let opened;
beforeAll(async () => {
  browser = await launchBrowser();
  opened = await openPage(browser, inject('baseURL'));
  await waitForApp(opened.page);
}, 120_000);
afterAll(() => browser?.close());

const cell = (page, name) => page.locator('#app').getByRole('textbox', { name, exact: true });
const message = (page) => page.locator('#app-message').textContent();

describe('a value typed in the keyframe table', () => {
  it.each([
    ['Enter', '1.234567', (page, input) => input.press('Enter')],
    ['Tab', '1.234568', (page, input) => input.press('Tab')],
    ['a click away', '1.234569', (page) => page.locator('#app .keyframe-table caption').click()],
  ])(
    'is kept, shown and announced to its last digit when committed by %s',
    async (_, typed, leave) => {
      const { page } = opened;
      const x = cell(page, 'Keyframe 2 x');
      await x.fill(typed);
      await leave(page, x);
      await expect
        .poll(() => page.evaluate(() => window.app.keyframes[1].position[0]))
        .toBe(Number(typed));
      expect(await x.inputValue()).toBe(typed);
      expect(await message(page)).toBe(`Set keyframe 2 x to ${typed}.`);
    },
  );

  it('announces "5." as 5, with one full stop', async () => {
    const { page } = opened;
    const y = cell(page, 'Keyframe 2 y');
    await y.fill('5.');
    await y.press('Enter');
    await expect.poll(() => page.evaluate(() => window.app.keyframes[1].position[1])).toBe(5);
    expect(await message(page)).toBe('Set keyframe 2 y to 5.');
  });

  it('refuses "1,000", which reads as a thousand or as one, and keeps the old value', async () => {
    const { page } = opened;
    const z = cell(page, 'Keyframe 2 z');
    const before = await page.evaluate(() => window.app.keyframes[1].position[2]);
    await z.fill('1,000');
    await z.press('Enter');
    await expect.poll(() => message(page)).toMatch(/“1,000” could mean 1000 or 1\.000/);
    expect(await page.evaluate(() => window.app.keyframes[1].position[2])).toBe(before);
    // A decimal comma that cannot be read as thousands is still taken.
    await z.fill('0,25');
    await z.press('Enter');
    await expect.poll(() => page.evaluate(() => window.app.keyframes[1].position[2])).toBe(0.25);
  });
});
