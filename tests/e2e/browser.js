// Launching Debian's Chromium through playwright-core, and opening the page with
// watchers for console errors and for requests that leave the page's origin.
import { chromium } from 'playwright-core';

/** The flags Chromium needs here: as root, offline, WebGL in SwiftShader. */
export const CHROMIUM_FLAGS = [
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

/**
 * Starts headless Chromium (CHROMIUM_PATH or /usr/bin/chromium). There is no GPU here: WebGL
 * runs in SwiftShader either way. By default the page is composited in software, not through
 * SwiftShader's GL: that cuts the GPU process's CPU time per page load from about 1.5 s to
 * 0.25 s on this two-core machine, and the canvas's pixels are the same. But then the main
 * thread reads the WebGL canvas back at every frame it commits, which no phone does (a phone
 * composites on its GPU): `compositing: 'gpu'` is for the benches that measure the main thread
 * as on a phone.
 * @param {{ compositing?: 'software' | 'gpu' }} [options]
 */
export function launchBrowser({ compositing = 'software' } = {}) {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: compositing === 'gpu' ? CHROMIUM_FLAGS : [...CHROMIUM_FLAGS, '--disable-gpu-compositing'],
    headless: true,
  });
}

/**
 * Options of a new browser context: a 1280 × 900 desktop at device scale 1 that asks for
 * reduced motion, so the page starts paused (tests that need playback press Play) and an
 * idle page leaves the two cores to the test; `extra` adds or overrides options. Service
 * workers are blocked, as in a browser without them: each page load would otherwise fetch
 * the whole page into a cache in the background; offline.e2e.js allows them.
 */
export function contextOptions(extra = {}) {
  return {
    viewport: { width: 1280, height: 900 },
    deviceScaleFactor: 1,
    reducedMotion: 'reduce',
    serviceWorkers: 'block',
    ...extra,
  };
}

/**
 * Opens `url` in a new context and page. Resolves to { context, page, consoleErrors,
 * externalRequests }; requests outside the page's origin are recorded and aborted.
 * `device` adds context options such as { isMobile: true, hasTouch: true } (see contextOptions).
 */
export async function openPage(
  browser,
  url,
  { viewport = { width: 1280, height: 900 }, device = {} } = {},
) {
  const context = await browser.newContext(contextOptions({ viewport, ...device }));
  const page = await context.newPage();
  const origin = new URL(url).origin;
  const consoleErrors = [];
  const externalRequests = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') consoleErrors.push(msg.text());
  });
  page.on('pageerror', (err) => consoleErrors.push(String(err)));
  await context.route('**/*', (route) => {
    const target = route.request().url();
    if (target.startsWith(origin) || target.startsWith('data:') || target.startsWith('blob:')) {
      return route.continue();
    }
    externalRequests.push(target);
    return route.abort();
  });
  // Software WebGL on two shared cores can make a first load slow; wait for it.
  await page.goto(url, { timeout: 90_000 });
  return { context, page, consoleErrors, externalRequests };
}

/**
 * Renders every section of the write-up for good, as following a link of its contents does
 * (the click on it is heard, its jump prevented, so the address and the scroll stay). The
 * figures of a far section are otherwise brought up to date only when the reader comes near
 * (src/ui/page/shownSections.js); after this they follow every change, for tests that read
 * them wherever the page is scrolled.
 * @param {import('playwright-core').Page} page
 */
export async function renderAllSections(page) {
  await page.evaluate(() => {
    const link = document.querySelector('#writeup nav.contents a');
    link?.addEventListener('click', (event) => event.preventDefault(), { once: true });
    link?.dispatchEvent(new MouseEvent('click', { bubbles: true, cancelable: true }));
  });
  await page.waitForFunction(
    () =>
      document.getElementById('writeup')?.classList.contains('sections-rendered') &&
      !document.querySelector('[data-figures-owed]'),
  );
}
