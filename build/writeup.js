// The write-up's sections are Markdown files (writeup/NN-id.md), typeset here when the page is
// built: this plugin serves them as the module `virtual:writeup`, an array of
// { id, number, title, html, figures } in file-name order (`figures`: the names of the live
// figures the section places, in order), with every formula already rendered by KaTeX
// to HTML + MathML, so the page ships the HTML and KaTeX's CSS and fonts, not KaTeX's JavaScript
// for the text. A section's HTML has marks (PART_BREAK) between top-level blocks about every
// 32 kB, where the page may parse it in parts.
//
// Toolchain: markdown-it with markdown-it-texmath. markdown-it is one small, well-kept parser
// with a token stream that keeps each block's source lines (which the errors below need);
// texmath only finds the `$…$` and `$$…$$` delimiters and takes the KaTeX we already depend on
// as its engine (it has no dependencies of its own), so the write-up and the live figures use
// one KaTeX version and one stylesheet. (unified + remark-math + rehype-katex would work as
// well, with two syntax trees and some thirty packages more.) The rendering of each formula is
// done here, with KaTeX's errors thrown, not by texmath, which would print them into the page.
//
// In a file: `{{name}}` is a number the text quotes, filled from src/ui/page/quotes.js (itself
// computed from src/ui/page/facts/quoted.js by the page's own src/math, in Node); `{{figure name}}`
// on a line of its own is a live figure's place (src/ui/page/slots.js). An unknown name, a
// slot with no figure, TeX that KaTeX refuses or a `$` that opens no formula stops the build
// with the file, the line and what is wrong. On the dev server a saved file re-renders its
// section in the open page (src/ui/page/page.js listens for `writeup:section`).
import { readdirSync, readFileSync } from 'node:fs';
import { basename, join, relative, resolve } from 'node:path';
import process from 'node:process';
import katex from 'katex';
import MarkdownIt from 'markdown-it';
import texmath from 'markdown-it-texmath';
import { PART_BREAK } from '../src/ui/page/parts.js';

const VIRTUAL_ID = 'virtual:writeup';
const RESOLVED_ID = '\0' + VIRTUAL_ID;
/** A section's file: a two-digit position, then its id (the anchor of in-page links). */
const SECTION_FILE = /^(\d\d)-([a-z][a-z0-9-]*)\.md$/;
const PLACEHOLDER = /\{\{([^{}]*)\}\}/g;
const NAME = /^\s*([A-Za-z][\w.]*)\s*$/;
const SLOT_LINE = /^\s*\{\{\s*figure\s+([A-Za-z][\w-]*)\s*\}\}\s*$/;
const HEADING_ID = /\s*\{#([a-z][a-z0-9-]*)\}\s*$/;
/**
 * About how many characters of HTML a part of a section holds (PART_BREAK): ~14 ms of parsing
 * at 4× CPU here (160 kB took 62–73 ms).
 */
const PART_CHARS = 32_000;

/** A mistake in a section's source: `file:line: message`. */
export class WriteupError extends Error {
  /**
   * @param {string} file
   * @param {number} line 1-based
   * @param {string} message
   */
  constructor(file, line, message) {
    super(`${file}:${line}: ${message}`);
    this.name = 'WriteupError';
    this.file = file;
    this.line = line;
  }
}

/** @param {string} tex @param {boolean} displayMode @param {(message: string) => never} fail */
function typeset(tex, displayMode, fail) {
  try {
    const html = katex.renderToString(tex, {
      displayMode,
      throwOnError: true,
      // Warnings (unknown Unicode in math, …) are errors too: what KaTeX guesses is not typeset.
      strict: 'error',
      output: 'htmlAndMathml',
    });
    return displayMode
      ? `<div class="math-display">${html}</div>`
      : `<span class="math-inline">${html}</span>`;
  } catch (err) {
    return fail(`TeX that KaTeX refuses in $${tex}$: ${/** @type {Error} */ (err).message}`);
  }
}

/** The markdown-it instance: HTML allowed (the text is the course's own), math by texmath. */
function createMarkdown() {
  const md = new MarkdownIt({ html: true, typographer: false });
  md.use(texmath, { engine: katex, delimiters: 'dollars' });
  // The formulas are rendered (and checked) in renderSection; the rules print the result.
  for (const rule of ['math_inline', 'math_inline_double', 'math_block', 'math_block_eqno']) {
    md.renderer.rules[rule] = (tokens, idx) => tokens[idx].meta.html;
  }
  return md;
}

const markdown = createMarkdown();

/** A filled number that an operator beside it would split: a product (2.6 × 10⁸) or signed. */
const COMPOUND = /\\cdot|\\times|[×·]|^\s*[-−+]/;
/** TeX commands that separate a number from what follows: relations, spaces, brackets. */
const SEPARATING_COMMANDS =
  /^(approx|sim|simeq|le|leq|ge|geq|ne|neq|lt|gt|to|in|quad|qquad|mapsto|colon|text|left|right|bigl|bigr|Bigl|Bigr|biggl|biggr)$/;
/** Operators that bind at least as tightly as a product, as they may stand before a number… */
const OPERATOR_BEFORE = /(\\cdot|\\times|[/×·*^_]|[-−]|[A-Za-z0-9}])\s*$/;
/** …and after it (a letter or an opening bracket right after it multiplies). */
const OPERATOR_AFTER = /^\s*(\\cdot|\\times|[/×·*^_!]|[A-Za-z0-9(\\])/;

/**
 * The operator beside the placeholder at line[start … end) that would take only part of
 * `value`, if value is a product or signed and no bracket encloses it; '' otherwise. Words
 * beside a number in the text are not operators: a letter counts only inside a formula,
 * where juxtaposition multiplies, and a minus before only for a signed value.
 * @param {string} line
 * @param {number} start
 * @param {number} end
 * @param {string} value
 */
export function unbracketedOperator(line, start, end, value) {
  if (!COMPOUND.test(value)) return '';
  const inMath = (line.slice(0, start).match(/(?<!\\)\$/g)?.length ?? 0) % 2 === 1;
  const head = line.slice(0, start);
  const tail = line.slice(end);
  // A TeX command beside it: a relation or a space separates, a symbol (\pi) multiplies.
  const commandBefore = /\\([A-Za-z]+)\s*$/.exec(head)?.[1];
  const commandAfter = /^\s*\\([A-Za-z]+)/.exec(tail)?.[1];
  const before = commandBefore
    ? SEPARATING_COMMANDS.test(commandBefore) ? '' : `\\${commandBefore}` // prettier-ignore
    : (OPERATOR_BEFORE.exec(head)?.[1] ?? '');
  const after = commandAfter
    ? SEPARATING_COMMANDS.test(commandAfter) ? '' : `\\${commandAfter}` // prettier-ignore
    : (OPERATOR_AFTER.exec(tail)?.[1] ?? '');
  const letter = (/** @type {string} */ op) => /^[A-Za-z0-9}(]$/.test(op);
  const signed = /^\s*[-−+]/.test(value);
  if (before && (inMath || !letter(before)) && (signed || !/^[-−]$/.test(before))) return before;
  if (after && (inMath || !letter(after))) return after;
  return '';
}

/**
 * Replaces each `{{name}}` of `source` by `quotes[name]` and each `{{figure name}}` line by the
 * figure's slot element, line by line (so line numbers stay those of the file).
 * @param {string} source
 * @param {{ file: string, quotes: Record<string, string>, slots: readonly string[] }} context
 * @returns {{ text: string, figures: string[] }}
 */
export function fillPlaceholders(source, { file, quotes, slots }) {
  const figures = [];
  const lines = source.split('\n').map((line, k) => {
    const fail = (message) => {
      throw new WriteupError(file, k + 1, message);
    };
    const slot = SLOT_LINE.exec(line);
    if (slot) {
      const name = slot[1];
      if (!slots.includes(name)) {
        fail(
          `{{figure ${name}}}: no figure is called "${name}" (the figures: ${slots.join(', ')})`,
        );
      }
      if (figures.includes(name)) fail(`{{figure ${name}}} is placed twice in this section`);
      figures.push(name);
      return `<div class="figure-slot" data-figure="${name}"></div>`;
    }
    return line.replace(PLACEHOLDER, (whole, inner, at) => {
      if (/^\s*figure\b/.test(inner)) fail(`${whole}: a figure slot stands on a line of its own`);
      const name = NAME.exec(inner)?.[1];
      if (!name) fail(`${whole} is not a placeholder: write {{name}} or {{figure name}}`);
      if (!Object.hasOwn(quotes, /** @type {string} */ (name))) {
        fail(`unknown placeholder ${whole} (the names are in src/ui/page/quotes.js)`);
      }
      const value = quotes[/** @type {string} */ (name)];
      const operator = unbracketedOperator(line, at, at + whole.length, value);
      if (operator) {
        fail(
          `${whole} is “${value}”, a product or a signed number, next to “${operator}”: ` +
            `write (${whole}) so that the operator takes the whole number`,
        );
      }
      return value;
    });
  });
  return { text: lines.join('\n'), figures };
}

/**
 * Renders each formula of `tokens` into token.meta.html, failing with the formula's line, and
 * fails on a `$` left in the text (a formula that was not closed).
 * @param {any[]} tokens markdown-it's block tokens
 * @param {string} file
 */
function typesetTokens(tokens, file) {
  for (const token of tokens) {
    const first = token.map ? token.map[0] + 1 : 1;
    if (token.type.startsWith('math_block')) {
      token.meta = {
        html: typeset(token.content, true, (message) => {
          throw new WriteupError(file, first, message);
        }),
      };
    }
    if (token.type !== 'inline' || !token.children) continue;
    let line = first;
    for (const child of token.children) {
      const fail = (message) => {
        throw new WriteupError(file, line, message);
      };
      if (child.type === 'softbreak' || child.type === 'hardbreak') line += 1;
      else if (child.type.startsWith('math_inline')) {
        child.meta = { html: typeset(child.content, child.type === 'math_inline_double', fail) };
      } else if (child.type === 'text' && child.content.includes('$')) {
        fail(`a $ that opens no formula (write \\$ for a dollar sign): “${child.content.trim()}”`);
      }
    }
  }
}

/**
 * Section headings: `#` is the section's title (once, first); `##` and below become h3, h4, …
 * (the page's h2 is the section's), and a trailing `{#id}` sets the heading's id.
 * @param {any[]} tokens
 * @param {string} file
 * @returns {string} the title's Markdown
 */
function takeTitle(tokens, file) {
  const open = tokens[0];
  if (open?.type !== 'heading_open' || open.tag !== 'h1') {
    throw new WriteupError(
      file,
      (open?.map?.[0] ?? 0) + 1,
      'a section starts with its title, “# Title”',
    );
  }
  const title = tokens[1].content;
  tokens.splice(0, 3);
  for (let i = 0; i < tokens.length; i++) {
    const token = tokens[i];
    if (token.type !== 'heading_open' && token.type !== 'heading_close') continue;
    const level = Number(token.tag.slice(1));
    if (level === 1) {
      throw new WriteupError(
        file,
        (token.map?.[0] ?? 0) + 1,
        'a section has one “# Title”; use ## below it',
      );
    }
    token.tag = `h${level + 1}`;
    if (token.type === 'heading_open') {
      const inline = tokens[i + 1];
      const id = HEADING_ID.exec(inline.content)?.[1];
      if (id) {
        token.attrSet('id', id);
        inline.content = inline.content.replace(HEADING_ID, '');
        const last = inline.children[inline.children.length - 1];
        last.content = last.content.replace(HEADING_ID, '');
      }
    }
  }
  return title;
}

/**
 * The HTML of `tokens` with PART_BREAK between top-level blocks, so that a part holds at most
 * PART_CHARS characters unless one block alone is longer (a block is never split): without
 * the marks, what rendering them at once gives.
 * @param {any[]} tokens
 * @param {object} env
 * @param {number} [partChars]
 */
function renderInParts(tokens, env, partChars = PART_CHARS) {
  /** @type {string[]} */
  const blocks = [];
  let start = 0;
  for (let i = 1; i <= tokens.length; i++) {
    // A top-level block starts at i: an opening token, or one that is a whole block.
    if (i < tokens.length && (tokens[i].level !== 0 || tokens[i].nesting === -1)) continue;
    blocks.push(markdown.renderer.render(tokens.slice(start, i), markdown.options, env));
    start = i;
  }
  /** @type {string[]} */
  const parts = [];
  let part = '';
  for (const block of blocks) {
    if (part && part.length + block.length > partChars) {
      parts.push(part);
      part = '';
    }
    part += block;
  }
  if (part) parts.push(part);
  return parts.join(PART_BREAK);
}

/**
 * Renders one section file.
 * @param {string} file the path shown in errors
 * @param {string} source the file's Markdown
 * @param {{ quotes: Record<string, string>, slots: readonly string[], number?: number,
 *   partChars?: number }} data `partChars`: the parts' length (PART_CHARS)
 * @returns {{ id: string, number: number, title: string, html: string, figures: string[] }}
 */
export function renderSection(file, source, { quotes, slots, number = 1, partChars }) {
  const match = SECTION_FILE.exec(basename(file));
  if (!match) throw new WriteupError(file, 1, 'a section file is named NN-id.md (01-problem.md)');
  const id = match[2];
  const { text, figures } = fillPlaceholders(source, { file, quotes, slots });
  const env = {};
  const tokens = markdown.parse(text, env);
  const titleSource = takeTitle(tokens, file);
  typesetTokens(tokens, file);
  const titleTokens = markdown.parseInline(titleSource, env);
  typesetTokens(titleTokens, file);
  const title = markdown.renderer.render(titleTokens, markdown.options, env);
  const body = renderInParts(tokens, env, partChars);
  const html =
    `<section id="${id}" class="writeup-section" aria-labelledby="${id}-title">` +
    `<h2 id="${id}-title"><span class="section-number">${number}.</span> ${title}</h2>` +
    `${body}</section>`;
  return { id, number, title: titleSource.replace(/\$/g, ''), html, figures };
}

/** The section files of `dir`, in order. @param {string} dir */
export function sectionFiles(dir) {
  return readdirSync(dir)
    .filter((name) => SECTION_FILE.test(name))
    .sort()
    .map((name) => join(dir, name));
}

/**
 * Renders every section of `dir`.
 * @param {string} dir
 * @param {{ quotes: Record<string, string>, slots: readonly string[] }} data
 * @param {string} [root] file names in errors are relative to it
 */
export function renderWriteup(dir, data, root = process.cwd()) {
  const files = sectionFiles(dir);
  const sections = files.map((path, k) =>
    renderSection(relative(root, path), readFileSync(path, 'utf8'), { ...data, number: k + 1 }),
  );
  const seen = new Set();
  for (const s of sections) {
    if (seen.has(s.id)) throw new WriteupError(s.id, 1, `two sections have the id "${s.id}"`);
    seen.add(s.id);
  }
  return sections;
}

/** The module's code: the sections as data. @param {ReturnType<typeof renderWriteup>} sections */
const moduleCode = (sections) => `export default ${JSON.stringify(sections)};\n`;

/**
 * The Vite plugin.
 * @param {{ dir?: string, data: () => Promise<{ quotes: Record<string, string>, slots: readonly string[] }> }} options
 *   `dir`: the sections' folder; `data()`: the quotes and the figure slots' names.
 */
export function writeup({ dir = 'writeup', data }) {
  /** @type {string} */
  let root = process.cwd();
  /** @type {Promise<{ quotes: Record<string, string>, slots: readonly string[] }> | null} */
  let loaded = null;
  const load = () => (loaded ??= data());
  const folder = () => resolve(root, dir);
  return {
    name: 'writeup',
    /** @param {{ root: string }} config */
    configResolved(config) {
      root = config.root;
    },
    /** @param {string} id */
    resolveId(id) {
      return id === VIRTUAL_ID ? RESOLVED_ID : null;
    },
    /** @param {string} id */
    async load(id) {
      if (id !== RESOLVED_ID) return null;
      const sections = renderWriteup(folder(), await load(), root);
      // @ts-ignore: Rollup's plugin context
      for (const path of sectionFiles(folder())) this.addWatchFile(path);
      return moduleCode(sections);
    },
    /**
     * A saved section file is re-rendered and sent to the open page; a bad one is shown in
     * Vite's error overlay.
     * @param {{ file: string, server: any }} context
     */
    async handleHotUpdate({ file, server }) {
      if (resolve(file).indexOf(folder()) !== 0 || !file.endsWith('.md')) return undefined;
      const module = server.moduleGraph.getModuleById(RESOLVED_ID);
      if (module) server.moduleGraph.invalidateModule(module);
      const files = sectionFiles(folder());
      const k = files.indexOf(resolve(file));
      if (k < 0) {
        server.ws.send({ type: 'full-reload' });
        return [];
      }
      try {
        const section = renderSection(relative(root, file), readFileSync(file, 'utf8'), {
          ...(await load()),
          number: k + 1,
        });
        server.ws.send({ type: 'custom', event: 'writeup:section', data: section });
      } catch (err) {
        const e = /** @type {Error} */ (err);
        server.ws.send({
          type: 'error',
          err: { message: e.message, stack: '', plugin: 'writeup' },
        });
      }
      return [];
    },
  };
}
