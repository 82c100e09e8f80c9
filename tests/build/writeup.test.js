// The write-up's build step (build/writeup.js) on fixtures: good source becomes typeset HTML
// with its numbers and slots; bad source stops the build with the file, the line and what is
// wrong; on the dev server a saved file is sent to the page re-rendered.
import { cpSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { renderWriteup, writeup } from '../../build/writeup.js';

const FIXTURES = 'tests/build/fixtures/writeup';
const data = { quotes: { turn: '40°' }, slots: ['ball'] };
const render = (name) => renderWriteup(join(FIXTURES, name), data);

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

describe('renderWriteup on bad source', () => {
  const failure = (name) => {
    try {
      render(name);
    } catch (err) {
      return err.message;
    }
    return 'no error';
  };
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

describe('the plugin', () => {
  const setup = () => {
    const dir = mkdtempSync(join(tmpdir(), 'writeup-'));
    cpSync(join(FIXTURES, 'good'), dir, { recursive: true });
    const plugin = writeup({ dir, data: async () => data });
    plugin.configResolved({ root: dir });
    return { dir, plugin };
  };
  it('serves virtual:writeup as the rendered sections', async () => {
    const { dir, plugin } = setup();
    const id = plugin.resolveId('virtual:writeup');
    const watched = [];
    const code = await plugin.load.call({ addWatchFile: (f) => watched.push(f) }, id);
    const sections = JSON.parse(code.replace(/^export default /, '').replace(/;\n$/, ''));
    expect(sections.map((s) => s.id)).toEqual(['intro', 'more']);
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
