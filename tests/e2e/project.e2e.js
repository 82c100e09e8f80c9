// "Download my project" and "Download the starter project", in Chromium, as a student and an
// instructor would use them: paste a careful solution, write a discussion, run the checks,
// animate, capture linear and 4-point, press the button, unzip the file, and open its
// index.html from file:// with the network watched. The site must draw (keyframes in orange,
// the path, the moving object), log no error, request nothing but its own files, and draw the
// same dense path as the page's "Animate with my functions" to 1e-12.
import { mkdtemp, mkdir, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { unzipSync } from 'fflate';
import validator from 'gltf-validator';
import { afterAll, describe, expect, it } from 'vitest';
import { contextOptions } from './browser.js';
import { paste, runChecks, useSelfCheckPage } from './selfcheckHelpers.js';
import { createHash } from 'node:crypto';
import { CORRECT, ENDLESS, NAIVE } from '../selfcheck/students.js';
import { STUDENT_PROJECT_FILES } from '../project/files.js';

const DISCUSSION = 'Direct R (eq. 6) averages the entries of R: the plane <shrinks> & shears.';

/** Presses `name` and resolves to the downloaded file's name and bytes. */
async function downloadFile(page, name) {
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 60_000 }),
    page.getByRole('button', { name }).click(),
  ]);
  return { name: download.suggestedFilename(), bytes: await readFile(await download.path()) };
}

/** Unzips `bytes` into a fresh folder; resolves to { dir, files }. */
async function unzipTo(bytes) {
  const dir = await mkdtemp(join(tmpdir(), 'project-'));
  const entries = unzipSync(new Uint8Array(bytes));
  for (const [path, content] of Object.entries(entries)) {
    await mkdir(dirname(join(dir, path)), { recursive: true });
    await writeFile(join(dir, path), content);
  }
  return { dir, files: Object.keys(entries).sort() };
}

/**
 * Opens `file` (an index.html) from file:// in a fresh context and waits for the sketch's
 * path and a few drawn frames. Resolves to { page, requests, consoleErrors }.
 */
async function openSite(browser, file) {
  const context = await browser.newContext(contextOptions({ reducedMotion: 'no-preference' }));
  const page = await context.newPage();
  const requests = [];
  const consoleErrors = [];
  page.on('request', (request) => requests.push(request.url()));
  page.on('console', (msg) => {
    if (msg.type() === 'error') consoleErrors.push(msg.text());
  });
  page.on('pageerror', (err) => consoleErrors.push(String(err)));
  await page.goto(pathToFileURL(file).href, { timeout: 90_000 });
  await page.waitForFunction(() => window.path && window.frameCount > 3, null, { timeout: 90_000 });
  return { context, page, requests, consoleErrors };
}

/** Counts the canvas's pixels: all not background, orange (keyframes), blue (the path). */
function countPixels(page) {
  return page.evaluate(() => {
    const source = document.querySelector('#sketch canvas');
    const copy = document.createElement('canvas');
    copy.width = source.width;
    copy.height = source.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(source, 0, 0);
    const { data } = ctx.getImageData(0, 0, copy.width, copy.height);
    let drawn = 0;
    let orange = 0;
    let blue = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      if (Math.abs(r - 250) + Math.abs(g - 250) + Math.abs(b - 250) > 30) drawn++;
      if (r > 180 && g > 70 && g < 170 && b < 90) orange++;
      if (b > 180 && r < 90 && g > 100 && g < 180) blue++;
    }
    return { drawn, orange, blue };
  });
}

/** The largest difference between the site's window.path (R as rows) and frames (column-major). */
function worstDifference(site, frames) {
  let worst = 0;
  for (let i = 0; i < frames.positions.length; i++) {
    for (let k = 0; k < 3; k++) {
      worst = Math.max(worst, Math.abs(site.positions[i][k] - frames.positions[i][k]));
      for (let j = 0; j < 3; j++) {
        worst = Math.max(worst, Math.abs(site.rotations[i][k][j] - frames.rotations[i][j * 3 + k]));
      }
    }
  }
  return worst;
}

describe('the project downloads', { timeout: 400_000 }, () => {
  const shared = useSelfCheckPage();
  const folders = [];
  afterAll(() => Promise.all(folders.map((dir) => rm(dir, { recursive: true, force: true }))));

  it('keeps the discussion in this browser, as the code is kept', async () => {
    const { page } = shared.opened;
    await page.getByLabel('What went wrong, in your words').fill(DISCUSSION);
    expect(
      await page.evaluate(() => localStorage.getItem('pose-interpolation:self-check-discussion')),
    ).toBe(DISCUSSION);
    await page.reload();
    await page.getByRole('button', { name: 'Run checks' }).waitFor();
    expect(await page.getByLabel('What went wrong, in your words').inputValue()).toBe(DISCUSSION);
  });

  it('zips a site that draws the student’s own path, offline, from file://', async () => {
    const { page } = shared.opened;
    await page.evaluate(() => window.app.setScheme('four-point'));
    await paste(page, CORRECT);
    expect(await runChecks(page)).toBe('All 8 checks pass.');
    await page.getByRole('button', { name: 'Animate with my functions' }).click();
    await page.waitForFunction(() => window.app.overlays.some(([id]) => id === 'self-check'));
    const studentPath = await page.evaluate(() => {
      const [, { frames }] = window.app.overlays.find(([id]) => id === 'self-check');
      return {
        positions: frames.positions.map((p) => Array.from(p)),
        rotations: frames.rotations.map((R) => Array.from(R)),
      };
    });
    // The captures of the write-up's side-by-side figure go into the project's images.
    const capture = page.locator('#capture-side-by-side');
    await capture.scrollIntoViewIfNeeded();
    await capture.click();
    await page.waitForFunction(() => document.querySelectorAll('#side-by-side figure').length === 2); // prettier-ignore

    const zip = await downloadFile(page, 'Download my project');
    expect(zip.name).toBe('interpolation.zip');
    const { dir, files } = await unzipTo(zip.bytes);
    folders.push(dir);
    const names = files.map((f) => f.replace(/^interpolation\//, ''));
    expect(names).toEqual(STUDENT_PROJECT_FILES);
    expect(await readFile(join(dir, 'interpolation/student.js'), 'utf8')).toBe(CORRECT);
    const html = await readFile(join(dir, 'interpolation/index.html'), 'utf8');
    expect(html).toContain('the plane &lt;shrinks&gt; &amp; shears.');
    expect(html).toContain('All 8 checks pass.');
    expect(html).toMatch(/<time datetime="\d{4}-\d\d-\d\dT/);
    expect(html).toContain('<img src="images/linear.png"');

    const site = await openSite(shared.browser, join(dir, 'interpolation/index.html'));
    const sitePath = await site.page.evaluate(() => ({ mode: window.pathMode, ...window.path }));
    expect(sitePath.mode).toBe('four-point');
    expect(sitePath.positions.length).toBe(studentPath.positions.length);
    const worst = worstDifference(sitePath, studentPath);
    console.log(`interpolation.zip: ${zip.bytes.length} bytes (${names.join(', ')}); largest difference from the page's path ${worst}`); // prettier-ignore
    expect(worst).toBeLessThanOrEqual(1e-12);
    const pixels = await countPixels(site.page);
    expect(pixels.orange).toBeGreaterThan(200);
    expect(pixels.blue).toBeGreaterThan(50);
    // The other two paths come from keys 1 and 3, as the page says.
    await site.page.keyboard.press('1');
    expect(await site.page.evaluate(() => window.pathMode)).toBe('linear');
    await site.page.getByRole('button', { name: '3 Direct R (eq. 6)' }).click();
    expect(await site.page.evaluate(() => window.pathMode)).toBe('direct-r');
    expect(await site.page.evaluate(() => document.getElementById('sketch-status').textContent)).toBe('Direct R: the rule in sketch.js, 4 levels.'); // prettier-ignore
    const own = files.filter((f) => !f.endsWith('.txt')).map((f) => pathToFileURL(join(dir, f)).href); // prettier-ignore
    expect(site.requests.filter((url) => !own.includes(url))).toEqual([]);
    expect(site.consoleErrors).toEqual([]);
    await site.context.close();
  });

  it('packs the results of exactly the code it packs: checked again after an edit, with its SHA-256', async () => {
    const { page } = shared.opened;
    await paste(page, NAIVE);
    const naive = await runChecks(page);
    expect(naive).toMatch(/^\d of 8 checks pass\.$/);
    expect(await page.locator('#self-check').getAttribute('data-checked')).toBe('current');
    // An edit after the run: the page says the results are of the code before it.
    await paste(page, CORRECT);
    expect(await page.locator('#self-check').getAttribute('data-checked')).toBe('stale');
    await expect.poll(() => page.locator('.self-check-stale').textContent()).toMatch(/^Not checked since the last edit/); // prettier-ignore
    const zip = await downloadFile(page, 'Download my project');
    const { dir } = await unzipTo(zip.bytes);
    folders.push(dir);
    expect(await readFile(join(dir, 'interpolation/student.js'), 'utf8')).toBe(CORRECT);
    const html = await readFile(join(dir, 'interpolation/index.html'), 'utf8');
    const sha = createHash('sha256').update(CORRECT).digest('hex');
    expect(html).toContain(`on the student.js of this project (SHA-256 <code>${sha}</code>): All 8 checks pass.`); // prettier-ignore
    expect(html).not.toContain(naive);
    // The panel shows the run the download made, of the code in the box.
    expect(await page.locator('#self-check [role="status"]').first().textContent()).toBe('All 8 checks pass.'); // prettier-ignore
    expect(await page.locator('#self-check').getAttribute('data-checked')).toBe('current');
  });

  it('packs a stopped run as its message, never the results of an earlier run', async () => {
    const { page } = shared.opened;
    await paste(page, CORRECT);
    expect(await runChecks(page)).toBe('All 8 checks pass.');
    await paste(page, ENDLESS);
    expect(await runChecks(page)).toMatch(/^Your code was stopped: phiToR had not returned/);
    const zip = await downloadFile(page, 'Download my project');
    const { dir } = await unzipTo(zip.bytes);
    folders.push(dir);
    const html = await readFile(join(dir, 'interpolation/index.html'), 'utf8');
    const sha = createHash('sha256').update(ENDLESS).digest('hex');
    expect(html).toContain(`(SHA-256 <code>${sha}</code>): Your code was stopped: phiToR had not returned`); // prettier-ignore
    expect(html).not.toContain('checks pass');
  });

  it('zips a starter that runs before any function is written', async () => {
    const { page } = shared.opened;
    const zip = await downloadFile(page, 'Download the starter project');
    expect(zip.name).toBe('interpolation-starter.zip');
    console.log(`interpolation-starter.zip: ${zip.bytes.length} bytes`);
    const { dir, files } = await unzipTo(zip.bytes);
    folders.push(dir);
    expect(files.some((f) => f.includes('images/'))).toBe(false);
    const student = await readFile(join(dir, 'interpolation-starter/student.js'), 'utf8');
    expect(student).toMatch(/function phiToR\(phi\) \{\n {2}const R = \[/);

    const site = await openSite(shared.browser, join(dir, 'interpolation-starter/index.html'));
    const keyframes = await page.evaluate(() => window.app.keyframes.length);
    const levels = await page.evaluate(() => window.app.levels);
    const path = await site.page.evaluate(() => window.path);
    expect(path.positions.length).toBe((keyframes - 1) * 2 ** levels + 1);
    // The template's phiToR gives the identity: inserted frames do not turn.
    expect(path.rotations[1]).toEqual([[1, 0, 0], [0, 1, 0], [0, 0, 1]]); // prettier-ignore
    const pixels = await countPixels(site.page);
    expect(pixels.orange).toBeGreaterThan(200);
    expect(pixels.drawn).toBeGreaterThan(pixels.orange);
    const own = files.map((f) => pathToFileURL(join(dir, f)).href);
    expect(site.requests.filter((url) => !own.includes(url))).toEqual([]);
    expect(site.consoleErrors).toEqual([]);
    await site.context.close();
  });
  it('exports the motion as TUM and imports it back, every 16th row, to 1e-12', async () => {
    const { page } = shared.opened;
    await page.evaluate(() => window.app.setLevels(4));
    const before = await page.evaluate(() => window.app.keyframes);
    const tum = await downloadFile(page, 'Export trajectory (TUM)');
    expect(tum.name).toMatch(/^pose-trajectory-.*\.txt$/);
    await page.evaluate(() => window.app.setKeyframes(window.app.keyframes.slice(0, 2)));
    await page.setInputFiles('#import-file', { name: tum.name, mimeType: 'text/plain', buffer: tum.bytes }); // prettier-ignore
    const offer = page.locator('#import-offer');
    await offer.waitFor();
    expect(await page.locator('#page-status .status-error').textContent()).toMatch(
      /has \d+ poses, more than the 32 keyframes the page takes\. Every 16th row \(the file marks its keyframes so\) gives \d+ keyframes\. Nothing was changed\./,
    );
    expect(await page.evaluate(() => window.app.keyframes.length)).toBe(2);
    await offer.click();
    expect(await page.locator('#page-status .status-info').textContent()).toMatch(/every 16th row of the TUM file/); // prettier-ignore
    const after = await page.evaluate(() => window.app.keyframes);
    expect(after.length).toBe(before.length);
    let worst = 0;
    after.forEach((kf, i) => {
      kf.position.forEach((x, k) => (worst = Math.max(worst, Math.abs(x - before[i].position[k]))));
      kf.rotation.forEach((x, k) => (worst = Math.max(worst, Math.abs(x - before[i].rotation[k]))));
    });
    expect(worst).toBeLessThanOrEqual(1e-12);
  });

  it('refuses a trajectory with a bad row, naming the line, and changes nothing', async () => {
    const { page } = shared.opened;
    const before = await page.evaluate(() => window.app.keyframes);
    const text = '# t tx ty tz qx qy qz qw\n0 0 0 0 0 0 0 1\n\n1 1 0 0 0 0 NaN 1\n';
    await page.setInputFiles('#import-file', { name: 'bad.txt', mimeType: 'text/plain', buffer: Buffer.from(text) }); // prettier-ignore
    await page.waitForFunction(() => /line 4/.test(document.querySelector('#page-status .status-error').textContent)); // prettier-ignore
    expect(await page.locator('#page-status .status-error').textContent()).toBe(
      'The file “bad.txt”, line 4: the qz value “NaN” is not a number. Nothing was changed.',
    );
    expect(await page.evaluate(() => window.app.keyframes)).toEqual(before);
  });

  it('exports a .glb that the glTF Validator passes, with every dense frame', async () => {
    const { page } = shared.opened;
    const frames = await page.evaluate(() => window.app.frames.positions.length);
    const glb = await downloadFile(page, 'Export motion (glTF .glb)');
    expect(glb.name).toMatch(/^pose-motion-.*\.glb$/);
    const report = await validator.validateBytes(new Uint8Array(glb.bytes));
    expect(report.issues.numErrors).toBe(0);
    expect(report.issues.numWarnings).toBe(0);
    expect(report.info.animationCount).toBe(1);
    const json = JSON.parse(new TextDecoder().decode(glb.bytes.subarray(20, 20 + glb.bytes.readUInt32LE(12)))); // prettier-ignore
    const input = json.accessors[json.animations[0].samplers[0].input];
    expect(input.count).toBe(frames);
  });
});
