// The assignment's web site as a zip ("Create a web site to post your applets … send the
// link to the web site and the zipped source code"), in the p5.js web editor's layout:
//   index.html   the page: the applet, then the discussion, the captures and the check results
//   sketch.js    the applet (p5 global mode), calling the student's functions
//   style.css    the page's style
//   student.js   the student's code exactly as typed (the template's, for the starter)
//   keyframes.js the keyframes, levels, closed and speed of the page when downloaded
//   p5.min.js    p5.js (with its load-time translation fetch removed, p5File.js)
//   p5.license.txt  p5's licence (LGPL 2.1)
//   images/linear.png, images/four-point.png  the captures, when there are any
// Every part the student has not made yet is left out, with a note on the page saying so.
// The page's text from the student is escaped: it is shown, never run.
import { strToU8, zipSync } from 'fflate';

/**
 * @typedef {import('../math/types.js').KeyframeLike} KeyframeLike
 *   rotation column-major, as in src/math
 * @typedef {{ group: string, title: string, status: string, error: string }} ResultRow
 * @typedef {{ date: string, summary: string, rows: ResultRow[], sha256?: string }} CheckReport
 *   the results of the checks run on the code of SHA-256 `sha256` (student.js, as packed);
 *   no rows when the run ended without results (its message is the summary)
 * @typedef {{ scheme: string, label: string, png: Uint8Array }} Capture
 * @typedef {{ index: string, sketch: string, style: string, p5: string, p5License: string,
 *   p5Version: string }} SiteSources the site's fixed files (src/project/site/) and p5
 * @typedef {{ kind: 'student' | 'starter', code: string, discussion?: string,
 *   report?: CheckReport | null, captures?: Capture[], keyframes: KeyframeLike[],
 *   levels: number, closed: boolean, speed: number, date: Date }} ProjectInput
 */

/** The folder the zip's files are in: the name of the assignment's Processing project. */
export const PROJECT_FOLDER = 'interpolation';

/**
 * `text` with &, <, >, " and ' written as entities, safe inside HTML text and attributes.
 * @param {string} text
 * @returns {string}
 */
export function escapeHtml(text) {
  return String(text).replace(
    /[&<>"']/g,
    (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c] ?? c,
  );
}

/** A paragraph of the note kind: what is missing and how to add it. */
const note = (/** @type {string} */ text) => `<p class="note">${escapeHtml(text)}</p>`;

/**
 * keyframes.js: the keyframes as the assignment writes them, x a position and R three rows.
 * @param {ProjectInput} input
 * @returns {string}
 */
export function keyframesScript({ keyframes, levels, closed, speed, date }) {
  const rows = keyframes.map(({ position: p, rotation: r }) => {
    const R = [0, 1, 2].map((i) => `[${r[i]}, ${r[3 + i]}, ${r[6 + i]}]`);
    return `  { x: [${p[0]}, ${p[1]}, ${p[2]}], R: [${R.join(', ')}] },`;
  });
  return [
    `// The keyframes of the page on ${date.toISOString().slice(0, 10)}: x the position, R the`,
    '// rotation as 3 rows (R[i][j] is row i, column j).',
    'const KEYFRAMES = [',
    ...rows,
    '];',
    '',
    '// How many times the keyframes are subdivided, whether the path is a closed loop, and',
    '// how fast the object moves, in keyframe intervals a second.',
    `const LEVELS = ${levels};`,
    `const CLOSED = ${closed};`,
    `const SPEED = ${speed};`,
    '',
  ].join('\n');
}

/**
 * The HTML of the check results, or a note when the checks have not been run.
 * @param {CheckReport | null | undefined} report
 * @param {'student' | 'starter'} kind
 * @returns {string}
 */
export function resultsHtml(report, kind) {
  if (kind === 'starter') return note('Run the checks on the class page and their results go here.'); // prettier-ignore
  if (!report) {
    return note('No check results: the checks were not run before this project was downloaded.');
  }
  const when = new Date(report.date);
  const code = report.sha256
    ? ` on the student.js of this project (SHA-256 <code>${escapeHtml(report.sha256)}</code>)`
    : '';
  const checked = `<p>Checked on <time datetime="${escapeHtml(report.date)}">${escapeHtml(when.toUTCString())}</time>${code}: ${escapeHtml(report.summary)}</p>`; // prettier-ignore
  if (report.rows.length === 0) return checked;
  const rows = report.rows.map(
    (row) =>
      `<tr class="${row.status === 'fail' ? 'fail' : ''}"><td>${escapeHtml(row.group)}</td>` +
      `<td>${escapeHtml(row.title)}</td><td>${escapeHtml(statusText(row.status))}</td>` +
      `<td>${escapeHtml(row.error)}</td></tr>`,
  );
  return [
    checked,
    '<table>',
    '<thead><tr><th>Function</th><th>Check</th><th>Result</th><th>Worst error</th></tr></thead>',
    `<tbody>${rows.join('')}</tbody>`,
    '</table>',
  ].join('\n');
}

/** The words of a check's status. */
function statusText(/** @type {string} */ status) {
  return { pass: '✓ Pass', fail: '✗ Fail', missing: '○ Not written yet' }[status] ?? status;
}

/**
 * The HTML of the captures, or a note when there are none.
 * @param {Capture[]} captures
 * @param {'student' | 'starter'} kind
 * @returns {string}
 */
export function capturesHtml(captures, kind) {
  if (captures.length === 0) {
    return note(
      kind === 'starter'
        ? 'Capture the linear and the 4-point path and put the images here.'
        : 'No captures: “Capture linear and 4-point side by side” on the class page makes them.',
    );
  }
  return captures
    .map(
      (c) =>
        `<figure><img src="images/${escapeHtml(c.scheme)}.png" alt="${escapeHtml(c.label)} path" />` +
        `<figcaption>${escapeHtml(c.label)}</figcaption></figure>`,
    )
    .join('\n');
}

/**
 * The HTML of the discussion, or a note when there is none.
 * @param {string | undefined} discussion
 * @param {'student' | 'starter'} kind
 * @returns {string}
 */
export function discussionHtml(discussion, kind) {
  if (kind === 'starter' || !discussion?.trim()) {
    return note(
      kind === 'starter'
        ? 'Say here what went wrong when R is interpolated directly (eq. 6), and why.'
        : 'No discussion yet: write it in “What went wrong, in your words” on the class page.',
    );
  }
  return `<div class="discussion">${escapeHtml(discussion.trim())}</div>`;
}

/**
 * The site's files by their path in the zip: text, or bytes for the images.
 * @param {ProjectInput} input
 * @param {SiteSources} sources
 * @returns {Record<string, string | Uint8Array>}
 */
export function projectFiles(input, sources) {
  const captures = input.kind === 'starter' ? [] : (input.captures ?? []);
  const title =
    input.kind === 'starter'
      ? 'Project 2: interpolation of position and orientation (starter)'
      : 'Project 2: interpolation of position and orientation';
  const fill = /** @type {Record<string, string>} */ ({
    TITLE: escapeHtml(title),
    LEVELS: String(input.levels),
    P5_VERSION: escapeHtml(sources.p5Version),
    DISCUSSION: discussionHtml(input.discussion, input.kind),
    CAPTURES: capturesHtml(captures, input.kind),
    RESULTS: resultsHtml(input.report, input.kind),
  });
  const index = sources.index.replace(/\{\{([A-Z0-9_]+)\}\}/g, (whole, name) => {
    if (!(name in fill)) throw new Error(`index.html: no value for ${whole}`);
    return fill[name];
  });
  /** @type {Record<string, string | Uint8Array>} */
  const files = {
    'index.html': index,
    'sketch.js': sources.sketch,
    'style.css': sources.style,
    'student.js': input.code,
    'keyframes.js': keyframesScript(input),
    'p5.min.js': sources.p5,
    'p5.license.txt': sources.p5License,
  };
  for (const c of captures) files[`images/${c.scheme}.png`] = c.png;
  return files;
}

/**
 * The zip of `files` in PROJECT_FOLDER (or `folder`), dated `date`.
 * @param {Record<string, string | Uint8Array>} files
 * @param {{ folder?: string, date: Date }} options
 * @returns {Uint8Array}
 */
export function zipFiles(files, { folder = PROJECT_FOLDER, date }) {
  /** @type {import('fflate').Zippable} */
  const entries = {};
  for (const [path, content] of Object.entries(files)) {
    const bytes = typeof content === 'string' ? strToU8(content) : content;
    // PNGs are compressed already.
    entries[`${folder}/${path}`] = [bytes, { level: path.endsWith('.png') ? 0 : 6, mtime: date }];
  }
  return zipSync(entries);
}
