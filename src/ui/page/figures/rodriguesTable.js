// The Rodrigues table: the textbook inverse of Rodrigues' formula (θ from arccos of the trace,
// eq. 5.8; u by dividing by 2 sin θ, eq. 6.8) against the page's RToPhi, on the angles where
// the textbook formulas break. Its rows are computed when the page is built
// (src/ui/page/facts/tables.js's rodriguesRows, shipped as data).
import figureData from 'virtual:figure-data';
import { fmt, h, m, tableHead } from '../../dom.js';

/**
 * The table as a figure, from its rows.
 * @param {import('../facts/figureData.js').FigureData['rodrigues']} rows
 */
export function createRodriguesTable(rows) {
  const cell = (/** @type {number} */ e) => (Number.isNaN(e) ? 'NaN' : e === 0 ? '0' : fmt(e, 3));
  return h(
    'figure',
    { class: 'table-figure', id: 'rodrigues-table' },
    h(
      'table',
      { class: 'numbers' },
      tableHead('θ', 'error of (5.8) + (6.8) as written', 'error of this page’s RToPhi'),
      h(
        'tbody',
        {},
        rows.map((r) =>
          h(
            'tr',
            {},
            h('th', { scope: 'row' }, r.label),
            h('td', { dataset: { error: String(r.textbook) } }, cell(r.textbook)),
            h('td', { dataset: { error: String(r.careful) } }, cell(r.careful)),
          ),
        ),
      ),
    ),
    h(
      'figcaption',
      {},
      'Computed by this page’s code when the page was built: ',
      m("|\\vec\\phi\\,' - \\vec\\phi|"),
      ' after ',
      m("\\vec\\phi \\to \\mathbf{R} \\to \\vec\\phi\\,'"),
      ' about the axis (2, −3, 6)/7. NaN: the trace rounded to exactly 3, so θ = 0 and (6.8) ',
      'divided 0 by 0. Near π the textbook φ keeps its direction and gets the wrong length: ',
      m('\\arccos'),
      ' is as steep at −1 as at +1 (the next table follows it closer to π). At π exactly, ',
      m('\\sin\\theta'),
      ' is as small as the rounding of the entries and the axis is lost too. The page’s RToPhi goes through a quaternion (Shepperd’s ',
      'method picks the largest component, so nothing is divided by a small number) and takes ',
      m('\\theta = 2\\operatorname{atan2}(\\lVert \\mathbf{q}_v \\rVert, q_w)'),
      ', which keeps small angles.',
    ),
  );
}

/** @type {import('../slots.js').MakeFigure} */
export const rodriguesTableFigure = () => ({ element: createRodriguesTable(figureData.rodrigues) });
