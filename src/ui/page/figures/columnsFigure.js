// What R means: its columns are the object's own axes written in world coordinates. The figure
// draws them for a keyframe and turns it by G (a quarter turn about z) on either side: G·R
// turns the object about the world's z axis, R·G about its own z axis. It also gives RᵢᵀRⱼ,
// the turn from one keyframe to the next in the first one's own frame.
import { RAD2DEG } from '../../../math/angles.js';
import { multiply, multiplyTransposeA, phiToR, RToPhiUnchecked } from '../../../math/rotation.js';
import { fmt, h, mt, replace } from '../../dom.js';
import { matrixValues, NAMED_MATRIX, RELATIVE_TURN } from '../texTemplates.js';
import { ballView, drawTriad, figureColours, prepareCanvas } from './canvas.js';

/** The turn G of the figure: a quarter turn about the world's (or the object's) z axis. */
export const QUARTER_TURN_Z = phiToR([0, 0, Math.PI / 2]);

/**
 * Returns the three columns of R (its x, y and z body axes in world coordinates).
 * @param {ArrayLike<number>} R column-major
 */
export function columnsOf(R) {
  return [0, 1, 2].map((c) => [R[c * 3], R[c * 3 + 1], R[c * 3 + 2]]);
}

/**
 * Returns G·R (side 'world': turned about world axes) or R·G (side 'body': about its own).
 * @param {import('../../../math/types.js').Mat3} R
 * @param {import('../../../math/types.js').Mat3} G
 * @param {'world' | 'body'} side
 */
export function turnedBy(R, G, side) {
  return side === 'world' ? multiply(G, R) : multiply(R, G);
}

/**
 * The turn from keyframe rotation Ri to Rj: { phi } = log(Riᵀ Rj) in Ri's own frame, with
 * { axis } (unit, or zeros) and { angle } in radians.
 * @param {import('../../../math/types.js').Mat3} Ri
 * @param {import('../../../math/types.js').Mat3} Rj
 */
export function relativeTurn(Ri, Rj) {
  const phi = RToPhiUnchecked(multiplyTransposeA(Ri, Rj), new Float64Array(3));
  const angle = Math.hypot(...phi);
  return { phi, angle, axis: Array.from(phi, (x) => (angle === 0 ? 0 : x / angle)) };
}

/**
 * The values of the matrix template's slots for R (column-major), three decimals
 * (rounding-level entries as 0).
 * @param {ArrayLike<number>} R
 */
export function matrixEntries(R) {
  return matrixValues(R, (x) => (Math.abs(x) < 5e-4 ? '0' : fmt(x, 3)));
}

/**
 * A signature of the keyframes' rotations, to redraw only when they change.
 * @param {{ rotation: ArrayLike<number> }[]} keyframes
 */
export const rotationsKey = (keyframes) =>
  keyframes.map((k) => Array.from(k.rotation).join(',')).join(';');

/** The figure. Returns { element, update(keyframes) }. */
export function createColumnsFigure() {
  const select = h('select', { id: 'columns-keyframe' });
  const radios = [
    ['none', 'R alone'],
    ['world', 'G·R: turn about the world’s z'],
    ['body', 'R·G: turn about the object’s own z'],
  ].map(([value, label]) => {
    const input = h('input', {
      type: 'radio',
      name: 'columns-side',
      value,
      checked: value === 'none',
    });
    return { input, element: h('label', { class: 'inline' }, input, ` ${label}`) };
  });
  // Labelled from the start (a screen reader may reach it before its first drawing).
  const canvas = h('canvas', {
    class: 'figure-canvas',
    role: 'img',
    'aria-label': 'The axes of the chosen keyframe, the columns of its R, as three arrows.',
  });
  const matrix = h('div', { class: 'columns-matrix', id: 'columns-matrix' });
  const legend = h('p', { class: 'columns-legend' });
  const caption = h('figcaption', { id: 'columns-caption', 'aria-live': 'polite' });
  const element = h(
    'figure',
    { class: 'live-figure', id: 'columns-figure' },
    h('div', { class: 'control-row' }, h('label', { for: 'columns-keyframe' }, 'Keyframe'), select),
    h(
      'fieldset',
      { class: 'control-row' },
      h('legend', {}, 'Turn it by G, a quarter turn about z'),
      radios.map((r) => r.element),
    ),
    h('div', { class: 'columns-row' }, canvas, h('div', {}, matrix, legend)),
    caption,
  );
  /** @type {{ rotation: import('../../../math/types.js').Mat3 }[]} */
  let keyframes = [];
  let chosen = 1;
  /** @type {string | null} */
  let drawnKey = null;

  const side = () =>
    /** @type {'body' | 'world' | 'none'} */ (
      radios.find((r) => r.input.checked)?.input.value ?? 'none'
    );

  const draw = () => {
    const i = Math.min(chosen, keyframes.length - 1);
    const R = keyframes[i].rotation;
    const s = side();
    const shown = s === 'none' ? R : turnedBy(R, QUARTER_TURN_Z, s);
    const colours = figureColours();
    const ctx = prepareCanvas(canvas, 260, 240);
    ctx.font = '12px system-ui, sans-serif';
    const view = ballView(130, 130, 80);
    // The world axes, faint, then R's columns (dashed when turned) and the turned columns.
    const muted = { ...colours, axes: Array(3).fill(colours.muted) };
    drawTriad(ctx, view, [1, 0, 0, 0, 1, 0, 0, 0, 1], muted, { width: 1, alpha: 0.35 });
    ['x', 'y', 'z'].forEach((name, k) => {
      const e = [0, 0, 0];
      e[k] = 1.08;
      const [x, y] = view(...e);
      ctx.fillStyle = colours.muted;
      ctx.fillText(`world ${name}`, x + 2, y);
    });
    if (s !== 'none') drawTriad(ctx, view, R, colours, { width: 1.5, alpha: 0.35 });
    drawTriad(ctx, view, shown, colours, { width: 3 });
    replace(
      matrix,
      mt(NAMED_MATRIX[s === 'none' ? 'R' : s === 'world' ? 'GR' : 'RG'], matrixEntries(shown)),
    );
    replace(
      legend,
      ['x (nose)', 'y (left wing)', 'z (top)'].map((name, k) => [
        h('span', {
          class: 'swatch',
          style: `display:inline-block;width:0.8em;height:0.8em;background:${colours.axes[k]}`,
          'aria-hidden': 'true',
        }),
        ` column ${k + 1}: the object’s ${name} `,
      ]),
    );
    const cols = columnsOf(shown);
    const next = i + 1 < keyframes.length ? i + 1 : null;
    const rel = next === null ? null : relativeTurn(R, keyframes[next].rotation);
    element.dataset.side = s;
    replace(
      caption,
      `Keyframe ${i + 1}: the columns of the matrix are the object’s own axes in world `,
      'coordinates: its nose (x, red) points along ',
      `(${cols[0].map((x) => fmt(x, 3)).join(', ')}), its top (z, blue) along `,
      `(${cols[2].map((x) => fmt(x, 3)).join(', ')}). `,
      s === 'world'
        ? 'G·R turns every column about the world’s z axis: their heights (third entries) stay. '
        : s === 'body'
          ? 'R·G mixes the columns of R: the object turns about its own z axis, which stays put. '
          : '',
      rel
        ? [
            mt(RELATIVE_TURN, [String(i + 1), String(i + 2)]),
            ` is the turn from keyframe ${i + 1} to ${i + 2} in keyframe ${i + 1}’s own frame: `,
            `${fmt(rel.angle * RAD2DEG, 2)}° about (${rel.axis.map((x) => fmt(x, 3)).join(', ')}) of its own axes.`,
          ]
        : '',
    );
    canvas.setAttribute(
      'aria-label',
      `The axes of keyframe ${i + 1}${s === 'none' ? '' : s === 'world' ? ' turned by G·R' : ' turned by R·G'}: ${caption.textContent}`,
    );
  };

  select.addEventListener('change', () => {
    chosen = Number(select.value);
    draw();
  });
  for (const r of radios) r.input.addEventListener('change', draw);
  return {
    element,
    /** Redraws for new keyframes ([{ rotation }]). */
    update(/** @type {{ rotation: import('../../../math/types.js').Mat3 }[]} */ next) {
      const key = rotationsKey(next);
      if (key === drawnKey) return;
      drawnKey = key;
      keyframes = next;
      if (select.options.length !== keyframes.length) {
        replace(
          select,
          keyframes.map((_, k) => h('option', { value: String(k) }, String(k + 1))),
        );
      }
      select.value = String(Math.min(chosen, keyframes.length - 1));
      draw();
    },
  };
}

/** @type {import('../slots.js').MakeFigure} */
export const columnsFigure = ({ app }) => {
  const columns = createColumnsFigure();
  return { element: columns.element, update: () => columns.update(app.keyframes) };
};
