/**
 * The results of the student's subdivide functions, below the conversion checks: one group of
 * rows per function (or one "not written yet" row), each check with pass/fail in words and a
 * symbol, its worst error, where it failed first (the frame, the student's value and the
 * rule's), a hint with a link to the write-up, and for subdivideDirect the worst det. The rows
 * are checked (src/selfcheck/subdivideAnswer.js) before anything is shown.
 */
import { validateSubdivideRows } from '../../selfcheck/subdivideAnswer.js';
import { SUBDIVIDE_VARIANTS } from '../../selfcheck/subdivideBridge.js';
import { h } from '../dom.js';
import { formatError, formatNumber } from './format.js';
import { inputsText } from './results.js';

/** @type {Record<string, string>} */
const STATUS_TEXT = { pass: '✓ Pass', fail: '✗ Fail', missing: '○ Not written yet' };

/**
 * Returns a position or a rotation (3 rows) as code text.
 * @param {number[] | number[][]} values
 */
export function formatValues(values) {
  const list = (/** @type {number[]} */ v) => `[${v.map(formatNumber).join(', ')}]`;
  return Array.isArray(values[0])
    ? `[${/** @type {number[][]} */ (values).map(list).join(', ')}]`
    : list(/** @type {number[]} */ (values));
}

/**
 * Returns the "where" text of a row's worst case: the input, the frame and both values.
 * @param {import('../../selfcheck/subdivideAnswer.js').CheckedWorst | null} worst a checked
 *   row's worst case
 */
export function whereText(worst) {
  if (!worst) return '';
  const parts = [worst.label];
  if (worst.frame !== undefined) parts.push(`frame ${worst.frame}`);
  if (worst.yours && worst.rule) {
    const name = worst.quantity === 'rotation' ? 'R' : 'x';
    parts.push(
      `your ${name} = ${formatValues(worst.yours)}, the rule’s ${formatValues(worst.rule)}`,
    );
  }
  return parts.join('; ');
}

/**
 * Returns the summary of one function's rows: "subdivide: 6 of 7 checks pass."
 * @param {string} fn
 * @param {{ status: unknown }[]} rows
 */
export function summarizeFunction(fn, rows) {
  if (rows.length === 1 && rows[0].status === 'missing') return `${fn}: not written yet.`;
  const passed = rows.filter((row) => row.status === 'pass').length;
  if (passed === rows.length) return `${fn}: all ${rows.length} checks pass.`;
  return `${fn}: ${passed} of ${rows.length} checks pass.`;
}

/** @param {import('../../selfcheck/subdivideAnswer.js').CheckedRow} row a checked row */
function rowElements(row) {
  const worst = row.worst;
  const error = worst?.message ?? (row.status === 'missing' ? '—' : formatError(worst?.error));
  const cells = [
    h(
      'tr',
      {
        class: `check ${row.status}`,
        'data-subdivide-check': row.id,
        'data-status': row.status,
      },
      [
        h('th', { scope: 'row' }, [
          h('span', { class: 'check-title', text: row.title }),
          h('span', {
            class: 'check-what',
            text:
              row.status === 'missing'
                ? row.what
                : `${row.what}; ${inputsText(row).replace('inputs', 'comparisons')}`,
          }),
        ]),
        h('td', { class: 'check-status', text: STATUS_TEXT[row.status] }),
        h('td', { class: 'check-error', text: error }),
        h('td', { class: 'check-input', text: whereText(worst) || '—' }),
      ],
    ),
  ];
  if (row.note) {
    cells.push(
      h('tr', { class: 'check-note', 'data-subdivide-note-for': row.id }, [
        h('td', { colspan: 4, text: row.note }),
      ]),
    );
  }
  if (row.status === 'fail' && row.hint) {
    cells.push(
      h('tr', { class: 'check-hint', 'data-subdivide-hint-for': row.id }, [
        h('td', { colspan: 4 }, [
          h('p', { text: row.hint.text }),
          h('a', { href: row.hint.anchor, text: `Read more: ${row.hint.linkText}` }),
        ]),
      ]),
    );
  }
  return cells;
}

/**
 * Returns `{ element, summary }`: the element showing the subdivide rows of a run and the
 * sentence summing them up (for the panel's status), or a message saying why they cannot be
 * shown when the answer is malformed.
 * @param {unknown} untrustedRows the worker's rows, checked here
 */
export function renderSubdivideResults(untrustedRows) {
  let rows;
  try {
    rows = validateSubdivideRows(untrustedRows ?? []);
  } catch (error) {
    const message = `Your subdivide results cannot be shown: ${error instanceof Error ? error.message : String(error)}`;
    return {
      element: h('p', {
        class: 'self-check-subdivide-error',
        'data-kind': 'error',
        text: message,
      }),
      summary: message,
    };
  }
  const title = h('h3', { id: 'self-check-subdivide-title', text: 'Your subdivide functions' });
  const groups = SUBDIVIDE_VARIANTS.map((variant) => ({
    variant,
    rows: rows.filter((row) => row.fn === variant.fn),
  })).filter((group) => group.rows.length > 0);
  const summary = groups.map(({ variant, rows: r }) => summarizeFunction(variant.fn, r)).join(' ');
  const bodies = groups.map(({ variant, rows: r }) =>
    h('tbody', { 'data-fn': variant.fn }, [
      h('tr', { class: 'check-group' }, [
        h('th', { scope: 'rowgroup', colspan: 4 }, [
          h('code', { text: variant.fn }),
          ` — the ${variant.label}`,
        ]),
      ]),
      ...r.flatMap(rowElements),
    ]),
  );
  const table = h('table', { class: 'self-check-results self-check-subdivide-results' }, [
    h('caption', {
      text: 'Checked with your own phiToR and RTophi, one pass at a time; values to 1e-12 unless the check says otherwise',
    }),
    h('thead', {}, [
      h('tr', {}, [
        h('th', { scope: 'col', text: 'Check' }),
        h('th', { scope: 'col', text: 'Result' }),
        h('th', { scope: 'col', text: 'Worst error' }),
        h('th', { scope: 'col', text: 'Where' }),
      ]),
    ]),
    ...bodies,
  ]);
  // A group inside the panel's own section, not a section (a landmark) of its own.
  const attributes = {
    class: 'self-check-subdivide',
    role: 'group',
    'aria-labelledby': title.id,
  };
  const element = h('div', attributes, [title, table]);
  return { element, summary };
}
