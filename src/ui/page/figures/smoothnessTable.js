// The live smoothness table of "Smoother than 4-point": for each scheme that gives rotations,
// the largest angular acceleration |ω̇| at levels 4…8 of the current keyframes, whether it
// grows, whether the keyframes are hit, and the worst overshoot (src/math/smoothness.js).
import { SCHEMES } from '../../../math/path.js';
import { SUMMARY_LEVELS, summarizeSmoothness } from '../../../math/smoothness.js';
import { fmt, h, replace } from '../../dom.js';

import { RAD2DEG } from '../../../math/angles.js';

/**
 * A largest |ω̇| below this (radians per interval²) is rounding, not acceleration: the rules
 * that reproduce a uniform turn give at most 1.5 · 10⁻¹⁰ on "Same axis" and "Closed loop" at
 * 8 levels (tests/ui/page/figures/smoothnessTable.test.js), and a real acceleration here is
 * of order 0.1 or more.
 */
export const ROUNDING_ACCELERATION = 1e-6;

/**
 * How the largest |ω̇| behaves as the levels grow: 'rounding' when it stays below
 * ROUNDING_ACCELERATION at every level, else 'grows' or 'bounded' as summarizeSmoothness says.
 * @param {{ largest: number[], grows: boolean }} summary
 */
export function growthLabel({ largest, grows }) {
  if (Math.max(...largest) < ROUNDING_ACCELERATION) return '0 (rounding)';
  return grows ? 'grows' : 'bounded';
}
/** Only the schemes whose frames are rotations have an angular acceleration (not direct-R). */
const MEASURED = SCHEMES.filter((s) => s.rotations);

/**
 * The smoothness table. Returns { element, update() }.
 * @param {import('../../../app.js').PoseApp} app the store
 */
export function createSmoothnessTable(app) {
  const body = h('tbody');
  const element = h(
    'table',
    { class: 'smoothness-table', id: 'smoothness-table' },
    h('caption', {}, 'Measured on the current keyframes (recomputed when they change)'),
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col' }, 'scheme'),
        SUMMARY_LEVELS.map((L) => h('th', { scope: 'col' }, `max |ω̇|, L = ${L}`)),
        h('th', { scope: 'col' }, 'as L grows'),
        h('th', { scope: 'col' }, 'keyframes'),
        h('th', { scope: 'col' }, 'worst overshoot'),
      ),
    ),
    body,
  );
  const update = () => {
    const keyframes = app.keyframes;
    replace(
      body,
      MEASURED.map(({ id, label }) => {
        const s = summarizeSmoothness(keyframes, (levels) => app.framesOf(id, levels));
        const hit = s.keyframeAngle < 1e-9 && s.keyframeDistance < 1e-9;
        return h(
          'tr',
          { 'data-scheme': id, 'data-value': JSON.stringify(s) },
          h('th', { scope: 'row' }, label),
          s.largest.map((x) => h('td', {}, fmt(x, 2))),
          h('td', {}, growthLabel(s)),
          h(
            'td',
            {},
            hit
              ? 'hit'
              : `missed by up to ${fmt(s.keyframeAngle * RAD2DEG, 3)}°, ${fmt(s.keyframeDistance, 3)}`,
          ),
          h('td', {}, fmt(s.overshoot, 3)),
        );
      }),
    );
  };
  return { element, update };
}

/** @type {import('../slots.js').MakeFigure} */
export const smoothnessTableFigure = ({ app }) => {
  const smoothness = createSmoothnessTable(app);
  return { element: smoothness.element, update: () => smoothness.update() };
};
