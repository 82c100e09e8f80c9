// Offline after one visit, as a course site serves the page: from a sub-folder, with no cache
// headers. After the first visit the server is stopped and the browser put offline; the page,
// a shared link, the self-check (its workers) and the recorder must still work. Then the site
// changes: the page offers the new version, keeps the old one until asked, and the person's
// setup survives the reload into it.
import { cp, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { linkFor } from '../../src/state/links.js';
import { contextOptions, launchBrowser } from './browser.js';
import { waitForApp } from './sketchHelpers.js';
import { paste, runChecks } from './selfcheckHelpers.js';
import { CORRECT } from '../selfcheck/students.js';

const PREFIX = '/math2605/project2/';
let browser;
let folder;
beforeAll(async () => {
  browser = await launchBrowser();
  folder = await mkdtemp(join(tmpdir(), 'pose-offline-'));
}, 60_000);
afterAll(async () => {
  await browser?.close();
  if (folder) await rm(folder, { recursive: true, force: true });
});

/** A copy of the built page in its own folder, served by its own server (which it stops). */
async function site(name) {
  const root = join(folder, name);
  await cp('dist', root, { recursive: true });
  const { startStaticServer } = await import('./static-server.js');
  const server = await startStaticServer(root, { prefix: PREFIX });
  return { root, ...server };
}

/** A context that lets the page register its service worker (the other tests block it). */
async function newContext() {
  const context = await browser.newContext(contextOptions({ serviceWorkers: 'allow' }));
  context.setDefaultTimeout(90_000);
  return context;
}

/** Opens `url` and waits until the service worker controls the page (its cache is full). */
async function openControlled(context, url) {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(url, { timeout: 90_000 });
  await waitForApp(page);
  await page.waitForFunction(() => navigator.serviceWorker.controller?.state === 'activated');
  return { page, errors };
}

const ready = (page) =>
  page.waitForFunction(() => Number(document.getElementById('writeup')?.dataset.updated) > 0);

describe('after one visit', () => {
  it('the page, a link, the self-check and the recorder work with the network off', async () => {
    const served = await site('first');
    const context = await newContext();
    try {
      const { page, errors } = await openControlled(context, served.url);
      await served.close();
      await context.setOffline(true);
      await page.reload();
      await waitForApp(page);
      await ready(page);

      // The self-check starts its two workers from the cache and grades the code.
      const status = await runChecksOn(page);
      expect(status).toMatch(/^All \d+ checks pass/);

      // The recorder's chunk comes from the cache, and it records.
      await page.locator('#record').scrollIntoViewIfNeeded();
      await page.getByRole('button', { name: 'Record animated GIF' }).click();
      await page.waitForFunction(
        () => document.querySelector('#record [role="status"]')?.dataset.kind !== 'busy',
        null,
        { timeout: 90_000 },
      );
      await expect.poll(() => page.locator('#record a[download]').count()).toBe(1);

      // A shared link opens offline too (the service worker answers for index.html).
      const keyframes = [
        { position: [0, 0, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] },
        { position: [1.5, 0, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] },
      ];
      const snapshot = await page.evaluate(() => window.app.getSnapshot());
      await page.goto(linkFor({ ...snapshot, keyframes }, served.url));
      await waitForApp(page);
      expect(await page.evaluate(() => window.app.keyframes.map((k) => k.position[0]))).toEqual([
        0, 1.5,
      ]);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  }, 240_000);
});

async function runChecksOn(page) {
  await page.locator('#self-check').scrollIntoViewIfNeeded();
  await page.getByLabel('Your phiToR and RTophi').waitFor();
  await paste(page, CORRECT);
  return runChecks(page);
}

describe('when the course site changes', () => {
  it('offers the new version, keeps the old one until asked, and keeps the setup', async () => {
    const served = await site('update');
    const context = await newContext();
    try {
      const a = await openControlled(context, served.url);
      const b = await openControlled(context, served.url);
      await a.page.evaluate(() => window.app.setLevels(2));
      expect(await a.page.locator('.update-notice').isVisible()).toBe(false);

      // A new build: another index.html, and a service worker that lists its new revision.
      const index = join(served.root, 'index.html');
      await writeFile(
        index,
        (await readFile(index, 'utf8')).replace('<head>', '<head><meta name="build" content="2" />'), // prettier-ignore
      );
      const sw = join(served.root, 'sw.js');
      const source = await readFile(sw, 'utf8');
      const changed = source.replace(
        /("?url"?:\s*"index\.html",\s*"?revision"?:\s*")[^"]+"/,
        '$1changed"',
      );
      expect(changed).not.toBe(source);
      await writeFile(sw, changed);

      // A check for updates, as a reload or a return to the tab makes.
      await a.page.evaluate(() => navigator.serviceWorker.getRegistration().then((r) => r.update())); // prettier-ignore
      const notice = a.page.locator('.update-notice');
      await expect.poll(() => notice.isVisible(), { timeout: 60_000 }).toBe(true);
      expect(await notice.textContent()).toMatch(/A new version of this page is available/);
      expect(await a.page.locator('meta[name="build"]').count()).toBe(0);

      await notice.getByRole('button', { name: 'Reload' }).click();
      await a.page.waitForFunction(() => document.querySelector('meta[name="build"]'), null, {
        timeout: 60_000,
      });
      await waitForApp(a.page);
      expect(await a.page.evaluate(() => window.app.levels)).toBe(2);
      expect(await a.page.locator('.update-notice').isVisible()).toBe(false);

      // The other tab still runs the old page and says so.
      await expect
        .poll(() => b.page.locator('.update-notice').textContent(), { timeout: 30_000 })
        .toMatch(/updated in another tab/);
      expect(a.errors).toEqual([]);
      expect(b.errors).toEqual([]);
    } finally {
      await context.close();
      await served.close();
    }
  }, 240_000);
});
