// The self-check's workers on the built page: kept warm between runs, so that a page whose
// service worker does not have the files yet (a first visit; service workers blocked here)
// goes on checking offline, after a run that had to be stopped too; and a self-check whose own
// files did not load says so, never blaming the student's code.
import { cp, readdir, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { contextOptions, launchBrowser } from './browser.js';
import { paste, runChecks as runChecksOf } from './selfcheckHelpers.js';
import { startStaticServer } from './static-server.js';
import { CORRECT, ENDLESS } from '../selfcheck/students.js';

describe('the self-check’s workers', { timeout: 240_000 }, () => {
  let browser;
  let site;

  beforeAll(async () => {
    [browser, site] = await Promise.all([launchBrowser(), startStaticServer('dist')]);
  });

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  /**
   * Opens the page in a fresh context; `route(context)` may change what the site answers, and
   * `served` is another site to open.
   */
  async function open(route = async () => {}, served = site) {
    const context = await browser.newContext(contextOptions());
    await route(context);
    const page = await context.newPage();
    page.setDefaultTimeout(120_000);
    await page.goto(served.url, { timeout: 120_000 });
    await page.waitForFunction(() => window.app?.canvas, null, { timeout: 120_000 });
    await page.getByRole('button', { name: 'Run checks' }).waitFor();
    return { context, page };
  }

  /** Runs the checks on `code`; resolves to { text, kind } of the status line. */
  async function runChecks(page, code) {
    await paste(page, code);
    const text = await runChecksOf(page);
    return { text, kind: await page.locator('#self-check [role="status"]').first().getAttribute('data-kind') }; // prettier-ignore
  }

  it('checks offline after one run online, before any service worker, also after a run that was stopped', async () => {
    const { context, page } = await open();
    expect((await runChecks(page, CORRECT)).text).toBe('All 8 checks pass.');
    await context.setOffline(true);
    expect((await runChecks(page, CORRECT)).text).toBe('All 8 checks pass.');
    // A stopped run costs its worker; the one kept ready takes over, with no file to fetch.
    expect((await runChecks(page, ENDLESS)).text).toMatch(/^Your code was stopped: phiToR had not returned/); // prettier-ignore
    expect((await runChecks(page, CORRECT)).text).toBe('All 8 checks pass.');
    await page.getByRole('button', { name: 'Animate with my functions' }).click();
    await page.waitForFunction(() => window.app.overlays.some(([id]) => id === 'self-check'));
    expect(await page.locator('#self-check [role="status"]').first().textContent()).toMatch(/is drawn in teal/); // prettier-ignore
    await context.close();
  });

  /**
   * A copy of the built page whose worker script `change(path)` removes or rewrites, served;
   * resolves to the site ({ url, close }; close also removes the copy).
   */
  async function alteredSite(change) {
    const dir = join(tmpdir(), `pose-workers-${process.pid}-${Date.now()}`);
    await cp('dist', dir, { recursive: true });
    const file = (await readdir(join(dir, 'assets'))).find((f) => /^worker-.*\.js$/.test(f));
    await change(join(dir, 'assets', file));
    const served = await startStaticServer(dir);
    return { url: served.url, close: () => served.close().then(() => rm(dir, { recursive: true })) }; // prettier-ignore
  }

  it('says the tab is an older version when the worker’s file is gone from the site', async () => {
    // The site updated under an open tab: the tab's hashed worker file no longer exists.
    const updated = await alteredSite((path) => rm(path));
    const { context, page } = await open(async () => {}, updated);
    const { text, kind } = await runChecks(page, CORRECT);
    expect(kind).toBe('error');
    expect(text).toBe(
      'The self-check could not start (none of your code ran): this tab is an older version of the page, whose files the site no longer has (the page was updated, in another tab perhaps). Reload the page: your code and your discussion are kept.',
    );
    await context.close();
    await updated.close();
  });

  it('says a broken worker script is the self-check’s, not the student’s memory', async () => {
    const broken = await alteredSite((path) => writeFile(path, 'this is not { JavaScript'));
    const { context, page } = await open(async () => {}, broken);
    const { text, kind } = await runChecks(page, CORRECT);
    expect(kind).toBe('error');
    expect(text).toMatch(/^The self-check could not start \(none of your code ran\): its files loaded but did not run in this browser/); // prettier-ignore
    expect(text).not.toMatch(/memory/);
    await context.close();
    await broken.close();
  });

  it('says the engine’s file could not be reached offline, blaming none of the student’s code', async () => {
    const { context, page } = await open((c) =>
      c.route('**/assets/*.wasm', (route) => route.abort('internetdisconnected')),
    );
    const { text, kind } = await runChecks(page, CORRECT);
    expect(kind).toBe('error');
    expect(text).toMatch(/^The self-check could not start \(none of your code ran\): its files could not be loaded, and this browser has not kept them: you may be offline/); // prettier-ignore
    await context.close();
  });
});
