// The self-check panel in Chromium, used as a student would: paste code into the labelled
// text area, press the buttons, read the rows; and the page around it must not notice.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchBrowser } from './browser.js';
import { openSelfCheck, paste, runChecks } from './selfcheckHelpers.js';
import { nextFrames } from './sketchHelpers.js';
import { CORRECT, ENDLESS, NAIVE, NAIVE_UNGUARDED } from '../selfcheck/students.js';

const CHECK_IDS = [
  'known-values',
  'orthogonality',
  'round-trip',
  'small-angles',
  'near-pi',
  'half-turn',
  'zero-vector',
  'shapes',
];

const open = openSelfCheck;

/** Returns { id: { status, error, hint, link } } from the results table. */
function readRows(page) {
  return page.evaluate(() => {
    const rows = {};
    for (const tr of document.querySelectorAll('#self-check tr[data-check]')) {
      const hint = document.querySelector(`#self-check tr[data-hint-for="${tr.dataset.check}"]`);
      rows[tr.dataset.check] = {
        status: tr.dataset.status,
        shown: tr.querySelector('.check-status').textContent,
        error: tr.querySelector('.check-error').textContent,
        input: tr.querySelector('.check-input').textContent,
        hint: hint?.querySelector('p').textContent ?? null,
        link: hint?.querySelector('a').getAttribute('href') ?? null,
      };
    }
    return rows;
  });
}

// Each test loads the whole page (sketch, write-up, plots) in software WebGL; on a busy
// two-core machine a load alone can take 20 s, so the tests get more than the default minute.
describe('the self-check panel', { timeout: 180_000 }, () => {
  let browser;
  // The tests share one page (every page load costs seconds of software WebGL): each pastes
  // its own code, and the one that reloads the page comes last.
  let shared;
  const sharedPage = async () => (shared ??= await open(browser));
  beforeAll(async () => {
    browser = await launchBrowser();
  });
  afterAll(async () => {
    if (shared) {
      expect(shared.consoleErrors).toEqual([]);
      expect(shared.externalRequests).toEqual([]);
    }
    await browser?.close();
  });

  it('passes every check for a correct implementation, and its 4-point path matches to 1e-9', async () => {
    const { page, consoleErrors, externalRequests } = await sharedPage();
    await paste(page, CORRECT);
    expect(await runChecks(page)).toBe('All 8 checks pass.');
    const rows = await readRows(page);
    expect(Object.keys(rows)).toEqual(CHECK_IDS);
    for (const id of CHECK_IDS) {
      expect(rows[id].status, id).toBe('pass');
      expect(rows[id].shown).toBe('✓ Pass');
      expect(rows[id].hint).toBeNull();
    }

    await page.evaluate(() => window.app.setScheme('four-point'));
    const before = await page.locator('canvas').first().screenshot();
    await page.getByRole('button', { name: 'Animate with my functions' }).click();
    await page.waitForFunction(() => window.app.overlays.some(([id]) => id === 'self-check'));
    const deviation = await page.evaluate(() => {
      const overlay = window.app.overlays.find(([id]) => id === 'self-check')[1];
      const ref = window.app.frames;
      let worst = 0;
      for (let i = 0; i < ref.rotations.length; i++) {
        for (let k = 0; k < 9; k++) {
          worst = Math.max(worst, Math.abs(overlay.frames.rotations[i][k] - ref.rotations[i][k]));
        }
        for (let k = 0; k < 3; k++) {
          worst = Math.max(worst, Math.abs(overlay.frames.positions[i][k] - ref.positions[i][k]));
        }
      }
      return { worst, count: overlay.frames.rotations.length, expected: ref.rotations.length };
    });
    expect(deviation.count).toBe(deviation.expected);
    expect(deviation.worst).toBeLessThan(1e-9);
    const shown = await page.locator('.self-check-deviation').textContent();
    expect(shown).toMatch(/^Largest deviation from the page’s path: Linear \d\.\de-1\d \(frame \d+\), 4-point \d\.\de-1\d \(frame \d+\)\.$/); // prettier-ignore
    const shownDeviation = Number(await page.locator('.self-check-deviation').getAttribute('data-four-point')); // prettier-ignore
    expect(shownDeviation).toBeLessThan(1e-9);
    await nextFrames(page, 3);
    const after = await page.locator('canvas').first().screenshot();
    expect(after.equals(before)).toBe(false);

    expect(await page.getByRole('radio', { name: 'My 4-point path' }).isChecked()).toBe(true);
    await page.getByRole('radio', { name: 'My linear path' }).check();
    const label = () =>
      page.evaluate(() => window.app.overlays.find(([id]) => id === 'self-check')[1].label);
    await expect.poll(label, { timeout: 10_000 }).toBe('Your functions (Linear)');

    await page.getByRole('button', { name: 'Hide my path' }).click();
    expect(await page.evaluate(() => window.app.overlays.some(([id]) => id === 'self-check'))).toBe(false); // prettier-ignore
    expect(consoleErrors).toEqual([]);
    expect(externalRequests).toEqual([]);
  });

  it('computes my path again when the keyframes or the levels change', async () => {
    const { page, consoleErrors } = await sharedPage();
    const start = await page.evaluate(() => window.app.getSnapshot());
    await paste(page, CORRECT);
    await page.getByRole('button', { name: 'Animate with my functions' }).click();
    const overlayCount = () =>
      page.evaluate(
        () => window.app.overlays.find(([id]) => id === 'self-check')?.[1].frames.rotations.length,
      );
    await expect.poll(overlayCount, { timeout: 20_000 }).toBe(await page.evaluate(() => window.app.frames.rotations.length)); // prettier-ignore
    await page.evaluate(() => window.app.setLevels(2));
    const expected = await page.evaluate(() => window.app.frames.rotations.length);
    await expect.poll(overlayCount, { timeout: 20_000 }).toBe(expected);
    await page.evaluate(() => {
      const keyframes = window.app.keyframes;
      keyframes[1].position = keyframes[1].position.map((x) => x + 1);
      window.app.setKeyframes(keyframes);
    });
    const matches = () =>
      page.evaluate(() => {
        const overlay = window.app.overlays.find(([id]) => id === 'self-check')[1].frames;
        const ref = window.app.frames;
        return overlay.positions.every((p, i) => p.every((x, k) => Math.abs(x - ref.positions[i][k]) < 1e-12)); // prettier-ignore
      });
    await expect.poll(matches, { timeout: 20_000 }).toBe(true);
    expect(consoleErrors).toEqual([]);
    // The shared page as it was for the next tests.
    await page.getByRole('button', { name: 'Hide my path' }).click();
    await page.evaluate((snapshot) => window.app.loadSnapshot(snapshot), start);
  });

  it('fails exactly the small-angle, near-π and exactly-π checks of the naive version, with hints', async () => {
    const { page, consoleErrors } = await sharedPage();
    await paste(page, NAIVE);
    expect(await runChecks(page)).toBe('5 of 8 checks pass.');
    const rows = await readRows(page);
    const failed = CHECK_IDS.filter((id) => rows[id].status === 'fail');
    expect(failed).toEqual(['small-angles', 'near-pi', 'half-turn']);
    expect(rows['small-angles'].hint).toMatch(/acos of the trace loses small angles/);
    expect(rows['small-angles'].link).toBe('#rodrigues');
    expect(rows['small-angles'].error).toBe('1.0e0 (relative to θ)');
    expect(rows['small-angles'].input).toMatch(/θ = 1e-(8|10|12) about .*R = \[\[1, /);
    expect(rows['near-pi'].hint).toMatch(/sin θ → 0/);
    expect(rows['near-pi'].link).toBe('#near-pi');
    expect(rows['half-turn'].hint).toMatch(/R − Rᵀ = 0/);
    expect(rows['half-turn'].link).toBe('#near-pi');
    expect(await page.getByRole('link', { name: /Read more/ }).count()).toBe(3);
    expect(consoleErrors).toEqual([]);
  });

  it('stops an endless loop and reports it while the page keeps drawing', async () => {
    const { page, consoleErrors } = await sharedPage();
    await page.evaluate(() => window.app.play());
    await paste(page, ENDLESS);
    // Counts the animation frames the page draws while the run lasts (until the status is
    // no longer "busy"): student code on the main thread would leave this at 0 or 1.
    const watch = page.evaluate(
      () =>
        new Promise((resolve) => {
          const status = document.querySelector('#self-check [role="status"]');
          const t0 = window.app.time;
          let frames = 0;
          let seenBusy = false;
          const tick = () => {
            frames++;
            seenBusy ||= status.dataset.kind === 'busy';
            if (!seenBusy || status.dataset.kind === 'busy') requestAnimationFrame(tick);
            else resolve({ frames, moved: window.app.time !== t0 });
          };
          requestAnimationFrame(tick);
        }),
    );
    const status = await runChecks(page);
    const { frames, moved } = await watch;
    expect(status).toMatch(/^Your code was stopped: phiToR had not returned/);
    const shown = page.locator('#self-check [role="status"]');
    expect(await shown.getAttribute('data-kind')).toBe('timeout');
    expect(frames).toBeGreaterThan(3);
    expect(moved).toBe(true);
    expect(await page.getByRole('button', { name: 'Run checks' }).isEnabled()).toBe(true);
    expect(consoleErrors).toEqual([]);
    await page.evaluate(() => window.app.pause());
  });

  describe('code that reaches for the page or the network', () => {
    let opened;
    let before;
    const pageState = () =>
      opened.page.evaluate(() => ({
        title: document.title,
        keyframes: JSON.stringify(window.app.keyframes),
        sections: [...document.querySelectorAll('section')].map((s) => s.id),
        sketch: Boolean(document.querySelector('canvas')),
        sentinel: localStorage.getItem('test-sentinel'),
      }));
    beforeAll(async () => {
      opened = await sharedPage();
      await opened.page.evaluate(() => localStorage.setItem('test-sentinel', 'kept'));
      before = await pageState();
    });
    afterAll(async () => {
      expect(opened.externalRequests).toEqual([]);
      expect(opened.consoleErrors).toEqual([]);
    });

    const ANIMATED = new Set(['document', 'localStorage', 'fetch', 'import()', 'postMessage']);
    it.each([
      ['document', 'function phiToR(phi) { document.body.textContent = "gone"; return phi; }', /phiToR threw ReferenceError: 'document' is not defined at line 1 Your code runs in a JavaScript engine of its own/], // prettier-ignore
      ['localStorage', 'function phiToR(phi) { localStorage.clear(); return phi; }', /phiToR threw ReferenceError: 'localStorage' is not defined at line 1 Your code runs in a JavaScript engine/], // prettier-ignore
      ['window', 'function phiToR(phi) { window.app.setKeyframes([]); return phi; }', /phiToR threw ReferenceError: 'window' is not defined/], // prettier-ignore
      ['fetch', 'function phiToR(phi) { fetch("https://example.com/?" + phi); return phi; }', /phiToR threw ReferenceError: 'fetch' is not defined/], // prettier-ignore
      ['fetch on the global scope’s prototype', 'function phiToR(phi) { Object.getPrototypeOf(globalThis).fetch.call(globalThis, "https://example.com/"); return phi; }', /phiToR threw TypeError: cannot read property 'call' of undefined at line 1/], // prettier-ignore
      ['navigator', 'function phiToR(phi) { navigator.locks.request("x", () => {}); return phi; }', /phiToR threw ReferenceError: 'navigator' is not defined/], // prettier-ignore
      ['FontFace', 'function phiToR(phi) { new FontFace("x", "url(https://example.com/f.woff2)").load(); return phi; }', /phiToR threw ReferenceError: 'FontFace' is not defined/], // prettier-ignore
      ['XMLHttpRequest', 'function phiToR(phi) { const x = new XMLHttpRequest(); x.open("GET", "https://example.com/"); x.send(); return phi; }', /phiToR threw ReferenceError: 'XMLHttpRequest' is not defined/], // prettier-ignore
      ['WebSocket', 'function phiToR(phi) { new WebSocket("wss://example.com/"); return phi; }', /phiToR threw ReferenceError: 'WebSocket' is not defined/], // prettier-ignore
      ['importScripts', 'function phiToR(phi) { importScripts("https://example.com/a.js"); return phi; }', /phiToR threw ReferenceError: 'importScripts' is not defined/], // prettier-ignore
      ['import()', 'function phiToR(phi) { import("https://example.com/a.js"); return phi; }', /phiToR must return 3 rows of 3 numbers, but row 0 is the number/], // prettier-ignore
      ['Function', 'function phiToR(phi) { (function () {}).constructor("return fetch")()("https://example.com/"); return phi; }', /phiToR threw ReferenceError: 'fetch' is not defined/], // prettier-ignore
      ['postMessage', 'function phiToR(phi) { postMessage({ type: "checks", rows: [] }); return phi; }', /phiToR threw ReferenceError: 'postMessage' is not defined/], // prettier-ignore
      ['top level', 'document.title = "changed";\nfunction phiToR(phi) { return phi; }', /Your code threw while it was being defined: ReferenceError: 'document' is not defined \(line 1\)/], // prettier-ignore
    ])('reports %s as an error and changes nothing on the page', async (name, phiToR, message) => {
      const { page } = opened;
      await paste(page, `${phiToR}\nfunction RTophi(R) { return [0, 0, 0]; }`);
      await runChecks(page);
      expect(await page.locator('#self-check').textContent()).toMatch(message);
      expect(await pageState()).toEqual(before);
      expect(opened.externalRequests).toEqual([]);
      // "Animate" runs the same worker: try it for a few of the cases (each run costs seconds).
      if (!ANIMATED.has(name)) return;
      await page.getByRole('button', { name: 'Animate with my functions' }).click();
      await page.waitForFunction(() =>
        document
          .querySelector('#self-check [role="status"]')
          .textContent.startsWith('Your path could not be drawn'),
      );
      expect(await page.locator('#self-check [role="status"]').textContent()).toMatch(message);
      expect(await page.evaluate(() => window.app.overlays.some(([id]) => id === 'self-check'))).toBe(false); // prettier-ignore
      expect(await pageState()).toEqual(before);
      expect(opened.externalRequests).toEqual([]);
    });
  });

  it('never lets a broken implementation break the page: a NaN path is refused and reported', async () => {
    const { page, consoleErrors } = await sharedPage();
    await paste(page, NAIVE_UNGUARDED.replace('const k = theta', 'const k = NaN * theta'));
    await page.getByRole('button', { name: 'Animate with my functions' }).click();
    await page.waitForFunction(() => document.querySelector('#self-check [role="status"]').dataset.kind === 'error'); // prettier-ignore
    expect(await page.locator('#self-check [role="status"]').textContent()).toMatch(
      /^Your path could not be drawn: RTophi returned phi\[0\] = NaN \(while computing the linear path\)$/,
    );
    expect(await page.evaluate(() => window.app.overlays.length)).toBe(0);
    await page.evaluate(() => window.app.play());
    const t0 = await page.evaluate(() => window.app.time);
    const a = await page.locator('canvas').first().screenshot();
    // The animation goes on: wait until it has moved on and been drawn.
    await page.waitForFunction((t) => Math.abs(window.app.time - t) > 0.01, t0);
    await nextFrames(page, 2);
    const b = await page.locator('canvas').first().screenshot();
    expect(a.equals(b)).toBe(false);
    expect(consoleErrors).toEqual([]);
    await page.evaluate(() => window.app.pause());
  });

  it('names the line of a runtime error in the student’s code', async () => {
    const { page } = await sharedPage();
    await paste(
      page,
      'function phiToR(phi) {\n  const R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];\n  return R[phi.length][0];\n}\nfunction RTophi(R) { return [0, 0, 0]; }',
    );
    await runChecks(page);
    const rows = await readRows(page);
    expect(rows['known-values'].error).toBe(
      'phiToR threw TypeError: cannot read property of undefined at line 3',
    );
  });

  it('keeps the code over a reload, and asks in a dialog before resetting the template', async () => {
    const { page } = await sharedPage();
    const code = `${CORRECT}\n// my own note ${Date.now()}\n`;
    await paste(page, code);
    await page.reload();
    await page.getByRole('button', { name: 'Run checks' }).waitFor();
    expect(await page.getByLabel('Your phiToR and RTophi').inputValue()).toBe(code);

    await page.getByRole('button', { name: 'Reset template' }).click();
    const dialog = page.getByRole('dialog', { name: 'Discard your code?' });
    await dialog.waitFor();
    const status = page.locator('#self-check [role="status"]').first();
    await dialog.getByRole('button', { name: 'Keep my code' }).click();
    await page.waitForFunction(() => !document.querySelector('#self-check-reset-dialog').open);
    await expect.poll(() => status.textContent(), { timeout: 15_000 }).toBe('Your code was kept.');
    expect(await page.getByLabel('Your phiToR and RTophi').inputValue()).toBe(code);

    await page.evaluate(
      () => (document.querySelector('#self-check [role="status"]').textContent = ''),
    );
    await page.getByRole('button', { name: 'Reset template' }).click();
    await dialog.waitFor();
    await page.keyboard.press('Escape');
    await expect.poll(() => status.textContent(), { timeout: 15_000 }).toBe('Your code was kept.');
    expect(await page.getByLabel('Your phiToR and RTophi').inputValue()).toBe(code);

    await page.getByRole('button', { name: 'Reset template' }).click();
    await dialog.getByRole('button', { name: 'Discard and reset' }).click();
    await expect
      .poll(() => status.textContent(), { timeout: 15_000 })
      .toBe('The template is back.');
    const reset = await page.getByLabel('Your phiToR and RTophi').inputValue();
    expect(reset).toMatch(/^\/\/ Complete the two functions of the assignment/);
    await page.reload();
    await page.getByRole('button', { name: 'Run checks' }).waitFor();
    expect(await page.getByLabel('Your phiToR and RTophi').inputValue()).toBe(reset);
  });
});
