/**
 * The "Grade submissions" page (grade.html), for instructors without a terminal: drop a
 * folder or many zips, and each is graded as `npm run grade` grades it (src/grade/grade.js),
 * its code checked in the self-check's own supervisor and worker (src/grade/runChecks.js),
 * one submission at a time a spare core. The table is the one grades.html shows
 * (src/grade/report.js), with a link to download grades.csv. The files are read in the page
 * and never sent anywhere; the captures are shown from blob: URLs.
 * A damaged copy of the page kept by the service worker is repaired as the class page's is
 * (public/cache-repair.js, loaded before this module): at `load` when this module never ran,
 * and when the checks' chunk fails to load (importChunk).
 */
import { gradesCsv } from '../../grade/csv.js';
import { gradeClass } from '../../grade/grade.js';
import { enableSorting, GRADES_CSS, gradesTableHtml } from '../../grade/report.js';
import { checkInPageWorker, importClient } from '../../grade/runChecks.js';
import { MAX_ZIP_BYTES } from '../../grade/limits.js';
import { InputError, messageOf } from '../../state/messages.js';
import { h, replace } from '../dom.js';
import { importChunk } from '../lazy.js';

// The page's code has started (it and every module it imports ran): public/cache-repair.js
// checks the kept copy at `load` when it has not. Neither this module nor any it imports awaits
// at its top level, so this has run by `load` whenever they all could.
document.documentElement.dataset.started = 'true';

/**
 * Imports the self-check's client. A chunk that fails to load has the kept copy checked and
 * repaired (importChunk; the page then reloads once); otherwise an InputError says why.
 */
async function loadChecks() {
  try {
    return await importChunk('the checks', importClient);
  } catch (err) {
    if (err instanceof InputError) throw err;
    throw new InputError(`The checks could not be loaded (${err instanceof Error ? err.message : String(err)}). Reload the page to try again.`); // prettier-ignore
  }
}

/**
 * The .zip files of a drop: files as they are, folders read through (their entries' paths
 * kept as the files' names).
 * @param {DataTransfer} transfer
 * @returns {Promise<{ name: string, file: File }[]>}
 */
async function droppedZips(transfer) {
  /** @type {{ name: string, file: File }[]} */
  const found = [];
  /** @param {FileSystemEntry} entry */
  const walk = async (entry) => {
    if (entry.isFile) {
      const fileEntry = /** @type {FileSystemFileEntry} */ (entry);
      /** @type {File} */
      const file = await new Promise((resolve, reject) => fileEntry.file(resolve, reject));
      found.push({ name: entry.fullPath.replace(/^\//, ''), file });
    } else if (entry.isDirectory) {
      const reader = /** @type {FileSystemDirectoryEntry} */ (entry).createReader();
      for (;;) {
        /** @type {FileSystemEntry[]} */
        const batch = await new Promise((resolve, reject) => reader.readEntries(resolve, reject));
        if (batch.length === 0) break;
        for (const child of batch) await walk(child);
      }
    }
  };
  const entries = Array.from(transfer.items, (item) => item.webkitGetAsEntry?.()).filter(
    (e) => !!e,
  );
  if (entries.length > 0) for (const entry of entries) await walk(entry);
  else for (const file of Array.from(transfer.files)) found.push({ name: file.name, file });
  return found.filter(({ name }) => /\.zip$/i.test(name));
}

/**
 * The submissions of a list of files, each read when it is graded, or a problem for a file
 * too large to read.
 * @param {{ name: string, file: File }[]} files
 */
function submissionsOf(files) {
  const sorted = [...files].sort((a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
  return sorted.map(({ name, file }) =>
    file.size > MAX_ZIP_BYTES
      ? { file: name, problem: `The zip is ${Math.round(file.size / 2 ** 20)} MB, more than the ${MAX_ZIP_BYTES / 2 ** 20} MB a submission may have.` } // prettier-ignore
      : { file: name, read: async () => new Uint8Array(await file.arrayBuffer()) },
  );
}

/** Builds the page into `root`. */
function initGradePage(root = /** @type {HTMLElement} */ (document.getElementById('grade'))) {
  const style = h('style', { text: GRADES_CSS });
  const files = h('input', { type: 'file', id: 'grade-files', multiple: true, accept: '.zip,application/zip' }); // prettier-ignore
  const folder = h('input', { type: 'file', id: 'grade-folder', webkitdirectory: true });
  const zone = h('div', { class: 'grade-drop', id: 'grade-drop', tabindex: '0' }, [
    h('p', { text: 'Drop a folder of submissions, or their zips, here; or choose them:' }),
    h('p', {}, [
      h('label', { for: 'grade-files', text: 'Zips ' }),
      files,
      ' ',
      h('label', { for: 'grade-folder', text: 'A folder ' }),
      folder,
    ]),
  ]);
  const status = h('p', { id: 'grade-status', role: 'status', 'aria-live': 'polite' });
  const csvLink = h('a', { id: 'grade-csv', download: 'grades.csv', hidden: true, text: 'Download grades.csv' }); // prettier-ignore
  const table = h('div', { id: 'grade-table' });
  replace(root, style, zone, status, h('p', {}, [csvLink]), table);

  /** @type {string[]} */
  let urls = [];
  let run = 0;

  /** @param {{ name: string, file: File }[]} chosen */
  async function grade(chosen) {
    const mine = ++run;
    for (const url of urls) URL.revokeObjectURL(url);
    urls = [];
    csvLink.hidden = true;
    table.dataset.graded = '0';
    replace(table);
    if (chosen.length === 0) {
      status.textContent = 'No .zip file among those: choose the students’ project zips.';
      return;
    }
    status.textContent = `Reading ${chosen.length} zip${chosen.length === 1 ? '' : 's'}…`;
    const submissions = submissionsOf(chosen);
    const cores = navigator.hardwareConcurrency || 2;
    let grades;
    try {
      grades = await gradeClass(submissions, {
        check: (source) => checkInPageWorker(source, loadChecks),
        concurrency: Math.max(1, Math.floor(cores / 2)),
        onGraded: (_, done, total) => {
          if (mine === run) status.textContent = `Graded ${done} of ${total}…`;
        },
      });
    } catch (err) {
      if (mine === run) status.textContent = `No submission was graded. ${messageOf(err)}`;
      console.error(err);
      return;
    }
    if (mine !== run) return;
    const html = gradesTableHtml(grades, {
      pageUrl: './index.html',
      captureUrl: (_, capture) => {
        if (capture.bytes.length === 0) return null;
        const url = URL.createObjectURL(new Blob([/** @type {Uint8Array<ArrayBuffer>} */ (capture.bytes)], { type: 'image/png' })); // prettier-ignore
        urls.push(url);
        return url;
      },
    });
    // Made by report.js, every text of a submission escaped; the page's policy runs no
    // script but its own in any case.
    table.innerHTML = html;
    const element = table.querySelector('table');
    if (element) enableSorting(/** @type {HTMLTableElement} */ (element));
    const csvUrl = URL.createObjectURL(new Blob([gradesCsv(grades)], { type: 'text/csv' }));
    urls.push(csvUrl);
    csvLink.href = csvUrl;
    csvLink.hidden = false;
    const problems = grades.filter((g) => g.problem).length;
    status.textContent = `Graded ${grades.length} submission${grades.length === 1 ? '' : 's'}, ${problems} with a problem.`; // prettier-ignore
    table.dataset.graded = String(grades.length);
  }

  const pick = (/** @type {HTMLInputElement} */ input) => () =>
    grade(Array.from(input.files ?? [], (file) => ({ name: file.webkitRelativePath || file.name, file })).filter(({ name }) => /\.zip$/i.test(name))); // prettier-ignore
  files.addEventListener('change', pick(files));
  folder.addEventListener('change', pick(folder));
  zone.addEventListener('dragover', (event) => {
    event.preventDefault();
    zone.classList.add('over');
  });
  zone.addEventListener('dragleave', () => zone.classList.remove('over'));
  zone.addEventListener('drop', async (event) => {
    event.preventDefault();
    zone.classList.remove('over');
    if (event.dataTransfer) grade(await droppedZips(event.dataTransfer));
  });
}

initGradePage();
