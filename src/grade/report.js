/**
 * The grades as an HTML table, the same for grades.html (written by `npm run grade`) and for
 * the "Grade submissions" page: one `<tbody>` a submission, its row of the CSV's cells and a
 * row that opens on its failed checks with the hints the page shows, its problem, its
 * discussion and its captures. Every text of a submission is escaped: it is shown, never run.
 * The columns sort with enableSorting, which grades.html carries as its one inline script
 * (allowed by its hash in the document's content security policy, and nothing else).
 */
import { escapeHtml } from '../project/project.js';
import { sha256Base64 } from './codeKey.js';
import { COLUMNS, gradeCells } from './csv.js';

/**
 * @typedef {import('./grade.js').Grade} Grade
 * @typedef {{ captureUrl?: (grade: Grade, capture: import('./grade.js').CaptureFile) => string | null,
 *   siteUrl?: (grade: Grade) => string | null, pageUrl?: string }} ReportLinks how the report
 *   links a capture, a student's site and the class page (for the hints' sections)
 */

/**
 * The sort key of one cell: a number for counts and "passed/total" (missing −1, empty −2), or
 * the text.
 * @param {string} column
 * @param {string | number | null} value
 */
function sortKey(column, value) {
  if (value === null || value === '') return column === 'file' || column === 'problem' || column === 'code_sha256' || column === 'same_code_as' ? '' : '-2'; // prettier-ignore
  if (typeof value === 'number') return String(value);
  if (value === 'missing') return '-1';
  const fraction = /^(\d+)\/(\d+)$/.exec(value);
  return fraction ? String(Number(fraction[1]) / Number(fraction[2])) : value;
}

/**
 * The details of one grade: its problem, failed checks and hints, discussion and captures.
 * @param {Grade} grade
 * @param {ReportLinks} links
 */
function detailsHtml(grade, { captureUrl, siteUrl, pageUrl }) {
  const parts = [];
  if (grade.problem) parts.push(`<p class="problem">${escapeHtml(grade.problem)}</p>`);
  const site = siteUrl?.(grade);
  if (site) parts.push(`<p><a href="${escapeHtml(site)}">Run their site</a> (it runs the student’s code in this browser)</p>`); // prettier-ignore
  if (grade.checksPassed !== null) {
    if (grade.failed.length === 0) parts.push('<p>Every check written passes.</p>');
    else {
      const items = grade.failed.map((f) => {
        const link = f.hint && pageUrl ? ` <a href="${escapeHtml(pageUrl + f.hint.anchor)}">${escapeHtml(f.hint.linkText)}</a>` : f.hint ? ` (${escapeHtml(f.hint.linkText)})` : ''; // prettier-ignore
        const hint = f.hint ? `<p class="hint">${escapeHtml(f.hint.text)}${link}</p>` : '';
        return `<li><strong>${escapeHtml(f.group)}: ${escapeHtml(f.title)}</strong> (${escapeHtml(f.what)}): ${escapeHtml(f.worst)}${hint}</li>`; // prettier-ignore
      });
      parts.push(`<h3>Failed checks</h3><ul class="failed">${items.join('')}</ul>`);
    }
  }
  if (grade.key) {
    parts.push('<h3>Discussion</h3>');
    parts.push(grade.discussion ? `<blockquote class="discussion">${escapeHtml(grade.discussion)}</blockquote>` : '<p>No discussion.</p>'); // prettier-ignore
    parts.push('<h3>Captures</h3>');
    const figures = grade.captures.map((c) => {
      const url = captureUrl?.(grade, c);
      const name = escapeHtml(c.path.slice(grade.root.length));
      return url ? `<figure><img src="${escapeHtml(url)}" alt="${name}" /><figcaption>${name}</figcaption></figure>` : `<p>${name} (not shown)</p>`; // prettier-ignore
    });
    parts.push(figures.length ? `<div class="captures">${figures.join('')}</div>` : '<p>No captures.</p>'); // prettier-ignore
  }
  return parts.join('\n');
}

/**
 * The table of `grades`: a header of sort buttons, then a `<tbody>` a grade.
 * @param {Grade[]} grades
 * @param {ReportLinks} [links]
 */
export function gradesTableHtml(grades, links = {}) {
  const head = COLUMNS.map((c) => `<th scope="col"><button type="button">${escapeHtml(c)}</button></th>`).join(''); // prettier-ignore
  const bodies = grades.map((grade) => {
    const cells = gradeCells(grade).map((value, k) => {
      const full = value === null ? '' : String(value);
      const tag = k === 0 ? 'th scope="row"' : 'td';
      const sort = `data-sort="${escapeHtml(sortKey(COLUMNS[k], value))}"`;
      // The digest is shown by its first 12 digits and a problem by its first 100 characters,
      // whole in the cell's title, the row's details and the CSV.
      const shown = { code_sha256: 12, problem: 100 }[COLUMNS[k]];
      if (shown && full.length > shown) return `<td ${sort} title="${escapeHtml(full)}">${escapeHtml(full.slice(0, shown))}…</td>`; // prettier-ignore
      return `<${tag} ${sort}>${escapeHtml(full)}</${tag.slice(0, 2)}>`;
    });
    const failed = grade.failed.length;
    const summary = grade.problem ? 'The problem' : `${failed === 0 ? 'Every check passes' : `${failed} failed check${failed === 1 ? '' : 's'}`}, the discussion and the captures`; // prettier-ignore
    return (
      `<tbody class="grade${grade.problem ? ' has-problem' : ''}"><tr>${cells.join('')}</tr>` +
      `<tr class="grade-details"><td colspan="${COLUMNS.length}"><details><summary>${escapeHtml(summary)}</summary>\n${detailsHtml(grade, links)}\n</details></td></tr></tbody>` // prettier-ignore
    );
  });
  return `<table class="grades"><thead><tr>${head}</tr></thead>\n${bodies.join('\n')}\n</table>`;
}

/**
 * Makes the column buttons of a grades table sort its submissions, ascending then descending
 * (aria-sort on the header says which). Self-contained: grades.html carries its source.
 * @param {HTMLTableElement} table
 */
export function enableSorting(table) {
  const heads = Array.from(table.querySelectorAll('thead th'));
  heads.forEach((th, column) => {
    th.querySelector('button')?.addEventListener('click', () => {
      const ascending = th.getAttribute('aria-sort') !== 'ascending';
      for (const other of heads) other.removeAttribute('aria-sort');
      th.setAttribute('aria-sort', ascending ? 'ascending' : 'descending');
      const key = (/** @type {HTMLTableSectionElement} */ body) => {
        const cell = /** @type {HTMLElement} */ (body.rows[0].cells[column]);
        return cell.dataset.sort ?? cell.textContent ?? '';
      };
      const bodies = Array.from(table.tBodies);
      bodies.sort((a, b) => {
        const x = key(a);
        const y = key(b);
        const numbers = x !== '' && y !== '' && !Number.isNaN(Number(x)) && !Number.isNaN(Number(y)); // prettier-ignore
        const order = numbers ? Number(x) - Number(y) : x.localeCompare(y);
        return ascending ? order : -order;
      });
      for (const body of bodies) table.appendChild(body);
    });
  });
}

/** The style of the table, in grades.html and on the page. */
export const GRADES_CSS = `
table.grades { border-collapse: collapse; font: 14px/1.4 system-ui, sans-serif; }
table.grades th, table.grades td { border-bottom: 1px solid #ccc; padding: 4px 8px; text-align: left; vertical-align: top; }
table.grades thead button { font: inherit; font-weight: bold; background: none; border: none; cursor: pointer; padding: 0; }
table.grades th[aria-sort='ascending'] button::after { content: ' ▲'; }
table.grades th[aria-sort='descending'] button::after { content: ' ▼'; }
table.grades .has-problem th, table.grades .has-problem td { background: #fff3e0; }
table.grades .grade-details td { border-bottom: 2px solid #999; }
table.grades .discussion { white-space: pre-wrap; margin: 0 0 0 1em; max-width: 60em; }
table.grades .captures { display: flex; gap: 12px; flex-wrap: wrap; }
table.grades .captures img { max-width: 360px; height: auto; border: 1px solid #ccc; }
table.grades .hint { color: #444; margin: 2px 0 8px; max-width: 60em; }
table.grades .problem { color: #a00; }
`;

/**
 * grades.html: the table, its style and its sorting, dated. Its content security policy runs
 * only the sorting script (by its hash), loads images only from its own folder, and nothing
 * else.
 * @param {Grade[]} grades
 * @param {ReportLinks & { title?: string, date?: Date }} [options]
 */
export async function gradesDocument(
  grades,
  { title = 'Grades', date = new Date(), ...links } = {},
) {
  const script = `(${enableSorting.toString()})(document.querySelector('table.grades'));`;
  const hash = await sha256Base64(script);
  const problems = grades.filter((g) => g.problem).length;
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8" />
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src 'self' file:; style-src 'unsafe-inline'; script-src 'sha256-${hash}'" />
<meta name="viewport" content="width=device-width, initial-scale=1" />
<title>${escapeHtml(title)}</title>
<style>${GRADES_CSS}</style>
</head>
<body>
<h1>${escapeHtml(title)}</h1>
<p>${grades.length} submission${grades.length === 1 ? '' : 's'} graded on ${escapeHtml(date.toUTCString())}, ${problems} with a problem. Each row opens on the failed checks, with the hints the page shows the student. The buttons of the header sort the table.</p>
${gradesTableHtml(grades, links)}
<script>${script}</script>
</body>
</html>
`;
}
