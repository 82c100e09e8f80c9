import { readFile } from 'node:fs/promises';
import { describe, expect, it } from 'vitest';
import { formulaLiterals, jsFiles, prerenderedFormulas } from '../../build/tex-prerender.js';
import { sentinel, TEMPLATES } from '../../src/ui/page/texTemplates.js';

const UI = new URL('../../src/ui/', import.meta.url).pathname;

describe('formulaLiterals', () => {
  it('reads single-, double- and back-quoted formulas with their escapes, inline and display', () => {
    const source = [
      "m('\\\\vec\\\\phi')",
      'M("|\\\\vec\\\\phi\\\\,\' - x|")',
      'm(`\\\\theta = 2`)',
      "m('it\\'s')",
    ].join('; ');
    expect(formulaLiterals(source)).toEqual([
      [false, '\\vec\\phi'],
      [true, "|\\vec\\phi\\,' - x|"],
      [false, '\\theta = 2'],
      [false, "it's"],
    ]);
  });

  it("skips formulas made at run time and calls that are not the builder's m and M", () => {
    const source = "m(`R_{${i}}`); m(tex); dom('x'); app.m('y'); item('z'); m('a' + b)";
    expect(formulaLiterals(source)).toEqual([]);
  });
});

describe('prerenderedFormulas', () => {
  it("typesets every formula the page's figures write as a literal, and every template", async () => {
    const entries = new Map(await prerenderedFormulas());
    let literals = 0;
    for (const file of await jsFiles(UI)) {
      const source = await readFile(file, 'utf8');
      for (const [display, tex] of formulaLiterals(source)) {
        literals++;
        expect(entries.has(`${display ? 'D' : 'I'}:${tex}`), `${file}: ${tex}`).toBe(true);
      }
      // Every call of the builder's m or M is a literal the pattern reads: a formula made at
      // run time would need KaTeX's JavaScript, and is written as a template (mt) instead.
      const calls = source.match(/(?<![\w$.])[mM]\(/g) ?? [];
      expect(formulaLiterals(source).length, `${file}: a formula made at run time`).toBe(
        calls.length,
      );
    }
    expect(literals).toBeGreaterThan(10);
    for (const template of TEMPLATES) expect(entries.has(`I:${template}`)).toBe(true);
  });

  it("writes each slot's sentinel in the HTML, the MathML and the TeX annotation", async () => {
    const entries = new Map(await prerenderedFormulas());
    for (const template of TEMPLATES) {
      const html = /** @type {string} */ (entries.get(`I:${template}`));
      const slots = [...template.matchAll(/#(\d+)/g)].map((s) => Number(s[1]));
      expect(slots.length).toBeGreaterThan(0);
      for (const k of slots) {
        expect(html.split(sentinel(k)).length - 1, `${template} #${k}`).toBe(3);
      }
      expect(html).toContain('class="katex-mathml"');
    }
  });
});
