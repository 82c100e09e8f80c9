// The write-up's build step (build/writeup.js) on fixtures: good source becomes typeset HTML
// with its numbers and slots; bad source stops the build with the file, the line and what is
// wrong; on the dev server a saved file is sent to the page re-rendered.
import { cpSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { fillPlaceholders, renderSection, renderWriteup, writeup } from '../../build/writeup.js';
import { PART_BREAK } from '../../src/ui/page/parts.js';

const FIXTURES = 'tests/build/fixtures/writeup';
const data = { quotes: { turn: '40°' }, slots: ['ball'] };
const render = (name) => renderWriteup(join(FIXTURES, name), data);
/** The message `run` throws, or 'no error'. @param {() => unknown} run */
const messageOf = (run) => {
  try {
    run();
  } catch (err) {
    return err.message;
  }
  return 'no error';
};

describe('renderWriteup', () => {
  const [intro, more] = render('good');
  it('numbers the sections in file order and takes the id from the file name', () => {
    expect([intro.id, intro.number, more.id, more.number]).toEqual(['intro', 1, 'more', 2]);
    expect(intro.html).toMatch(
      /^<section id="intro" class="writeup-section" aria-labelledby="intro-title">/,
    );
    expect(intro.html).toContain(
      '<h2 id="intro-title"><span class="section-number">1.</span> Intro with',
    );
  });
  it('fills a placeholder with its quote', () => {
    expect(intro.html).toContain('The turn is 40° about');
    expect(intro.html).not.toContain('{{');
  });
  it('typesets inline and display math with KaTeX to HTML and MathML, with its tag', () => {
    expect(intro.html).toMatch(
      /<span class="math-inline"><span class="katex"><span class="katex-mathml"><math/,
    );
    expect(intro.html).toMatch(/<div class="math-display"><span class="katex-display">/);
    expect(intro.html).toContain('katex-tag');
    // The title's formula too.
    expect(intro.html.indexOf('katex')).toBeLessThan(intro.html.indexOf('</h2>'));
  });
  it('places a figure slot and gives ## headings their {#id} as h3', () => {
    expect(intro.figures).toEqual(['ball']);
    expect(intro.html).toContain('<div class="figure-slot" data-figure="ball"></div>');
    expect(intro.html).toContain('<h3 id="a-part">A part</h3>');
    expect(intro.html).toContain('<a href="#a-part">the part</a>');
  });
  it('gives the contents a title as text', () => {
    expect(intro.title).toBe('Intro with \\theta');
  });
});

describe("a section's parts (parsed a task each by the page)", () => {
  // 60 paragraphs with math, a list and a long display formula: about 40 kB of HTML.
  const long = [
    '# A long section',
    ...Array.from(
      { length: 60 },
      (_, k) => `Paragraph ${k}: the turn $\\theta_{${k}} = ${k}°$ about $\\mathbf{u}$.`,
    ),
    '- one\n- two\n- three',
    `$$${Array.from({ length: 40 }, (_, k) => `x_{${k}}`).join(' + ')}$$`,
  ].join('\n\n');
  const whole = renderSection('writeup/09-long.md', long, { ...data, partChars: Infinity }).html;
  const inParts = renderSection('writeup/09-long.md', long, { ...data, partChars: 4000 }).html;
  const parts = inParts.split(PART_BREAK);

  it('are the HTML rendered at once, with marks between them', () => {
    expect(whole).not.toContain(PART_BREAK);
    expect(parts.length).toBeGreaterThan(5);
    expect(parts.join('')).toBe(whole);
  });

  it('hold at most partChars characters, unless one block alone is longer', () => {
    for (const part of parts.slice(0, -1)) {
      const blocks = part.split(/(?=<(?:p|ul|div class="math-display")[ >])/).filter(Boolean);
      expect(part.length <= 4000 || blocks.length === 1).toBe(true);
    }
  });

  it('break only between top-level blocks: each part after the first starts a block', () => {
    for (const part of parts.slice(1)) expect(part).toMatch(/^<(p|ul|div class="math-display")>/);
    expect(parts[0]).toMatch(/^<section id="long"/);
    expect(parts.at(-1)).toMatch(/<\/section>$/);
  });

  it('are one for a section shorter than partChars (edge case)', () => {
    const [intro] = render('good');
    expect(intro.html).not.toContain(PART_BREAK);
  });
});

describe('renderWriteup on bad source', () => {
  const failure = (name) => messageOf(() => render(name));
  it('names the file and line of an unknown placeholder, and the placeholder', () => {
    expect(failure('unknown-placeholder')).toBe(
      `${FIXTURES}/unknown-placeholder/01-a.md:4: unknown placeholder {{angel}} (the names are in src/ui/page/quotes.js)`,
    );
  });
  it('names the file and line of a slot with no figure, and the figures there are', () => {
    expect(failure('missing-figure')).toBe(
      `${FIXTURES}/missing-figure/01-a.md:5: {{figure bal}}: no figure is called "bal" (the figures: ball)`,
    );
  });
  it('names the file and line of TeX that KaTeX refuses, with KaTeX’s message', () => {
    const message = failure('bad-tex');
    expect(message).toMatch(
      new RegExp(
        `^${FIXTURES}/bad-tex/01-a.md:4: TeX that KaTeX refuses in \\$\\\\frac\\{1\\}\\{\\$: KaTeX parse error`,
      ),
    );
  });
  it('names the line of a $ that opens no formula', () => {
    expect(failure('open-dollar')).toMatch(
      new RegExp(`^${FIXTURES}/open-dollar/01-a.md:6: a \\$ that opens no formula`),
    );
  });
  it('asks for a title when a section has none', () => {
    expect(failure('no-title')).toBe(
      `${FIXTURES}/no-title/01-a.md:1: a section starts with its title, “# Title”`,
    );
  });
});

describe('a filled number beside an operator', () => {
  const quotes = { small: '1.2 \\cdot 10^{-16}', big: '2.6 × 10⁸', plain: '7', signed: '−3' };
  const fill = (line) => fillPlaceholders(line, { file: 'a.md', quotes, slots: [] }).text;
  const refused = (line) => messageOf(() => fill(line));
  it('stops the build where an operator would take only part of a product', () => {
    expect(refused('$\\pi\\delta/{{small}}$')).toBe(
      'a.md:1: {{small}} is “1.2 \\cdot 10^{-16}”, a product or a signed number, next to “/”: write ({{small}}) so that the operator takes the whole number',
    );
    expect(refused('$\\pi{{small}}$')).toMatch(/next to “\\pi”/);
    expect(refused('$2{{small}}$')).toMatch(/next to “2”/);
    expect(refused('$x^{{small}}$')).toMatch(/next to “\^”/);
    expect(refused('$\\sqrt{{small}}$')).toMatch(/next to “\\sqrt”/);
    expect(refused('$ {{small}}^2$')).toMatch(/next to “\^”/);
    expect(refused('about {{big}}/16 of it')).toMatch(/next to “\/”/);
    expect(refused('x − {{signed}}')).toMatch(/next to “−”/);
  });
  it('fills it in brackets, beside a relation or a sum, and in the words of the text', () => {
    expect(fill('$\\pi\\delta/({{small}})$')).toBe('$\\pi\\delta/(1.2 \\cdot 10^{-16})$');
    expect(fill('$-1 - {{small}}$, $\\approx {{small}}$, $t^{ {{small}} }$')).toContain('t^{ 1.2');
    expect(fill('off by {{big}} at most, {{plain}}/16 and ×{{plain}}')).toBe(
      'off by 2.6 × 10⁸ at most, 7/16 and ×7',
    );
  });
});

describe('the plugin', () => {
  const setup = () => {
    const dir = mkdtempSync(join(tmpdir(), 'writeup-'));
    cpSync(join(FIXTURES, 'good'), dir, { recursive: true });
    const plugin = writeup({ dir, data: async () => data });
    plugin.configResolved({ root: dir });
    return { dir, plugin };
  };
  it('serves virtual:writeup as the rendered sections, with the figures each places', async () => {
    const { dir, plugin } = setup();
    const id = plugin.resolveId('virtual:writeup');
    const watched = [];
    const code = await plugin.load.call({ addWatchFile: (f) => watched.push(f) }, id);
    const sections = JSON.parse(code.replace(/^export default /, '').replace(/;\n$/, ''));
    expect(sections.map((s) => s.id)).toEqual(['intro', 'more']);
    // With the figures each places, which the page loads before their sections go in.
    expect(sections.map((s) => s.figures)).toEqual([['ball'], []]);
    expect(watched).toEqual([join(dir, '01-intro.md'), join(dir, '02-more.md')]);
    rmSync(dir, { recursive: true });
  });
  it('sends a saved section to the page re-rendered, and an error to the overlay', async () => {
    const { dir, plugin } = setup();
    const sent = [];
    const server = {
      ws: { send: (m) => sent.push(m) },
      moduleGraph: { getModuleById: () => null, invalidateModule: () => {} },
    };
    const file = join(dir, '02-more.md');
    writeFileSync(file, '# More\n\nEdited at {{turn}}.\n');
    expect(await plugin.handleHotUpdate({ file, server })).toEqual([]);
    expect(sent[0].type).toBe('custom');
    expect(sent[0].event).toBe('writeup:section');
    expect(sent[0].data.id).toBe('more');
    expect(sent[0].data.html).toContain('Edited at 40°.');
    writeFileSync(file, '# More\n\n{{nope}}\n');
    await plugin.handleHotUpdate({ file, server });
    expect(sent[1].type).toBe('error');
    expect(sent[1].err.message).toBe(
      '02-more.md:3: unknown placeholder {{nope}} (the names are in src/ui/page/quotes.js)',
    );
    rmSync(dir, { recursive: true });
  });
  it('leaves other files to Vite', async () => {
    const { dir, plugin } = setup();
    expect(await plugin.handleHotUpdate({ file: '/elsewhere/a.js', server: {} })).toBeUndefined();
    rmSync(dir, { recursive: true });
  });
});
