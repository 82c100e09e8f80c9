/**
 * grades.csv: one row a zip, the columns of COLUMNS in that order, every cell quoted as
 * RFC 4180 says (commas, quotes, line breaks), and a cell that a spreadsheet would read as a
 * formula (starting with =, +, -, an at sign, a tab or a carriage return) written after a quote (').
 */
import { SUBDIVIDE_FUNCTIONS } from './grade.js';

/** The columns of grades.csv, in order. */
export const COLUMNS = Object.freeze(['file', 'checks_passed', 'checks_total', ...SUBDIVIDE_FUNCTIONS, 'discussion_words', 'captures', 'code_sha256', 'same_code_as', 'problem']); // prettier-ignore

/**
 * One cell: `value` as text, defused for spreadsheets and quoted when it needs to be.
 * @param {string | number | null} value
 */
export function csvCell(value) {
  if (value === null || value === undefined) return '';
  let text = String(value);
  if (typeof value !== 'number' && /^[=+\-@\t\r]/.test(text)) text = `'${text}`;
  return /[",\r\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

/**
 * The cells of a grade, by COLUMNS.
 * @param {import('./grade.js').Grade} grade
 * @returns {(string | number | null)[]}
 */
export function gradeCells(grade) {
  const graded = grade.checksPassed !== null;
  return [
    grade.file,
    grade.checksPassed,
    grade.checksTotal,
    ...SUBDIVIDE_FUNCTIONS.map((fn) => (graded ? (grade.subdivides[fn] ?? 'missing') : '')),
    graded || grade.key ? grade.words : null,
    graded || grade.key ? grade.captures.length : null,
    grade.codeSha256,
    grade.sameCodeAs.join('; '),
    grade.problem,
  ];
}

/**
 * The text of grades.csv (UTF-8 with a byte order mark, so that spreadsheets read it as
 * UTF-8; lines end in CRLF).
 * @param {import('./grade.js').Grade[]} grades
 */
export function gradesCsv(grades) {
  const lines = [COLUMNS.join(','), ...grades.map((g) => gradeCells(g).map(csvCell).join(','))];
  return `\ufeff${lines.join('\r\n')}\r\n`;
}
