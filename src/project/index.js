// "Download my project" and "Download the starter project": the site's files, p5.min.js and
// its licence are in this chunk, loaded only when a download is asked for (1 MB of p5 that
// the page itself never needs before its first frame). Pure but for Vite's `?raw` imports.
import index from './site/index.html?raw';
import sketch from './site/sketch.js?raw';
import style from './site/style.css?raw';
import p5Min from '../../node_modules/p5/lib/p5.min.js?raw';
import p5License from '../../node_modules/p5/license.txt?raw';
import { p5WithoutTranslationFetch } from './p5File.js';
import { PROJECT_FOLDER, projectFiles, zipFiles } from './project.js';

export { PROJECT_FOLDER };

/** The version in p5.min.js's first line (`/*! p5.js v2.4.0 …`). */
const P5_VERSION = /p5\.js v([\d.]+)/.exec(p5Min.slice(0, 200))?.[1] ?? 'unknown';

/** @type {import('./project.js').SiteSources | null} */
let sources = null;

/**
 * The site's fixed files, p5 without its translation fetch included (made once).
 * @returns {import('./project.js').SiteSources}
 */
export function siteSources() {
  sources ??= {
    index,
    sketch,
    style,
    p5: p5WithoutTranslationFetch(p5Min),
    p5License,
    p5Version: P5_VERSION,
  };
  return sources;
}

/**
 * The zip of the project `input` describes: `{ name, bytes }`, name the file to save.
 * @param {import('./project.js').ProjectInput} input
 * @returns {{ name: string, bytes: Uint8Array, files: string[] }}
 */
export function buildProjectZip(input) {
  const files = projectFiles(input, siteSources());
  const folder = input.kind === 'starter' ? `${PROJECT_FOLDER}-starter` : PROJECT_FOLDER;
  return {
    name: `${folder}.zip`,
    bytes: zipFiles(files, { folder, date: input.date }),
    files: Object.keys(files).map((path) => `${folder}/${path}`),
  };
}
