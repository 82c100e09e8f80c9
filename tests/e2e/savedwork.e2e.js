// The user's work in Chromium, used as a person would: typing in the keyframe table and
// pressing Enter, opening a shared link beside their own setup, two tabs, an unreadable save,
// and a browser that blocks site data.
import { readFile } from 'node:fs/promises';
import { describe, expect, inject, it } from 'vitest';
import { linkFor } from '../../src/state/links.js';
import {
  BACKUP_KEY,
  MY_KEYFRAMES,
  STORAGE_KEY,
  atobUrl,
  cell,
  makeMySetup,
  newContext,
  openTab,
  openTwoTabs,
  poll,
  ready,
  schemeRadio,
  snapshotOf,
  stored,
  useBrowser,
} from './savedWorkHelpers.js';

const DAMAGED = '{"format":"pose-interpolation/state","version":1,"state":{"keyframes":[{"pos';

/** A whole setup unlike the page's default, every field given. */
const THEIR_SETUP = {
  version: 1,
  scheme: 'four-point',
  levels: 3,
  closed: true,
  compare: null,
  view: { keyframes: true, ghosts: false, path: true, object: true },
  speed: 1.25,
  loop: true,
};

useBrowser();

/**
 * Opens the page in a new profile whose localStorage holds `entries` on the first visit only
 * (a reload finds what the page made of them), and waits for the unreadable-save banner.
 */
async function openWithUnreadable(entries) {
  const seed = `if (!sessionStorage.getItem('seeded')) {
    sessionStorage.setItem('seeded', '1');
    for (const [k, v] of Object.entries(${JSON.stringify(entries)})) localStorage.setItem(k, v);
  }`;
  const { page, errors } = await openTab(await newContext({ content: seed }));
  const banner = page.getByRole('region', { name: /could not be read/ });
  await poll(() => banner.isVisible()).toBe(true);
  return { page, errors, banner };
}

describe('saved work', () => {
  it('commits a typed value once on Enter, exactly as typed, as one undo step', async () => {
    const { page, errors } = await openTab(await newContext());
    await page.evaluate(() => window.app.pause());

    const x = cell(page, 'Keyframe 2 x');
    await x.fill('1.234567');
    await x.press('Enter');
    await poll(() => page.evaluate(() => window.app.keyframes[1].position[0])).toBe(1.234567);
    expect(await x.inputValue()).toBe('1.234567');
    expect(await page.locator('#app-message').textContent()).toBe('Set keyframe 2 x to 1.234567.');

    const y = cell(page, 'Keyframe 2 y');
    await y.fill('0.004');
    await y.press('Enter');
    await poll(() => page.evaluate(() => window.app.keyframes[1].position[1])).toBe(0.004);
    // Leaving the cell commits nothing more and keeps the digits on screen.
    await y.press('Tab');
    expect(await page.evaluate(() => window.app.keyframes[1].position[1])).toBe(0.004);
    expect(await y.inputValue()).toBe('0.004');
    expect(await x.inputValue()).toBe('1.234567');

    const beforeAngle = await page.evaluate(() => window.app.keyframes[2]);
    const angle = cell(page, 'Keyframe 3 angle (degrees)');
    await angle.fill('33.33');
    await angle.press('Enter');
    await angle.press('Tab');
    expect(await angle.inputValue()).toBe('33.33');
    const shown = await page.evaluate(() => {
      const R = window.app.keyframes[2].rotation;
      return (Math.acos((R[0] + R[4] + R[8] - 1) / 2) * 180) / Math.PI;
    });
    expect(Math.abs(shown - 33.33)).toBeLessThan(1e-9);

    // One press of Undo takes the angle back to what it was before it was typed.
    await page.getByRole('button', { name: 'Undo' }).click();
    expect(await page.evaluate(() => window.app.keyframes[2])).toEqual(beforeAngle);
    expect(await angle.inputValue()).not.toBe('33.33');

    // Tab alone commits too, every digit kept.
    const z = cell(page, 'Keyframe 1 z');
    await z.fill('-2.7182818');
    await z.press('Tab');
    await poll(() => page.evaluate(() => window.app.keyframes[0].position[2])).toBe(-2.7182818);
    expect(errors).toEqual([]);
  }, 150_000);

  it('shows a shared link without touching the user’s own setup until they keep it', async () => {
    // Someone else's setup, as a link made by "Copy link" on their page.
    const theirs = { ...THEIR_SETUP, keyframes: MY_KEYFRAMES.slice().reverse() };
    const link = linkFor(theirs, inject('baseURL'));

    const context = await newContext();
    const { page, errors } = await openTab(context);
    const mine = await makeMySetup(page);
    const myText = await stored(page);
    await page.goto(link);
    await ready(page);
    const banner = page.getByRole('region', { name: /You are looking at a shared setup/ });
    await expect.poll(() => banner.isVisible()).toBe(true);
    expect(await snapshotOf(page)).toEqual(theirs);
    // Changing the shared setup saves nothing over the user's own …
    await schemeRadio(page, 'Linear').check();
    await poll(() => page.url()).toMatch(/state=/);
    await poll(async () => JSON.parse(atobUrl(new URL(page.url()).hash.slice('#state='.length))).state.scheme).toBe('linear'); // prettier-ignore
    expect(await stored(page)).toBe(myText);
    // … and a reload shows the shared setup with the change again.
    await page.reload();
    await ready(page);
    expect(await page.evaluate(() => window.app.scheme)).toBe('linear');
    expect(await banner.isVisible()).toBe(true);

    // "Back to my setup", from the keyboard.
    await page.getByRole('button', { name: 'Back to my setup' }).focus();
    await page.keyboard.press('Enter');
    await poll(() => banner.isVisible()).toBe(false);
    expect(await snapshotOf(page)).toEqual(mine);
    expect(page.url()).not.toContain('state=');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('copy-link');

    // Open the link again and keep it (Space on the button): now it is the user's own.
    await page.goto(link);
    await ready(page);
    await schemeRadio(page, 'Log-exp 4-point').check();
    await page.getByRole('button', { name: 'Keep it' }).focus();
    await page.keyboard.press('Space');
    await poll(() => banner.isVisible()).toBe(false);
    const kept = JSON.parse(await stored(page)).state;
    expect(kept).toEqual({ ...theirs, scheme: 'log-exp' });
    expect(page.url()).not.toContain('state=');
    expect(errors).toEqual([]);
  }, 480_000);

  it('keeps two open tabs on the same setup: a change in one shows in the other', async () => {
    const { a, b } = await openTwoTabs();
    await schemeRadio(a.page, 'Linear').check();
    await poll(() => b.page.evaluate(() => window.app.scheme)).toBe('linear');
    expect(await b.page.locator('#page-status .status-info').textContent()).toMatch(
      /changed in another tab/,
    );
    const x = cell(b.page, 'Keyframe 1 x');
    await x.fill('1.25');
    await x.press('Enter');
    await poll(() => a.page.evaluate(() => window.app.keyframes[0].position[0])).toBe(1.25);
    expect(await cell(a.page, 'Keyframe 1 x').inputValue()).toBe('1.25');
    expect(JSON.parse(await stored(a.page)).state.scheme).toBe('linear');
    expect([...a.errors, ...b.errors]).toEqual([]);
  }, 240_000);

  it('keeps an unreadable save until the user discards it, and offers it for download', async () => {
    // A save written by something this page cannot read.
    const { page, errors, banner } = await openWithUnreadable({ [STORAGE_KEY]: DAMAGED });
    expect(await banner.textContent()).toMatch(/is not valid JSON/);
    expect(await stored(page, BACKUP_KEY)).toBe(DAMAGED);

    // Changes are saved, and the unreadable text stays where it was put aside.
    await page.locator('#app').getByRole('slider', { name: 'Subdivision levels' }).fill('2');
    await poll(async () => JSON.parse((await stored(page)) ?? '{}').state?.levels).toBe(2);
    expect(await stored(page, BACKUP_KEY)).toBe(DAMAGED);

    const downloading = page.waitForEvent('download');
    await page.getByRole('button', { name: 'Download the unreadable save' }).click();
    const download = await downloading;
    expect(await readFile(await download.path(), 'utf8')).toBe(DAMAGED);

    await page.reload();
    await ready(page);
    await poll(() => banner.isVisible()).toBe(true);
    expect(await page.evaluate(() => window.app.levels)).toBe(2);

    await page.getByRole('button', { name: 'Discard' }).click();
    await poll(() => banner.isVisible()).toBe(false);
    expect(await stored(page, BACKUP_KEY)).toBe(null);
    await page.reload();
    await ready(page);
    expect(await banner.isVisible()).toBe(false);
    expect(errors).toEqual([]);
  }, 240_000);

  it('keeps a second, different unreadable save too: Download and Discard act on the one shown', async () => {
    const OLDER = '{"format":"pose-interpolation/state","version":"one"}';
    const { page, errors, banner } = await openWithUnreadable({
      [BACKUP_KEY]: OLDER,
      [STORAGE_KEY]: DAMAGED,
    });
    expect(await banner.textContent()).toMatch(/is not valid JSON.* 1 more unreadable save is kept aside/); // prettier-ignore
    expect(await stored(page, `${BACKUP_KEY}-2`)).toBe(DAMAGED);
    expect(await stored(page, BACKUP_KEY)).toBe(OLDER);

    const downloadText = async () => {
      const downloading = page.waitForEvent('download');
      await page.getByRole('button', { name: 'Download the unreadable save' }).click();
      return readFile(await (await downloading).path(), 'utf8');
    };
    expect(await downloadText()).toBe(DAMAGED);
    await page.getByRole('button', { name: 'Discard' }).click();
    await poll(() => banner.textContent()).toMatch(/format version “one”, which is not a number/);
    expect(await stored(page, `${BACKUP_KEY}-2`)).toBe(null);
    expect(await stored(page, BACKUP_KEY)).toBe(OLDER);
    expect(await downloadText()).toBe(OLDER);
    await page.getByRole('button', { name: 'Discard' }).click();
    await poll(() => banner.isVisible()).toBe(false);
    expect(await stored(page, BACKUP_KEY)).toBe(null);
    expect(errors).toEqual([]);
  }, 240_000);

  it('works with site data blocked, and says once that saving is off', async () => {
    const context = await newContext(() => {
      // What Chromium does when the user blocks site data: reading localStorage throws.
      Object.defineProperty(window, 'localStorage', {
        get() {
          throw new DOMException('The operation is insecure.', 'SecurityError');
        },
      });
    });
    const { page, errors } = await openTab(context);
    expect(errors).toEqual([]);
    await expect.poll(() => page.locator('#saving-note').textContent()).toMatch(/^Saving is off/);
    // The self-check and Record sections are there and answer.
    await expect.poll(() => page.getByRole('textbox', { name: 'Your phiToR and RTophi' }).isVisible()).toBe(true); // prettier-ignore
    // Record is a chunk of its own, built when it nears the viewport or the browser is idle.
    await page.waitForFunction(() => document.getElementById('record')?.dataset.loaded);
    expect(await page.getByRole('button', { name: 'Record animated GIF' }).isVisible()).toBe(true);
    await page.getByRole('textbox', { name: 'Your phiToR and RTophi' }).press('End');
    await page.keyboard.type(' ');
    // Editing works and nothing repeats the news.
    const x = cell(page, 'Keyframe 1 x');
    await x.fill('0.5');
    await x.press('Enter');
    await poll(() => page.evaluate(() => window.app.keyframes[0].position[0])).toBe(0.5);
    await schemeRadio(page, 'Linear').check();
    const saying = await page.evaluate(
      () => document.body.innerText.match(/Saving is off|could not be saved|Could not keep/g) ?? [],
    );
    expect(saying).toEqual(['Saving is off']);
    expect(errors).toEqual([]);
  }, 150_000);
});
