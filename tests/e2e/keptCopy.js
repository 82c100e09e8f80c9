// What the browser tests of the page kept by its service worker share (offline.e2e.js,
// gradeOffline.e2e.js): copies of the built page served from a course site's sub-folder with
// no cache headers, each by a server of its own that a test may stop; contexts that let the
// page register its worker; and a kept file damaged in the worker's cache.
import { cp, mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll } from 'vitest';
import { contextOptions, launchBrowser } from './browser.js';
import { startStaticServer } from './static-server.js';

/** The course site's sub-folder the copies are served from. */
export const PREFIX = '/math2605/project2/';

/**
 * Launches the file's Chromium and makes its folder of copies (`name`: the folder's prefix)
 * before its tests, and removes both after. Returns { browser (once launched), site(name): a
 * copy of dist/ served by its own server ({ root, url, close }), newContext(): a context that
 * allows service workers (the other browser tests block them) }.
 * @param {string} name
 */
export function keptCopies(name) {
  /** @type {import('playwright-core').Browser} */
  let browser;
  /** @type {string} */
  let folder;
  beforeAll(async () => {
    browser = await launchBrowser();
    folder = await mkdtemp(join(tmpdir(), `${name}-`));
  }, 60_000);
  afterAll(async () => {
    await browser?.close();
    if (folder) await rm(folder, { recursive: true, force: true });
  });
  return {
    get browser() {
      return browser;
    },
    /** @param {string} copy */
    async site(copy) {
      const root = join(folder, copy);
      await cp('dist', root, { recursive: true });
      const server = await startStaticServer(root, { prefix: PREFIX });
      return { root, ...server };
    },
    async newContext() {
      const context = await browser.newContext(contextOptions({ serviceWorkers: 'allow' }));
      context.setDefaultTimeout(90_000);
      return context;
    },
  };
}

/**
 * Replaces the kept copy of the first precached file whose path matches `pattern` with `body`;
 * resolves to its URL, or null.
 * @param {import('playwright-core').Page} page
 * @param {RegExp} pattern
 * @param {string} body
 */
export const damageKept = (page, pattern, body) =>
  page.evaluate(
    async ([source, text]) => {
      for (const name of await caches.keys()) {
        const cache = await caches.open(name);
        const request = (await cache.keys()).find((r) => new RegExp(source).test(new URL(r.url).pathname)); // prettier-ignore
        if (!request) continue;
        const type = request.url.endsWith('.wasm') ? 'application/wasm' : 'text/javascript';
        await cache.put(request, new Response(text, { headers: { 'content-type': type } }));
        return request.url;
      }
      return null;
    },
    [pattern.source, body],
  );
