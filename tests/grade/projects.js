// Submissions as "Download my project" makes them, for the grader's tests and its benchmark:
// the project's input (src/project/project.js's ProjectInput) of a student's code and
// discussion, and, for plain Node where Vite's ?raw imports do not exist, the same zip made by
// projectFiles and zipFiles from the site's files read from disk.
import { readFileSync } from 'node:fs';
import { p5WithoutTranslationFetch } from '../../src/project/p5File.js';
import { PROJECT_FOLDER, projectFiles, zipFiles } from '../../src/project/project.js';
import { phiToR } from '../../src/math/rotation.js';

/** Bytes that start as a PNG does (the grader counts a capture by its signature). */
export const PNG = new Uint8Array([137, 80, 78, 71, 13, 10, 26, 10, 0, 0, 0, 13, 73, 72, 68, 82]);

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
