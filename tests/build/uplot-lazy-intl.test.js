import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { lazyIntl, uplotLazyIntl } from '../../build/uplot-lazy-intl.js';

const file = 'node_modules/uplot/dist/uPlot.esm.js';
const code = readFileSync(file, 'utf8');

/** Evaluates uPlot's module top level (what runs when it is imported) counting Intl formatters. */
function formattersMadeAtLoad(source) {
  const made = [];
  const Intl = {
    NumberFormat: function NumberFormat() {
      made.push('NumberFormat');
      return { format: String };
    },
    DateTimeFormat: function DateTimeFormat() {
      made.push('DateTimeFormat');
      return { resolvedOptions: () => ({ timeZone: 'UTC' }) };
    },
  };
  // The module's body as a function: its exports are not needed, only its top level.
  const body = source
    .replace(/^export\s*\{[\s\S]*?\};?\s*$/m, '')
    .replace(/^export default .*$/m, '');
  new Function('Intl', 'window', 'document', 'navigator', body)(
    Intl,
    undefined,
    undefined,
    undefined,
  );
  return made;
}

describe('lazyIntl', () => {
  it("makes uPlot's Intl formatters at first use: none while its module is evaluated", () => {
    expect(formattersMadeAtLoad(code)).toEqual(['NumberFormat', 'DateTimeFormat']);
    expect(formattersMadeAtLoad(lazyIntl(code))).toEqual([]);
  });

  it('keeps what they format: fmtNum and the local time zone, made once when first asked', () => {
    const patched = lazyIntl(code);
    expect(patched).toContain(
      "(numFormatter ??= new Intl.NumberFormat(domEnv ? nav.language : 'en-US')).format(val)",
    );
    expect(patched).toContain('else if (tz == localTz())');
    expect(patched).toContain('uPlot.fmtNum = fmtNum;');
  });

  it('fails loudly when a uPlot upgrade moves the code it patches', () => {
    expect(() => lazyIntl('export const x = 1;')).toThrow(/check the uPlot version/);
    const twice = code.replace(
      'else if (tz == localTz)',
      'else if (tz == localTz) {} else if (tz == localTz)',
    );
    expect(() => lazyIntl(twice)).toThrow(/not in uPlot once/);
    const otherUse = `${code}\nconst again = localTz;`;
    expect(() => lazyIntl(otherUse)).toThrow(/uses localTz where/);
  });
});

describe('uplotLazyIntl', () => {
  const { transform } = uplotLazyIntl();
  it("patches uPlot's ES module in a build and on the dev server (with ?v=…), nothing else", () => {
    const id = `/work/${file}`;
    expect(transform(code, id)?.code).toContain('let numFormatter = null;');
    expect(transform(code, `${id}?v=1234abcd`)?.code).toContain('let numFormatter = null;');
    expect(transform(code, '/work/src/ui/page/figures/plots.js')).toBeNull();
  });
});
