// The figures' data as the page receives it ('virtual:figure-data'): exactly what the Node
// functions compute, NaN and −0 included, so the shipped tables cannot go stale or lose a value.
import { describe, expect, it } from 'vitest';
import { figureData as figureDataPlugin, literal, moduleCode } from '../../build/figure-data.js';
import { figureData } from '../../src/ui/page/facts/figureData.js';
import config from '../../vite.config.js';

/** The default export of module `code`. @param {string} code */
const evaluate = async (code) =>
  (await import(`data:text/javascript,${encodeURIComponent(code)}`)).default;

describe('literal', () => {
  it('writes back every number exactly, NaN, ±Infinity and −0 included', async () => {
    const value = {
      numbers: [NaN, Infinity, -Infinity, -0, 0, 5e-324, 0.1 + 0.2, -1.7976931348623157e308],
      nested: [{ label: 'π − 10⁻¹⁰', "it's": '"quoted"\n', yes: true, none: null }],
    };
    const back = await evaluate(moduleCode(value));
    expect(back).toEqual(value);
    expect(Object.is(back.numbers[3], -0)).toBe(true);
    expect(Object.is(back.numbers[4], 0)).toBe(true);
  });

  it('refuses what is not data, saying where it is', () => {
    expect(() => literal({ rows: [1, undefined] })).toThrow(/data\.rows\[1\] is undefined/);
    expect(() => literal({ f: () => 1 })).toThrow(/data\.f is Function/);
    expect(() => literal({ phi: new Float64Array(3) })).toThrow(/data\.phi is Float64Array/);
    expect(() => literal(new Map())).toThrow(/data is Map/);
  });
});

describe('the figure-data plugin', () => {
  it('serves only virtual:figure-data, computing its data once', async () => {
    let calls = 0;
    const plugin = figureDataPlugin({ data: () => ({ calls: ++calls }) });
    expect(plugin.resolveId('virtual:other')).toBe(null);
    const id = plugin.resolveId('virtual:figure-data');
    expect(plugin.load('other')).toBe(null);
    expect(await evaluate(await plugin.load(id))).toEqual({ calls: 1 });
    expect(await evaluate(await plugin.load(id))).toEqual({ calls: 1 });
  });

  it('ships, as the page’s build wires it, what figureData() computes now', async () => {
    const plugin = config.plugins.flat().find((p) => p?.name === 'figure-data');
    const shipped = await evaluate(await plugin.load(plugin.resolveId('virtual:figure-data')));
    const computed = figureData();
    expect(shipped).toEqual(computed);
    // The textbook column of the Rodrigues table is NaN where the trace rounds to 3 (JSON
    // would have sent null).
    expect(shipped.rodrigues.filter((r) => Number.isNaN(r.textbook)).length).toBeGreaterThan(0);
  });
});
