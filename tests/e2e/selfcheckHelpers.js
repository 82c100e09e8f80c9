// Helpers of the self-check's browser tests: opening the page at its self-check, typing a
// student's code and running the checks.
import { afterAll, beforeAll, expect, inject } from 'vitest';
import { launchBrowser, openPage } from './browser.js';

/** Opens the page in a new context of `browser` and waits for the sketch and the panel. */
export async function openSelfCheck(browser) {
  const opened = await openPage(browser, inject('baseURL'));
  await opened.page.waitForFunction(() => window.app?.canvas);
  await opened.page.getByRole('button', { name: 'Run checks' }).waitFor();
  return opened;
}

/**
 * One page at its self-check for the tests of a describe block: opened before the first
 * (beforeAll), and afterwards checked for console errors and requests off its origin, then
 * closed (afterAll). Returns { browser, opened }, filled before the first test.
 */
export function useSelfCheckPage() {
  /** @type {{ browser: any, opened: any }} */
  const shared = { browser: null, opened: null };
  beforeAll(async () => {
    shared.browser = await launchBrowser();
    shared.opened = await openSelfCheck(shared.browser);
  });
  afterAll(async () => {
    expect(shared.opened?.consoleErrors).toEqual([]);
    expect(shared.opened?.externalRequests).toEqual([]);
    await shared.browser?.close();
  });
  return shared;
}

/** Puts `code` in the self-check's code box, as a student pasting it. */
export async function paste(page, code) {
  await page.getByLabel('Your phiToR and RTophi').fill(code);
}

/** Presses "Run checks" and resolves to the status line once the run is over. */
export async function runChecks(page) {
  await page.getByRole('button', { name: 'Run checks' }).click();
  await page.waitForFunction(() => {
    const s = document.querySelector('#self-check [role="status"]');
    return s && s.dataset.kind !== 'busy' && s.textContent !== '';
  });
  return page.locator('#self-check [role="status"]').first().textContent();
}
