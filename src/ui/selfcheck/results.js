/**
 * The table of check results: one row per check with pass/fail (in words and a symbol, not
 * colour alone), the worst error, the input that produced it, and under a failed check its
 * hint with a link to the write-up.
 */
import { h } from '../dom.js';
import { formatError, formatInput } from './format.js';

/**
 * Returns "60 inputs", or "12 of 60 inputs fail" for a failed check.
 * @param {{ count: number, failures?: number }} row
 */
export function inputsText({ count, failures = 0 }) {
  return failures > 0 ? `${failures} of ${count} inputs fail` : `${count} inputs`;
}

/**
 * Returns the `<table>` of the rows of a run (see src/selfcheck/checks.js).
 * @param {import('../../selfcheck/protocol.js').CheckRow[]} rows the checked rows of a run
 */
export function renderResults(rows) {
  const body = h('tbody');
  for (const row of rows) {
    const pass = row.status === 'pass';
    const worst = row.worst;
    const relative = row.id === 'small-angles' ? ' (relative to θ)' : '';
    body.append(
      h('tr', { class: `check ${row.status}`, 'data-check': row.id, 'data-status': row.status }, [
        h('th', { scope: 'row' }, [
          h('span', { class: 'check-title', text: row.title }),
          h('span', { class: 'check-what', text: `${row.what}; ${inputsText(row)}` }),
        ]),
        h('td', { class: 'check-status' }, [pass ? '✓ Pass' : '✗ Fail']),
        h('td', { class: 'check-error' }, [
          worst?.message
            ? h('span', { class: 'check-message', text: worst.message })
            : `${formatError(worst?.error)}${relative}`,
        ]),
        h('td', { class: 'check-input' }, [
          worst ? h('span', { class: 'check-label', text: worst.label }) : null,
          worst ? h('code', { text: formatInput(worst.input) }) : null,
        ]),
      ]),
    );
    if (!pass && row.hint) {
      body.append(
        h('tr', { class: 'check-hint', 'data-hint-for': row.id }, [
          h('td', { colspan: 4 }, [
            h('p', { text: row.hint.text }),
            h('a', { href: row.hint.anchor, text: `Read more: ${row.hint.linkText}` }),
          ]),
        ]),
      );
    }
  }
  return h('table', { class: 'self-check-results' }, [
    h('caption', { text: `Tolerance ${formatError(rows[0]?.tolerance)}` }),
    h('thead', {}, [
      h('tr', {}, [
        h('th', { scope: 'col', text: 'Check' }),
        h('th', { scope: 'col', text: 'Result' }),
        h('th', { scope: 'col', text: 'Worst error' }),
        h('th', { scope: 'col', text: 'Input that produced it' }),
      ]),
    ]),
    body,
  ]);
}
