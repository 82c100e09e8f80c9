// The record panel in Chromium: a WebM that is a real multi-frame file, a GIF with the
// expected frames, and the screen exactly as it was before the recording.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage } from './browser.js';
import { nextFrames } from './sketchHelpers.js';

const EBML = 0x1a45dfa3;
const SEGMENT = 0x18538067;
const CLUSTER = 0x1f43b675;
const BLOCK_GROUP = 0xa0;
const SIMPLE_BLOCK = 0xa3;
const BLOCK = 0xa1;
const MASTERS = new Set([SEGMENT, CLUSTER, BLOCK_GROUP]);

/** Reads an EBML variable-length integer at `at`; keepMarker for element ids. */
function readVint(bytes, at, keepMarker) {
  const first = bytes[at];
  let length = 1;
  while (length <= 8 && !(first & (0x80 >> (length - 1)))) length++;
  let value = keepMarker ? first : first & (0xff >> length);
  let allOnes = value === 0xff >> length;
  for (let k = 1; k < length; k++) {
    value = value * 256 + bytes[at + k];
    allOnes &&= bytes[at + k] === 0xff;
  }
  return { value, length, unknown: !keepMarker && allOnes };
}

/** Counts the SimpleBlocks and Blocks of a WebM file, descending into Segment and Clusters. */
function countBlocks(bytes) {
  let blocks = 0;
  let at = 0;
  const stack = [bytes.length];
  while (at < bytes.length) {
    while (at >= stack[stack.length - 1]) stack.pop();
    const id = readVint(bytes, at, true);
    const size = readVint(bytes, at + id.length, false);
    const body = at + id.length + size.length;
    if (id.value === SIMPLE_BLOCK || id.value === BLOCK) blocks++;
    if (MASTERS.has(id.value)) {
      // Unknown-size masters (MediaRecorder streams) run to the end of their parent.
      if (!size.unknown) stack.push(body + size.value);
      at = body;
    } else {
      at = body + size.value;
    }
  }
  return blocks;
}

/** Counts the image descriptors of a GIF (each frame has one), walking its blocks. */
function countGifFrames(bytes) {
  let at = 13;
  if (bytes[10] & 0x80) at += 3 * 2 ** ((bytes[10] & 7) + 1);
  let frames = 0;
  while (at < bytes.length && bytes[at] !== 0x3b) {
    if (bytes[at] === 0x21) {
      at += 2;
    } else if (bytes[at] === 0x2c) {
      frames++;
      const packed = bytes[at + 9];
      at += 10;
      if (packed & 0x80) at += 3 * 2 ** ((packed & 7) + 1);
      at += 1;
    } else {
      throw new Error(`unexpected GIF block 0x${bytes[at].toString(16)} at ${at}`);
    }
    while (bytes[at] !== 0) at += bytes[at] + 1;
    at += 1;
  }
  return frames;
}

async function open(browser) {
  const opened = await openPage(browser, inject('baseURL'));
  await opened.page.waitForFunction(() => window.app?.canvas);
  await opened.page.getByRole('button', { name: 'Record WebM video' }).waitFor();
  return opened;
}

/** Clicks the download link of the record panel and returns the file's bytes and name. */
async function downloadedBytes(page) {
  const link = page.locator('#record a[download]');
  await link.waitFor();
  const [download] = await Promise.all([page.waitForEvent('download'), link.click()]);
  const stream = await download.createReadStream();
  const chunks = [];
  for await (const chunk of stream) chunks.push(chunk);
  return { bytes: new Uint8Array(Buffer.concat(chunks)), name: download.suggestedFilename() };
}

async function waitForRecording(page) {
  await page.waitForFunction(
    () => document.querySelector('#record [role="status"]').dataset.kind !== 'busy',
    null,
    { timeout: 60_000 },
  );
}

// The tests share one page: each sets the speed, time and playback it records from, and
// checks the page gives them back. Each plays or steps a whole loop in software WebGL: more
// than the default minute on a busy two-core machine.
describe('the record panel', { timeout: 180_000 }, () => {
  let browser;
  let opened;
  beforeAll(async () => {
    browser = await launchBrowser();
    opened = await open(browser);
  }, 180_000);
  afterAll(() => browser?.close());
  /** The shared page, with the console errors of this test only. */
  const shared = () => {
    opened.consoleErrors.length = 0;
    return opened;
  };

  it('records a valid WebM of several frames and leaves the screen as it was', async () => {
    const { page, consoleErrors } = shared();
    await page.evaluate(() => {
      window.app.setSpeed(1.5);
      window.app.pause();
      window.app.setTime(0.37);
    });
    await nextFrames(page, 3);
    const before = await page.locator('canvas').first().screenshot();
    await page.getByRole('button', { name: 'Record WebM video' }).click();
    expect(await page.locator('#record-progress').isVisible()).toBe(true);
    await waitForRecording(page);
    expect(await page.locator('#record [role="status"]').textContent()).toMatch(
      /^The video is ready \(\d+ kB\)\.$|^The video is ready \(\d+\.\d MB\)\.$/,
    );
    expect(Number(await page.locator('#record-progress').getAttribute('value'))).toBe(1);
    const { bytes, name } = await downloadedBytes(page);
    expect(name).toMatch(/^pose-interpolation-[\w-]+\.webm$/);
    expect((bytes[0] << 24) | (bytes[1] << 16) | (bytes[2] << 8) | bytes[3]).toBe(EBML | 0);
    expect(countBlocks(bytes)).toBeGreaterThan(1);

    expect(await page.evaluate(() => [window.app.time, window.app.playing])).toEqual([0.37, false]);
    await nextFrames(page, 3);
    const after = await page.locator('canvas').first().screenshot();
    expect(after.equals(before)).toBe(true);
    expect(consoleErrors).toEqual([]);
  });

  it('records an animated GIF, one frame per step of the loop, and resumes playing', async () => {
    const { page, consoleErrors } = shared();
    await page.evaluate(() => {
      window.app.setSpeed(3);
      window.app.setTime(0.5);
      window.app.play();
    });
    const expected = await page.evaluate(() => {
      const segments = window.app.closed ? window.app.keyframes.length : window.app.keyframes.length - 1; // prettier-ignore
      return Math.max(2, Math.min(150, Math.round((segments / window.app.speed) * 20)));
    });
    await page.getByLabel('GIF width').selectOption('320');
    await page.getByRole('button', { name: 'Record animated GIF' }).click();
    await waitForRecording(page);
    const { bytes, name } = await downloadedBytes(page);
    expect(name).toMatch(/\.gif$/);
    expect(String.fromCharCode(...bytes.slice(0, 6))).toBe('GIF89a');
    const canvas = await page.evaluate(() => [window.app.canvas.width, window.app.canvas.height]);
    expect(bytes[6] | (bytes[7] << 8)).toBe(320);
    expect(bytes[8] | (bytes[9] << 8)).toBe(Math.round((canvas[1] * 320) / canvas[0]));
    expect(countGifFrames(bytes)).toBe(expected);
    expect(await page.getByRole('img', { name: /Animated GIF of one loop/ }).isVisible()).toBe(
      true,
    );
    expect(await page.evaluate(() => window.app.playing)).toBe(true);
    expect(consoleErrors).toEqual([]);
  });

  it('stops a recording on request and still gives back the playback state', async () => {
    const { page } = shared();
    await page.evaluate(() => {
      window.app.setSpeed(0.2);
      window.app.pause();
      window.app.setTime(0.8);
    });
    await page.getByRole('button', { name: 'Record animated GIF' }).click();
    await page.waitForFunction(() => Number(document.querySelector('#record-progress').value) > 0);
    await page.getByRole('button', { name: 'Stop recording' }).click();
    await waitForRecording(page);
    expect(await page.locator('#record [role="status"]').textContent()).toMatch(/^Stopped/);
    const { bytes } = await downloadedBytes(page);
    expect(countGifFrames(bytes)).toBeGreaterThan(0);
    expect(countGifFrames(bytes)).toBeLessThan(150);
    expect(await page.evaluate(() => [window.app.time, window.app.playing])).toEqual([0.8, false]);
  });
});
