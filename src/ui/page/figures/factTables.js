// Small tables and notes of the figures in src/ui/page/facts.js: the textbook RTophi near
// θ = π, and the two experiments on random near-π keyframes (jumps across θ = π, re-deriving
// φ at every pass), which take a moment and are filled in once computed.
import { fmt, h, m, mt, replace, tableHead } from '../../dom.js';
import { PI_MINUS, scientific } from '../texTemplates.js';

/** A table cell's text. @param {number} x @param {number} [digits] */
const cell = (x, digits = 2) => (Number.isNaN(x) ? 'NaN' : x === 0 ? '0' : fmt(x, digits));
/** A power of ten as 10⁻⁸. @param {number} d */
const decadeLabel = (d) => fmt(d, 1).replace(/^1\.0 × /, '');
/** @param {number} d */
const deltaLabel = (d) => `π − ${decadeLabel(d)}`;

/**
 * The near-π table from facts.js's nearPiRows, with `law` (nearPiLaw) for its caption.
 * @param {ReturnType<typeof import('../facts.js').nearPiRows>} rows
 * @param {ReturnType<typeof import('../facts.js').nearPiLaw>} law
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
      'Computed in your browser as the page loads, about the axis (2, −3, 6)/7, with ',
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

/** The paragraph on jumps across θ = π by rule, filled once facts.crossings is computed. */
export function createCrossingsNote() {
  const element = h('p', { id: 'crossings-note', class: 'live-note', 'aria-live': 'polite' });
  element.textContent = 'Counting jumps across θ = π on random keyframes near θ = π…';
  return {
    element,
    /**
     * @param {{ [scheme: string]: number, sets: number, levels: number }} c counts by scheme id
     * @param {{ from: number, to: number }} angles
     */
    fill(c, angles) {
      element.dataset.linear = String(c.linear);
      element.dataset.fourPoint = String(c['four-point']);
      replace(
        element,
        `Counted just now on ${c.sets} random sets of 4 keyframes with angles from ${angles.from}° `,
        `to ${angles.to}° `,
        `about random axes, at ${c.levels} levels: the linear rule jumps across θ = π `,
        `${c.linear} times, the 4-point rule ${c['four-point']} times.`,
      );
    },
  };
}

/** The paragraph on re-deriving φ at every pass, filled once facts.reDeriving is computed. */
export function createReDerivingNote() {
  const element = h('p', { id: 're-deriving-note', class: 'live-note', 'aria-live': 'polite' });
  element.textContent = 'Comparing the two ways on random keyframes near θ = π…';
  return {
    element,
    /**
     * @param {{ linear: number, fourPoint: number, levels: number }} r
     * @param {number} sets
     */
    fill(r, sets) {
      element.dataset.linear = String(r.linear);
      element.dataset.fourPoint = String(r.fourPoint);
      replace(
        element,
        `Measured just now on the ${sets} random near-π sets below, at ${r.levels} levels: `,
        're-deriving φ at every pass changes the linear path by at most ',
        `${fmt(r.linear, 2)}° (rounding: a midpoint of two vectors in the ball stays in the ball, `,
        'where RTophi gives it back unchanged), and the 4-point path by up to ',
        `${fmt(r.fourPoint, 3)}°: its negative weights push frames past |φ| = π, RTophi returns `,
        'them from the opposite side, and the next pass averages across the jump.',
      );
    },
  };
}
