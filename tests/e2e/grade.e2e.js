// The "Grade submissions" page (grade.html) in Chromium, as an instructor uses it: choose the
// class's zips, wait for the table, sort it, open a student's failed checks, download the CSV.
// The zips are made by the page's own "Download my project" code (buildProjectZip).
import { mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { strToU8, unzipSync, zipSync } from 'fflate';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { buildProjectZip } from '../../src/project/index.js';
import { gradeFolder } from '../../scripts/grade/folder.js';
import { axeOn } from './axe.js';
import { contextOptions, launchBrowser, openPage } from './browser.js';
import { ENDLESS, NAIVE_UNGUARDED } from '../selfcheck/students.js';
import { ALL_CORRECT } from '../selfcheck/subdivideStudents.js';
import { parseCsv, projectInput } from '../grade/projects.js';

const zipOf = (code, discussion = '') => Buffer.from(buildProjectZip(projectInput(code, discussion)).bytes); // prettier-ignore

const FILES = [
  { name: 'naive.zip', buffer: zipOf(NAIVE_UNGUARDED, 'It <img src=x onerror="window.hacked=1"> shrinks.') }, // prettier-ignore
  { name: 'correct.zip', buffer: zipOf(ALL_CORRECT, 'Averaging R is not a rotation.') },
  { name: 'copy.zip', buffer: zipOf(`// mine\n${ALL_CORRECT.replace(/\n {2}/g, '\n    ')}`) },
  { name: 'broken.zip', buffer: zipOf(ALL_CORRECT).subarray(0, 4000) },
  { name: 'bomb.zip', buffer: Buffer.from(zipSync({ ...unzipSync(zipOf(ALL_CORRECT)), 'interpolation/zeros.bin': new Uint8Array(20 * 2 ** 20) })) }, // prettier-ignore
  { name: 'notes.txt', buffer: Buffer.from(strToU8('not a zip')) },
].map((f) => ({ ...f, mimeType: f.name.endsWith('.zip') ? 'application/zip' : 'text/plain' }));

let browser;
let opened;
beforeAll(async () => {
  browser = await launchBrowser();
  opened = await openPage(browser, new URL('grade.html', inject('baseURL')).href);
}, 120_000);
afterAll(async () => {
  await opened?.context.close();
  await browser?.close();
});

/** The cells of the table's submission rows, in the order shown. */
const rowsShown = (page) =>
  page.$$eval('tbody.grade', (bodies) =>
    bodies.map((b) => Array.from(b.rows[0].cells, (c) => c.textContent)),
  );

describe('the Grade submissions page', () => {
  it('is linked from the class page', async () => {
    const html = await (await fetch(new URL('index.html', inject('baseURL')))).text();
    expect(html).toContain('href="./grade.html"');
  });

  it('grades the chosen zips with the page’s checks: 4/8, 8/8, the copy, the problems', async () => {
    const { page } = opened;
    await page.getByLabel('Zips').setInputFiles(FILES);
    await page.waitForSelector('#grade-table[data-graded="5"]', { timeout: 90_000 });
    await expect.poll(() => page.locator('#grade-status').textContent()).toBe('Graded 5 submissions, 2 with a problem.'); // prettier-ignore
    const rows = Object.fromEntries((await rowsShown(page)).map((cells) => [cells[0], cells]));
    expect(Object.keys(rows)).toEqual(['bomb.zip', 'broken.zip', 'copy.zip', 'correct.zip', 'naive.zip']); // prettier-ignore
    expect(rows['naive.zip'].slice(1, 8)).toEqual(['4', '8', 'missing', 'missing', 'missing', '5', '2']); // prettier-ignore
    expect(rows['correct.zip'].slice(1, 8)).toEqual(['8', '8', '7/7', '6/6', '7/7', '6', '2']);
    expect(rows['copy.zip'][9]).toBe('correct.zip');
    expect(rows['correct.zip'][9]).toBe('copy.zip');
    expect(rows['broken.zip'][10]).toMatch(/^It is not a zip file/);
    expect(rows['bomb.zip'][10]).toMatch(/inflates to more than the 16 MB a file may have: a zip bomb/); // prettier-ignore
  });

  it('sorts by a column, descending on the second press', async () => {
    const { page } = opened;
    const button = page.getByRole('button', { name: 'checks_passed' });
    await button.click();
    await button.click();
    await expect.poll(() => page.locator('th[aria-sort="descending"]').textContent()).toBe('checks_passed'); // prettier-ignore
    const order = (await rowsShown(page)).map((cells) => cells[1]);
    expect(order).toEqual(['8', '8', '4', '', '']);
  });

  it('opens a student’s failed checks with the page’s hints, the discussion as text and the captures', async () => {
    const { page } = opened;
    const body = page.locator('tbody.grade', { has: page.locator('th', { hasText: 'naive.zip' }) });
    await body.locator('summary').click();
    await expect.poll(() => body.locator('.hint').first().isVisible()).toBe(true);
    const text = await body.locator('details').textContent();
    expect(text).toContain('phiToR and RTophi: Small angles');
    expect(text).toContain('acos of the trace loses small angles');
    expect(await body.locator('.failed li').count()).toBe(4);
    expect(await body.locator('.hint a').first().getAttribute('href')).toBe(
      './index.html#rodrigues',
    );
    expect(await body.locator('.discussion').textContent()).toBe('It <img src=x onerror="window.hacked=1"> shrinks.'); // prettier-ignore
    expect(await page.evaluate(() => window.hacked)).toBeUndefined();
    await expect.poll(() => body.locator('.captures img').evaluateAll((imgs) => imgs.map((i) => i.complete && i.naturalWidth))).toEqual([1, 1]); // prettier-ignore
  });

  it('downloads grades.csv with the same grades', async () => {
    const { page } = opened;
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('link', { name: 'Download grades.csv' }).click()]); // prettier-ignore
    expect(download.suggestedFilename()).toBe('grades.csv');
    const { rows } = parseCsv(await readFile(await download.path(), 'utf8'));
    expect(rows['naive.zip'].checks_passed).toBe('4');
    expect(rows['correct.zip']).toMatchObject({ checks_passed: '8', subdivide: '7/7', subdivideLinear: '6/6', subdivideDirect: '7/7', same_code_as: 'copy.zip' }); // prettier-ignore
    expect(rows['bomb.zip'].problem).toMatch(/zip bomb/);
  });

  it('grades a folder chosen with “A folder”, naming each zip by its path in it', async () => {
    const { page } = opened;
    const dir = await mkdtemp(join(tmpdir(), 'class-'));
    await writeFile(join(dir, 'naive.zip'), FILES[0].buffer);
    await writeFile(join(dir, 'notes.txt'), 'not a zip');
    await page.getByLabel('A folder').setInputFiles(dir);
    await page.waitForSelector('#grade-table[data-graded="1"]', { timeout: 90_000 });
    const rows = await rowsShown(page);
    expect(rows.map((cells) => cells.slice(0, 2))).toEqual([[`${dir.split('/').pop()}/naive.zip`, '4']]); // prettier-ignore
    await rm(dir, { recursive: true, force: true });
  });

  it('grades zips dropped on it', async () => {
    const { page } = opened;
    const zips = [FILES[1], FILES[3]].map((f) => ({ name: f.name, bytes: Array.from(f.buffer) }));
    await page.evaluate((list) => {
      const transfer = new DataTransfer();
      for (const { name, bytes } of list) transfer.items.add(new File([new Uint8Array(bytes)], name, { type: 'application/zip' })); // prettier-ignore
      document.getElementById('grade-drop').dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true })); // prettier-ignore
    }, zips);
    await page.waitForSelector('#grade-table[data-graded="2"]', { timeout: 90_000 });
    expect((await rowsShown(page)).map((cells) => cells.slice(0, 2))).toEqual([['broken.zip', ''], ['correct.zip', '8']]); // prettier-ignore
  });

  it('stops a submission that loops by the engine’s work, with the page’s sentence naming the function, and grades the other', async () => {
    const { page } = opened;
    await page.getByLabel('Zips').setInputFiles([{ name: 'endless.zip', mimeType: 'application/zip', buffer: zipOf(ENDLESS) }, FILES[1]]); // prettier-ignore
    await page.waitForSelector('#grade-table[data-graded="2"]', { timeout: 90_000 });
    const rows = Object.fromEntries((await rowsShown(page)).map((cells) => [cells[0], cells]));
    expect(rows['correct.zip'].slice(1, 3)).toEqual(['8', '8']);
    expect(rows['endless.zip'][1]).toBe('');
    expect(rows['endless.zip'][10]).toMatch(/^student\.js could not be checked: Your code was stopped: phiToR had not returned from its first call,…$/); // prettier-ignore
    // The cell shows the first 100 characters; the row opens on the whole sentence.
    const body = page.locator('tbody.grade', { has: page.locator('th', { hasText: 'endless.zip' }) }); // prettier-ignore
    await body.locator('summary').click();
    expect(await body.locator('.problem').textContent()).toMatch(/^student\.js could not be checked: Your code was stopped: phiToR had not returned from its first call, with phi = \[.*\], after 112 times the work of the largest call of a correct solution/); // prettier-ignore
  });

  it('has no serious or critical accessibility violations (axe-core), a row opened', async () => {
    const { page } = opened;
    await page.locator('tbody.grade summary').last().click();
    const results = await axeOn(page).analyze();
    const bad = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical'); // prettier-ignore
    expect(bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual([]); // prettier-ignore
  });

  it('logs no error and sends nothing off the page', () => {
    expect(opened.consoleErrors).toEqual([]);
    expect(opened.externalRequests).toEqual([]);
  });
});

describe('grades.html of npm run grade, opened from its folder', () => {
  let folder;
  let context;
  let page;
  const errors = [];
  beforeAll(async () => {
    folder = await mkdtemp(join(tmpdir(), 'grades-html-'));
    for (const { name, buffer } of FILES) await writeFile(join(folder, name), buffer);
    await gradeFolder(folder, { workers: 1 });
    context = await browser.newContext(contextOptions());
    page = await context.newPage();
    page.on('console', (msg) => msg.type() === 'error' && errors.push(msg.text()));
    page.on('pageerror', (error) => errors.push(String(error)));
    await page.goto(pathToFileURL(join(folder, 'grades.html')).href);
  }, 120_000);
  afterAll(async () => {
    await context?.close();
    await rm(folder, { recursive: true, force: true });
  });

  it('sorts under its own content security policy and shows the unzipped captures', async () => {
    await page.getByRole('button', { name: 'checks_passed' }).click();
    await expect.poll(() => page.locator('th[aria-sort="ascending"]').textContent()).toBe('checks_passed'); // prettier-ignore
    expect((await rowsShown(page)).map((cells) => cells[1])).toEqual(['', '', '4', '8', '8']);
    const body = page.locator('tbody.grade', { has: page.locator('th', { hasText: 'correct.zip' }) }); // prettier-ignore
    await body.locator('summary').first().click();
    await expect.poll(() => body.locator('.captures img').evaluateAll((imgs) => imgs.map((i) => i.complete && i.naturalWidth))).toEqual([1, 1]); // prettier-ignore
    expect(await body.getByRole('link', { name: 'Run their site' }).getAttribute('href')).toBe('submissions/correct/interpolation/index.html'); // prettier-ignore
    expect(errors).toEqual([]);
  });
});
