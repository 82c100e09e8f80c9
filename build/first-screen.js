// The first screen's words in the built HTML, so that they are painted with the page's first
// frame, before its JavaScript has arrived, and do not move when it comes:
// - the pointer hint under the sketch (the largest text of a phone's first screen, and so its
//   largest contentful paint), written into index.html's `#app-message` from
//   src/ui/controls/inputHints.js: both inputs' hints, CSS showing the one the primary pointer
//   suggests (src/styles/app.css); src/main.js then says the hint of the input it follows in
//   their place;
// - the legend's fixed entries (src/ui/controls/legend.js), above the hint, which the legend
//   then keeps in step with the sketch.
import { pathToFileURL } from 'node:url';

const HINTS_MARK = '<!-- the pointer hints (build/first-screen.js) -->';
const LEGEND_MARK = '<!-- the legend (build/first-screen.js) -->';
const HINTS = new URL('../src/ui/controls/inputHints.js', import.meta.url);
const LEGEND = new URL('../src/ui/controls/legend.js', import.meta.url);

/** A module of src read anew (the dev server follows an edit of it). @param {URL} url */
const fresh = (url) => import(`${pathToFileURL(url.pathname).href}?t=${Date.now()}`);

/** Escapes text for HTML. @param {string} text */
export const escapeHtml = (text) =>
  text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** The pointer hints' HTML: one span an input. */
async function hintsHtml() {
  const { pointerHint } = await fresh(HINTS);
  return ['mouse', 'touch']
    .map((input) => `<span class="hint-${input}">${escapeHtml(pointerHint(input))}</span>`)
    .join('');
}

/** The legend's list with its fixed entries, as createLegend() writes them. */
async function legendHtml() {
  /** @type {{ FIXED: [string, string][] }} */
  const { FIXED } = await fresh(LEGEND);
  const items = FIXED.map(
    ([color, text]) =>
      `<li><span class="swatch" style="background:${escapeHtml(color)}" aria-hidden="true"></span>${escapeHtml(text)}</li>`,
  );
  return `<ul class="app-legend" aria-label="Colours in the sketch">${items.join('')}</ul>`;
}

/** Vite plugin filling the marks of index.html (the page; other pages have none). */
export function firstScreen() {
  return {
    name: 'first-screen',
    /** @param {string} html */
    async transformIndexHtml(html) {
      if (!html.includes('id="app-message"')) return html;
      for (const mark of [HINTS_MARK, LEGEND_MARK])
        if (!html.includes(mark)) throw new Error(`first-screen: index.html lacks ${mark}`);
      return html.replace(HINTS_MARK, await hintsHtml()).replace(LEGEND_MARK, await legendHtml());
    },
  };
}
