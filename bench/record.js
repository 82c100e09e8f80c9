// Writes a benchmark's figures into docs/benchmarks.json, the one record of what the benchmarks
// measured, and renders docs/BENCHMARKS.md from it. Each benchmark's entry holds when and where
// it ran (date, commit, load average, cores, arguments) and its figures, each beside its
// baseline of the same run; a run replaces only its own benchmark's entry. Figures are named in
// bench/figures.js, and a benchmark must write exactly the ones declared there.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { availableParallelism, cpus, loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import { format, resolveConfig } from 'prettier';
import { BENCHMARKS } from './figures.js';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
export const JSON_PATH = `${ROOT}docs/benchmarks.json`;
export const MARKDOWN_PATH = `${ROOT}docs/BENCHMARKS.md`;

/** The load average when the benchmark started (this module is imported at its start). */
const loadAtStart = loadavg();

/**
 * @typedef {{ value: number, baseline?: number }} Measured
 * @typedef {{ date: string, commit: string, args: string[], cores: number, cpu: string,
 *   load: { start: number[], end: number[] }, figures: Record<string, Measured> }} Entry
 */

/** Four significant digits: the benchmarks' scatter is far wider. */
const round = (/** @type {number} */ x) => Number(x.toPrecision(4));

/** The commit the benchmark ran on, with `+changes` when the work tree differed from it. */
function commit() {
  const git = (/** @type {string[]} */ args) =>
    execFileSync('git', args, { cwd: ROOT, encoding: 'utf8' }).trim();
  const changed = git(['status', '--porcelain', '--', '.', ':!docs/benchmarks.json', ':!docs/BENCHMARKS.md']); // prettier-ignore
  return `${git(['rev-parse', '--short', 'HEAD'])}${changed ? '+changes' : ''}`;
}

/** The record so far, or an empty one. */
export function readRecord() {
  if (!existsSync(JSON_PATH)) return {};
  try {
    return JSON.parse(readFileSync(JSON_PATH, 'utf8'));
  } catch (error) {
    throw new Error(`${JSON_PATH} is not valid JSON (${error.message}): fix or delete it`, {
      cause: error,
    });
  }
}

/**
 * Records `figures` ({ name: value } or { name: [value, baseline] }) as benchmark `id`'s entry,
 * replacing its previous one, and renders docs/BENCHMARKS.md.
 * @param {string} id a key of BENCHMARKS
 * @param {Record<string, number | [number, number]>} figures
 */
export async function recordFigures(id, figures) {
  const declared = BENCHMARKS[id];
  if (!declared) throw new Error(`no benchmark "${id}" in bench/figures.js`);
  const names = Object.keys(declared.figures);
  const extra = Object.keys(figures).filter((n) => !names.includes(n));
  const missing = names.filter((n) => !(n in figures));
  if (extra.length || missing.length) {
    throw new Error(`${id}: figures not as declared in bench/figures.js (undeclared: ${extra.join(', ') || 'none'}; missing: ${missing.join(', ') || 'none'})`); // prettier-ignore
  }
  /** @type {Record<string, Measured>} */
  const measured = {};
  for (const name of names) {
    const [value, baseline] = [figures[name]].flat();
    if (!Number.isFinite(value) || (baseline !== undefined && !Number.isFinite(baseline)))
      throw new Error(`${id}.${name}: not a finite number (${figures[name]})`);
    if ((baseline !== undefined) !== ('baseline' in declared.figures[name]))
      throw new Error(`${id}.${name}: a baseline ${baseline === undefined ? 'is declared but not given' : 'is given but not declared'}`); // prettier-ignore
    measured[name] = baseline === undefined ? { value: round(value) } : { value: round(value), baseline: round(baseline) }; // prettier-ignore
  }
  const record = readRecord();
  record[id] = /** @type {Entry} */ ({
    date: new Date().toISOString().replace(/\.\d+Z$/, 'Z'),
    commit: commit(),
    args: process.argv.slice(2),
    cores: availableParallelism(),
    cpu: cpus()[0]?.model ?? 'unknown',
    load: { start: loadAtStart.map(round2), end: loadavg().map(round2) },
    figures: measured,
  });
  // In the order of bench/figures.js, so that a run moves nothing else in the file.
  const ordered = Object.fromEntries(Object.keys(BENCHMARKS).filter((k) => k in record).map((k) => [k, record[k]])); // prettier-ignore
  await writeFormatted(JSON_PATH, JSON.stringify(ordered, null, 2));
  await writeFormatted(MARKDOWN_PATH, renderMarkdown(ordered));
  console.log(`\nrecorded ${names.length} figures as "${id}" in docs/benchmarks.json`);
}

const round2 = (/** @type {number} */ x) => Math.round(x * 100) / 100;

/** Writes `text` as Prettier would leave it, so that `npm run lint` passes on generated files. */
async function writeFormatted(path, text) {
  const options = (await resolveConfig(path)) ?? {};
  writeFileSync(path, await format(text, { ...options, filepath: path }));
}

/** A number as the tables show it. */
const show = (/** @type {number} */ x) =>
  Math.abs(x) >= 1000 ? Math.round(x).toLocaleString('en-US') : String(x);

/**
 * docs/BENCHMARKS.md: one table a benchmark, from the record.
 * @param {Record<string, Entry>} record
 */
export function renderMarkdown(record) {
  const lines = [
    '# Benchmark figures',
    '',
    'Generated from `docs/benchmarks.json` by the benchmarks (`npm run bench`, `bench/record.js`):',
    'do not edit. Each benchmark replaces its own section when it runs; the figure names are',
    'declared in `bench/figures.js`, and code and docs cite a figure as',
    '`docs/benchmarks.json: BENCHMARK.FIGURE`. The machine is shared: the load average (1, 5 and',
    '15 minutes, at the start and the end of the run) says how much other work ran beside it.',
  ];
  for (const [id, entry] of Object.entries(record)) {
    const bench = BENCHMARKS[id];
    const args = entry.args.length ? ` ${entry.args.join(' ')}` : '';
    lines.push(
      '',
      `## ${id}`,
      '',
      `${bench.what}`,
      '',
      `\`node bench/${bench.script}${args}\`, ${entry.date}, commit ${entry.commit}, ${entry.cores} cores (${entry.cpu}), load average ${entry.load.start.join(' ')} → ${entry.load.end.join(' ')}.`, // prettier-ignore
      '',
      '| figure | value | unit | baseline | ratio | what (baseline) |',
      '| --- | --: | --- | --: | --: | --- |',
    );
    for (const [name, { value, baseline }] of Object.entries(entry.figures)) {
      const f = bench.figures[name] ?? { what: '(no longer declared)', unit: '' };
      const ratio = baseline ? `${(value / baseline).toFixed(2)}×` : '';
      const what = f.baseline ? `${f.what} (${f.baseline})` : f.what;
      lines.push(`| \`${name}\` | ${show(value)} | ${f.unit} | ${baseline === undefined ? '' : show(baseline)} | ${ratio} | ${what} |`); // prettier-ignore
    }
  }
  return `${lines.join('\n')}\n`;
}
