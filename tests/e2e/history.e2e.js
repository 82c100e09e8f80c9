// One history a tab, and links in the fragment, in Chromium with two tabs of one browser
// profile: Undo after a load or after following another tab takes back nothing that was not
// done in this tab, and after an import everything it set; the self-check's code follows the
// other tab; a shared setup's edit survives a reload at once; a long setup's link is refused
// for a file and a long shared link opens without its setup reaching the server; a drag
// survives another tab deleting its keyframe.
import { describe, expect, inject, it } from 'vitest';
import { phiToR } from '../../src/math/rotation.js';
import { linkFor } from '../../src/state/links.js';
import { createStore } from '../../src/state/store.js';
import {
  CODE_KEY,
  cell,
  makeMySetup,
  newContext,
  openTab,
  openTwoTabs,
  poll,
  ready,
  snapshotOf,
  stored,
  useBrowser,
} from './savedWorkHelpers.js';
import { canvasOrigin, nextFrames } from './sketchHelpers.js';

const undoButton = (page) => page.getByRole('button', { name: 'Undo', exact: true });
const codeBox = (page) => page.getByRole('textbox', { name: 'Your phiToR and RTophi' });

/** 24 keyframes turned about oblique axes, every digit kept: a link of over 8,000 characters. */
function manyKeyframes() {
  return Array.from({ length: 24 }, (_, i) => ({
    position: [Math.sin(i) * 3, Math.cos(i) / 3, (i + 1) / 9],
    rotation: Array.from(phiToR([Math.sin(i), Math.cos(i), i / 10])),
  }));
}

useBrowser();

/** Presses Ctrl+Z with the focus on no control, as on the page's background. */
async function pressUndoKey(page) {
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press('Control+z');
}

describe('one history a tab', () => {
  it('restores the saved setup with Undo disabled, and Ctrl+Z takes nothing back', async () => {
    const context = await newContext();
    const { page, errors } = await openTab(context);
    const mine = await makeMySetup(page);
    const myText = await stored(page);
    await page.reload();
    await ready(page);
    expect(await snapshotOf(page)).toEqual(mine);
    expect(await undoButton(page).isDisabled()).toBe(true);
    await pressUndoKey(page);
    await poll(() => page.locator('#app-message').textContent()).toBe('Nothing to undo.');
    expect(await snapshotOf(page)).toEqual(mine);
    expect(await stored(page)).toBe(myText);
    expect(errors).toEqual([]);
  }, 240_000);

  it('follows another tab’s edit without an undo step, so Undo here cannot revert it', async () => {
    const { a, b } = await openTwoTabs();
    const x = cell(a.page, 'Keyframe 1 x');
    await x.fill('1.25');
    await x.press('Enter');
    await poll(() => b.page.evaluate(() => window.app.keyframes[0].position[0])).toBe(1.25);
    expect(await undoButton(b.page).isDisabled()).toBe(true);
    await pressUndoKey(b.page);
    await poll(() => b.page.locator('#app-message').textContent()).toBe('Nothing to undo.');
    expect(await b.page.evaluate(() => window.app.keyframes[0].position[0])).toBe(1.25);
    expect(await a.page.evaluate(() => window.app.keyframes[0].position[0])).toBe(1.25);
    expect(JSON.parse(await stored(a.page)).state.keyframes[0].position[0]).toBe(1.25);
    // The tab that made the edit takes it back, and the other follows.
    await undoButton(a.page).click();
    await poll(() => b.page.evaluate(() => window.app.keyframes[0].position[0])).not.toBe(1.25);
    expect([...a.errors, ...b.errors]).toEqual([]);
  }, 240_000);

  it('takes back everything an imported setup file set with one Undo', async () => {
    const { page, errors } = await openTab(await newContext());
    const before = await snapshotOf(page);
    const imported = {
      ...before,
      keyframes: manyKeyframes().slice(0, 5),
      scheme: 'slerp',
      levels: 2,
      closed: true,
      compare: 'linear',
      view: { ...before.view, ghosts: false },
    };
    const file = JSON.stringify({ format: 'pose-interpolation/state', version: 1, state: imported }); // prettier-ignore
    await page.locator('#import-file').setInputFiles({
      name: 'setup.json',
      mimeType: 'application/json',
      buffer: Buffer.from(file),
    });
    await poll(() => page.locator('#page-status .status-info').textContent()).toBe(
      'Loaded the setup from “setup.json”.',
    );
    expect(await snapshotOf(page)).toEqual(imported);
    await undoButton(page).click();
    await poll(() => snapshotOf(page)).toEqual(before);
    await poll(async () => JSON.parse(await stored(page)).state).toEqual(before);
    expect(errors).toEqual([]);
  }, 240_000);

  it('ends a drag whose keyframe another tab deleted, without an error or a step', async () => {
    const { a, b } = await openTwoTabs();
    await a.page.evaluate(() => window.app.pause());
    const last = (await a.page.evaluate(() => window.app.keyframeCount)) - 1;
    const at = await a.page.evaluate((i) => window.app.screenPositionOf(i), last);
    const o = await canvasOrigin(a.page);
    await a.page.mouse.move(o.x + at.x, o.y + at.y);
    await a.page.mouse.down();
    await a.page.mouse.move(o.x + at.x + 10, o.y + at.y + 5);
    await poll(() => a.page.evaluate(() => window.app.inGesture)).toBe(true);
    await b.page.evaluate((i) => window.app.deleteKeyframe(i), last);
    await poll(() => a.page.evaluate(() => window.app.keyframeCount)).toBe(last);
    for (let k = 1; k <= 5; k++) {
      await a.page.mouse.move(o.x + at.x + 10 + 8 * k, o.y + at.y + 5);
    }
    await a.page.mouse.up();
    await nextFrames(a.page, 2);
    expect(a.errors).toEqual([]);
    expect(await a.page.evaluate(() => window.app.canUndo)).toBe(false);
    expect((await snapshotOf(a.page)).keyframes).toEqual((await snapshotOf(b.page)).keyframes);
    expect(JSON.parse(await stored(b.page)).state.keyframes).toHaveLength(last);
    expect(b.errors).toEqual([]);
  }, 240_000);

  it('keeps the student’s code when an older tab is typed in: it shows the newer code first', async () => {
    const { a, b } = await openTwoTabs();
    await codeBox(a.page).fill('function phiToR(phi) { return mine; }');
    await poll(() => stored(a.page, CODE_KEY)).toBe('function phiToR(phi) { return mine; }');
    await poll(() => codeBox(b.page).inputValue()).toBe('function phiToR(phi) { return mine; }');
    await codeBox(b.page).press('End');
    await b.page.keyboard.type(' ');
    await poll(() => stored(b.page, CODE_KEY)).toBe('function phiToR(phi) { return mine; } ');
    await a.page.close();
    expect(await stored(b.page, CODE_KEY)).toBe('function phiToR(phi) { return mine; } ');
    expect([...a.errors, ...b.errors]).toEqual([]);
  }, 240_000);
});

describe('links in the fragment', () => {
  it('keeps a shared setup’s edit through a reload at once, and Back to my setup keeps mine', async () => {
    const context = await newContext();
    const { page, errors } = await openTab(context);
    const mine = await makeMySetup(page);
    const theirs = { ...mine, scheme: 'four-point', levels: 3 };
    await page.goto(linkFor(theirs, inject('baseURL')));
    await ready(page);
    await poll(() => page.locator('#shared-banner').isVisible()).toBe(true);
    // The edit and the reload in one go: well within the address bar's 300 ms delay.
    const loaded = page.waitForEvent('load');
    await page
      .evaluate(() => {
        window.app.setScheme('linear');
        location.reload();
      })
      .catch(() => {}); // the page goes away under the evaluation
    await loaded;
    await ready(page);
    expect(await snapshotOf(page)).toEqual({ ...theirs, scheme: 'linear' });
    expect(await page.locator('#shared-banner').isVisible()).toBe(true);
    expect(new URL(page.url()).hash).toMatch(/^#state=/);
    expect(JSON.parse(await stored(page)).state).toEqual(mine);
    await page.getByRole('button', { name: 'Back to my setup' }).click();
    await poll(() => snapshotOf(page)).toEqual(mine);
    expect(page.url()).not.toContain('state=');
    expect(errors).toEqual([]);
  }, 300_000);

  it('refuses to copy a link of over 8,000 characters and offers “Export setup”', async () => {
    const context = await newContext();
    const { page, errors } = await openTab(context);
    await page.evaluate((k) => window.app.setKeyframes(k), manyKeyframes());
    await page.getByRole('button', { name: 'Copy link' }).click();
    await poll(() => page.locator('#page-status .status-error').textContent()).toMatch(
      /^This setup makes a link of [\d,]+ characters, more than the 8,000 .* Use “Export setup” to share it as a file instead\.$/,
    );
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('export-setup');
    expect(await page.getByRole('textbox', { name: 'Link to this setup' }).inputValue()).toBe('');
    const downloading = page.waitForEvent('download');
    await page.keyboard.press('Enter');
    expect((await downloading).suggestedFilename()).toMatch(/^pose-setup-.*\.json$/);
    expect(errors).toEqual([]);
  }, 240_000);

  it('opens a long shared link without its setup reaching the server', async () => {
    const context = await newContext();
    const page = await context.newPage();
    const asked = [];
    page.on('request', (request) => asked.push(request.url()));
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    // The page's default settings, as the store in Node has them, with the long keyframes.
    const snapshot = { ...createStore().getSnapshot(), keyframes: manyKeyframes() };
    const link = linkFor(snapshot, inject('baseURL'));
    expect(link.length).toBeGreaterThan(8000);
    await page.goto(link);
    await ready(page);
    expect(await snapshotOf(page)).toEqual(snapshot);
    expect(asked.length).toBeGreaterThan(0);
    expect(asked.filter((url) => url.includes('state='))).toEqual([]);
    expect(asked.every((url) => url.length < 1000)).toBe(true);
    expect(errors).toEqual([]);
  }, 240_000);

  it('opens an old ?state= link and a #state= pasted into the open page’s address', async () => {
    const context = await newContext();
    const { page, errors } = await openTab(context);
    const base = inject('baseURL');
    const theirs = { ...(await snapshotOf(page)), scheme: 'slerp', levels: 2 };
    const fragment = new URL(linkFor(theirs, base)).hash;
    await page.goto(`${base}?state=${fragment.slice('#state='.length)}`);
    await ready(page);
    expect(await snapshotOf(page)).toEqual(theirs);
    expect(new URL(page.url()).search).toBe('');
    expect(new URL(page.url()).hash).toMatch(/^#state=/);

    await page.getByRole('button', { name: 'Back to my setup' }).click();
    await poll(() => page.locator('#shared-banner').isVisible()).toBe(false);
    const mine = await stored(page);
    const other = { ...theirs, scheme: 'linear' };
    // Pasted into the address bar: the same page with a new fragment, not loaded again.
    await page.evaluate(() => (window.notReloaded = true));
    await page.goto(linkFor(other, base));
    await poll(() => page.evaluate(() => window.app.scheme)).toBe('linear');
    expect(await snapshotOf(page)).toEqual(other);
    expect(await page.evaluate(() => window.notReloaded)).toBe(true);
    expect(await page.locator('#shared-banner').isVisible()).toBe(true);
    expect(await page.evaluate(() => window.app.canUndo)).toBe(false);
    expect(await stored(page)).toBe(mine);
    expect(errors).toEqual([]);
  }, 300_000);
});
