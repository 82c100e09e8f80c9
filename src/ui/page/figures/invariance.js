// The invariance control: turn every keyframe by the same rotation G (x ↦ Gx, R ↦ GR) and
// compare S(G·R), the scheme run on the turned keyframes, with G·S(R), the original path
// turned afterwards. A scheme that does not depend on the world frame gives the same frames.
import { SKETCH } from '../../../styles/palette.js';
import { RAD2DEG } from '../../../math/angles.js';
import { densify, SCHEMES } from '../../../math/path.js';
import { ROTATION_SCHEMES } from '../../../math/schemes.js';
import { angleBetween, apply, multiply, phiToR } from '../../../math/rotation.js';
import { controlRow, fmt, h, replace, tableHead } from '../../dom.js';
import { readSettings } from '../../setup.js';

export const AXES = {
  x: [1, 0, 0],
  y: [0, 1, 0],
  z: [0, 0, 1],
  oblique: [1 / Math.sqrt(3), 1 / Math.sqrt(3), 1 / Math.sqrt(3)],
};
export const OVERLAY_TURNED_FIRST = 'invariance-turned-first';
export const OVERLAY_TURNED_AFTER = 'invariance-turned-after';

/**
 * The rotation G by `degrees` about the named axis.
 * @param {keyof typeof AXES} axis
 * @param {number} degrees
 */
export function rotationG(axis, degrees) {
  const u = AXES[axis];
  const a = degrees / RAD2DEG;
  return phiToR([u[0] * a, u[1] * a, u[2] * a]);
}

/**
 * Keyframes turned by G.
 * @param {import('../../../math/types.js').Keyframe[]} keyframes
 * @param {import('../../../math/types.js').Mat3} G
 */
export function turnKeyframes(keyframes, G) {
  return keyframes.map((k) => ({
    position: Array.from(apply(G, k.position)),
    rotation: Array.from(multiply(G, k.rotation)),
  }));
}

/**
 * Frames ({ positions, rotations }) turned by G.
 * @param {{ positions: ArrayLike<number>[], rotations: import('../../../math/types.js').Mat3[], step?: number }} frames
 * @param {import('../../../math/types.js').Mat3} G
 */
export function turnFrames(frames, G) {
  return {
    positions: frames.positions.map((p) =>
      apply(G, /** @type {import('../../../math/types.js').Vec3} */ (p)),
    ),
    rotations: frames.rotations.map((R) => multiply(G, R)),
    step: frames.step,
  };
}

/**
 * The gap between S(G·R) and G·S(R) for one scheme: { turnedFirst, turnedAfter, angle (largest,
 * radians; for direct-R undefined), entries (largest |entry| difference), position }. `frames`
 * is S(R), the frames of `keyframes` with these settings (the store's framesOf); S(G·R), of
 * keyframes the user never set, is computed here.
 * @param {import('../../../math/types.js').Keyframe[]} keyframes
 * @param {import('../../../math/types.js').Mat3} G
 * @param {{ scheme: string, levels: number, closed?: boolean }} settings
 * @param {{ positions: ArrayLike<number>[], rotations: import('../../../math/types.js').Mat3[], step?: number }} frames
 */
export function invarianceGap(keyframes, G, { scheme, levels, closed = false }, frames) {
  const turnedFirst = densify(turnKeyframes(keyframes, G), { scheme, levels, closed });
  const turnedAfter = turnFrames(frames, G);
  // The angle between two frames is defined only where they are rotations (not direct-R's).
  const rotations = ROTATION_SCHEMES.includes(scheme);
  let angle = 0;
  let entries = 0;
  let position = 0;
  for (let i = 0; i < turnedFirst.count; i++) {
    const A = turnedFirst.rotations[i];
    const B = turnedAfter.rotations[i];
    for (let e = 0; e < 9; e++) entries = Math.max(entries, Math.abs(A[e] - B[e]));
    if (rotations) angle = Math.max(angle, angleBetween(A, B));
    const p = turnedFirst.positions[i];
    const q = turnedAfter.positions[i];
    position = Math.max(position, Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
  }
  return {
    turnedFirst,
    turnedAfter,
    angle: rotations ? angle : undefined,
    entries,
    position,
  };
}

/**
 * The panel. Returns { element, update(app) }.
 * @param {import('../../../app.js').PoseApp} app the store
 */
export function createInvariance(app) {
  const axis = h(
    'select',
    { id: 'invariance-axis' },
    h('option', { value: 'x' }, 'x axis'),
    h('option', { value: 'y' }, 'y axis'),
    h('option', { value: 'z' }, 'z axis'),
    h('option', { value: 'oblique', selected: true }, '(1, 1, 1)/√3'),
  );
  const angle = h('input', {
    id: 'invariance-angle',
    type: 'range',
    min: '-180',
    max: '180',
    step: '5',
    value: '90',
  });
  const angleText = h('output', { for: 'invariance-angle', id: 'invariance-angle-text' }, '90°');
  const overlay = h('input', { id: 'invariance-overlay', type: 'checkbox' });
  const table = h('table', { class: 'numbers', id: 'invariance-table' });
  const summary = h('p', { id: 'invariance-summary', 'aria-live': 'polite' });
  const element = h(
    'div',
    { class: 'invariance', id: 'invariance' },
    controlRow(
      'Turn the world by G about',
      'invariance-axis',
      axis,
      h('label', { for: 'invariance-angle' }, 'by'),
      angle,
      angleText,
    ),
    h(
      'div',
      { class: 'control-row' },
      h(
        'label',
        { class: 'inline' },
        overlay,
        ' Overlay S(G·R) (purple) and G·S(R) (green) in the sketch',
      ),
    ),
    summary,
    table,
  );

  const G = () =>
    rotationG(/** @type {'x' | 'y' | 'z' | 'oblique'} */ (axis.value), Number(angle.value));

  const refresh = () => {
    const settings = readSettings(app);
    const g = G();
    angleText.textContent = `${angle.value}°`;
    const rows = SCHEMES.map(({ id, label }) => {
      const gap = invarianceGap(app.keyframes, g, { ...settings, scheme: id }, app.framesOf(id));
      return { id, label, gap };
    });
    replace(
      table,
      tableHead('scheme', 'largest angle between S(G·R) and G·S(R)', 'largest entry difference'),
      h(
        'tbody',
        {},
        rows.map(({ id, label, gap }) =>
          h(
            'tr',
            {
              class: id === settings.scheme ? 'current' : null,
              dataset: { scheme: id, angle: String(gap.angle ?? ''), entries: String(gap.entries) },
            },
            h('th', { scope: 'row' }, label, id === settings.scheme ? ' (shown)' : ''),
            h(
              'td',
              {},
              gap.angle === undefined ? '— (not rotations)' : `${fmt(gap.angle * RAD2DEG, 3)}°`,
            ),
            h('td', {}, fmt(gap.entries, 3)),
          ),
        ),
      ),
    );
    const mine = /** @type {(typeof rows)[number]} */ (rows.find((r) => r.id === settings.scheme));
    const invariant = mine.gap.entries < 1e-9;
    summary.dataset.entries = String(mine.gap.entries);
    summary.textContent =
      `${mine.label}: ` +
      (invariant
        ? `S(G·R) and G·S(R) agree (largest entry difference ${fmt(mine.gap.entries, 2)}, rounding only).`
        : `S(G·R) and G·S(R) differ by up to ${fmt((mine.gap.angle ?? 0) * RAD2DEG, 3)}°: the path depends on the world frame.`);
    if (overlay.checked) {
      const closed = settings.closed;
      app.setOverlay(OVERLAY_TURNED_FIRST, mine.gap.turnedFirst, {
        color: SKETCH.turnedFirst,
        label: 'S(G·R)',
        closed,
      });
      app.setOverlay(OVERLAY_TURNED_AFTER, mine.gap.turnedAfter, {
        color: SKETCH.turnedAfter,
        label: 'G·S(R)',
        closed,
      });
    }
  };

  overlay.addEventListener('change', () => {
    if (!overlay.checked) {
      app.setOverlay(OVERLAY_TURNED_FIRST, null);
      app.setOverlay(OVERLAY_TURNED_AFTER, null);
    }
    refresh();
  });
  axis.addEventListener('change', refresh);
  angle.addEventListener('input', refresh);

  return { element, update: refresh };
}

/** @type {import('../slots.js').MakeFigure} */
export const invarianceFigure = ({ app }) => {
  const invariance = createInvariance(app);
  return { element: invariance.element, update: () => invariance.update() };
};
