// The write-up's own figures in Chromium, used as a person would: the slider of the glued
// ball, the G·R / R·G toggle, the pair of keyframes of the geodesic figure, the angular
// velocity figure, the shaded long way on the speed plot, the "Show it" button, and the
// figures computed when the page is built, the sections rendered only near the viewport. One page, shared by the tests in order.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { nearPiExperiments } from '../../src/ui/page/facts/nearPiSets.js';
import { launchBrowser, openPage } from './browser.js';

/** expect.poll with room for a busy machine. */
const poll = (fn) => expect.poll(fn, { timeout: 30_000 });

/** A cheap fingerprint of a canvas's pixels. */
const canvasHash = (page, selector) =>
  page.evaluate((sel) => document.querySelector(sel).toDataURL().length, selector);

const schemeRadio = (page, name) =>
  page.getByRole('group', { name: 'Sketch controls' }).getByRole('radio', { name, exact: true });

const updated = (page) =>
  page.evaluate(() => Number(document.getElementById('writeup').dataset.updated ?? 0));

/**
 * Whether the browser renders the contents of section `id` (content-visibility: auto;
 * checkVisibility says whether it skips them, the heading one of them).
 */
const rendered = (page, id) =>
  page.evaluate(
    (sel) =>
      document
        .getElementById(sel)
        .firstElementChild.checkVisibility({ contentVisibilityAuto: true }),
    id,
  );

/** The form fields of section `id` in the page, and the stand-ins of those kept out of it. */
const fields = (page, id) =>
  page.evaluate((sel) => {
    const section = document.getElementById(sel);
    return {
      fields: section.querySelectorAll('input, select, textarea').length,
      standIns: section.querySelectorAll('.field-stand-in').length,
    };
  }, id);

/**
 * Scrolls to the top and waits until the browser skips section `id` and the page has heard so
 * (the event comes with a frame).
 */
async function scrollToTopUntilSkipped(page, id) {
  await page.evaluate(() => window.scrollTo(0, 0));
  await poll(() => rendered(page, id)).toBe(false);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 50))))); // prettier-ignore
}

describe('the write-up’s figures', () => {
  let browser;
  let page;
  let consoleErrors;
  beforeAll(async () => {
    browser = await launchBrowser();
    ({ page, consoleErrors } = await openPage(browser, inject('baseURL')));
    page.setDefaultTimeout(90_000);
    await page.waitForFunction(() => window.app?.canvas && document.querySelector('#problem'));
    await page.waitForFunction(
      () => Number(document.getElementById('writeup').dataset.updated) > 0,
    );
  }, 180_000);
  afterAll(() => browser?.close());

  it('keeps a far section’s form fields out of the page, behind stand-ins', async () => {
    // (First: five quiet seconds after the first refresh, the catch-up puts them back.)
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
    expect(await rendered(page, 'strange-movements')).toBe(false);
    // A field that goes into the page has Chromium lay out the skipped section it is in.
    const far = await fields(page, 'strange-movements');
    expect(far.fields).toBe(0);
    expect(far.standIns).toBeGreaterThanOrEqual(4);
    // The sections near the top at load went in with theirs.
    expect(await fields(page, 'problem')).toEqual({ fields: expect.any(Number), standIns: 0 });
    expect((await fields(page, 'problem')).fields).toBeGreaterThanOrEqual(5);
  });

  it('renders a far section only once the reader comes near it, and keeps its real height', async () => {
    const renderedHere = (id) => rendered(page, id);
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
    expect(await renderedHere('smoother')).toBe(false);
    expect(await renderedHere('direct-r')).toBe(false);
    // Its text is in the page all along (find-in-page and screen readers reach it).
    expect(await page.locator('#smoother').textContent()).toMatch(/B-spline/);
    const held = await fields(page, 'smoother');
    expect(held.fields).toBe(0);
    expect(held.standIns).toBeGreaterThan(0);
    await page.locator('#smoother').scrollIntoViewIfNeeded();
    await poll(() => renderedHere('smoother')).toBe(true);
    // Its form fields are back, labelled and shown.
    await poll(() => fields(page, 'smoother')).toEqual({ fields: held.standIns, standIns: 0 });
    const slider = page.locator('#smoother input[type="range"]').first();
    expect(await slider.evaluate((el) => el.labels.length)).toBeGreaterThan(0);
    expect(await slider.isVisible()).toBe(true);
    const height = await page.evaluate(
      () => document.getElementById('smoother').getBoundingClientRect().height,
    );
    expect(height).not.toBe(2000);
    expect(height).toBeGreaterThan(500);
    await page.evaluate(() => window.scrollTo(0, 0));
    await poll(() => renderedHere('smoother')).toBe(false);
    expect(
      await page.evaluate(() => document.getElementById('smoother').getBoundingClientRect().height),
    ).toBe(height);
  });

  it('brings a far section’s figures up to date when the reader comes near, not before', async () => {
    await scrollToTopUntilSkipped(page, 'smoother');
    const plot = page.locator('#plot-acceleration');
    const owed = () => page.evaluate(() => document.getElementById('smoother').hasAttribute('data-figures-owed')); // prettier-ignore
    const levels = await page.evaluate(() => window.app.levels);
    const next = levels === 3 ? 4 : 3;
    const before = await updated(page);
    await page.evaluate((n) => window.app.setLevels(n), next);
    await poll(() => updated(page)).toBeGreaterThan(before);
    // Far away (the section is skipped), the acceleration plot still shows the old level and
    // its section says it owes it a refresh; the live views at the top follow at once.
    expect(await owed()).toBe(true);
    expect(await plot.getAttribute('data-levels')).not.toBe(String(next));
    await plot.scrollIntoViewIfNeeded();
    await poll(() => plot.getAttribute('data-levels')).toBe(String(next));
    expect(await owed()).toBe(false);
    expect(Number(await plot.getAttribute('data-value'))).toBeGreaterThan(0);
    // Near, it follows each change as it comes.
    const again = await updated(page);
    await page.evaluate((n) => window.app.setLevels(n), levels);
    await poll(() => updated(page)).toBeGreaterThan(again);
    await poll(() => plot.getAttribute('data-levels')).toBe(String(levels));
    await page.evaluate(() => window.scrollTo(0, 0));
  });

  it('brings far figures up to date anyway after five quiet seconds, without the reader coming near', async () => {
    await scrollToTopUntilSkipped(page, 'smoother');
    const plot = page.locator('#plot-acceleration');
    const levels = await page.evaluate(() => window.app.levels);
    const next = levels === 3 ? 4 : 3;
    const before = await updated(page);
    const changed = Date.now();
    await page.evaluate((n) => window.app.setLevels(n), next);
    await poll(() => updated(page)).toBeGreaterThan(before);
    expect(await plot.getAttribute('data-levels')).not.toBe(String(next));
    await poll(() => plot.getAttribute('data-levels')).toBe(String(next));
    // Not before the quiet time (5 s after the last figure pass owed it, the slow one's).
    expect(Date.now() - changed).toBeGreaterThan(5000);
    await poll(() => page.evaluate(() => document.querySelector('[data-figures-owed]'))).toBe(null);
    // The far sections' form fields are back too, one section an idle moment.
    await poll(() => page.evaluate(() => document.querySelectorAll('.field-stand-in').length)).toBe(0); // prettier-ignore
    expect((await fields(page, 'strange-movements')).fields).toBeGreaterThanOrEqual(4);
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
    await page.evaluate((n) => window.app.setLevels(n), levels);
  });

  it('brings every far figure up to date, before printing', async () => {
    await scrollToTopUntilSkipped(page, 'smoother');
    const plot = page.locator('#plot-acceleration');
    const levels = await page.evaluate(() => window.app.levels);
    const next = levels === 3 ? 4 : 3;
    // (The test before left the far figures owed the sketch's level.)
    await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
    expect(await plot.getAttribute('data-levels')).toBe(String(levels));
    const before = await updated(page);
    await page.evaluate((n) => window.app.setLevels(n), next);
    await poll(() => updated(page)).toBeGreaterThan(before);
    expect(await plot.getAttribute('data-levels')).not.toBe(String(next));
    // The browser prints what `beforeprint`'s handlers leave: nothing may wait for a frame.
    const printed = await page.evaluate(() => {
      window.dispatchEvent(new Event('beforeprint'));
      return {
        levels: document.getElementById('plot-acceleration').getAttribute('data-levels'),
        owed: document.querySelectorAll('[data-figures-owed]').length,
      };
    });
    expect(printed).toEqual({ levels: String(next), owed: 0 });
    const back = await updated(page);
    await page.evaluate((n) => window.app.setLevels(n), levels);
    await poll(() => updated(page)).toBeGreaterThan(back);
    await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
    expect(await plot.getAttribute('data-levels')).toBe(String(levels));
  });

  it('shows the figures on random near-π keyframes from the build’s data, far from the reader', async () => {
    // Filled as the notes went into the page, without the reader coming near: nothing is
    // computed in the page.
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
    expect(await rendered(page, 'strange-movements')).toBe(false);
    const { crossings, reDeriving, sets } = nearPiExperiments();
    const note = page.locator('#crossings-note');
    expect(await note.textContent()).toContain(
      `Counted on ${sets} seeded random sets of 4 keyframes`,
    );
    expect(await note.textContent()).toMatch(/the linear rule jumps across θ = π 0 times/);
    expect(Number(await note.getAttribute('data-linear'))).toBe(crossings.linear);
    expect(Number(await note.getAttribute('data-four-point'))).toBe(crossings['four-point']);
    expect(crossings['four-point']).toBeGreaterThan(0);
    const reDerivingNote = page.locator('#re-deriving-note');
    expect(Number(await reDerivingNote.getAttribute('data-linear'))).toBe(reDeriving.linear);
    expect(Number(await reDerivingNote.getAttribute('data-four-point'))).toBe(reDeriving.fourPoint);
    expect(reDeriving.linear).toBeLessThan(1e-9);
    expect(reDeriving.fourPoint).toBeGreaterThan(1);
  });

  it('loads none of the code that computes the facts, with the figures that show them drawn', async () => {
    await page.locator('#crossings-note').scrollIntoViewIfNeeded();
    await page.locator('#rodrigues-table').scrollIntoViewIfNeeded();
    // Every script the page has loaded so far, its chunks included.
    const scripts = await page.evaluate(() =>
      Promise.all(
        performance
          .getEntriesByType('resource')
          .map((e) => e.name)
          .filter((url) => new URL(url).pathname.endsWith('.js'))
          .map(async (url) => ({ url, text: await (await fetch(url)).text() })),
      ),
    );
    expect(scripts.map((s) => s.url).some((url) => /\/page-[\w-]+\.js$/.test(url))).toBe(true);
    // Each module of src/ui/page/facts/ throws messages that begin so.
    expect(scripts.filter((s) => s.text.includes('facts: ')).map((s) => s.url)).toEqual([]);
    await page.evaluate(() => window.scrollTo(0, 0));
  });

  it('shows the whole focus ring of a control at the left edge of a section', async () => {
    // A section clips what it paints (its content-visibility contains paint): the ring of the
    // "Show it" button, flush with the section's left edge, is drawn in its clip margin.
    const button = page.locator('#show-same-axis');
    await button.focus();
    await page.keyboard.press('Shift+Tab');
    await page.keyboard.press('Tab');
    expect(await button.evaluate((b) => b.matches(':focus-visible'))).toBe(true);
    const box = await button.boundingBox();
    const sectionLeft = await page.evaluate(
      () => document.getElementById('subdivision').getBoundingClientRect().left,
    );
    expect(box.x - sectionLeft).toBeLessThan(1);
    // The 5 px left of the button: the ring is 3 px wide, 2 px away from it.
    const strip = await page.screenshot({
      clip: { x: box.x - 5, y: box.y + 4, width: 5, height: box.height - 8 },
    });
    const ring = await button.evaluate(async (b, png) => {
      const img = new Image();
      img.src = `data:image/png;base64,${png}`;
      await img.decode();
      const c = document.createElement('canvas');
      [c.width, c.height] = [img.width, img.height];
      const ctx = c.getContext('2d');
      ctx.drawImage(img, 0, 0);
      const data = ctx.getImageData(0, 0, c.width, c.height).data;
      const [r, g, bl] = getComputedStyle(b).outlineColor.match(/\d+/g).map(Number);
      let n = 0;
      for (let k = 0; k < data.length; k += 4) {
        if (Math.abs(data[k] - r) + Math.abs(data[k + 1] - g) + Math.abs(data[k + 2] - bl) < 60)
          n++;
      }
      return { n, rows: c.height };
    }, strip.toString('base64'));
    expect(ring.n).toBeGreaterThanOrEqual(2 * ring.rows);
    await button.blur();
  });

  it('lands on the target of every in-page link, though far sections were never rendered', async () => {
    // Sections hold an estimated height until rendered: a jump must not land by the estimate.
    const top = (id) =>
      page.evaluate((sel) => document.getElementById(sel).getBoundingClientRect().top, id);
    const contents = page.getByRole('navigation', { name: 'Sections' });
    await contents.getByRole('link', { name: 'Smoother than 4-point' }).click();
    await poll(() => top('smoother')).toBeCloseTo(16, 0); // its scroll-margin-top, 1rem
    await contents.getByRole('link', { name: 'What goes wrong with direct-R' }).click();
    await poll(() => top('direct-r')).toBeCloseTo(16, 0);
    // A link in the text, to a part of section 2 from section 5.
    await page.locator('#strange-movements a[href="#near-pi"]').click();
    await poll(() => top('near-pi')).toBeCloseTo(0, 0);
    await page.evaluate(() => window.scrollTo(0, 0));
  });

  it('quotes figures the page computed: 340° for a 20° turn, 7/16, and the near-π table', async () => {
    const strange = await page.locator('#strange-movements').textContent();
    expect(strange).toMatch(/swings back through 340° instead of turning on by 20°/);
    expect(strange).toMatch(/0°, 170°, 340°, 510°/);
    expect(await page.locator('#subdivision').textContent()).toContain('7/16');
    expect(await page.locator('#near-pi-table tbody tr').count()).toBe(5);
    const tenth = page.locator('#near-pi-table tr[data-delta="1e-10"] td').first();
    expect(Number(await tenth.getAttribute('data-length-error'))).toBeGreaterThan(1e6);
    expect(await page.locator('#subdivide-pseudocode').textContent()).toMatch(/min\(i\+2, n−1\)/);
  });

  it('turns the object past 180° with the slider: φ comes back from the other side', async () => {
    const figure = page.locator('#antipodal-figure');
    const before = await canvasHash(page, '#antipodal-figure canvas');
    await page.getByLabel('Turn about u = (1, 2, 2)/3 by').fill('200');
    await poll(() => figure.getAttribute('data-flipped')).toBe('true');
    expect(Number(await figure.getAttribute('data-theta'))).toBeCloseTo(160, 9);
    expect(await page.locator('#antipodal-caption').textContent()).toMatch(
      /Past 180°, RTophi gives the same rotation as 160° about −u/,
    );
    expect(await page.locator('#antipodal-angle-text').textContent()).toBe('200°');
    expect(await canvasHash(page, '#antipodal-figure canvas')).not.toBe(before);
    await page.getByLabel('Turn about u = (1, 2, 2)/3 by').fill('90');
    await poll(() => figure.getAttribute('data-flipped')).toBe('false');
  });

  it('turns a keyframe about the world’s z or its own z with the G·R / R·G toggle', async () => {
    const figure = page.locator('#columns-figure');
    const matrix = () => page.locator('#columns-matrix').textContent();
    const alone = await matrix();
    await page.getByLabel('G·R: turn about the world’s z').check();
    await poll(() => figure.getAttribute('data-side')).toBe('world');
    expect(await page.locator('#columns-caption').textContent()).toMatch(/heights .* stay/);
    const world = await matrix();
    await page.getByLabel('R·G: turn about the object’s own z').check();
    await poll(() => figure.getAttribute('data-side')).toBe('body');
    const body = await matrix();
    expect(new Set([alone, world, body]).size).toBe(3);
    expect(await page.locator('#columns-caption').textContent()).toMatch(/own z axis/);
  });

  it('shows the straight line in φ as the geodesic from R = I, and not otherwise', async () => {
    const figure = page.locator('#geodesic-figure');
    await page.getByLabel('Between keyframes').selectOption({ label: '1 and 2' });
    await poll(() => figure.getAttribute('data-parallel')).toBe('true');
    expect(Number(await figure.getAttribute('data-largest-angle'))).toBeLessThan(1e-9);
    await page.getByLabel('Between keyframes').selectOption({ label: '2 and 3' });
    await poll(() => figure.getAttribute('data-parallel')).toBe('false');
    expect(Number(await figure.getAttribute('data-largest-angle'))).toBeGreaterThan(1);
    expect(await page.locator('#geodesic-caption').textContent()).toMatch(/not the shortest arc/);
  });

  it('shades the long way on the speed plot for linear, and the ω turn at its keyframes', async () => {
    const before = await updated(page);
    await page.evaluate(() => {
      const rotZ = (d) => {
        const a = (d * Math.PI) / 180;
        return [Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a), 0, 0, 0, 1];
      };
      window.app.setKeyframes([
        { position: [-1, 0, 0], rotation: rotZ(150) },
        { position: [0, 0, 0], rotation: rotZ(170) },
        { position: [1, 0, 0], rotation: rotZ(190) },
      ]);
    });
    await schemeRadio(page, 'Linear').check();
    await poll(() => updated(page)).toBeGreaterThan(before);
    await poll(() => page.locator('#plot-speed figcaption').textContent()).toMatch(
      /shaded: 1 interval where φ takes the long way/,
    );
    // The linear detour turns the object back about −z: ω reverses at keyframe 2.
    await poll(() =>
      page.locator('#velocity-figure').getAttribute('data-largest-turn').then(Number),
    ).toBeCloseTo(180, 6);
    await schemeRadio(page, 'SLERP').check();
    await poll(() => page.locator('#plot-speed figcaption').textContent()).not.toMatch(/shaded/);
    // Every scheme that averages φ takes the long way there, the 6-point one too; the
    // relative-rotation ones do not.
    await schemeRadio(page, '6-point').check();
    await poll(() => page.locator('#plot-speed figcaption').textContent()).toMatch(
      /shaded: 1 interval where φ takes the long way/,
    );
    await schemeRadio(page, 'Log-exp 6-point').check();
    await poll(() => page.locator('#plot-speed figcaption').textContent()).not.toMatch(/shaded/);
    expect(await page.locator('[data-half-turns]').first().textContent()).toMatch(
      /the Linear, 4-point and 6-point schemes, which average φ, swing the object round there; SLERP, Log-exp 4-point, Log-exp 6-point and B-spline do not\./,
    );
  });

  it('while playing, draws only the figures on the screen; the others follow when they come on it, or at the pause', async () => {
    const pixels = () => page.evaluate(() => document.querySelector('#phi-ball canvas').toDataURL()); // prettier-ignore
    const below = () => page.evaluate(() => document.getElementById('phi-ball').getBoundingClientRect().top > innerHeight); // prettier-ignore
    const frameIndex = () => page.evaluate(() => window.app.frameIndex);
    const twoFrames = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))); // prettier-ignore
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.evaluate(() => window.app.setTime(0));
    await twoFrames();
    const still = await pixels();
    // The φ-ball's section is rendered (it is the first), but the ball is below the screen.
    expect(await rendered(page, 'problem')).toBe(true);
    expect(await below()).toBe(true);
    await page.evaluate(() => window.app.play());
    const start = await frameIndex();
    await poll(() => frameIndex()).toBeGreaterThan(start + 2);
    expect(await pixels()).toBe(still);
    // On the screen it follows the animation.
    await page.locator('#phi-ball').scrollIntoViewIfNeeded();
    await poll(() => pixels()).not.toBe(still);
    const seen = await pixels();
    await poll(() => pixels()).not.toBe(seen);
    // Off it again, it stops; the pause gives it the time playback stopped at.
    await page.evaluate(() => window.scrollTo(0, 0));
    await poll(() => below()).toBe(true);
    await twoFrames();
    const left = await pixels();
    const leftAt = await frameIndex();
    await poll(() => frameIndex()).toBeGreaterThan(leftAt + 2);
    expect(await pixels()).toBe(left);
    await page.evaluate(() => window.app.pause());
    await poll(() => pixels()).not.toBe(left);
    const atPause = await pixels();
    // (Set to the time it paused at, the ball is drawn the same.)
    await page.evaluate(() => window.app.setTime(window.app.time));
    await twoFrames();
    expect(await pixels()).toBe(atPause);
  });

  it('loads the “Same axis” preset with 4-point from the Show it button', async () => {
    await page.getByRole('button', { name: 'Show it: load “Same axis” with 4-point' }).click();
    await poll(() => page.evaluate(() => window.app.scheme)).toBe('four-point');
    expect(await page.evaluate(() => window.app.keyframes.length)).toBe(4);
    expect(consoleErrors).toEqual([]);
  });
});
