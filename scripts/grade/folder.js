// `npm run grade -- FOLDER`: every .zip of FOLDER graded by the page's checks in worker threads
// (pool.js), each unzipped into FOLDER/submissions/<name>/ (so that grades.html can link each
// student's site and captures), and FOLDER/grades.csv and FOLDER/grades.html written. The
// grading itself is src/grade/grade.js's, the same as the "Grade submissions" page's.
import { lstat, mkdir, readdir, readFile, rm, stat, writeFile } from 'node:fs/promises';
import { dirname, join, resolve, sep } from 'node:path';
import { gradeClass } from '../../src/grade/grade.js';
import { gradesCsv } from '../../src/grade/csv.js';
import { MAX_ZIP_BYTES } from '../../src/grade/limits.js';
import { gradesDocument } from '../../src/grade/report.js';
import { createCheckPool } from './pool.js';

/** The folder, inside FOLDER, that the submissions are unzipped into. */
export const SUBMISSIONS = 'submissions';

/**
 * The folder name of a zip's files: its name without .zip, only letters, digits, '.', '_' and
 * '-', never starting with a dot, unique among `taken`.
 * @param {string} file
 * @param {Set<string>} taken
 */
export function folderName(file, taken) {
  const base = file.replace(/\.zip$/i, '').replace(/[^\w.-]/g, '_').replace(/^\.+/, '') || 'submission'; // prettier-ignore
  let name = base;
  for (let k = 2; taken.has(name.toLowerCase()); k++) name = `${base}-${k}`;
  taken.add(name.toLowerCase());
  return name;
}

/** A relative URL of path segments, each encoded. */
const urlOf = (/** @type {string[]} */ parts) => parts.flatMap((p) => p.split('/')).map(encodeURIComponent).join('/'); // prettier-ignore

/**
 * Writes `entries` (safe relative paths, zip.js) into `base`, which is emptied first.
 * @param {string} base
 * @param {Map<string, Uint8Array>} entries
 */
async function unzipInto(base, entries) {
  await rm(base, { recursive: true, force: true });
  await mkdir(base, { recursive: true });
  for (const [path, bytes] of entries) {
    const target = resolve(base, ...path.split('/'));
    if (!target.startsWith(base + sep)) throw new Error(`${path} would leave ${base}`);
    await mkdir(dirname(target), { recursive: true });
    await writeFile(target, bytes, { flag: 'wx' });
  }
}

/**
 * Throws when `path` (FOLDER/submissions) is a link or a file: each submission's folder in it
 * is emptied before it is unzipped, and through a link that would empty folders elsewhere
 * (a student's "Documents.zip" would take the linked folder's Documents).
 * @param {string} path
 */
async function refuseLinkedSubmissions(path) {
  let info;
  try {
    info = await lstat(path);
  } catch {
    return;
  }
  if (info.isSymbolicLink() || !info.isDirectory()) {
    throw new Error(`${path} is ${info.isSymbolicLink() ? 'a link' : 'not a folder'}: the grader unzips each submission into a folder of its own there, emptied first. Move it away, or grade with --no-unzip.`); // prettier-ignore
  }
}

/**
 * Grades every .zip of `folder` and writes grades.csv and grades.html there. Returns
 * `{ grades, csv, html }` (the paths written). `workers`: threads (one a core by default);
 * `unzip`: whether to unzip each submission (for the links of grades.html);
 * `onGraded(grade, done, total)` after each.
 * @param {string} folder
 * @param {{ workers?: number, unzip?: boolean, onGraded?: (grade: any, done: number, total: number) => void }} [options]
 */
export async function gradeFolder(folder, { workers, unzip = true, onGraded } = {}) {
  const root = resolve(folder);
  if (unzip) await refuseLinkedSubmissions(join(root, SUBMISSIONS));
  const files = (await readdir(root)).filter((name) => /\.zip$/i.test(name)).sort();
  const submissions = [];
  for (const file of files) {
    const info = await stat(join(root, file));
    if (!info.isFile()) submissions.push({ file, problem: 'It is not a file.' });
    else if (info.size > MAX_ZIP_BYTES)
      submissions.push({ file, problem: `The zip is ${Math.round(info.size / 2 ** 20)} MB, more than the ${MAX_ZIP_BYTES / 2 ** 20} MB a submission may have.` }); // prettier-ignore
    else submissions.push({ file, read: async () => new Uint8Array(await readFile(join(root, file))) }); // prettier-ignore
  }
  const taken = new Set();
  const folders = new Map();
  const sites = new Map();
  const pool = createCheckPool({ size: workers });
  let grades;
  try {
    grades = await gradeClass(submissions, {
      check: pool.check,
      concurrency: pool.size,
      keepCaptures: false,
      onGraded,
      onOpened: unzip
        ? async (file, entries, submission) => {
            const name = folderName(file, taken);
            await unzipInto(join(root, SUBMISSIONS, name), entries);
            folders.set(file, name);
            if (entries.has(`${submission.root}index.html`)) sites.set(file, name);
          }
        : undefined,
    });
  } finally {
    await pool.close();
  }
  const csv = join(root, 'grades.csv');
  const html = join(root, 'grades.html');
  await writeFile(csv, gradesCsv(grades));
  const document = await gradesDocument(grades, {
    title: `Grades of ${root.split(sep).pop()}`,
    captureUrl: (grade, capture) => (folders.has(grade.file) ? urlOf([SUBMISSIONS, folders.get(grade.file), capture.path]) : null), // prettier-ignore
    siteUrl: (grade) => (sites.has(grade.file) ? urlOf([SUBMISSIONS, sites.get(grade.file), `${grade.root}index.html`]) : null), // prettier-ignore
  });
  await writeFile(html, document);
  return { grades, csv, html };
}
