// "Import keyframes…" with real-world trajectory files, in Chromium: TUM RGB-D ground truth
// (4-decimal quaternions, thousands of rows, a path a metre across) through the every-k-th-row
// offer, a file whose own keyframe stride is longer than it, and a binary file named .csv.
import { describe, expect, it } from 'vitest';
import { tumGroundTruth } from '../helpers/tumGroundTruth.js';
import { newContext, openTab, poll, useBrowser } from './savedWorkHelpers.js';

useBrowser();

/** Chooses a file of `text` (or bytes) called `name` in "Import keyframes…". */
const choose = (page, name, content) =>
  page.setInputFiles('#import-file', {
    name,
    mimeType: 'text/plain',
    buffer: Buffer.isBuffer(content) ? content : Buffer.from(content),
  });

const status = (page, kind) => page.locator(`#page-status .status-${kind}`).textContent();

describe('importing a trajectory file', () => {
  it('takes TUM RGB-D ground truth through the offer, renormalised and scaled, saying both', async () => {
    const { page, errors } = await openTab(await newContext());
    await choose(page, 'groundtruth.txt', tumGroundTruth());
    const offer = page.getByRole('button', { name: 'Import every 94th row (32 keyframes)' });
    await offer.waitFor();
    expect(await status(page, 'error')).toBe(
      'The file “groundtruth.txt” has 3000 poses, more than the 32 keyframes the page takes. ' +
        'Every 94th row gives 32 keyframes. Nothing was changed.',
    );
    await offer.click();
    await poll(() => page.evaluate(() => window.app.keyframeCount)).toBe(32);
    expect(await status(page, 'info')).toBe(
      'Loaded 32 keyframes, every 94th row of the TUM file “groundtruth.txt”. Quaternions ' +
        'renormalised: off by up to 9.1 × 10⁻⁵, the file’s 4 decimals. The path is 0.947 units ' +
        'across, small beside the plane: its positions were scaled ×10 about its centre to fit the scene.', // prettier-ignore
    );
    // Readable: the keyframes spread over the canvas once the view is fitted to them.
    const spread = await page.evaluate(() => {
      const points = Array.from({ length: window.app.keyframeCount }, (_, i) => window.app.screenPositionOf(i)); // prettier-ignore
      const xs = points.map((p) => p.x);
      const ys = points.map((p) => p.y);
      const { width, height } = window.app.canvas.getBoundingClientRect();
      return Math.max((Math.max(...xs) - Math.min(...xs)) / width, (Math.max(...ys) - Math.min(...ys)) / height); // prettier-ignore
    });
    expect(spread).toBeGreaterThan(0.5);
    expect(errors).toEqual([]);
  }, 240_000);

  it('offers only what can be taken: a stride longer than the file gives way to one that fits', async () => {
    const { page, errors } = await openTab(await newContext());
    const rows = Array.from({ length: 100 }, (_, i) => `${i} ${i / 20 - 2.5} 0 0 0 0 0 1`);
    await choose(page, 'marked.txt', `# keyframe every 256 rows\n${rows.join('\n')}\n`);
    const offer = page.getByRole('button', { name: 'Import every 4th row (25 keyframes)' });
    await offer.click();
    await poll(() => page.evaluate(() => window.app.keyframeCount)).toBe(25);
    expect(await status(page, 'info')).toBe('Loaded 25 keyframes, every 4th row of the TUM file “marked.txt”.'); // prettier-ignore
    expect(errors).toEqual([]);
  }, 240_000);

  it('says a binary file named .csv is not text, with no raw control characters', async () => {
    const { page, errors } = await openTab(await newContext());
    const before = await page.evaluate(() => window.app.getSnapshot());
    const png = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x2c, 0x07]); // prettier-ignore
    await choose(page, 'photo.csv', png);
    await poll(() => status(page, 'error')).toBe(
      'The file “photo.csv” is not a text file (it holds binary data): a trajectory is text, a pose a line. Nothing was changed.', // prettier-ignore
    );
    expect(await page.evaluate(() => window.app.getSnapshot())).toEqual(before);
    expect(errors).toEqual([]);
  }, 240_000);
});
