// Small tables and notes of numbers computed when the page is built
// (src/ui/page/facts/figureData.js, shipped as data): the textbook RTophi near θ = π, and the
// two experiments on seeded random near-π keyframes (jumps across θ = π, re-deriving φ at
// every pass).
import figureData from 'virtual:figure-data';
import { fmt, h, m, mt, tableHead } from '../../dom.js';
import { PI_MINUS, scientific } from '../texTemplates.js';

/** A table cell's text. @param {number} x @param {number} [digits] */
const cell = (x, digits = 2) => (Number.isNaN(x) ? 'NaN' : x === 0 ? '0' : fmt(x, digits));
/** A power of ten as 10⁻⁸. @param {number} d */
const decadeLabel = (d) => fmt(d, 1).replace(/^1\.0 × /, '');
/** @param {number} d */
const deltaLabel = (d) => `π − ${decadeLabel(d)}`;

/** @typedef {import('../facts/figureData.js').FigureData} FigureData */

/**
 * The near-π table from its rows (facts/tables.js's nearPiRows), with `law` (nearPiLaw) for
 * its caption.
 * @param {FigureData['nearPi']['rows']} rows
 * @param {FigureData['nearPi']['law']} law
 */
export function createNearPiTable(rows, law) {
  return h(
    'figure',
    { class: 'table-figure', id: 'near-pi-table' },
    h(
      'table',
      { class: 'numbers' },
      tableHead(
        'θ',
        'textbook: error of |φ|',
        ['that error × ', m('\\delta^2')],
        'textbook: error of the direction (rad)',
        'atan2 form: |φ′ − φ|',
        'this page’s RToPhi: |φ′ − φ|',
      ),
      h(
        'tbody',
        {},
        rows.map((r) =>
          h(
            'tr',
            { dataset: { delta: String(r.delta) } },
            h('th', { scope: 'row' }, deltaLabel(r.delta)),
            h('td', { dataset: { lengthError: String(r.lengthError) } }, cell(r.lengthError)),
            h('td', {}, cell(r.scaled)),
            h('td', {}, cell(r.directionError)),
            h('td', { dataset: { atan2Error: String(r.atan2Error) } }, cell(r.atan2Error)),
            h('td', {}, cell(r.pageError)),
          ),
        ),
      ),
    ),
    h(
      'figcaption',
      {},
      'Computed by this page’s code when the page was built, about the axis (2, −3, 6)/7, with ',
      m('\\delta = \\pi - \\theta'),
      '. Where the middle column stays near ',
      m('10^{-16}'),
      ', the length error of (5.8) + (6.8) grows like ',
      m('10^{-16}/\\delta^2'),
      `, down to about δ = ${fmt(law.edge, 1)}. Below that the trace is at rounding distance `,
      'from −1: where ',
      m('(\\operatorname{tr}\\mathbf{R} - 1)/2'),
      ' rounds to −1, θ comes out as π and the length as about ',
      m('\\pi\\delta/\\sin(\\mathrm{fl}(\\pi))'),
      ` (δ = ${decadeLabel(law.clamped.delta)} and ${decadeLabel(law.minusOne.delta)}); `,
      'where it rounds one step above −1, θ comes out as ',
      mt(PI_MINUS, scientific(law.above.thetaGap, 2)),
      ` and the length collapses (δ = ${decadeLabel(law.above.delta)}: off by nearly π). `,
      'The atan2 form keeps the length; its ',
      'axis, taken from the skew part alone, loses digits like ',
      m('10^{-16}/\\delta'),
      '.',
    ),
  );
}

/**
 * The paragraph on jumps across θ = π by rule on the near-π sets.
 * @param {FigureData['nearPiSets']} experiments
 */
export function createCrossingsNote({ crossings: c, angles, sets }) {
  return h(
    'p',
    { id: 'crossings-note', class: 'live-note', dataset: { linear: String(c.linear), fourPoint: String(c['four-point']) } }, // prettier-ignore
    `Counted on ${sets} seeded random sets of 4 keyframes with angles from ${angles.from}° `,
    `to ${angles.to}° about random axes, at ${c.levels} levels, when this page was built: `,
    `the linear rule jumps across θ = π ${c.linear} times, the 4-point rule ${c['four-point']} times.`,
  );
}

/**
 * The paragraph on re-deriving φ at every pass on the near-π sets.
 * @param {FigureData['nearPiSets']} experiments
 */
export function createReDerivingNote({ reDeriving: r, sets }) {
  return h(
    'p',
    { id: 're-deriving-note', class: 'live-note', dataset: { linear: String(r.linear), fourPoint: String(r.fourPoint) } }, // prettier-ignore
    `Measured on the ${sets} seeded random near-π sets below, at ${r.levels} levels, when this `,
    'page was built: re-deriving φ at every pass changes the linear path by at most ',
    `${fmt(r.linear, 2)}° (rounding: a midpoint of two vectors in the ball stays in the ball, `,
    'where RTophi gives it back unchanged), and the 4-point path by up to ',
    `${fmt(r.fourPoint, 3)}°: its negative weights push frames past |φ| = π, RTophi returns `,
    'them from the opposite side, and the next pass averages across the jump.',
  );
}

/** @type {import('../slots.js').MakeFigure} */
export const nearPiTableFigure = () => ({
  element: createNearPiTable(figureData.nearPi.rows, figureData.nearPi.law),
});

/** @type {import('../slots.js').MakeFigure} */
export const crossingsFigure = () => ({ element: createCrossingsNote(figureData.nearPiSets) });

/** @type {import('../slots.js').MakeFigure} */
export const reDerivingFigure = () => ({
  element: createReDerivingNote(figureData.nearPiSets),
});
