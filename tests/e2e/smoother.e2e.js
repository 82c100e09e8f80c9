// "Smoother than 4-point" in Chromium, as a person uses it: the angular-acceleration plots'
// own level slider, the B-spline's misses drawn in the sketch, and the step-through of the
// 6-point and B-spline rules. One page for every test; playback stays paused.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage, renderAllSections } from './browser.js';
import { nextFrames } from './sketchHelpers.js';

/** expect.poll with room for a busy machine. */
const poll = (fn) => expect.poll(fn, { timeout: 30_000 });

/** The scheme radio button named `name` among the sketch's controls. */
const schemeRadio = (page, name) =>
  page.getByRole('group', { name: 'Sketch controls' }).getByRole('radio', { name, exact: true });

const levelSlider = (page) => page.getByLabel('Level of these plots');

/** The largest |ω̇| beside the slider: { text, value, levels }. */
const largestShown = (page) =>
  page.locator('#acceleration-largest').evaluate((el) => ({
    text: el.textContent,
    value: Number(el.dataset.value),
    levels: Number(el.dataset.levels),
  }));

/** The plots' caption, which names the scheme and level plotted. */
const caption = (page) => page.locator('#plot-acceleration figcaption').textContent();

/** A short fingerprint of the |ω̇| plot's pixels. */
const plotPicture = (page) =>
  page
    .locator('#plot-acceleration canvas')
    .first()
    .evaluate((c) => c.toDataURL());

/** Clicks the scheme radio `name` and waits until the sketch draws the new frames. */
async function chooseScheme(page, name, id) {
  await schemeRadio(page, name).click();
  await page.waitForFunction((want) => window.app.scheme === want, id);
  await nextFrames(page, 3);
}

/**
 * Types frame `n` into the step-through, presses Enter, and waits until the panel shows it.
 * (A refresh of the live views used to overwrite a number being typed: src/ui/page/figures/
 * stepThrough.js now leaves the focused field alone.)
 */
async function showFrame(page, n) {
  const field = page.getByLabel('Frame number');
  await field.fill(String(n));
  await field.press('Enter');
  const output = page.locator('#step-through .step-output');
  await poll(() => output.textContent()).toMatch(new RegExp(`^Frame ${n} of`));
}

/** Moves the slider with the keyboard, as a person would, to `levels`. */
async function slideTo(page, levels) {
  const slider = levelSlider(page);
  await slider.focus();
  const now = Number(await slider.inputValue());
  const key = levels > now ? 'ArrowRight' : 'ArrowLeft';
  for (let k = 0; k < Math.abs(levels - now); k++) await page.keyboard.press(key);
  await poll(() => largestShown(page).then((s) => s.levels)).toBe(levels);
}

/**
 * For each line from a keyframe to the B-spline frame at its time (app.keyframeDistances),
 * the canvas pixels at 15 points along its middle part, in CSS pixels.
 */
const missSamples = (page) =>
  page.evaluate(() => {
    const d = window.app.keyframeDistances;
    const keyframes = window.app.keyframes;
    const samples = [];
    for (const miss of d.misses) {
      if (miss.distance < 0.05) continue;
      const a = window.app.screenPositionOfPoint(keyframes[miss.index].position);
      const b = window.app.screenPositionOfPoint(miss.point);
      for (let s = 0; s < 15; s++) {
        const f = 0.3 + (0.5 * s) / 14;
        samples.push({ x: a.x + f * (b.x - a.x), y: a.y + f * (b.y - a.y) });
      }
    }
    return samples;
  });

/** How many of `samples` (CSS pixels) show the marks' grape colour (#9c36b5) or near it. */
const grapeAt = (page, samples) =>
  page.evaluate((points) => {
    const source = window.app.canvas;
    const c = document.createElement('canvas');
    c.width = source.width;
    c.height = source.height;
    const ctx = c.getContext('2d', { willReadFrequently: true });
    ctx.drawImage(source, 0, 0);
    const scale = source.width / source.clientWidth;
    let hits = 0;
    for (const p of points) {
      // The best of the 3×3 pixels around the point: the line is 1.5 CSS pixels wide.
      let hit = false;
      for (let dx = -1; dx <= 1; dx++) {
        for (let dy = -1; dy <= 1; dy++) {
          const x = Math.round(p.x * scale) + dx;
          const y = Math.round(p.y * scale) + dy;
          const [r, g, b] = ctx.getImageData(x, y, 1, 1).data;
          if (r - g > 40 && b - g > 60) hit = true;
        }
      }
      if (hit) hits++;
    }
    return hits;
  }, samples);

describe('smoother than 4-point', () => {
  let browser;
  let page;
  let consoleErrors;
  beforeAll(async () => {
    browser = await launchBrowser();
    ({ page, consoleErrors } = await openPage(browser, inject('baseURL')));
    page.context().setDefaultTimeout(90_000);
    await page.waitForFunction(() => window.app?.canvas, null, { timeout: 90_000 });
    await page.evaluate(() => {
      window.app.pause();
      window.app.setTime(0.4);
    });
    await page.waitForFunction(() => Number(document.getElementById('writeup').dataset.updated) > 0, null, { timeout: 90_000 }); // prettier-ignore
    await renderAllSections(page);
    await page.locator('#plot-acceleration').scrollIntoViewIfNeeded();
  }, 180_000);
  afterAll(async () => {
    await browser?.close();
  });

  it('has a level slider of its own that changes the plotted |ω̇| and the largest value shown', async () => {
    await chooseScheme(page, 'Linear', 'linear');
    const sketchLevels = await page.evaluate(() => window.app.levels);
    // It starts at the sketch's level.
    await poll(() => caption(page)).toMatch(new RegExp(`^Linear at ${sketchLevels} levels`));
    expect((await largestShown(page)).levels).toBe(sketchLevels);
    expect(Number(await levelSlider(page).inputValue())).toBe(sketchLevels);
    const before = await largestShown(page);
    const pictureBefore = await plotPicture(page);
    await slideTo(page, sketchLevels + 2);
    const after = await largestShown(page);
    // Linear's corners: |ω̇| doubles with each level.
    expect(after.value / before.value).toBeGreaterThan(3.5);
    expect(after.text).toMatch(/^largest \|ω̇\| = [\d.]+ rad per interval²$/);
    expect(after.text).not.toBe(before.text);
    expect(await plotPicture(page)).not.toBe(pictureBefore);
    expect(await caption(page)).toMatch(
      new RegExp(`^Linear at ${sketchLevels + 2} levels: largest`),
    );
    // The sketch keeps its own level.
    expect(await page.evaluate(() => window.app.levels)).toBe(sketchLevels);
    expect(await page.getByLabel('Subdivision levels').inputValue()).toBe(String(sketchLevels));
    // The sketch's level moves, the plots' does not, until they are told to follow again.
    await page.getByLabel('Subdivision levels').fill(String(sketchLevels - 1));
    await page.waitForFunction((n) => window.app.levels === n, sketchLevels - 1);
    await poll(() => page.locator('#acceleration-level-note').textContent()).toBe(
      `(the sketch shows ${sketchLevels - 1})`,
    );
    expect((await largestShown(page)).levels).toBe(sketchLevels + 2);
    await page.getByRole('button', { name: 'Follow the sketch’s level' }).click();
    await poll(() => largestShown(page).then((s) => s.levels)).toBe(sketchLevels - 1);
    expect(await page.getByRole('button', { name: 'Follow the sketch’s level' }).isDisabled()).toBe(
      true,
    );
    await page.getByLabel('Subdivision levels').fill(String(sketchLevels));
    await poll(() => largestShown(page).then((s) => s.levels)).toBe(sketchLevels);
  }, 120_000);

  it('keeps its level when the scheme changes, and shows C² rules bounded as it rises', async () => {
    await slideTo(page, 6);
    await chooseScheme(page, '6-point', 'six-point');
    await poll(() => caption(page)).toMatch(/^6-point at 6 levels/);
    const at6 = await largestShown(page);
    await slideTo(page, 8);
    const at8 = await largestShown(page);
    expect(at8.value).toBeLessThan(1.1 * at6.value);
    expect(at8.value).toBeGreaterThan(0);
    await chooseScheme(page, '4-point', 'four-point');
    await poll(() => caption(page)).toMatch(/^4-point at 8 levels/);
    const fourAt8 = await largestShown(page);
    await slideTo(page, 6);
    expect(fourAt8.value).toBeGreaterThan(1.5 * (await largestShown(page)).value);
  }, 120_000);

  it('draws the B-spline’s misses in the sketch, with their distances, and only for the B-spline', async () => {
    await chooseScheme(page, 'B-spline', 'b-spline');
    const samples = await missSamples(page);
    expect(samples.length).toBe(30); // the two inner keyframes; the open ends stay
    expect(await grapeAt(page, samples)).toBeGreaterThan(20);
    const tags = page.locator('.keyframe-miss:not([hidden])');
    await poll(() => tags.count()).toBe(2);
    const distances = await page.evaluate(() => window.app.keyframeDistances);
    for (const [k, tag] of (await tags.all()).entries()) {
      const miss = distances.misses[k + 1];
      expect(await tag.textContent()).toBe(
        `${miss.distance.toFixed(3)} · ${((miss.angle * 180) / Math.PI).toFixed(1)}°`,
      );
    }
    const legend = page.getByRole('list', { name: 'Colours in the sketch' });
    await poll(() => legend.textContent()).toContain(
      `B-spline misses the keyframes: thin lines from each keyframe to the frame at its time, up to ${distances.largestDistance.toFixed(3)} away`,
    );

    // The same places drawn with an interpolating rule: no marks, no tags, no legend entry.
    await chooseScheme(page, '6-point', 'six-point');
    expect(await grapeAt(page, samples)).toBeLessThan(4);
    await poll(() => tags.count()).toBe(0);
    expect(await legend.textContent()).not.toContain('misses the keyframes');

    // Compared with the B-spline, the marks come back.
    await page.getByLabel('Compare with').selectOption({ label: 'B-spline' });
    await page.waitForFunction(() => window.app.compare === 'b-spline');
    await nextFrames(page, 3);
    expect(await grapeAt(page, samples)).toBeGreaterThan(20);
    await page.getByLabel('Compare with').selectOption({ index: 0 });
    await page.waitForFunction(() => window.app.compare === null);
  }, 120_000);

  it('steps through a 6-point frame with its six parents, the /256 weights and the ghosts', async () => {
    await chooseScheme(page, '6-point', 'six-point');
    const output = page.locator('#step-through .step-output');
    await page.locator('#step-through').scrollIntoViewIfNeeded();
    // At 4 levels, frame 8 is inserted by pass 1 between keyframes 1 and 2.
    await page.getByLabel('Frame number').fill('8');
    await page.getByLabel('Frame number').press('Enter');
    await poll(() => output.textContent()).toMatch(
      /6-point rule \(3, −25, 150, 150, −25, 3\)\/256/,
    );
    const weights = await output.locator('table tbody tr td:nth-child(2)').allTextContents();
    expect(weights).toEqual(['3/256', '−25/256', '150/256', '150/256', '−25/256', '3/256']);
    const text = await output.textContent();
    expect(text).toMatch(/−2 \(t = −2\), ghost of 2/);
    expect(text).toMatch(/reflection of frame 1 through frame 0/);
    expect(Number(await output.getAttribute('data-difference'))).toBeLessThan(1e-12);
  }, 120_000);

  it('steps through the B-spline: old frames moved by (1, 6, 1)/8, new ones at (1, 1)/2', async () => {
    await chooseScheme(page, 'B-spline', 'b-spline');
    const output = page.locator('#step-through .step-output');
    await showFrame(page, 16);
    expect(await output.getAttribute('data-kind')).toBe('moved');
    const miss = await page.evaluate(() => window.app.keyframeDistances.misses[1]);
    expect(await output.textContent()).toContain(
      `is not keyframe 2 (it is ${miss.distance.toFixed(3)} away from it and turned by ${((miss.angle * 180) / Math.PI).toFixed(1)}°`,
    );
    expect(await output.locator('tbody td:nth-child(2)').allTextContents()).toEqual(['1/8', '6/8', '1/8']); // prettier-ignore
    expect(Number(await output.getAttribute('data-difference'))).toBeLessThan(1e-12);
    await showFrame(page, 17);
    expect(await output.getAttribute('data-kind')).toBe('inserted');
    expect(await output.textContent()).toMatch(/odd rule \(1, 1\)\/2/);
    expect(await output.locator('tbody td:nth-child(2)').allTextContents()).toEqual(['1/2', '1/2']);
    await page.getByLabel('Frame number').fill('0');
    await page.getByLabel('Frame number').press('Enter');
    await poll(() => output.textContent()).toMatch(/It is keyframe 1, at an open end/);
    expect(consoleErrors).toEqual([]);
  }, 120_000);
});
