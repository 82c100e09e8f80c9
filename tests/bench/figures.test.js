// The benchmarks' record (docs/benchmarks.json) and the names that cite it: every benchmark
// script declares the figures it writes (bench/figures.js) and writes them through
// bench/record.js, and every `docs/benchmarks.json: BENCHMARK.FIGURE` in the code and the docs
// names a declared figure, so that a citation cannot dangle. Read from the declarations and
// the sources, not from the measured values.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { BENCHMARKS, FIGURE_KEYS, REFERENCE } from '../../bench/figures.js';
import { JSON_PATH, MARKDOWN_PATH, readRecord, renderMarkdown } from '../../bench/record.js';

const ROOT = new URL('../../', import.meta.url).pathname;
const read = (/** @type {string} */ path) => readFileSync(join(ROOT, path), 'utf8');

/** The files under `dir` (recursively) whose names end in one of `endings`. */
function filesUnder(dir, endings) {
  return readdirSync(join(ROOT, dir)).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(join(ROOT, path)).isDirectory()) return filesUnder(path, endings);
    return endings.some((e) => name.endsWith(e)) ? [path] : [];
  });
}

/** The bench/ scripts that are benchmarks: the modules that export nothing are run, not imported. */
const scripts = readdirSync(join(ROOT, 'bench')).filter(
  (name) => name.endsWith('.js') && !/^export /m.test(read(`bench/${name}`)),
);

describe('bench/figures.js', () => {
  it('finds the benchmark scripts, and no helper among them', () => {
    for (const known of ['run.js', 'drag.js', 'longTasks.js', 'lighthouse.js'])
      expect(scripts).toContain(known);
    for (const helper of ['baseline.js', 'cpuTime.js', 'helix.js', 'record.js', 'figures.js'])
      expect(scripts).not.toContain(helper);
  });

  it('declares the figures of every benchmark script', () => {
    const declared = new Set(Object.values(BENCHMARKS).map((b) => b.script));
    expect(scripts.filter((s) => !declared.has(s))).toEqual([]);
  });

  it('names only scripts that exist, each writing its declared entries through bench/record.js', () => {
    for (const [id, { script, figures }] of Object.entries(BENCHMARKS)) {
      expect(existsSync(join(ROOT, 'bench', script)), script).toBe(true);
      const source = read(`bench/${script}`);
      expect(source, script).toMatch(/from '\.\/record\.js'/);
      // The id is written literally, or as one of the two a script chooses between.
      expect(source, `${script} writes "${id}"`).toContain(`'${id}'`);
      expect(Object.keys(figures).length, id).toBeGreaterThan(0);
    }
  });

  it('gives every figure a description and a unit, and names it as a citation can', () => {
    for (const key of FIGURE_KEYS) {
      const [bench, ...rest] = key.split('.');
      const figure = BENCHMARKS[bench].figures[rest.join('.')];
      expect(figure.what, key).toMatch(/\S/);
      expect(typeof figure.unit, key).toBe('string');
      expect([...`docs/benchmarks.json: ${key}`.matchAll(REFERENCE)].map((m) => m[1])).toEqual([key]); // prettier-ignore
    }
  });
});

describe('docs/benchmarks.json', () => {
  it('parses, and holds only declared benchmarks and figures (each one declared need not be measured yet), each a number beside its baseline', () => {
    const record = readRecord();
    for (const [id, entry] of Object.entries(record)) {
      const declared = BENCHMARKS[id];
      expect(declared, `benchmark "${id}" is declared`).toBeDefined();
      expect(entry.date).toMatch(/^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ$/);
      expect(entry.commit).toMatch(/^[0-9a-f]{7,}(\+changes)?$/);
      expect(entry.cores).toBeGreaterThan(0);
      expect(entry.load.start).toHaveLength(3);
      // A figure declared since the last run (a new scheme's) is not measured yet: that is
      // allowed, so that adding a scheme does not ask for every benchmark to be run again.
      const undeclared = Object.keys(entry.figures).filter((name) => !(name in declared.figures));
      expect(undeclared, `${id}: figures bench/figures.js does not declare`).toEqual([]);
      for (const [name, { value, baseline }] of Object.entries(entry.figures)) {
        expect(Number.isFinite(value), `${id}.${name}`).toBe(true);
        expect(baseline === undefined, `${id}.${name}: a baseline as declared`).toBe(
          declared.figures[name].baseline === undefined,
        );
      }
    }
  });

  it('is what docs/BENCHMARKS.md is rendered from', () => {
    if (!existsSync(JSON_PATH)) return expect(existsSync(MARKDOWN_PATH)).toBe(false);
    // Prettier pads the tables: compare the cells, not the spacing.
    const cells = (/** @type {string} */ md) =>
      md.replace(/ *\| */g, '|').replace(/\|:?-+:?(?=\|)/g, '|-');
    expect(cells(read('docs/BENCHMARKS.md'))).toBe(cells(renderMarkdown(readRecord())));
  });
});

describe('citations of docs/benchmarks.json', () => {
  const sources = [
    ...filesUnder('src', ['.js', '.ts', '.css', '.html']),
    ...filesUnder('bench', ['.js']),
    ...filesUnder('docs', ['.md']),
    'README.md',
  ].filter((path) => path !== 'docs/BENCHMARKS.md');
  const citations = sources.flatMap((path) =>
    [...read(path).matchAll(REFERENCE)].map((m) => ({ path, key: m[1] })),
  );

  it('are found in the code and the docs', () => {
    expect(citations.length).toBeGreaterThan(10);
  });

  it('each name a figure, or a benchmark, that bench/figures.js declares', () => {
    const keys = new Set([...FIGURE_KEYS, ...Object.keys(BENCHMARKS)]);
    expect(citations.filter(({ key }) => !keys.has(key))).toEqual([]);
  });
});
