// The class page in Chromium, used as a person would: saving and sharing, bad links and files,
// the live direct-R figures, the plots, the φ-ball, the step-through, the invariance control,
// exports, present mode, the theme, accessibility, and the built page from a sub-folder.
import { cp, mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, afterEach, beforeAll, describe, expect, inject, it } from 'vitest';
import { contextOptions, launchBrowser, renderAllSections } from './browser.js';
import { nextFrames } from './sketchHelpers.js';
import { startStaticServer } from './static-server.js';
import { axeOn } from './axe.js';
import { fmt } from '../../src/ui/dom.js';
import { fillTemplate, MATRIX } from '../../src/ui/page/texTemplates.js';

/** Column-major rotation about z by `a` radians. */
const rotZ = (a) => [Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a), 0, 0, 0, 1];
/** Column-major rotation about x by `a` radians. */
const rotX = (a) => [1, 0, 0, 0, Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a)];

/** A setup unlike the default, to tell restored state from a fresh page. */
const CUSTOM_KEYFRAMES = [
  { position: [-2, 0, 0], rotation: rotZ(0.3) },
  { position: [0, 1.5, 0.5], rotation: rotX(2.5) },
  { position: [2, -0.5, 0], rotation: rotZ(-2.8) },
];

/** Records Content-Security-Policy violations from the first script on. */
async function watchCsp(context) {
  await context.addInitScript(() => {
    window.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      window.__cspViolations.push(`${e.violatedDirective} ${e.blockedURI}`),
    );
  });
}

/**
 * Counts the browser number formatters the page makes (window.__numberFormats): the first in a
 * page costs 84–96 ms of one task at 4× CPU, so the page makes none (src/ui/numbers.js).
 */
async function countNumberFormats(context) {
  await context.addInitScript(() => {
    window.__numberFormats = 0;
    const made = () => window.__numberFormats++;
    Intl.NumberFormat = new Proxy(Intl.NumberFormat, {
      construct: (target, args) => (made(), Reflect.construct(target, args)),
      apply: (target, self, args) => (made(), Reflect.apply(target, self, args)),
    });
    const toLocale = Number.prototype.toLocaleString;
    Number.prototype.toLocaleString = function (...args) {
      made();
      return toLocale.apply(this, args);
    };
  });
}

/** Contexts opened by the current test, closed after it even when it fails. */
const openContexts = new Set();

/**
 * Opens `url` in a new context, as tests/e2e/browser.js does but with room for a busy
 * machine; records console errors, failed responses, CSP violations (window.__cspViolations)
 * and requests off the page's origin (aborted). Waits until the sketch and write-up are up.
 */
async function open(browser, url = inject('baseURL'), { colorScheme = 'light' } = {}) {
  const context = await browser.newContext(contextOptions({ colorScheme }));
  openContexts.add(context);
  context.setDefaultTimeout(90_000);
  context.setDefaultNavigationTimeout(90_000);
  await watchCsp(context);
  await countNumberFormats(context);
  const origin = new URL(url).origin;
  const consoleErrors = [];
  const externalRequests = [];
  const failedRequests = [];
  await context.route('**/*', (route) => {
    const target = route.request().url();
    if (target.startsWith(origin) || /^(data|blob):/.test(target)) return route.continue();
    externalRequests.push(target);
    return route.abort();
  });
  const page = await context.newPage();
  page.on('console', (m) => m.type() === 'error' && consoleErrors.push(m.text()));
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  page.on('response', (r) => r.status() >= 400 && failedRequests.push(`${r.status()} ${r.url()}`));
  await page.goto(url);
  await ready(page);
  return { context, page, consoleErrors, externalRequests, failedRequests };
}

async function ready(page) {
  await page.waitForFunction(() => window.app?.canvas && document.querySelector('#rodrigues'));
  await page.waitForFunction(() => Number(document.getElementById('writeup').dataset.updated) > 0);
  // The tests read figures wherever the page is scrolled (writeup.e2e.js checks that a far
  // section's figures wait for the reader).
  await renderAllSections(page);
}

/** The plots are a chunk of their own, built when they near the viewport or at idle time. */
async function plotsReady(page) {
  await page.waitForFunction(() => document.getElementById('plots-slot')?.dataset.loaded);
}

/** The scheme radio button named `name` among the sketch's controls. */
const schemeRadio = (page, name) =>
  page.getByRole('group', { name: 'Sketch controls' }).getByRole('radio', { name, exact: true });

/** Applies the custom setup through the controls and the console handle. */
async function applyCustomSetup(page) {
  await page.evaluate((k) => window.app.setKeyframes(k), CUSTOM_KEYFRAMES);
  await schemeRadio(page, 'SLERP').check();
  await page.evaluate(() => window.app.setLevels(3));
}

const setupOf = (page) =>
  page.evaluate(() => ({
    keyframes: window.app.keyframes.map((k) => ({
      position: Array.from(k.position),
      rotation: Array.from(k.rotation),
    })),
    scheme: window.app.scheme,
    levels: window.app.levels,
  }));

/** How many refreshes of the live figures have completed (#writeup[data-updated]). */
const updatedCount = (page) =>
  page.evaluate(() => Number(document.getElementById('writeup').dataset.updated));

/** expect.poll with room for a busy machine (Vitest's default waits only 1 s). */
const poll = (fn, options = {}) => expect.poll(fn, { timeout: 20_000, ...options });

/** The text of the page's error line. */
const errorText = (page) => page.locator('#page-status .status-error').textContent();

/** base64url of UTF-8 text, as the page writes links. */
const b64 = (text) => Buffer.from(text, 'utf8').toString('base64url');

const stateText = (state, version = 1) =>
  JSON.stringify({ format: 'pose-interpolation/state', version, state });

const keyframesText = (keyframes, version = 1) =>
  JSON.stringify({ format: 'pose-interpolation/keyframes', version, keyframes });

/** Counts the pixels of a canvas that anything was drawn on (alpha above 0). */
const inkOf = (page, selector) =>
  page.evaluate((sel) => {
    const c = document.querySelector(sel);
    const copy = document.createElement('canvas');
    copy.width = c.width;
    copy.height = c.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(c, 0, 0);
    const data = ctx.getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i + 3] > 0) ink++;
    return ink;
  }, selector);

const canvasHash = (page, selector) =>
  page.evaluate((sel) => document.querySelector(sel).toDataURL().length, selector);

describe('the class page', () => {
  let browser;
  let shared = null;
  beforeAll(async () => {
    browser = await launchBrowser();
  });
  afterAll(async () => {
    await shared?.context.close();
    await browser?.close();
  });

  /**
   * One page for the tests that change the setup, reload the page or open a link in it,
   * opened by the first of them; each later one starts from the default setup again, paused
   * at t = 0 (as the page loads for a system that asks for reduced motion), once the live
   * views have refreshed. Tests that need an empty storage or a fresh context open their own.
   */
  async function sharedPage() {
    if (!shared) {
      shared = await open(browser);
      openContexts.delete(shared.context);
      shared.initial = await shared.page.evaluate(() => window.app.getSnapshot());
      return shared;
    }
    const before = await updatedCount(shared.page);
    await shared.page.evaluate((snapshot) => {
      window.app.loadSnapshot(snapshot);
      window.app.select(0);
      window.app.pause();
      window.app.setTime(0);
    }, shared.initial);
    await poll(() => updatedCount(shared.page)).toBeGreaterThan(before);
    return shared;
  }
  afterEach(async () => {
    for (const context of openContexts) await context.close().catch(() => {});
    openContexts.clear();
  }, 120_000);

  it('typesets the write-up with KaTeX under the CSP, with no error and no outside request', async () => {
    // The first test to ask for the shared page: it is fresh, as open() gives it.
    const { page, consoleErrors, externalRequests, failedRequests } = await sharedPage();
    for (const id of [
      'problem',
      'rodrigues',
      'subdivision',
      'direct-r',
      'strange-movements',
      'smoothness',
    ]) {
      expect(await page.locator(`#${id} h2`).count(), id).toBe(1);
    }
    // At least the 212 formulas of the write-up before it was typeset at build time, each with
    // MathML for screen readers.
    const formulas = await page.locator('#writeup .katex').count();
    expect(formulas).toBeGreaterThanOrEqual(212);
    expect(await page.locator('#writeup .katex > .katex-mathml > math').count()).toBe(formulas);
    // The seed's equation numbers are typeset as tags.
    const tags = (await page.locator('#writeup .katex-display .katex-tag').allTextContents()).map(
      (t) => t.replace(/\s/g, ''),
    );
    for (const tag of ['(1,2)', '(3)', '(5)', '(6)', '(6.2)', '(5.8)', '(6.8)']) {
      expect(tags).toContain(tag);
    }
    await page.evaluate(() => document.fonts.ready);
    expect(await page.evaluate(() => document.fonts.check('16px KaTeX_Main'))).toBe(true);
    expect(await page.evaluate(() => window.__cspViolations)).toEqual([]);
    expect(consoleErrors).toEqual([]);
    expect(externalRequests).toEqual([]);
    expect(failedRequests).toEqual([]);
  }, 120_000);

  it("shows the figures' own formulas typeset at build, numbers filled in, with no KaTeX JavaScript requested", async () => {
    const { page, context } = await open(browser);
    const requested = [];
    // open() has loaded the page and built every section; later requests are seen here, and
    // the earlier ones are in the resource timing entries.
    page.on('request', (r) => requested.push(r.url()));
    await page.evaluate(() => window.app.setScheme('direct-r'));
    await page.getByLabel('Frame number').fill('5');
    await page.getByLabel('Frame number').press('Enter');
    const output = page.locator('.step-output');
    await poll(() => output.textContent()).toMatch(/Frame 5 of \d+ .* was inserted by pass/);
    const shown = await page.evaluate(() => {
      const formulas = [...document.querySelectorAll('#writeup .step-output .katex')];
      const last = formulas.at(-1);
      return {
        count: formulas.length,
        html: last?.querySelector('.katex-html')?.textContent ?? '',
        tex: last?.querySelector('annotation')?.textContent ?? '',
        mathml: last?.querySelector('math')?.textContent ?? '',
        R: Array.from(window.app.frames.rotations[5]),
      };
    });
    // The four parents' matrices and the result, each a typeset matrix with its numbers.
    expect(shown.count).toBe(5);
    const entries = shown.R.map((x) => fmt(x, 3));
    expect(shown.tex).toBe(fillTemplate(MATRIX, entries));
    for (const text of [shown.html, shown.mathml]) {
      expect(text).not.toMatch(/777\d{4}|#\d/);
      for (const entry of entries) expect(text).toContain(entry.replace(/^-/, '\u2212'));
    }
    // The columns figure's matrix and its relative turn, also typeset.
    const columns = await page.evaluate(() =>
      [...document.querySelectorAll('#writeup .katex annotation')]
        .map((a) => a.textContent)
        .filter((t) => /^\\mathbf\{R\}(_\{\d+\}| = )/.test(t ?? '')),
    );
    expect(columns.some((t) => t.startsWith('\\mathbf{R} = \\begin{pmatrix}'))).toBe(true);
    const turn = columns
      .map((t) => /^\\mathbf\{R\}_\{(\d+)\}\^\\mathsf\{T\}\\mathbf\{R\}_\{(\d+)\}$/.exec(t ?? ''))
      .find(Boolean);
    expect(turn).toBeTruthy();
    expect(Number(turn?.[2])).toBe(Number(turn?.[1]) + 1);
    const loaded = await page.evaluate(() =>
      performance.getEntriesByType('resource').map((e) => e.name),
    );
    expect([...loaded, ...requested].filter((u) => /katex[^/]*\.js/i.test(u))).toEqual([]);
    await context.close();
  }, 120_000);

  it('keeps every live view in step, with no error, as levels and keyframes change', async () => {
    const { page, consoleErrors } = await sharedPage();
    const updated = () =>
      page.evaluate(() => Number(document.getElementById('writeup').dataset.updated));
    for (const change of [
      () => window.app.setLevels(2),
      () => window.app.setKeyframes(window.app.keyframes.slice(0, 2)),
      () => window.app.setLevels(6),
      () => window.app.setLevels(1),
    ]) {
      const before = await updated();
      await page.evaluate(change);
      await poll(updated).toBeGreaterThan(before);
    }
    expect(await page.locator('#direct-r-figures').getAttribute('data-levels')).toBe('1');
    expect(
      await page.locator('#direct-r-figures dd[data-figure=notRotations]').textContent(),
    ).toMatch(/ of 3$/);
    expect(consoleErrors).toEqual([]);
  }, 120_000);

  it('restores the last setup on reload', async () => {
    const { page } = await sharedPage();
    await applyCustomSetup(page);
    const before = await setupOf(page);
    expect(before.scheme).toBe('slerp');
    await page.reload();
    await ready(page);
    expect(await setupOf(page)).toEqual(before);
  }, 120_000);

  it('restores the saved setup before the write-up arrives, even if it never does', async () => {
    const { page, context } = await open(browser);
    await applyCustomSetup(page);
    const before = await setupOf(page);
    // The page's chunk (the write-up, its status line, the saving session) cannot load.
    await context.route(/\/assets\/page-[^/]*\.js$/, (route) => route.abort());
    await page.reload();
    await page.waitForFunction(() => document.getElementById('writeup').dataset.loadError);
    expect(await page.evaluate(() => window.app.stats.draws)).toBeGreaterThan(0);
    expect(await setupOf(page)).toEqual(before);
    // Saving does not depend on the write-up: an edit made now is there after a reload.
    await page.evaluate(() => window.app.setLevels(2));
    await poll(() =>
      page.evaluate(
        () => JSON.parse(localStorage.getItem('pose-interpolation:state')).state.levels,
      ),
    ).toBe(2);
    await page.reload();
    await page.waitForFunction(() => document.getElementById('writeup').dataset.loadError);
    expect(await page.evaluate(() => window.app.levels)).toBe(2);
    // The status line, which the write-up's toolbar would hold, is shown above the sketch.
    expect(await page.evaluate(() => document.querySelector('#page-status')?.nextElementSibling?.id)).toBe('app'); // prettier-ignore
    await context.close();
  }, 120_000);

  it('opens a copied link with the same setup in a fresh browser context', async () => {
    const { page, context } = await sharedPage();
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await applyCustomSetup(page);
    await page.getByRole('button', { name: 'Copy link' }).click();
    await poll(() => page.locator('#page-status .status-info').textContent()).toMatch(
      /Link copied|in the field/,
    );
    const link = await page.getByRole('textbox', { name: 'Link to this setup' }).inputValue();
    const clipboard = await page.evaluate(() => navigator.clipboard.readText());
    expect(clipboard).toBe(link);
    // The setup rides in the fragment, which the server never sees.
    expect(link).toMatch(/^[^?]*#state=[A-Za-z0-9_-]+$/);
    const before = await setupOf(page);
    await context.clearPermissions();

    const other = await open(browser, link);
    expect(await setupOf(other.page)).toEqual(before);
    expect(await other.page.locator('#page-status .status-info').textContent()).toMatch(
      /Opened the setup shared in the link/,
    );
    // It is shown as a shared setup: the address keeps it, so a reload shows it again, until
    // the user keeps it or goes back to their own (tests/e2e/savedwork.e2e.js).
    expect(await other.page.locator('#shared-banner').isVisible()).toBe(true);
    expect(other.page.url()).toContain('state=');
    await other.context.close();
  }, 120_000);

  // Every kind of bad link is refused in tests/ui/sharing/session.test.js; here one of each
  // layer (the encoding, the content, the limits) goes through a real page load.
  it('refuses a bad link on load with a message and keeps the setup', async () => {
    const { page } = await sharedPage();
    await applyCustomSetup(page);
    const before = await setupOf(page);
    const base = inject('baseURL');
    const good = { keyframes: CUSTOM_KEYFRAMES, scheme: 'linear', levels: 2 };
    const tooMany = Array.from({ length: 101 }, (_, i) => ({
      position: [i, 0, 0],
      rotation: rotZ(0),
    }));
    const tampered = {
      ...good,
      keyframes: [
        { ...CUSTOM_KEYFRAMES[0], rotation: rotZ(0).map((x) => 2 * x) },
        CUSTOM_KEYFRAMES[1],
      ],
    };
    const cases = [
      ['not base64', 'abc$def', /damaged/],
      ['tampered matrix', b64(stateText(tampered)), /Keyframe 1: the matrix is not a rotation/],
      ['too many keyframes', b64(stateText({ ...good, keyframes: tooMany })), /keyframes: 101/],
    ];
    for (const [name, code, message] of cases) {
      await page.goto(`${base}?state=${code}`);
      await ready(page);
      expect(await errorText(page), name).toMatch(message);
      expect(await errorText(page), name).toMatch(/Nothing was changed/);
      expect(await setupOf(page), name).toEqual(before);
      expect(new URL(page.url()).search, name).toBe('');
    }
  }, 300_000);

  it('refuses each kind of bad keyframes file with a message and keeps the keyframes', async () => {
    const { page } = await sharedPage();
    await applyCustomSetup(page);
    const before = await setupOf(page);
    const rotation = rotZ(0.5);
    const cases = [
      ['not JSON', '{ "format": ', /not valid JSON/],
      [
        'a bare list',
        JSON.stringify(CUSTOM_KEYFRAMES),
        /is not a pose-interpolation\/keyframes object/,
      ],
      [
        'wrong shape',
        keyframesText([
          { position: [0, 0, 0], rotation: rotation.slice(0, 6) },
          CUSTOM_KEYFRAMES[1],
        ]),
        /Keyframe 1: the rotation must have 9 numbers, not 6/,
      ],
      [
        'NaN written as text',
        keyframesText([{ position: [0, 'NaN', 0], rotation }, CUSTOM_KEYFRAMES[1]]),
        /Keyframe 1: the position, entry 2, is not a number/,
      ],
      [
        'a huge number',
        keyframesText([{ position: [0, 0, 0], rotation }, CUSTOM_KEYFRAMES[1]]).replace(
          '"position":[0,0,0]',
          '"position":[0,1e999,0]',
        ),
        /not a finite number/,
      ],
      [
        'not a rotation',
        keyframesText([
          CUSTOM_KEYFRAMES[0],
          { position: [0, 0, 0], rotation: [1, 0, 0, 0.3, 1, 0, 0, 0, 1] },
        ]),
        /Keyframe 2: the matrix is not a rotation/,
      ],
      [
        'a mirror',
        keyframesText([
          CUSTOM_KEYFRAMES[0],
          { position: [0, 0, 0], rotation: [-1, 0, 0, 0, 1, 0, 0, 0, 1] },
        ]),
        /det R = -1/,
      ],
      [
        'too many keyframes',
        keyframesText(Array.from({ length: 150 }, (_, i) => ({ position: [i, 0, 0], rotation }))),
        /Too many keyframes: 150/,
      ],
      ['one keyframe', keyframesText([CUSTOM_KEYFRAMES[0]]), /At least 2 keyframes/],
      ['old format', keyframesText(CUSTOM_KEYFRAMES, 0), /version 0, an old format/],
    ];
    for (const [name, text, message] of cases) {
      await page.setInputFiles('#import-file', {
        name: `${name}.json`,
        mimeType: 'application/json',
        buffer: Buffer.from(text),
      });
      await poll(() => errorText(page)).toMatch(message);
      expect(await errorText(page), name).toContain(`“${name}.json”`);
      expect(await setupOf(page), name).toEqual(before);
    }
  }, 120_000);

  it('exports the keyframes and imports them back', async () => {
    const { page } = await sharedPage();
    await applyCustomSetup(page);
    const before = await setupOf(page);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Export keyframes' }).click(),
    ]);
    const text = await readFile(await download.path(), 'utf8');
    expect(JSON.parse(text).keyframes).toEqual(before.keyframes);
    await page.evaluate(() => window.app.setKeyframes(window.app.keyframes.slice(0, 2)));
    await page.setInputFiles('#import-file', {
      name: 'mine.json',
      mimeType: 'application/json',
      buffer: Buffer.from(text),
    });
    await poll(() => page.locator('#page-status .status-info').textContent()).toMatch(
      /Loaded 3 keyframes from “mine.json”/,
    );
    expect((await setupOf(page)).keyframes).toEqual(before.keyframes);
  }, 120_000);

  it('exports the dense frames as CSV with one row a frame', async () => {
    const { page } = await sharedPage();
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Export frames (CSV)' }).click(),
    ]);
    const rows = (await readFile(await download.path(), 'utf8')).trim().split('\n');
    const frames = await page.evaluate(() => ({
      count: window.app.frames.rotations.length,
      last: Array.from(window.app.frames.positions.at(-1)),
    }));
    expect(rows).toHaveLength(frames.count + 1);
    expect(rows.at(-1).split(',').slice(2, 5).map(Number)).toEqual(frames.last);
  }, 120_000);

  it('shows direct-R figures that match app.frames when the sketch shows direct-R', async () => {
    const { page } = await sharedPage();
    const figures = () =>
      page.evaluate(() =>
        Object.fromEntries(
          [...document.querySelectorAll('#direct-r-figures dd')].map((d) => [
            d.dataset.figure,
            Number(d.dataset.value),
          ]),
        ),
      );
    // First with the sketch on 4-point: the figures use the store's direct-R frames.
    await schemeRadio(page, '4-point').check();
    const first = await updatedCount(page);
    await page.evaluate(() => window.app.setLevels(5));
    await poll(() => updatedCount(page)).toBeGreaterThan(first);
    expect(await page.locator('#direct-r-figures').getAttribute('data-levels')).toBe('5');
    const ownPass = await figures();
    const updated = await updatedCount(page);
    await schemeRadio(page, 'Direct R').check();
    await poll(() => page.evaluate(() => window.app.scheme)).toBe('direct-r');
    // The figures must have been refreshed after the change before they are compared.
    await poll(() => updatedCount(page)).toBeGreaterThan(updated);
    const shown = await figures();
    expect(shown).toEqual(ownPass);
    // Figures recomputed here from the frames the sketch draws.
    const fromFrames = await page.evaluate(() => {
      const det = (M) =>
        M[0] * (M[4] * M[8] - M[7] * M[5]) -
        M[3] * (M[1] * M[8] - M[7] * M[2]) +
        M[6] * (M[1] * M[5] - M[4] * M[2]);
      const gram = (M) =>
        [0, 1, 2].flatMap((i) =>
          [0, 1, 2].map(
            (j) => M[i * 3] * M[j * 3] + M[i * 3 + 1] * M[j * 3 + 1] + M[i * 3 + 2] * M[j * 3 + 2],
          ),
        );
      // Eigenvalues of the symmetric 3×3 RᵀR (trigonometric method): squared singular values.
      const eig = (A) => {
        const p1 = A[1] ** 2 + A[2] ** 2 + A[5] ** 2;
        const q = (A[0] + A[4] + A[8]) / 3;
        const p2 = (A[0] - q) ** 2 + (A[4] - q) ** 2 + (A[8] - q) ** 2 + 2 * p1;
        const p = Math.sqrt(p2 / 6);
        if (p < 1e-300) return [q, q, q];
        const B = A.map((a, k) => (a - (k % 4 === 0 ? q : 0)) / p);
        const r = Math.max(-1, Math.min(1, det(B) / 2));
        const phi = Math.acos(r) / 3;
        const e1 = q + 2 * p * Math.cos(phi);
        const e3 = q + 2 * p * Math.cos(phi + (2 * Math.PI) / 3);
        return [e1, 3 * q - e1 - e3, e3];
      };
      let detDeviation = 0;
      let orthogonality = 0;
      let sigmaMin = Infinity;
      let sigmaMax = 0;
      for (const R of window.app.frames.rotations) {
        detDeviation = Math.max(detDeviation, Math.abs(det(R) - 1));
        const G = gram(R);
        orthogonality = Math.max(
          orthogonality,
          Math.sqrt(G.reduce((s, g, k) => s + (g - (k % 4 === 0 ? 1 : 0)) ** 2, 0)),
        );
        const e = eig(G);
        sigmaMax = Math.max(sigmaMax, Math.sqrt(e[0]));
        sigmaMin = Math.min(sigmaMin, Math.sqrt(Math.max(0, e[2])));
      }
      return {
        detDeviation,
        orthogonality,
        sigmaMin,
        sigmaMax,
        count: window.app.frames.rotations.length,
      };
    });
    expect(fromFrames.count).toBe(97);
    for (const key of ['detDeviation', 'orthogonality', 'sigmaMin', 'sigmaMax']) {
      expect(Math.abs(shown[key] - fromFrames[key]), key).toBeLessThan(1e-9);
    }
    expect(shown.detDeviation).toBeGreaterThan(0.01);
    expect(await page.locator('#direct-r-figures').textContent()).toContain(
      shown.sigmaMin.toFixed(4).replace(/\.?0+$/, ''),
    );
  }, 120_000);

  it('draws both plots, moves their cursor with the animation, and redraws for direct-R', async () => {
    const { page } = await sharedPage();
    await plotsReady(page);
    const speedInk = await inkOf(page, '#plot-speed canvas');
    const detInk = await inkOf(page, '#plot-det canvas');
    expect(speedInk).toBeGreaterThan(2000);
    expect(detInk).toBeGreaterThan(2000);
    const before = await canvasHash(page, '#plot-det canvas');
    await schemeRadio(page, 'Direct R').check();
    await poll(() => canvasHash(page, '#plot-det canvas')).not.toBe(before);
    expect(await page.locator('#plot-det figcaption').textContent()).toMatch(/Direct R: largest/);
    const cursor = () =>
      page.locator('#plot-speed .plot-time').evaluate((el) => el.style.transform);
    const positions = new Set();
    for (let k = 0; k < 6; k++) {
      await page.evaluate((t) => window.app.setTime(t), k / 6);
      await nextFrames(page, 2);
      positions.add(await cursor());
    }
    expect(positions.size).toBeGreaterThan(1);
    // The axes' tick labels are the page's own: uPlot made no number formatter for them.
    expect(await page.evaluate(() => window.__numberFormats)).toBe(0);
  }, 120_000);

  it('plots |ω̇| for the scheme clicked and tables which rules stay bounded as L grows', async () => {
    const { page } = await sharedPage();
    const before = await updatedCount(page);
    await schemeRadio(page, '6-point').click();
    await poll(() => updatedCount(page)).toBeGreaterThan(before);
    expect(await page.evaluate(() => window.app.scheme)).toBe('six-point');
    expect(await inkOf(page, '#plot-acceleration canvas')).toBeGreaterThan(2000);
    await poll(() => page.locator('#plot-acceleration figcaption').textContent()).toMatch(
      /^6-point at \d levels: largest \|ω̇\|/,
    );
    const row = (id) => page.locator(`#smoothness-table tr[data-scheme="${id}"]`);
    for (const id of ['six-point', 'log-exp-6', 'b-spline']) {
      await expect.poll(() => row(id).textContent()).toMatch(/bounded/);
    }
    for (const id of ['linear', 'four-point', 'log-exp']) {
      expect(await row(id).textContent()).toMatch(/grows/);
    }
    expect(await row('b-spline').textContent()).toMatch(/missed by up to/);
    expect(await row('six-point').textContent()).toMatch(/hit/);
    const cursor = () =>
      page
        .locator('#plot-acceleration .plot-time')
        .first()
        .evaluate((el) => el.style.transform);
    const positions = new Set();
    for (let k = 0; k < 4; k++) {
      await page.evaluate((t) => window.app.setTime(t), k / 4);
      await nextFrames(page, 2);
      positions.add(await cursor());
    }
    expect(positions.size).toBeGreaterThan(1);
    expect(await page.evaluate(() => window.__numberFormats)).toBe(0);
  }, 120_000);

  it('shows the φ-ball, marks a θ = π crossing, and turns with the arrow keys', async () => {
    const { page } = await sharedPage();
    expect(await inkOf(page, '#phi-ball canvas')).toBeGreaterThan(3000);
    await page.evaluate(
      (k) => window.app.setKeyframes(k),
      [
        { position: [-1, 0, 0], rotation: rotZ((170 * Math.PI) / 180) },
        { position: [1, 0, 0], rotation: rotZ((190 * Math.PI) / 180) },
        { position: [2, 1, 0], rotation: rotZ((200 * Math.PI) / 180) },
      ],
    );
    await schemeRadio(page, 'SLERP').check();
    await poll(() => page.locator('#phi-ball figcaption').textContent()).toMatch(
      /jumps across θ = π/,
    );
    // 170° to 190° about z: φ goes from 170° to −170°, the long way round.
    expect(await page.locator('#keyframe-detours').textContent()).toMatch(
      /long way from keyframe 1 to 2 \(\|Δφ\| = 340° for a turn of 20°\)/,
    );
    const before = await canvasHash(page, '#phi-ball canvas');
    await page.locator('#phi-ball canvas').focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    expect(await canvasHash(page, '#phi-ball canvas')).not.toBe(before);
  }, 120_000);

  it('says where keyframes are nearly a half turn apart and shades that interval in the plots', async () => {
    const { page } = await sharedPage();
    await plotsReady(page);
    await page.getByLabel('Preset', { exact: true }).selectOption({ label: 'Large turns' });
    await schemeRadio(page, 'Log-exp 4-point').check();
    const note = page.locator('#keyframe-detours');
    await poll(() => note.getAttribute('data-half-turns')).toBe('1');
    expect(await note.textContent()).toMatch(
      /Keyframes 2 to 3 \(178\.3°\) are nearly a half turn apart/,
    );
    await poll(() => page.locator('#plot-speed figcaption').textContent()).toMatch(
      /nearly a half turn apart \(shaded, 1 interval\)/,
    );
    // The band over t in [1, 2] of t in [0, 3] tints every pixel of its columns with the warning
    // colour; a column over t = 0.5 has only the curve and the grid.
    const tinted = (t) =>
      page.evaluate((t) => {
        const canvas = document.querySelector('#plot-speed canvas');
        const over = document.querySelector('#plot-speed .u-over').getBoundingClientRect();
        const box = canvas.getBoundingClientRect();
        const scale = canvas.width / box.width;
        const x = Math.round((over.left - box.left + (t / 3) * over.width) * scale);
        const top = Math.round((over.top - box.top) * scale);
        const height = Math.round(over.height * scale);
        const copy = document.createElement('canvas');
        copy.width = canvas.width;
        copy.height = canvas.height;
        const ctx = copy.getContext('2d');
        ctx.drawImage(canvas, 0, 0);
        const data = ctx.getImageData(x, top, 1, height).data;
        let count = 0;
        for (let k = 0; k < data.length; k += 4) {
          if (data[k + 3] > 0 && data[k] > data[k + 2] + 50) count++;
        }
        return { count, height };
      }, t);
    const inside = await tinted(1.5);
    const outside = await tinted(0.5);
    expect(inside.count).toBeGreaterThan(0.8 * inside.height);
    expect(outside.count).toBeLessThan(0.2 * outside.height);
  }, 120_000);

  it('steps through an inserted frame and matches the frame the sketch draws', async () => {
    const { page } = await sharedPage();
    await page.getByLabel('Frame number').fill('5');
    await page.getByLabel('Frame number').press('Enter');
    const output = page.locator('.step-output');
    await poll(() => output.textContent()).toMatch(/Frame 5 of \d+ .* was inserted by pass/);
    expect(Number(await output.getAttribute('data-difference'))).toBeLessThan(1e-12);
    expect(await output.locator('tbody tr').count()).toBe(4);
    expect(await output.textContent()).toContain('9/16');
    await page.getByLabel('Frame number').fill('0');
    await page.getByLabel('Frame number').press('Enter');
    await poll(() => output.textContent()).toMatch(/is keyframe 1/);
    // A refresh of the live views while the reader is typing leaves the typed number alone.
    await page.getByLabel('Frame number').fill('3');
    const before = await updatedCount(page);
    await page.evaluate(() => {
      const [first] = window.app.keyframes;
      window.app.updateKeyframe(0, { position: first.position.map((x) => x + 0.25) });
    });
    await poll(() => updatedCount(page)).toBeGreaterThan(before);
    expect(await page.getByLabel('Frame number').inputValue()).toBe('3');
    await page.getByLabel('Frame number').press('Enter');
    await poll(() => output.textContent()).toMatch(/^Frame 3 of \d+ .* was inserted by pass/);
  }, 120_000);

  it('shows the invariance gap: large for 4-point, rounding for log-exp, with overlays', async () => {
    const { page } = await sharedPage();
    await schemeRadio(page, '4-point').check();
    const summary = page.locator('#invariance-summary');
    await poll(() => summary.textContent()).toMatch(/^4-point: .* differ by up to/);
    await page.getByLabel(/Overlay S\(G·R\)/).check();
    await poll(() => page.evaluate(() => window.app.overlays.map(([id]) => id).sort())).toEqual([
      'invariance-turned-after',
      'invariance-turned-first',
    ]);
    await schemeRadio(page, 'Log-exp 4-point').check();
    await poll(() => summary.textContent()).toMatch(/^Log-exp 4-point: .* agree/);
    expect(Number(await summary.getAttribute('data-entries'))).toBeLessThan(1e-12);
    await page.getByLabel(/Overlay S\(G·R\)/).uncheck();
    expect(await page.evaluate(() => window.app.overlays.length)).toBe(0);
  }, 120_000);

  it('saves a PNG of the sketch that is not blank', async () => {
    const { page } = await sharedPage();
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Save PNG' }).click(),
    ]);
    const bytes = await readFile(await download.path());
    expect(bytes.subarray(1, 4).toString()).toBe('PNG');
    const colours = await page.evaluate(async (b64png) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64png}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const ctx = c.getContext('2d');
      ctx.drawImage(img, 0, 0);
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      const seen = new Set();
      for (let i = 0; i < d.length; i += 4 * 97)
        seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      return seen.size;
    }, bytes.toString('base64'));
    expect(colours).toBeGreaterThan(20);
  }, 120_000);

  it('captures linear and 4-point side by side and restores the scheme', async () => {
    const { page } = await sharedPage();
    await schemeRadio(page, 'SLERP').check();
    await page.getByRole('button', { name: 'Capture linear and 4-point side by side' }).click();
    // Two captures of the software-rendered canvas: slow on a busy machine.
    await poll(() => page.locator('#side-by-side img').count(), { timeout: 60_000 }).toBe(2);
    const alts = await page
      .locator('#side-by-side img')
      .evaluateAll((els) => els.map((e) => e.alt));
    expect(alts[0]).toMatch(/Linear scheme/);
    expect(alts[1]).toMatch(/4-point scheme/);
    expect(await page.evaluate(() => window.app.scheme)).toBe('slerp');
  }, 120_000);

  it('turns present mode on with a toggle button and keeps it on reload', async () => {
    const { page } = await sharedPage();
    const size = () =>
      page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize));
    const normal = await size();
    const toggle = page.getByRole('button', { name: 'Present (large type)' });
    await toggle.click();
    expect(await toggle.getAttribute('aria-pressed')).toBe('true');
    expect(await size()).toBeGreaterThan(normal * 1.3);
    await page.reload();
    await ready(page);
    expect(await size()).toBeGreaterThan(normal * 1.3);
    // The shared page goes back to normal type for the tests after this one.
    await toggle.click();
    expect(await toggle.getAttribute('aria-pressed')).toBe('false');
    expect(await size()).toBe(normal);
  }, 120_000);

  it('follows a dark system theme', async () => {
    const { page } = await sharedPage();
    await page.emulateMedia({ colorScheme: 'dark' });
    try {
      const bg = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
      const [r, g, b] = bg.match(/\d+/g).map(Number);
      expect(r + g + b).toBeLessThan(150);
    } finally {
      await page.emulateMedia({ colorScheme: 'light' });
    }
  }, 120_000);

  it('has no serious or critical accessibility violations (axe-core)', async () => {
    const { page } = await sharedPage();
    // Sections far from the viewport are not rendered (content-visibility: auto), and axe
    // cannot read the colours of what is not rendered: render every section for the check.
    const renderAll = await page.addStyleTag({
      content: '.writeup-section { content-visibility: visible !important; }',
    });
    try {
      for (const colorScheme of ['light', 'dark']) {
        await page.emulateMedia({ colorScheme });
        // Every rule in the light theme; the dark theme changes only colours, so its pass runs
        // the rules that read colours.
        const axe = axeOn(page);
        if (colorScheme === 'dark') axe.withRules(['color-contrast', 'link-in-text-block']);
        const results = await axe.analyze();
        const bad = results.violations
          .filter((v) => v.impact === 'serious' || v.impact === 'critical')
          .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
        expect(bad, colorScheme).toEqual([]);
      }
    } finally {
      await renderAll.evaluate((style) => style.remove());
      await page.emulateMedia({ colorScheme: 'light' });
    }
  }, 300_000);

  it('works from a sub-folder of a plain static server with no outside request', async () => {
    const root = await mkdtemp(join(tmpdir(), 'pose-site-'));
    await cp('dist', join(root, 'class', 'pose'), { recursive: true });
    const server = await startStaticServer(root);
    try {
      const url = `${server.url}class/pose/`;
      const { page, consoleErrors, externalRequests, failedRequests } = await open(browser, url);
      await page.evaluate(() => document.fonts.ready);
      expect(await page.evaluate(() => document.fonts.check('16px KaTeX_Main'))).toBe(true);
      await plotsReady(page);
      expect(await inkOf(page, '#plot-speed canvas')).toBeGreaterThan(2000);
      expect(failedRequests).toEqual([]);
      expect(consoleErrors).toEqual([]);
      expect(externalRequests).toEqual([]);
    } finally {
      await server.close();
      await rm(root, { recursive: true, force: true });
    }
  }, 120_000);
});
