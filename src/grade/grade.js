/**
 * Grading a class: each submission's zip opened with its limits (zip.js, submission.js), its
 * code checked by the page's own checks (runChecks.js, given as `check`), and one grade a
 * zip, with the copies among them found (codeKey.js). A zip that cannot be read, code that
 * does not parse and a run stopped by a limit each give a grade with a `problem` sentence;
 * one never stops the others. The results are computed again, never read from the zip.
 */
import { formatError, formatInput } from '../selfcheck/format.js';
import { codeKey, sha256 } from './codeKey.js';
import { MAX_CAPTURE_BYTES_KEPT } from './limits.js';
import { stoppedByClock } from './runChecks.js';
import { readSubmission } from './submission.js';
import { readZip, ZipRefused } from './zip.js';

/** The student's subdivide functions, in the order of the columns. */
export const SUBDIVIDE_FUNCTIONS = Object.freeze(['subdivide', 'subdivideLinear', 'subdivideDirect']); // prettier-ignore

/**
 * @typedef {{ group: string, title: string, what: string, worst: string,
 *   hint: { text: string, anchor: string, linkText: string } | null }} FailedCheck
 * @typedef {{ path: string, bytes: Uint8Array }} CaptureFile
 * @typedef {{ file: string, problem: string, checksPassed: number | null,
 *   checksTotal: number | null, subdivides: Record<string, string>, words: number,
 *   captures: CaptureFile[], codeSha256: string, key: string, sameCodeAs: string[],
 *   failed: FailedCheck[], discussion: string, root: string }} Grade
 * @typedef {import('../selfcheck/client.js').RunAnswerTo<import('../selfcheck/protocol.js').CheckRequest>}
 *   CheckAnswer the panel's answer to a check of the code (runChecks.js)
 * @typedef {ReturnType<typeof readSubmission>} Submission
 * @typedef {import('../selfcheck/protocol.js').CheckRow['worst']
 *   | import('../selfcheck/subdivideAnswer.js').CheckedWorst | null} Worst a failed row's worst input
 */

/**
 * The worst input of a failed row, in words.
 * @param {Worst} worst
 */
function worstText(worst) {
  if (!worst) return '';
  if (typeof worst.message === 'string') return worst.message;
  // A subdivide row's worst case names no input.
  const input = 'input' in worst ? formatInput(worst.input) : '';
  return `worst error ${formatError(worst.error)} at ${worst.label}${input ? ` (${input})` : ''}`;
}

/**
 * The grade's fields of the panel's answer to a check of the code: counts, the subdivide
 * functions' "passed/total" or "missing", the failed checks with their hints; or the problem.
 * @param {CheckAnswer} answer
 */
export function resultsOf(answer) {
  if (answer?.type !== 'checks') {
    const message = typeof answer?.message === 'string' ? answer.message : 'The checks gave no answer.'; // prettier-ignore
    return { problem: `student.js could not be checked: ${message}` };
  }
  /** @type {FailedCheck[]} */
  const failed = [];
  for (const row of answer.rows) {
    if (row.status !== 'fail') continue;
    failed.push({ group: 'phiToR and RTophi', title: row.title, what: row.what, worst: worstText(row.worst), hint: row.hint }); // prettier-ignore
  }
  /** @type {Record<string, string>} */
  const subdivides = {};
  for (const fn of SUBDIVIDE_FUNCTIONS) {
    const rows = answer.subdivideRows.filter((row) => row.fn === fn);
    const written = rows.filter((row) => row.status !== 'missing');
    subdivides[fn] = written.length === 0 ? 'missing' : `${written.filter((r) => r.status === 'pass').length}/${written.length}`; // prettier-ignore
    for (const row of written) {
      if (row.status === 'fail') failed.push({ group: fn, title: row.title, what: row.what, worst: worstText(row.worst), hint: row.hint }); // prettier-ignore
    }
  }
  return {
    problem: '',
    checksPassed: answer.rows.filter((row) => row.status === 'pass').length,
    checksTotal: answer.rows.length,
    subdivides,
    failed,
  };
}

/**
 * Opens the zip `bytes`: `{ entries, submission }`, or `{ problem }` saying why it cannot be.
 * @param {Uint8Array} bytes
 */
export function openSubmission(bytes) {
  try {
    const entries = readZip(bytes);
    return { entries, submission: readSubmission(entries) };
  } catch (error) {
    if (error instanceof ZipRefused) return { problem: error.message };
    return { problem: `It could not be read: ${error instanceof Error ? error.message : String(error)}` }; // prettier-ignore
  }
}

/**
 * A grade with nothing graded: `problem` says why.
 * @param {string} file
 * @param {string} problem
 * @returns {Grade}
 */
function ungraded(file, problem) {
  return { file, problem, checksPassed: null, checksTotal: null, subdivides: {}, words: 0, captures: [], codeSha256: '', key: '', sameCodeAs: [], failed: [], discussion: '', root: '' }; // prettier-ignore
}

/**
 * Grades a class: `submissions` are `{ file, read }` (`read()` resolves to a zip's bytes, read
 * only when its lane comes to it, so that a class of large zips is never in memory at once),
 * `{ file, bytes }`, or `{ file, problem }` for one that cannot even be read; `check(source)` resolves to the panel's answer for a code
 * (runChecks.js). Up to `concurrency` checks run at once. A run stopped by the engine's work
 * budget gives that answer on any machine and is final; one stopped by a clock (the outer cap,
 * or a worker silent too long) is run again alone once the others are done, so a loaded
 * machine does not make its verdict.
 * `keepCaptures: false` keeps only the captures' paths (the Node tool links the unzipped files;
 * a class's images are then never all in memory); with `true` the captures' bytes are kept up
 * to `captureBytes` over the class, those past it with their paths only (empty bytes). `onOpened(file, entries, submission)` sees
 * each zip that opened (the Node tool unzips it),
 * `onGraded(grade, done, total)` each grade. Returns the grades in the order given, with
 * `sameCodeAs` filled in.
 * @param {({ file: string, read: () => Promise<Uint8Array> } | { file: string, bytes: Uint8Array } | { file: string, problem: string })[]} submissions
 * @param {{ check: (source: string) => Promise<CheckAnswer>, concurrency?: number, keepCaptures?: boolean, captureBytes?: number,
 *   onOpened?: (file: string, entries: Map<string, Uint8Array>, submission: Submission) => void | Promise<void>,
 *   onGraded?: (grade: Grade, done: number, total: number) => void }} options
 * @returns {Promise<Grade[]>}
 */
export async function gradeClass(
  submissions,
  {
    check,
    concurrency = 1,
    keepCaptures = true,
    captureBytes = MAX_CAPTURE_BYTES_KEPT,
    onOpened,
    onGraded,
  },
) {
  // prettier-ignore
  /** @type {Grade[]} */
  const grades = new Array(submissions.length);
  let done = 0;
  let kept = 0;
  /** The capture `c` as kept: its bytes while the class's captures fit in captureBytes. */
  const keep = (/** @type {CaptureFile} */ c) => {
    if (keepCaptures && kept + c.bytes.length <= captureBytes) {
      kept += c.bytes.length;
      return c;
    }
    return { path: c.path, bytes: new Uint8Array(0) };
  };
  const finish = (/** @type {number} */ index, /** @type {Grade} */ grade) => {
    grades[index] = grade;
    onGraded?.(grade, ++done, submissions.length);
  };
  /**
   * @param {number} index
   * @param {Submission} submission
   * @param {CheckAnswer} answer
   */
  const complete = async (index, submission, answer) => {
    const results = resultsOf(answer);
    finish(index, {
      ...ungraded(submissions[index].file, results.problem),
      checksPassed: results.checksPassed ?? null,
      checksTotal: results.checksTotal ?? null,
      subdivides: results.subdivides ?? {},
      failed: results.failed ?? [],
      words: submission.words,
      captures: submission.captures,
      discussion: submission.discussionShown,
      root: submission.root,
      codeSha256: await sha256(submission.code),
      key: await codeKey(submission.code),
    });
  };
  /** @type {{ index: number, submission: Submission }[]} */
  const stopped = [];
  // Each lane opens its next zip and checks it, so that opening and unzipping overlap the
  // checks of the other lanes.
  await inLanes(submissions.length, concurrency, async (index) => {
    const item = submissions[index];
    if ('problem' in item) return finish(index, ungraded(item.file, item.problem));
    let bytes;
    try {
      bytes = 'bytes' in item ? item.bytes : await item.read();
    } catch (error) {
      return finish(index, ungraded(item.file, `It could not be read: ${error instanceof Error ? error.message : String(error)}`)); // prettier-ignore
    }
    const { entries, submission, problem } = openSubmission(bytes);
    if (!entries || !submission) return finish(index, ungraded(item.file, problem ?? 'It could not be read.')); // prettier-ignore
    // Before the check, so that a submission waiting to be run again holds no more either.
    submission.captures = submission.captures.map(keep);
    try {
      await onOpened?.(item.file, entries, submission);
    } catch (error) {
      return finish(index, ungraded(item.file, `It could not be unzipped: ${error instanceof Error ? error.message : String(error)}`)); // prettier-ignore
    }
    const answer = await check(submission.code);
    if (stoppedByClock(answer)) stopped.push({ index, submission });
    else await complete(index, submission, answer);
  });
  await inLanes(stopped.length, 1, async (k) => {
    const { index, submission } = stopped[k];
    await complete(index, submission, await check(submission.code));
  });
  return markCopies(grades);
}

/**
 * Fills each grade's `sameCodeAs` with the other files whose code has the same key.
 * @param {Grade[]} grades
 */
export function markCopies(grades) {
  /** @type {Map<string, string[]>} */
  const byKey = new Map();
  for (const grade of grades) {
    if (!grade.key) continue;
    byKey.set(grade.key, [...(byKey.get(grade.key) ?? []), grade.file]);
  }
  for (const grade of grades) {
    grade.sameCodeAs = grade.key ? (byKey.get(grade.key) ?? []).filter((f) => f !== grade.file) : []; // prettier-ignore
  }
  return grades;
}

/**
 * Runs `work(0)` … `work(count − 1)` with at most `width` of them under way at once.
 * @param {number} count
 * @param {number} width
 * @param {(index: number) => Promise<unknown>} work
 */
async function inLanes(count, width, work) {
  let next = 0;
  const lane = async () => {
    while (next < count) await work(next++);
  };
  await Promise.all(Array.from({ length: Math.max(1, Math.min(width, count)) }, lane));
}
