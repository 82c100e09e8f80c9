// A table computed in the reader's browser: the textbook inverse of Rodrigues' formula
// (θ from arccos of the trace, eq. 5.8; u by dividing by 2 sin θ, eq. 6.8) against the
// page's RToPhi, on the angles where the textbook formulas break.
import { hat, multiply, phiToR, RToPhi } from '../../../math/rotation.js';
import { fmt, h, m, tableHead } from '../../dom.js';

/**
 * The textbook RTophi: eq. 5.8 and 6.8 as written, with no care at the ends.
 * @param {ArrayLike<number>} R column-major
 */
export function textbookRToPhi(R) {
  const theta = Math.acos(Math.min(1, Math.max(-1, (R[0] + R[4] + R[8] - 1) / 2)));
  const s = 2 * Math.sin(theta);
  const u = [(R[5] - R[7]) / s, (R[6] - R[2]) / s, (R[1] - R[3]) / s];
  return u.map((x) => theta * x);
}

/**
 * The textbook phiToR: eq. 6.2 as written, sin θ/θ and (1 − cos θ)/θ² with no series.
 * @param {number[]} phi
 */
export function textbookPhiToR(phi) {
  const theta = Math.hypot(phi[0], phi[1], phi[2]);
  const A = Math.sin(theta) / theta;
  const B = (1 - Math.cos(theta)) / (theta * theta);
  const K = hat(phi);
  const K2 = multiply(K, K);
  return Array.from(K, (k, e) => (e % 4 === 0 ? 1 : 0) + A * k + B * K2[e]);
}

/**
 * The atan2 form of RTophi: θ = atan2(½‖vee(R − Rᵀ)‖, ½(tr R − 1)) and φ = θ·v/‖v‖ with
 * v = ½ vee(R − Rᵀ), the axis still from the skew part only.
 * @param {ArrayLike<number>} R column-major
 */
export function atan2RToPhi(R) {
  const v = [0.5 * (R[5] - R[7]), 0.5 * (R[6] - R[2]), 0.5 * (R[1] - R[3])];
  const s = Math.hypot(...v);
  const theta = Math.atan2(s, 0.5 * (R[0] + R[4] + R[8] - 1));
  return v.map((x) => (s === 0 ? 0 : (x * theta) / s));
}

/**
 * Error of φ' against φ, allowing −φ at θ = π (the same rotation).
 * @param {number[]} phi
 * @param {number[]} exact
 * @param {boolean} atPi
 */
export function phiError(phi, exact, atPi) {
  const d = (/** @type {number} */ sign) => Math.hypot(...phi.map((x, k) => x - sign * exact[k]));
  const e = atPi ? Math.min(d(1), d(-1)) : d(1);
  return Number.isNaN(e) ? NaN : e;
}

/**
 * The test angles: tiny, small, ordinary, within 1e-10 of π, and π.
 * @type {[string, number][]}
 */
export const TABLE_ANGLES = [
  ['10⁻¹²', 1e-12],
  ['10⁻⁸', 1e-8],
  ['10⁻⁵', 1e-5],
  ['π/2', Math.PI / 2],
  ['π − 10⁻¹⁰', Math.PI - 1e-10],
  ['π', Math.PI],
];

/** Rows { label, theta, textbook, careful } of errors for an oblique axis. */
export function tableRows() {
  const axis = [2, -3, 6].map((x) => x / 7);
  return TABLE_ANGLES.map(([label, theta]) => {
    const phi = axis.map((x) => x * theta);
    const R = phiToR(phi);
    const atPi = theta === Math.PI;
    return {
      label,
      theta,
      textbook: phiError(textbookRToPhi(R), phi, atPi),
      careful: phiError(Array.from(RToPhi(R)), phi, atPi),
    };
  });
}

/** The table as a figure. */
export function createRodriguesTable() {
  const rows = tableRows();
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
      'Computed in your browser just now: ',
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
