// Submissions as "Download my project" makes them, for the grader's tests and its benchmark:
// the project's input (src/project/project.js's ProjectInput) of a student's code and
// discussion, and, for plain Node where Vite's ?raw imports do not exist, the same zip made by
// projectFiles and zipFiles from the site's files read from disk.
import { readFileSync } from 'node:fs';
import { p5WithoutTranslationFetch } from '../../src/project/p5File.js';
import { PROJECT_FOLDER, projectFiles, zipFiles } from '../../src/project/project.js';
import { phiToR } from '../../src/math/rotation.js';

/** A 1 × 1 PNG, as a capture (the grader counts a capture by its signature). */
export const PNG = Uint8Array.from(
  atob('iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg=='), // prettier-ignore
  (c) => c.charCodeAt(0),
);

/**
 * The input of "Download my project" for `code` and `discussion`, with two captures.
 * @param {string} code
 * @param {string} [discussion]
 */
export function projectInput(code, discussion = '') {
  return {
    kind: /** @type {'student'} */ ('student'),
    code,
    discussion,
    report: { date: '2026-04-09T12:00:00.000Z', summary: 'All 8 checks pass.', rows: [] },
    captures: [
      { scheme: 'linear', label: 'Linear, 4 levels', png: PNG },
      { scheme: 'four-point', label: '4-point, 4 levels', png: PNG },
    ],
    keyframes: [0, 1, 2, 3].map((i) => ({
      position: [i, 0, 0],
      rotation: phiToR([0, 0, 0.5 * i]),
    })),
    levels: 4,
    closed: false,
    speed: 0.5,
    date: new Date('2026-04-09T12:00:00Z'),
  };
}

const root = new URL('../../', import.meta.url);
const read = (/** @type {string} */ path) => readFileSync(new URL(path, root), 'utf8');

/** The site's files as src/project/index.js gives them, read from disk. */
export function diskSources() {
  return {
    index: read('src/project/site/index.html'),
    sketch: read('src/project/site/sketch.js'),
    style: read('src/project/site/style.css'),
    p5: p5WithoutTranslationFetch(read('node_modules/p5/lib/p5.min.js')),
    p5License: read('node_modules/p5/license.txt'),
    p5Version: '2.4.0',
  };
}

/**
 * The project zip of `code` and `discussion`, made as "Download my project" makes it.
 * @param {string} code
 * @param {string} [discussion]
 * @param {ReturnType<typeof diskSources>} [sources]
 */
export function diskProjectZip(code, discussion, sources = diskSources()) {
  const input = projectInput(code, discussion);
  return zipFiles(projectFiles(input, sources), { folder: PROJECT_FOLDER, date: input.date });
}

/** Rows of a CSV text as objects by its header (RFC 4180 quoting). */
export function parseCsv(text) {
  const rows = [];
  let row = [];
  let cell = '';
  let quoted = false;
  const body = text.replace(/^\ufeff/, '');
  for (let i = 0; i < body.length; i++) {
    const c = body[i];
    if (quoted) {
      if (c === '"' && body[i + 1] === '"') ((cell += '"'), i++);
      else if (c === '"') quoted = false;
      else cell += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') (row.push(cell), (cell = ''));
    else if (c === '\r' && body[i + 1] === '\n')
      row.push(cell), rows.push(row), (row = []), (cell = ''), i++; // prettier-ignore
    else cell += c;
  }
  const [header, ...rest] = rows;
  return { header, rows: Object.fromEntries(rest.map((r) => [r[0], Object.fromEntries(header.map((h, k) => [h, r[k]]))])) }; // prettier-ignore
}
