// The "Grade submissions" page (grade.html) kept by the service worker, as a course site serves
// it: from a sub-folder, with no cache headers. The page registers no worker of its own; the
// class page's worker, whose scope is the folder, precaches grade.html and its chunks, so after
// one visit of the class page the grade page is served from that copy and works with the
// network off. A damaged file of that copy (its entry, the start chunk it shares with the class
// page, the checks' chunk it imports when grading) is fetched again from the site and the page
// reloads once, saying so, as the class page does (public/cache-repair.js); where the site
// cannot help (its own copy broken, or out of reach) the page says in words what is wrong.
import { describe, expect, inject, it } from 'vitest';
import { buildProjectZip } from '../../src/project/index.js';
import { contextOptions } from './browser.js';
import { damageKept, keptCopies } from './keptCopy.js';
import { waitForApp } from './sketchHelpers.js';
import { projectInput } from '../grade/projects.js';
import { ALL_CORRECT } from '../selfcheck/subdivideStudents.js';

const ZIP = {
  name: 'correct.zip',
  mimeType: 'application/zip',
  buffer: Buffer.from(buildProjectZip(projectInput(ALL_CORRECT)).bytes),
};
const COULD_NOT_START = 'The page’s code could not be started. Reload the page to try again.';
const OFFLINE =
  'The page’s code could not be started, and the site could not be reached to check the copy kept in this browser: you may be offline. Connect, then reload the page.'; // prettier-ignore

const copies = keptCopies('pose-grade-offline');

/** The repair's sentence after the reload, naming the damaged file `name` (a RegExp source). */
const repairedSentence = (name) =>
  new RegExp(`^Part of this page kept in this browser was damaged \\(${name}-[^)]+\\.js\\); it was fetched again from the site, and the page was reloaded\\.$`); // prettier-ignore

/** Waits until the grade page's code has built its form (the page's code started). */
const waitForForm = (page) => page.getByLabel('Zips').waitFor({ timeout: 90_000 });

/** Grades the one correct zip and resolves to its row's first three cells and the status. */
async function gradeCorrect(page) {
  await page.getByLabel('Zips').setInputFiles([ZIP]);
  await page.waitForSelector('#grade-table[data-graded="1"]', { timeout: 90_000 });
  const cells = await page.$eval('tbody.grade', (b) => Array.from(b.rows[0].cells, (c) => c.textContent).slice(0, 3)); // prettier-ignore
  return { cells, status: await page.locator('#grade-status').textContent() };
}
const GRADED = { cells: ['correct.zip', '8', '8'], status: 'Graded 1 submission, 0 with a problem.' }; // prettier-ignore

/**
 * Puts `body` in the service worker's cache in place of the first kept script whose file name
 * starts with `start` ('grade-': the grade page's entry); resolves to its URL, or null.
 */
const damageScript = (page, start, body) =>
  damageKept(
    page,
    new RegExp(`/(?=${start.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')})[^/]*\\.js$`),
    body,
  );

/** The kept copy of `url`, as text. */
const keptText = (page, url) => page.evaluate(async (u) => (await caches.match(u))?.text(), url);

/** The name of the chunk the grade page's entry imports to run the checks (client-….js). */
const checksChunk = (page) =>
  page.evaluate(async () => {
    const entry = /** @type {HTMLScriptElement} */ (document.querySelector('script[type="module"][src]')); // prettier-ignore
    const text = await (await caches.match(entry.src))?.text();
    return /import\(\s*[`'"]\.\/(client-[\w-]+)\.js[`'"]\s*\)/.exec(text ?? '')?.[1] ?? null;
  });

describe('grade.html kept by the class page’s service worker', () => {
  it('repairs a damaged entry, start chunk and checks chunk, saying so, and grades offline', async () => {
    const server = await copies.site('site');
    const context = await copies.newContext();
    try {
      const page = await context.newPage();
      const outside = [];
      page.on('request', (r) => !r.url().startsWith(new URL(server.url).origin) && !/^(blob|data):/.test(r.url()) && outside.push(r.url())); // prettier-ignore
      // One visit of the class page: its worker registers and keeps the whole site.
      await page.goto(server.url, { timeout: 90_000 });
      await waitForApp(page);
      await page.waitForFunction(() => navigator.serviceWorker.controller?.state === 'activated');
      const notice = page.locator('.cache-repair-notice');
      const gradeUrl = `${server.url}grade.html`;

      // The entry emptied: its code never runs, the page loads blank but for its header.
      const entry = await damageScript(page, 'grade-', '');
      expect(entry).not.toBe(null);
      await page.goto(gradeUrl);
      await expect.poll(() => notice.textContent(), { timeout: 90_000 }).toMatch(repairedSentence('grade')); // prettier-ignore
      expect(await notice.isVisible()).toBe(true);
      await waitForForm(page);
      expect(await page.evaluate(() => !!navigator.serviceWorker.controller)).toBe(true);
      expect((await keptText(page, entry)).length).toBeGreaterThan(1000);
      expect(await gradeCorrect(page)).toEqual(GRADED);

      // The start chunk (shared with the class page) not JavaScript: the entry never runs.
      const start = await damageScript(page, 'start-', 'garbage(');
      expect(start).not.toBe(null);
      await page.reload();
      await expect.poll(() => notice.textContent(), { timeout: 90_000 }).toMatch(repairedSentence('start')); // prettier-ignore
      await waitForForm(page);
      expect(await keptText(page, start)).not.toBe('garbage(');

      // The checks' chunk, imported at the first grading, not JavaScript: importChunk repairs it
      // and the page reloads; the zips are then chosen again.
      const checks = await checksChunk(page);
      expect(checks).toMatch(/^client-/);
      const client = await damageScript(page, `${checks}.`, 'garbage(');
      expect(client).not.toBe(null);
      await page.getByLabel('Zips').setInputFiles([ZIP]);
      await expect.poll(() => notice.textContent(), { timeout: 90_000 }).toMatch(repairedSentence('client')); // prettier-ignore
      expect(await notice.textContent()).toContain(`(${checks}.js)`);
      await waitForForm(page);
      expect(await gradeCorrect(page)).toEqual(GRADED);

      // The site stopped and the network off: the kept copy serves the page and grades.
      await server.close();
      await context.setOffline(true);
      await page.reload();
      await waitForForm(page);
      expect(await notice.count()).toBe(0);
      expect(await gradeCorrect(page)).toEqual(GRADED);

      // Damaged again with the site out of reach: nothing can be repaired, and the page says why.
      expect(await damageScript(page, 'grade-', '')).toBe(entry);
      await page.reload();
      await expect.poll(() => notice.textContent(), { timeout: 90_000 }).toBe(OFFLINE);
      expect(await page.locator('#grade-files').count()).toBe(0);
      expect(outside).toEqual([]);
    } finally {
      await context.close();
      await server.close().catch(() => {});
    }
  }, 400_000);
});

describe('grade.html whose site’s own copy is broken (no kept copy to repair)', () => {
  it('says in words that its code could not start, or that the checks could not be loaded', async () => {
    const context = await copies.browser.newContext(contextOptions());
    context.setDefaultTimeout(90_000);
    try {
      const page = await context.newPage();
      const gradeUrl = new URL('grade.html', inject('baseURL')).href;
      const notice = page.locator('.cache-repair-notice');

      // The start chunk the site serves is not JavaScript.
      const broken = /\/assets\/start-[^/]+\.js$/;
      await page.route(broken, (route) => route.fulfill({ contentType: 'text/javascript', body: 'garbage(' })); // prettier-ignore
      await page.goto(gradeUrl, { timeout: 90_000 });
      await expect.poll(() => notice.textContent(), { timeout: 90_000 }).toBe(COULD_NOT_START);
      expect(await notice.getAttribute('role')).toBe('status');
      expect(await notice.isVisible()).toBe(true);
      expect(await page.locator('#grade-files').count()).toBe(0);
      await page.unroute(broken);

      // The checks' chunk the site serves is not JavaScript: the status line says so.
      const checks = /\/assets\/client-[^/]+\.js$/;
      await page.route(checks, (route) => route.fulfill({ contentType: 'text/javascript', body: 'garbage(' })); // prettier-ignore
      await page.reload();
      await waitForForm(page);
      await page.getByLabel('Zips').setInputFiles([ZIP]);
      await expect
        .poll(() => page.locator('#grade-status').textContent(), { timeout: 90_000 })
        .toMatch(/^No submission was graded\. The checks could not be loaded \(.+\)\. Reload the page to try again\.$/); // prettier-ignore
      expect(await notice.count()).toBe(0);
      expect(await page.locator('#grade-table').getAttribute('data-graded')).toBe('0');
      await page.unroute(checks);

      // The site has a newer version: this tab's entry and checks are gone from it.
      await page.reload();
      await waitForForm(page);
      await page.route(/\/assets\/(grade|client)-[^/?]+\.js(\?|$)/, (route) => route.fulfill({ status: 404, contentType: 'text/plain', body: 'not found' })); // prettier-ignore
      await page.getByLabel('Zips').setInputFiles([ZIP]);
      await expect
        .poll(() => page.locator('#grade-status').textContent(), { timeout: 90_000 })
        .toBe('No submission was graded. This tab is an older version of the page: reload to use the checks.'); // prettier-ignore
    } finally {
      await context.close();
    }
  }, 300_000);
});
