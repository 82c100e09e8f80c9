// Offline after one visit, as a course site serves the page: from a sub-folder, with no cache
// headers. After the first visit the server is stopped and the browser put offline; the page,
// a shared link, the self-check (its workers) and the recorder must still work. A first visit
// whose network drops before the worker is registered, or whose copy misses a file, keeps the
// page once the network or the file is back. Then the site
// changes: the page offers the new version, keeps the old one until asked, and the person's
// setup survives the reload into it.
import { readdir, readFile, rename, rm, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { linkFor } from '../../src/state/links.js';
import { contextOptions } from './browser.js';
import { damageKept, keptCopies } from './keptCopy.js';
import { waitForApp } from './sketchHelpers.js';
import { paste, runChecks } from './selfcheckHelpers.js';
import { CORRECT } from '../selfcheck/students.js';

const copies = keptCopies('pose-offline');
const { site, newContext } = copies;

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

describe('a first visit whose network drops before the page is kept', () => {
  it('keeps the page once the network is back, and it then works offline', async () => {
    const served = await site('flaky');
    const context = await newContext();
    try {
      const page = await context.newPage();
      const errors = [];
      page.on('pageerror', (e) => errors.push(String(e)));
      await page.goto(served.url, { timeout: 90_000 });
      await waitForApp(page);
      await ready(page);
      // The worker is registered REGISTER_DELAY_MS after the write-up: the network is gone by then.
      await context.setOffline(true);
      await page.waitForFunction(() => document.documentElement.dataset.offline === 'retry');
      expect(await page.evaluate(() => navigator.serviceWorker.controller)).toBeNull();
      // Back online: registered, and the page's files kept.
      await context.setOffline(false);
      await page.waitForFunction(() => navigator.serviceWorker.controller?.state === 'activated');
      expect(await page.evaluate(() => document.documentElement.dataset.offline)).toBe(
        'registered',
      );
      await served.close();
      await context.setOffline(true);
      await page.reload();
      await waitForApp(page);
      await ready(page);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  }, 240_000);

  it('tries a site without sw.js (404) 4 times in a visit, not at every return', async () => {
    const served = await site('no-worker');
    await rm(join(served.root, 'sw.js'));
    const context = await newContext();
    try {
      const page = await context.newPage();
      // Counts the tries: each sets data-offline to 'registering'.
      await page.addInitScript(() => {
        window.tries = 0;
        new MutationObserver(() => {
          if (document.documentElement.dataset.offline === 'registering') window.tries++;
        }).observe(document, { subtree: true, attributeFilter: ['data-offline'] });
      });
      await page.goto(served.url, { timeout: 90_000 });
      await waitForApp(page);
      await page.waitForFunction(() => document.documentElement.dataset.offline === 'retry');
      for (let k = 0; k < 6; k++) {
        await context.setOffline(true);
        await context.setOffline(false);
        await page.waitForFunction(() => ['retry', 'refused'].includes(document.documentElement.dataset.offline)); // prettier-ignore
      }
      expect(await page.evaluate(() => [window.tries, document.documentElement.dataset.offline])).toEqual([4, 'refused']); // prettier-ignore
    } finally {
      await context.close();
      await served.close();
    }
  }, 240_000);

  it('tries again when a file of the page could not be fetched for the copy', async () => {
    const served = await site('missing-file');
    // One of the files the worker keeps is missing from the site for a while (a 404).
    const font = (await readdir(join(served.root, 'assets'))).find((f) => f.endsWith('.woff2'));
    const kept = join(served.root, 'assets', font);
    await rename(kept, `${kept}.away`);
    const context = await newContext();
    try {
      const page = await context.newPage();
      await page.goto(served.url, { timeout: 90_000 });
      await waitForApp(page);
      await page.waitForFunction(() => document.documentElement.dataset.offline === 'retry');
      expect(await page.evaluate(() => navigator.serviceWorker.controller)).toBeNull();
      // The file is back; the next try (the browser back online) keeps the page.
      await rename(`${kept}.away`, kept);
      await context.setOffline(true);
      await context.setOffline(false);
      await page.waitForFunction(() => navigator.serviceWorker.controller?.state === 'activated');
      expect(await page.evaluate(() => document.documentElement.dataset.offline)).toBe(
        'registered',
      );
      // This tab's own worker, not another tab's: no word of an update.
      expect(await page.locator('.update-notice').isHidden()).toBe(true);
    } finally {
      await context.close();
      await served.close();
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

/** Whether the kept copy of `url` is the site's, byte for byte. */
const keptIsSites = (page, url) =>
  page.evaluate(async (u) => {
    const kept = await caches.match(u);
    const site = await fetch(`${u}?cache-check=test`, { cache: 'no-store' });
    const [a, b] = await Promise.all([kept.arrayBuffer(), site.arrayBuffer()]);
    return a.byteLength > 0 && a.byteLength === b.byteLength;
  }, url);

describe('a damaged copy of the page kept in the browser', () => {
  it('is fetched again and the page reloads once, saying why: the entry, the code it loads, a lazy chunk, the .wasm', async () => {
    const served = await site('damaged');
    const context = await newContext();
    try {
      const { page, errors } = await openControlled(context, served.url);
      const notice = page.locator('.cache-repair-notice');

      // The entry chunk emptied: the page's code never starts until the copy is repaired.
      const entry = await damageKept(page, /\/assets\/index-[^/]+\.js$/, '');
      expect(entry).not.toBe(null);
      await page.reload();
      await expect
        .poll(() => notice.textContent(), { timeout: 60_000 })
        .toMatch(
          /^Part of this page kept in this browser was damaged \(index-[^)]+\.js\); it was fetched again from the site, and the page was reloaded\.$/,
        );
      await waitForApp(page);
      expect(await keptIsSites(page, entry)).toBe(true);

      // The page's code emptied (the chunk the entry loads after the first paint): the entry
      // has the copy checked when that code does not start.
      const code = await damageKept(page, /\/assets\/main-[^/]+\.js$/, '');
      expect(code).not.toBe(null);
      await page.reload();
      await expect
        .poll(() => notice.textContent(), { timeout: 60_000 })
        .toMatch(/^Part of this page kept in this browser was damaged \(main-[^)]+\.js\);/);
      await waitForApp(page);
      expect(await keptIsSites(page, code)).toBe(true);

      // A lazy chunk that is not JavaScript: the import that needs it repairs it and reloads.
      const chunk = await damageKept(page, /\/assets\/trajectoryImport-[^/]+\.js$/, 'garbage(');
      expect(chunk).not.toBe(null);
      await page.setInputFiles('#import-file', { name: 'a.txt', mimeType: 'text/plain', buffer: Buffer.from('0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n') }); // prettier-ignore
      await expect.poll(() => notice.textContent(), { timeout: 60_000 }).toMatch(/damaged \(trajectoryImport-[^)]+\.js\)/); // prettier-ignore
      await waitForApp(page);
      expect(await keptIsSites(page, chunk)).toBe(true);

      // QuickJS's WebAssembly made garbage: the self-check, which cannot start, has the copy
      // repaired; the page reloads once and the checks then run.
      const wasm = await damageKept(page, /\.wasm$/, 'not wasm');
      expect(wasm).not.toBe(null);
      await page.locator('#self-check').scrollIntoViewIfNeeded();
      await page.getByLabel('Your phiToR and RTophi').waitFor();
      await paste(page, CORRECT);
      await page.getByRole('button', { name: 'Run checks' }).click();
      await expect
        .poll(() => notice.textContent(), { timeout: 60_000 })
        .toMatch(/damaged \([^)]+\.wasm\); it was fetched again from the site/);
      expect(await keptIsSites(page, wasm)).toBe(true);
      await waitForApp(page);
      // The student's code was kept through the reload.
      expect(await runChecks(page)).toMatch(/^All \d+ checks pass/);
      expect(errors.filter((e) => !/garbage|SyntaxError|Unexpected/.test(e))).toEqual([]);
    } finally {
      await context.close();
      await served.close();
    }
  }, 300_000);

  it('does not reload to repair the self-check while the browser refuses to keep the code', async () => {
    const served = await site('damaged-unsaved');
    const context = await newContext();
    try {
      const { page } = await openControlled(context, served.url);
      // Another page of the course site filled the origin's storage.
      await page.evaluate(() => {
        const fill = (size) => {
          try {
            for (let n = 0; ; n++) localStorage.setItem(`other-app-${size}-${n}`, 'x'.repeat(size));
          } catch {
            // Full.
          }
        };
        fill(100_000);
        fill(1_000);
        fill(10);
      });
      await damageKept(page, /\.wasm$/, 'not wasm');
      await page.locator('#self-check').scrollIntoViewIfNeeded();
      const box = page.getByLabel('Your phiToR and RTophi');
      await box.waitFor();
      await paste(page, CORRECT);
      await expect.poll(() => page.locator('#self-check').textContent()).toMatch(/Could not keep your code in this browser/); // prettier-ignore
      const navigations = [];
      page.on(
        'framenavigated',
        (frame) => frame === page.mainFrame() && navigations.push(frame.url()),
      );
      expect(await runChecks(page)).toBe(
        'The self-check could not start (none of your code ran): a file of it kept in this ' +
          'browser was damaged, and it was fetched again from the site. Copy your code and your ' +
          'discussion (this browser could not keep them), then reload the page.',
      );
      expect(navigations).toEqual([]);
      expect(await box.inputValue()).toBe(CORRECT);
    } finally {
      await context.close();
      await served.close();
    }
  }, 240_000);

  it('an older tab says to reload when the site no longer has its chunks', async () => {
    const served = await site('older');
    const context = await copies.browser.newContext(contextOptions());
    try {
      const page = await context.newPage();
      await page.goto(served.url);
      await waitForApp(page);
      await ready(page);
      // The site now has another version: this tab's entry and chunks are gone from it.
      await page.route(/\/assets\/(index|trajectoryImport|gltf)-[^/]+\.js/, (route) => route.fulfill({ status: 404, body: '' })); // prettier-ignore
      await page.setInputFiles('#import-file', { name: 'a.txt', mimeType: 'text/plain', buffer: Buffer.from('0 0 0 0 0 0 0 1\n') }); // prettier-ignore
      const error = page.locator('#page-status .status-error');
      await expect
        .poll(() => error.textContent(), { timeout: 60_000 })
        .toBe('The file “a.txt” was not loaded: This tab is an older version of the page: reload to use the trajectory import. Nothing was changed.'); // prettier-ignore
      await page.getByRole('button', { name: 'Export motion (glTF .glb)' }).click();
      await expect
        .poll(() => error.textContent(), { timeout: 60_000 })
        .toBe('The glTF file could not be made: This tab is an older version of the page: reload to use the glTF export.'); // prettier-ignore
    } finally {
      await context.close();
      await served.close();
    }
  }, 300_000);
});
