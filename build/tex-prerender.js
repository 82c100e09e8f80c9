// The live figures' formulas typeset at build time: 'virtual:prerendered-tex' is a Map from a
// formula (its TeX, after 'I:' inline or 'D:' display) to KaTeX's HTML of it, for every fixed
// formula the figures write (the literal arguments of the element builder's m() and M() in
// src/ui) and every template of src/ui/page/texTemplates.js, whose slots are typeset as
// sentinel numbers the page replaces by its values (src/ui/page/tex.js). So the page needs no
// KaTeX JavaScript for them; a formula missing from the map still loads KaTeX then.
import { readdir, readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import katex from 'katex';

const ID = 'virtual:prerendered-tex';
const RESOLVED = `\0${ID}`;
const UI = new URL('../src/ui/', import.meta.url).pathname;
const TEMPLATES = new URL('../src/ui/page/texTemplates.js', import.meta.url).pathname;

/** m('…'), M("…"), m(`…`) with no ${…}: a formula written as one string literal. */
const LITERAL =
  /(?<![\w$.])([mM])\(\s*(?:'((?:[^'\\\n]|\\.)*)'|"((?:[^"\\\n]|\\.)*)"|`((?:[^`\\$]|\\.)*)`)\s*\)/g;

/**
 * The value of a JavaScript string literal's body (its escapes as JavaScript reads them).
 * @param {string} body
 */
function unescape(body) {
  return body.replace(/\\(u\{[0-9a-fA-F]+\}|u[0-9a-fA-F]{4}|x[0-9a-fA-F]{2}|[^ux])/g, (_, e) => {
    if (e[0] === 'u' || e[0] === 'x') return String.fromCodePoint(parseInt(e.replace(/[ux{}]/g, ''), 16)); // prettier-ignore
    return { n: '\n', t: '\t', r: '\r', b: '\b', f: '\f', v: '\v', 0: '\0' }[e] ?? e;
  });
}

/**
 * Every formula written as a literal in `source`: [display, tex].
 * @param {string} source
 * @returns {[boolean, string][]}
 */
export function formulaLiterals(source) {
  return [...source.matchAll(LITERAL)].map((match) => [
    match[1] === 'M',
    unescape(match[2] ?? match[3] ?? match[4]),
  ]);
}

/** @param {string} dir @returns {Promise<string[]>} the .js files under dir */
export async function jsFiles(dir) {
  const entries = await readdir(dir, { withFileTypes: true });
  const nested = await Promise.all(
    entries.map((e) =>
      e.isDirectory()
        ? jsFiles(join(dir, e.name))
        : e.name.endsWith('.js')
          ? [join(dir, e.name)]
          : [],
    ),
  );
  return nested.flat();
}

/**
 * KaTeX's HTML of `tex` (HTML and MathML, as the page's typesetter renders), its slots typeset
 * as sentinels.
 * @param {string} tex
 * @param {boolean} display
 * @param {{ SLOT: RegExp, sentinel: (k: number) => string }} templates
 */
function render(tex, display, { SLOT, sentinel }) {
  const withSentinels = tex.replace(SLOT, (_, k) => `{${sentinel(Number(k))}}`);
  return katex.renderToString(withSentinels, {
    displayMode: display,
    throwOnError: true,
    output: 'htmlAndMathml',
  });
}

/**
 * The entries of the map: [key, html] for every literal formula under src/ui and every
 * template. A TeX error fails the build, naming the file.
 * @param {{ addWatchFile?: (file: string) => void }} [watcher]
 * @returns {Promise<[string, string][]>}
 */
export async function prerenderedFormulas(watcher) {
  const templates = await import(`${pathToFileURL(TEMPLATES).href}?t=${Date.now()}`);
  /** @type {Map<string, string>} */
  const map = new Map();
  const add = (
    /** @type {boolean} */ display,
    /** @type {string} */ tex,
    /** @type {string} */ where,
  ) => {
    const key = `${display ? 'D' : 'I'}:${tex}`;
    if (map.has(key)) return;
    try {
      map.set(key, render(tex, display, templates));
    } catch (err) {
      const why = err instanceof Error ? err.message : String(err);
      throw new Error(`${where}: the formula ${JSON.stringify(tex)} does not typeset: ${why}`, {
        cause: err,
      });
    }
  };
  for (const file of (await jsFiles(UI)).sort()) {
    watcher?.addWatchFile?.(file);
    for (const [display, tex] of formulaLiterals(await readFile(file, 'utf8')))
      add(display, tex, file);
  }
  watcher?.addWatchFile?.(TEMPLATES);
  for (const tex of templates.TEMPLATES) add(false, tex, TEMPLATES);
  return [...map];
}

/** Vite plugin serving 'virtual:prerendered-tex'. */
export function texPrerender() {
  return {
    name: 'tex-prerender',
    /** @param {string} source */
    resolveId(source) {
      return source === ID ? RESOLVED : null;
    },
    /** @param {string} id */
    async load(id) {
      if (id !== RESOLVED) return null;
      const entries = await prerenderedFormulas(/** @type {any} */ (this));
      return `export default new Map(${JSON.stringify(entries)});`;
    },
  };
}
