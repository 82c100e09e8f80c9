// Lighthouse 12.2.3's mobile audit (its defaults: a mid-range phone, simulated 4× CPU and slow
// 4G) of the built page beside a bare p5 WEBGL page (bench/bare with ?loop: p5.js, one turning
// box, a heading), both served gzipped from a sub-folder of 127.0.0.1 with no cache headers,
// as a course site serves them, the two alternating, each run in a fresh Chromium. Lighthouse
// simulates from each run's own trace, so single runs scatter widely here: the figures are
// medians over the runs, and only the ratios of one run mean anything.
// Printed for each page: the performance score, total blocking time, largest contentful paint,
// time to interactive, bytes transferred, and the requests for KaTeX's JavaScript (the
// write-up's formulas are typeset at build; none should be among the load's requests).
// Usage: node bench/lighthouse.js [--no-build] [--runs N] [--dir DIR]
// (DIR: another build of the page to measure instead of dist/, e.g. one of an older commit)
import { rm } from 'node:fs/promises';
import * as chromeLauncher from 'chrome-launcher';
import lighthouse from 'lighthouse';
import { build } from 'vite';
import { buildBarePage } from './barePage.js';
import { recordFigures } from './record.js';
import { CHROMIUM_FLAGS } from '../tests/e2e/browser.js';
import { startStaticServer } from '../tests/e2e/static-server.js';

const runsArg = process.argv.indexOf('--runs');
const RUNS = runsArg > 0 ? Number(process.argv[runsArg + 1]) : 3;
const dirArg = process.argv.indexOf('--dir');
const DIST = dirArg > 0 ? process.argv[dirArg + 1] : 'dist';

/** Chromium's flags here (tests/e2e/browser.js): as root, offline, WebGL in SwiftShader. */
const FLAGS = ['--headless=new', ...CHROMIUM_FLAGS];

/**
 * @typedef {{ score: number, tbt: number, lcp: number, tti: number, bytes: number,
 *   katex: string[] }} Audit
 */

/**
 * One Lighthouse mobile performance audit of `url` in a fresh Chromium.
 * @param {string} url
 * @returns {Promise<Audit>}
 */
async function audit(url) {
  const chrome = await chromeLauncher.launch({
    chromePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    chromeFlags: FLAGS,
  });
  try {
    const result = await lighthouse(url, {
      port: chrome.port,
      output: 'json',
      logLevel: 'error',
      onlyCategories: ['performance'],
    });
    if (!result) throw new Error(`Lighthouse gave no result for ${url}`);
    const { lhr } = result;
    if (lhr.runtimeError) throw new Error(`Lighthouse: ${lhr.runtimeError.message}`);
    const value = (/** @type {string} */ id) => {
      const v = lhr.audits[id]?.numericValue;
      if (typeof v !== 'number') throw new Error(`Lighthouse measured no ${id} for ${url}`);
      return v;
    };
    /** @type {{ url: string }[]} */
    const requests = /** @type {any} */ (lhr.audits['network-requests']?.details)?.items ?? [];
    return {
      score: Math.round((lhr.categories.performance.score ?? 0) * 100),
      tbt: value('total-blocking-time'),
      lcp: value('largest-contentful-paint'),
      tti: value('interactive'),
      bytes: value('total-byte-weight'),
      katex: requests.map((r) => r.url).filter((u) => /katex[^/]*\.js/i.test(u)),
    };
  } finally {
    await chrome.kill();
  }
}

/** @param {number[]} values */
function median(values) {
  const s = [...values].sort((a, b) => a - b);
  const mid = s.length >> 1;
  return s.length % 2 ? s[mid] : (s[mid - 1] + s[mid]) / 2;
}

if (!process.argv.includes('--no-build') && dirArg < 0) await build({ logLevel: 'warn' });
const bareDir = await buildBarePage();
const page = await startStaticServer(DIST, { prefix: '/course/pose-interpolation/', gzip: true });
const bare = await startStaticServer(bareDir, { prefix: '/course/bare/', gzip: true });

/** @type {{ page: Audit[], bare: Audit[] }} */
const audits = { page: [], bare: [] };
try {
  for (let run = 0; run < RUNS; run++) {
    // Alternating, and in both orders, so neither page always runs on a warmer machine.
    const order = run % 2 ? ['page', 'bare'] : ['bare', 'page'];
    for (const which of order) {
      const url = which === 'page' ? page.url : `${bare.url}?loop`;
      const a = await audit(url);
      audits[/** @type {'page' | 'bare'} */ (which)].push(a);
      console.log(
        `run ${run + 1} ${which.padEnd(4)}: score ${a.score}, TBT ${a.tbt.toFixed(0)} ms, ` +
          `LCP ${(a.lcp / 1000).toFixed(2)} s, TTI ${(a.tti / 1000).toFixed(2)} s, ` +
          `${(a.bytes / 1000).toFixed(0)} kB`,
      );
    }
  }
} finally {
  await page.close();
  await bare.close();
  await rm(bareDir, { recursive: true, force: true });
}

/** @param {Audit[]} list @param {keyof Omit<Audit, 'katex'>} key */
const med = (list, key) => median(list.map((a) => a[key]));
/** @param {keyof Omit<Audit, 'katex'>} key */
const pair = (key, scale = 1) => /** @type {[number, number]} */ ([med(audits.page, key) / scale, med(audits.bare, key) / scale]); // prettier-ignore
const rows = /** @type {const} */ ([
  ['performance score', 'score', (/** @type {number} */ v) => v.toFixed(0)],
  ['total blocking time', 'tbt', (/** @type {number} */ v) => `${v.toFixed(0)} ms`],
  ['largest contentful paint', 'lcp', (/** @type {number} */ v) => `${(v / 1000).toFixed(2)} s`],
  ['time to interactive', 'tti', (/** @type {number} */ v) => `${(v / 1000).toFixed(2)} s`],
  ['bytes transferred', 'bytes', (/** @type {number} */ v) => `${(v / 1000).toFixed(0)} kB`],
]);
console.log(
  `\nLighthouse 12.2.3 mobile audit, medians of ${RUNS} (${DIST} beside the bare p5 page):`,
);
console.log(`${''.padEnd(26)}${'bare p5'.padStart(12)}${'the page'.padStart(12)}   page / bare`);
for (const [label, key, show] of rows) {
  const b = med(audits.bare, key);
  const p = med(audits.page, key);
  console.log(
    `${label.padEnd(26)}${show(b).padStart(12)}${show(p).padStart(12)}   ${(p / b).toFixed(2)}×`,
  );
}
const katex = [...new Set(audits.page.flatMap((a) => a.katex))];
console.log(
  `KaTeX JavaScript among the page's requests: ${katex.length ? katex.join(', ') : 'none'}`,
);
console.log('Goals: TBT ≤ 1.2× the bare page, score ≥ the bare page, no KaTeX JavaScript.');
// Another build's figures (--dir) are a comparison, not the record of this commit.
if (dirArg < 0) {
  await recordFigures('lighthouse', {
    score: pair('score'),
    tbt: pair('tbt'),
    lcp: pair('lcp'),
    tti: pair('tti'),
    bytes: pair('bytes', 1000),
    katexRequests: katex.length,
  });
}
