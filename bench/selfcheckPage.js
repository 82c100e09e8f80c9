// node bench/selfcheckPage.js [--no-build] [--runs N]: the self-check on the built page in
// Chromium, as a student meets it, from the click to the answer in the status line: "Run
// checks" (the conversion checks and the three subdivide functions' checks) and "Animate with
// my functions" at 32 keyframes × 8 levels (7,937 frames: the linear and 4-point paths on the
// student's conversions, and each of their three subdivide functions applied 8 times), on the
// careful solution of the tests. Each is measured beside the cold path in the same run (the
// page opened with ?self-check=cold: a supervisor and a worker started for every run, as the
// self-check did before it kept them warm), the two pages alternating. Prints the medians and
// ranges of the runs after the first, and each page's first run.
import { build } from 'vite';
import { helixKeyframes } from './helix.js';
import { launchBrowser, contextOptions } from '../tests/e2e/browser.js';
import { startStaticServer } from '../tests/e2e/static-server.js';
import { ALL_CORRECT } from '../tests/selfcheck/subdivideStudents.js';
import { recordFigures } from './record.js';

const runsArg = process.argv.indexOf('--runs');
const RUNS = runsArg >= 0 ? Number(process.argv[runsArg + 1]) : 6;

if (!process.argv.includes('--no-build')) await build({ logLevel: 'warn' });
const site = await startStaticServer('dist');
const browser = await launchBrowser();

/** Opens the page (with `query`), pastes the careful solution and sets 32 keyframes × 8 levels. */
async function openPanel(query) {
  const context = await browser.newContext(contextOptions());
  const page = await context.newPage();
  page.setDefaultTimeout(120_000);
  await page.goto(`${site.url}${query}`, { timeout: 120_000 });
  await page.waitForFunction(() => window.app?.canvas, null, { timeout: 120_000 });
  await page.getByRole('button', { name: 'Run checks' }).waitFor();
  await page.getByLabel('Your phiToR and RTophi').fill(ALL_CORRECT);
  await page.evaluate(
    ({ list }) => {
      window.app.setKeyframes(list);
      window.app.setLevels(8);
      window.app.pause();
    },
    { list: helixKeyframes(32) },
  );
  return { context, page };
}

/**
 * Clicks `button` and resolves to the ms until the status line is no longer busy, with its text.
 * @param {import('playwright-core').Page} page
 * @param {string} button
 */
function clickToAnswer(page, button) {
  return page.evaluate(
    (name) =>
      new Promise((resolve) => {
        const status = document.querySelector('#self-check [role="status"]');
        const target = [...document.querySelectorAll('#self-check button')].find(
          (b) => b.textContent === name,
        );
        let t0 = 0;
        const observer = new MutationObserver(() => {
          if (status.dataset.kind === 'busy') return;
          observer.disconnect();
          resolve({ ms: performance.now() - t0, text: status.textContent });
        });
        observer.observe(status, { attributes: true, childList: true, subtree: true });
        t0 = performance.now();
        target.click();
      }),
    button,
  );
}

const pages = { cold: await openPanel('?self-check=cold'), warm: await openPanel('') };
const ACTIONS = { check: 'Run checks', animate: 'Animate with my functions' };
/** @type {Record<string, Record<string, number[]>>} */
const times = { cold: { check: [], animate: [] }, warm: { check: [], animate: [] } };
for (let run = 0; run < RUNS; run++) {
  for (const mode of ['cold', 'warm']) {
    for (const [action, button] of Object.entries(ACTIONS)) {
      const { ms, text } = await clickToAnswer(pages[mode].page, button);
      const expected = action === 'check' ? /^All 8 checks pass/ : /is drawn in teal/;
      if (!expected.test(text)) throw new Error(`${mode} ${action}: "${text}"`);
      times[mode][action].push(ms);
    }
  }
}

const median = (list) => [...list].sort((a, b) => a - b)[Math.floor(list.length / 2)];
const range = (list) => `${Math.round(Math.min(...list))}–${Math.round(Math.max(...list))}`;
console.log(
  `\nself-check on the built page, click to answer (ms; ${RUNS} runs each, the pages alternating; median and range of runs 2–${RUNS})\n`,
);
console.table(
  Object.entries(ACTIONS).map(([action, button]) => ({
    action: action === 'check' ? `${button} (conversions + 3 subdivides)` : `${button}, 32 × 8`,
    'cold (before)': `${Math.round(median(times.cold[action].slice(1)))} (${range(times.cold[action].slice(1))})`, // prettier-ignore
    'cold first': Math.round(times.cold[action][0]),
    'warm (after)': `${Math.round(median(times.warm[action].slice(1)))} (${range(times.warm[action].slice(1))})`, // prettier-ignore
    'warm first': Math.round(times.warm[action][0]),
  })),
);
await Promise.all(Object.values(pages).map(({ context }) => context.close()));
await browser.close();
await site.close();
const later = (/** @type {number[]} */ list) => median(list.slice(1));
await recordFigures('selfcheckPage', {
  check: [later(times.warm.check), later(times.cold.check)],
  animate: [later(times.warm.animate), later(times.cold.animate)],
  'check.first': [times.warm.check[0], times.cold.check[0]],
  'animate.first': [times.warm.animate[0], times.cold.animate[0]],
});
