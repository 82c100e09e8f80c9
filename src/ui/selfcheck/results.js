/**
 * The table of check results: one row per check with pass/fail (in words and a symbol, not
 * colour alone), the worst error, the input that produced it, and under a failed check its
 * hint with a link to the write-up.
 */
import { el } from './elements.js';
import { formatError, formatInput } from './format.js';

/** Returns "60 inputs", or "12 of 60 inputs fail" for a failed check. */
export function inputsText({ count, failures = 0 }) {
  return failures > 0 ? `${failures} of ${count} inputs fail` : `${count} inputs`;
}

/** Returns the `<table>` of the rows of a run (see src/selfcheck/checks.js). */
export function renderResults(rows) {
  const body = el('tbody');
  for (const row of rows) {
    const pass = row.status === 'pass';
    const worst = row.worst;
    const relative = row.id === 'small-angles' ? ' (relative to θ)' : '';
    body.append(
      el(
        'tr',
        { className: `check ${row.status}`, 'data-check': row.id, 'data-status': row.status },
        [
          el('th', { scope: 'row' }, [
            el('span', { className: 'check-title', text: row.title }),
            el('span', { className: 'check-what', text: `${row.what}; ${inputsText(row)}` }),
          ]),
          el('td', { className: 'check-status' }, [pass ? '✓ Pass' : '✗ Fail']),
          el('td', { className: 'check-error' }, [
            worst?.message
              ? el('span', { className: 'check-message', text: worst.message })
              : `${formatError(worst?.error)}${relative}`,
          ]),
          el('td', { className: 'check-input' }, [
            worst ? el('span', { className: 'check-label', text: worst.label }) : null,
            worst ? el('code', { text: formatInput(worst.input) }) : null,
          ]),
        ],
      ),
    );
    if (!pass && row.hint) {
      body.append(
        el('tr', { className: 'check-hint', 'data-hint-for': row.id }, [
          el('td', { colspan: 4 }, [
            el('p', { text: row.hint.text }),
            el('a', { href: row.hint.anchor, text: `Read more: ${row.hint.linkText}` }),
          ]),
        ]),
      );
    }
  }
  return el('table', { className: 'self-check-results' }, [
    el('caption', { text: `Tolerance ${formatError(rows[0]?.tolerance)}` }),
    el('thead', {}, [
      el('tr', {}, [
        el('th', { scope: 'col', text: 'Check' }),
        el('th', { scope: 'col', text: 'Result' }),
        el('th', { scope: 'col', text: 'Worst error' }),
        el('th', { scope: 'col', text: 'Input that produced it' }),
      ]),
    ]),
    body,
  ]);
}
