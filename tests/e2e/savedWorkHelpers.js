// Helpers of the saved-work browser tests (savedwork.e2e.js, history.e2e.js): browser
// contexts as browser profiles whose tabs share one localStorage, tabs that record their
// errors, and reading what a tab shows and saved.
import { afterAll, afterEach, beforeAll, expect, inject } from 'vitest';
import { contextOptions, launchBrowser } from './browser.js';

export const STORAGE_KEY = 'pose-interpolation:state';
export const BACKUP_KEY = 'pose-interpolation:state-unreadable';
export const CODE_KEY = 'pose-interpolation:self-check-code';

/** Column-major rotation about z by `a` radians. */
export const rotZ = (a) => [Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a), 0, 0, 0, 1];
export const MY_KEYFRAMES = [
  { position: [-2, 0, 0], rotation: rotZ(0.3) },
  { position: [1 / 3, 1.5, 0.5], rotation: rotZ(2.5) },
  { position: [2, -0.5, 0], rotation: rotZ(-2.8) },
];

/** `expect.poll` with room for a busy machine. */
export const poll = (fn, options = {}) => expect.poll(fn, { timeout: 20_000, ...options });

const contexts = new Set();
let browser = null;

/**
 * One Chromium for the test file (call once at its top level): launched before its tests,
 * closed after them, and every context newContext opened is closed after each test.
 */
export function useBrowser() {
  beforeAll(async () => {
    browser = await launchBrowser();
  });
  afterAll(() => browser?.close());
  afterEach(async () => {
    for (const context of contexts) await context.close().catch(() => {});
    contexts.clear();
  }, 120_000);
}

/** A new browser context (one "browser profile"); `init` runs before the page's scripts. */
export async function newContext(init) {
  const context = await browser.newContext(contextOptions());
  contexts.add(context);
  // Room for a busy machine: software WebGL on two shared cores can make a load slow.
  context.setDefaultTimeout(150_000);
  context.setDefaultNavigationTimeout(150_000);
  if (init) await context.addInitScript(init);
  return context;
}

/** Opens `url` in `context`, recording errors; waits for the sketch and the write-up. */
export async function openTab(context, url = inject('baseURL')) {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(url);
  await ready(page);
  return { page, errors };
}

/** Two tabs of one new browser profile, both loaded: `{ a, b }` as openTab gives them. */
export async function openTwoTabs() {
  const context = await newContext();
  const a = await openTab(context);
  const b = await openTab(context);
  return { a, b };
}

/** Waits for the sketch and the write-up (which restores and saves the setup). */
export async function ready(page) {
  await page.waitForFunction(() => window.app?.canvas && document.querySelector('#rodrigues'));
  await page.waitForFunction(() => Number(document.getElementById('writeup').dataset.updated) > 0);
}

/** A cell of the keyframe table, by its accessible name ("Keyframe 2 x"). */
export const cell = (page, name) =>
  page.locator('#app').getByRole('textbox', { name, exact: true });
/** A scheme's radio button in the sketch controls, by its label. */
export const schemeRadio = (page, name) =>
  page.getByRole('group', { name: 'Sketch controls' }).getByRole('radio', { name, exact: true });
/** The text stored under `key` in the tab's localStorage. */
export const stored = (page, key = STORAGE_KEY) =>
  page.evaluate((k) => localStorage.getItem(k), key);
export const snapshotOf = (page) => page.evaluate(() => window.app.getSnapshot());

/** Gives the page the user's own setup and waits until it is saved. */
export async function makeMySetup(page) {
  await page.evaluate((k) => window.app.setKeyframes(k), MY_KEYFRAMES);
  await schemeRadio(page, 'SLERP').check();
  await poll(async () => JSON.parse((await stored(page)) ?? 'null')?.state?.scheme).toBe('slerp');
  return snapshotOf(page);
}

/** base64url → text, in Node. */
export function atobUrl(code) {
  return Buffer.from(code, 'base64url').toString('utf8');
}
