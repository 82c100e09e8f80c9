import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { escapeHtml, firstScreen } from '../../build/first-screen.js';
import { pointerHint } from '../../src/ui/controls/inputHints.js';
import { FIXED } from '../../src/ui/controls/legend.js';

const transform = (/** @type {string} */ html) => firstScreen().transformIndexHtml(html);
const index = readFileSync('index.html', 'utf8');

describe('the first screen written into index.html', () => {
  it('gives #app-message both pointer hints, each in its own span, and nothing else', async () => {
    const html = await transform(index);
    const message = html.match(/<p id="app-message"[^>]*>([\s\S]*?)<\/p>/)?.[1].trim();
    expect(message).toBe(
      `<span class="hint-mouse">${pointerHint('mouse')}</span>` +
        `<span class="hint-touch">${pointerHint('touch')}</span>`,
    );
    expect(html).not.toContain('build/first-screen.js');
  });

  it('gives #app-legend the list createLegend keeps, with every fixed colour and its words', async () => {
    const html = await transform(index);
    const legend = html.match(/<div id="app-legend">([\s\S]*?)<\/div>/)?.[1] ?? '';
    const items = [...legend.matchAll(/<li><span class="swatch" style="background:([^"]+)" aria-hidden="true"><\/span>([^<]*)<\/li>/g)]; // prettier-ignore
    expect(items.map(([, color, text]) => [color, text])).toEqual(FIXED);
    expect(legend).toMatch(/^<ul class="app-legend" aria-label="Colours in the sketch">/);
  });

  it('escapes the words it writes (edge: markup or a quote in a hint would be parsed)', () => {
    expect(escapeHtml('a < b & "c" > d')).toBe('a &lt; b &amp; &quot;c&quot; &gt; d');
  });

  it('stops the build when index.html lost a mark, and leaves another page alone', async () => {
    const withoutLegend = index.replace('<!-- the legend (build/first-screen.js) -->', '');
    await expect(transform(withoutLegend)).rejects.toThrow(/index\.html lacks <!-- the legend/);
    const grade = '<!doctype html><body><main id="grade"></main></body>';
    expect(await transform(grade)).toBe(grade);
  });
});
