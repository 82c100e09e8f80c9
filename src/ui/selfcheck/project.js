/**
 * "Download my project" and "Download the starter project": the assignment's web site as a
 * zip (src/project/), made from what the panel holds (the code as typed, the discussion, the
 * latest check results with their date), the linear and 4-point captures of the write-up's
 * side-by-side figure, and the page's keyframes and settings. The zip writer and p5.min.js
 * are loaded on the first press only.
 */
import { sha256Hex } from '../../project/sha256.js';
import { validateSubdivideRows } from '../../selfcheck/subdivideAnswer.js';
import { TEMPLATE } from '../../selfcheck/template.js';
import { h } from '../dom.js';
import { download } from '../sharing/sharing.js';
import { formatError } from './format.js';

/**
 * @typedef {import('../../project/project.js').CheckReport} CheckReport
 * @typedef {import('../../project/project.js').Capture} Capture
 */

/** The scheme of each capture of the side-by-side figure, by the start of its caption. */
const CAPTURE_SCHEMES = [
  ['Linear', 'linear'],
  ['4-point', 'four-point'],
];

/**
 * The check results of a run on `source`, as the project's page shows them: one row per check
 * of the conversions and of each subdivide function, with its worst error in words, and the
 * SHA-256 of the code they belong to. A run that ended without results (a time-out, code that
 * does not parse) has no rows, and its message as the summary.
 * @param {{ type: string, message?: string,
 *   rows?: import('../../selfcheck/protocol.js').CheckRow[], subdivideRows?: unknown }} answer the
 *   panel's answer of the run
 * @param {string} summary the panel's summary line
 * @param {Date} date
 * @param {string} source the code that was checked
 * @returns {CheckReport}
 */
export function checkReport(answer, summary, date, source) {
  const sha256 = sha256Hex(source);
  if (answer.type !== 'checks' || !answer.rows) {
    return { date: date.toISOString(), summary: String(answer.message ?? summary), rows: [], sha256 }; // prettier-ignore
  }
  /** @param {{ status: unknown, worst: { message?: string | null, error?: number | null } | null }} row either kind of checked row */
  const errorText = (row) =>
    row.worst?.message ?? (row.status === 'missing' ? '—' : formatError(row.worst?.error));
  const rows = answer.rows.map((row) => ({
    group: 'phiToR and RTophi',
    title: String(row.title),
    status: String(row.status),
    error: errorText(row),
  }));
  /** @type {ReturnType<typeof validateSubdivideRows>} */
  let subdivideRows = [];
  try {
    subdivideRows = validateSubdivideRows(answer.subdivideRows ?? []);
  } catch {
    // The panel says why they cannot be shown; the project leaves them out.
  }
  for (const row of subdivideRows) {
    rows.push({
      group: String(row.fn),
      title: String(row.title),
      status: String(row.status),
      error: errorText(row),
    });
  }
  return { date: date.toISOString(), summary, rows, sha256 };
}

/**
 * The PNG bytes of a shown image, drawn again into a canvas (the page's content security
 * policy lets it show blob: images but not fetch them).
 * @param {HTMLImageElement} img
 * @returns {Promise<Uint8Array>}
 */
async function pngOf(img) {
  await img.decode();
  const canvas = document.createElement('canvas');
  canvas.width = img.naturalWidth;
  canvas.height = img.naturalHeight;
  canvas.getContext('2d')?.drawImage(img, 0, 0);
  const blob = await new Promise(
    (resolve, reject) =>
    canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the capture could not be read'))), 'image/png'), // prettier-ignore
  );
  return new Uint8Array(await /** @type {Blob} */ (blob).arrayBuffer());
}

/**
 * The linear and 4-point captures shown in the write-up's side-by-side figure, as PNG bytes.
 * @param {ParentNode} root
 * @returns {Promise<Capture[]>}
 */
export async function sideBySideCaptures(root = document) {
  const captures = [];
  for (const figure of Array.from(root.querySelectorAll('#side-by-side figure'))) {
    const img = figure.querySelector('img');
    const label = figure.querySelector('figcaption')?.textContent ?? '';
    const scheme = CAPTURE_SCHEMES.find(([start]) => label.startsWith(start))?.[1];
    if (!img || !scheme) continue;
    captures.push({ scheme, label, png: await pngOf(img) });
  }
  return captures;
}

/**
 * The two download buttons and their status line. `getCode` and `getDiscussion` read the
 * panel; `getReport(code)` resolves to the results of the checks run on exactly `code` (the
 * panel runs them again when the code changed since its last run); `app` gives the
 * keyframes, levels, closed and speed.
 * @param {import('../../app.js').PoseApp} app
 * @param {{ getCode: () => string, getDiscussion: () => string,
 *   getReport: (code: string) => Promise<CheckReport | null> }} panel
 */
export function createProjectDownloads(app, { getCode, getDiscussion, getReport }) {
  // A live region without the status role: the panel's own status line is its one `status`.
  const status = h('p', { class: 'self-check-project-status', 'aria-live': 'polite' });
  const mine = h('button', { type: 'button', id: 'download-project', text: 'Download my project' }); // prettier-ignore
  const starter = h('button', { type: 'button', id: 'download-starter', text: 'Download the starter project' }); // prettier-ignore

  /**
   * @param {'student' | 'starter'} kind
   * @param {HTMLButtonElement} button
   */
  async function build(kind, button) {
    button.disabled = true;
    status.dataset.kind = 'busy';
    status.textContent = 'Making the zip…';
    try {
      const code = kind === 'student' ? getCode() : TEMPLATE;
      const report = kind === 'student' ? await getReport(code) : null;
      status.textContent = 'Making the zip…';
      const captures = kind === 'student' ? await sideBySideCaptures() : [];
      const { buildProjectZip } = await import('../../project/index.js');
      const zip = buildProjectZip({
        kind,
        code,
        discussion: kind === 'student' ? getDiscussion() : '',
        report,
        captures,
        keyframes: app.keyframes,
        levels: app.levels,
        closed: Boolean(app.closed),
        speed: app.speed,
        date: new Date(),
      });
      download(
        zip.name,
        new Blob([/** @type {Uint8Array<ArrayBuffer>} */ (zip.bytes)], { type: 'application/zip' }),
      );
      status.dataset.kind = 'ok';
      status.dataset.files = zip.files.join(' ');
      status.textContent = `Saved ${zip.name} (${Math.round(zip.bytes.length / 1024)} kB, ${zip.files.length} files): open index.html in its folder.`; // prettier-ignore
      return zip;
    } catch (error) {
      status.dataset.kind = 'error';
      status.textContent = `The project could not be made: ${error instanceof Error ? error.message : String(error)}`; // prettier-ignore
      return null;
    } finally {
      button.disabled = false;
    }
  }

  mine.addEventListener('click', () => build('student', mine));
  starter.addEventListener('click', () => build('starter', starter));
  const element = h('div', { class: 'self-check-project' }, [
    h('h3', { text: 'Take it with you' }),
    h('p', {
      class: 'self-check-about',
      text:
        'Your project is the assignment’s web site as a zip: index.html with the applet, your ' +
        'discussion, the check results of the code it packs (run again if you edited it since) and the linear and 4-point captures, sketch.js, ' +
        'your code as student.js, style.css and p5.min.js. It opens from the folder, offline, ' +
        'and uploads to the p5.js web editor or any web host. The starter is the same site ' +
        'with the template’s empty functions, for a class.',
    }),
    h('div', { class: 'self-check-actions' }, [mine, starter]),
    status,
  ]);
  return {
    element,
    downloadProject: () => build('student', mine),
    downloadStarter: () => build('starter', starter),
  };
}
