// Live direct-R figures for the current keyframes: densify with 'direct-r', diagnose, and show
// the worst |det R − 1|, the smallest and largest singular values and ‖RᵀR − I‖_F; a picture
// of a cube under the worst matrix beside its nearest rotation; and the repair by the nearest
// rotation compared with log-exp.
import { RAD2DEG } from '../../../math/angles.js';
import { angleBetween, apply, det, nearestRotation } from '../../../math/rotation.js';
import { cssColor, fmt, h, replace } from '../../dom.js';
import { readSettings } from '../../setup.js';
import { project } from './phiBall.js';

/**
 * The direct-R figures of the direct-R `frames` and their diagnostics `diag` (the store's
 * framesOf / diagnosticsOf): { frames, diag, worst: { detDeviation, sigmaMin, sigmaMax,
 * orthogonality }, worstIndex (the frame with the smallest singular value), notRotations
 * (frames with ‖RᵀR − I‖ > 1e-9) }.
 * @param {{ frames: import('../../../math/path.js').Frames, diag: import('../../../state/derived.js').Diagnostics }} shown the store's direct-R frames and diagnostics
 */
export function directRFigures({ frames, diag }) {
  let worstIndex = 0;
  let notRotations = 0;
  for (let i = 0; i < diag.count; i++) {
    if (diag.sigmaMin[i] < diag.sigmaMin[worstIndex]) worstIndex = i;
    if (diag.orthogonality[i] > 1e-9) notRotations++;
  }
  return { frames, diag, worst: diag.worst, worstIndex, notRotations };
}

/**
 * The repair of direct-R by the nearest rotation, against the log-exp frames `reference` of the
 * same keyframes and settings: { largestAngle (radians, between repaired direct-R and log-exp
 * frames), at (its frame), smallestDet (of the direct-R matrices; the projection breaks down
 * when it nears 0) }.
 * @param {{ frames: { rotations: import('../../../math/types.js').Mat3[] } }} figures
 * @param {{ rotations: import('../../../math/types.js').Mat3[] }} reference
 */
export function repairFigures(figures, reference) {
  let largestAngle = 0;
  let at = 0;
  let smallestDet = Infinity;
  const repaired = new Float64Array(9);
  figures.frames.rotations.forEach((M, i) => {
    smallestDet = Math.min(smallestDet, det(M));
    const angle = angleBetween(nearestRotation(M, repaired), reference.rotations[i]);
    if (angle > largestAngle) {
      largestAngle = angle;
      at = i;
    }
  });
  return { largestAngle, at, smallestDet };
}

const CUBE_EDGES = [
  [0, 1], [1, 3], [3, 2], [2, 0], [4, 5], [5, 7], [7, 6], [6, 4], [0, 4], [1, 5], [2, 6], [3, 7],
]; // prettier-ignore
const CUBE = Array.from({ length: 8 }, (_, k) => [k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1]);

/**
 * Draws a cube under matrix M (with its axes) in one half of the canvas.
 * @param {CanvasRenderingContext2D} ctx
 * @param {import('../../../math/types.js').Mat3} M
 * @param {number} cx
 * @param {number} cy
 * @param {number} scale
 * @param {{ fg: string, x: string, y: string, z: string }} colours
 */
function drawCube(ctx, M, cx, cy, scale, colours) {
  // The default view of the φ-ball, so the two pictures are seen from the same side.
  /** @returns {[number, number]} */
  const view = (/** @type {ArrayLike<number>} */ p) => {
    const [u, v] = project(p[0], p[1], p[2], -0.6, 0.35);
    return [cx + scale * u, cy - scale * v];
  };
  const corners = CUBE.map((c) => view(apply(M, c, new Float64Array(3))));
  ctx.strokeStyle = colours.fg;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  for (const [a, b] of CUBE_EDGES) {
    ctx.moveTo(...corners[a]);
    ctx.lineTo(...corners[b]);
  }
  ctx.stroke();
  const origin = view([0, 0, 0]);
  [colours.x, colours.y, colours.z].forEach((colour, axis) => {
    const e = [0, 0, 0];
    e[axis] = 1.6;
    ctx.strokeStyle = colour;
    ctx.lineWidth = 3;
    ctx.beginPath();
    ctx.moveTo(...origin);
    ctx.lineTo(...view(apply(M, e, new Float64Array(3))));
    ctx.stroke();
  });
}

/**
 * The panel. Returns { element, repairElement, update(settings, shown), updateRepair(settings,
 * logExp, shown) }; `shown` is { frames, diag } of direct-R, `logExp` the log-exp frames.
 */
export function createDirectR() {
  const list = h('dl', { class: 'figures', id: 'direct-r-figures' });
  // Labelled before its first drawing too (a far section's figures are drawn when it nears
  // the viewport, and a screen reader reads them before that).
  const canvas = h('canvas', {
    class: 'cube-picture',
    width: '440',
    height: '220',
    role: 'img',
    'aria-label':
      'A cube under the direct-R frame furthest from a rotation, and under the nearest rotation.',
  });
  const caption = h('figcaption', {});
  const repair = h('p', { id: 'direct-r-repair', class: 'figures-note' });
  const element = h(
    'div',
    { class: 'direct-r' },
    list,
    h('figure', { class: 'cube-figure' }, canvas, caption),
  );
  /** @type {{ figures: ReturnType<typeof directRFigures> | null }} */
  const state = { figures: null };

  /** @param {string} key @param {string} label @param {number} value @param {string} text */
  const item = (key, label, value, text) => [
    h('dt', {}, label),
    h('dd', { dataset: { figure: key, value: String(value) } }, text),
  ];

  return {
    element,
    repairElement: repair,
    state,
    /** Shows the figures of the direct-R frames and diagnostics `shown`. */
    update(
      /** @type {import('../../setup.js').Settings} */ settings,
      /** @type {{ frames: import('../../../math/path.js').Frames, diag: import('../../../state/derived.js').Diagnostics }} */ shown,
    ) {
      const f = directRFigures(shown);
      state.figures = f;
      const w = f.worst;
      const tWorst = f.worstIndex * f.frames.step;
      replace(
        list,
        item('detDeviation', 'worst |det R − 1|', w.detDeviation, fmt(w.detDeviation, 4)),
        item('sigmaMin', 'smallest singular value', w.sigmaMin, fmt(w.sigmaMin, 4)),
        item('sigmaMax', 'largest singular value', w.sigmaMax, fmt(w.sigmaMax, 4)),
        item('orthogonality', 'worst ‖RᵀR − I‖', w.orthogonality, fmt(w.orthogonality, 4)),
        item(
          'notRotations',
          'frames that are not rotations',
          f.notRotations,
          `${f.notRotations} of ${f.diag.count}`,
        ),
      );
      list.dataset.levels = String(settings.levels);
      const M = f.frames.rotations[f.worstIndex];
      const Q = nearestRotation(M);
      const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      const colours = {
        fg: cssColor('--fg'),
        x: cssColor('--axis-x'),
        y: cssColor('--axis-y'),
        z: cssColor('--axis-z'),
      };
      drawCube(ctx, M, 110, 120, 48, colours);
      drawCube(ctx, Q, 330, 120, 48, colours);
      ctx.fillStyle = colours.fg;
      ctx.font = '13px system-ui, sans-serif';
      ctx.fillText('direct-R frame', 60, 18);
      ctx.fillText('nearest rotation', 280, 18);
      const text =
        `Left: a cube under the direct-R matrix at t = ${fmt(tWorst, 4)}, the frame with the ` +
        `smallest singular value (${fmt(w.sigmaMin, 3)}, det ${fmt(det(M), 3)}). ` +
        'Right: the same cube under the nearest rotation ' +
        (det(M) > 0
          ? '(the polar factor UVᵀ).'
          : '(U diag(1, 1, −1) Vᵀ: with det < 0 the polar factor UVᵀ would be a reflection).');
      caption.textContent = text;
      canvas.setAttribute('aria-label', text);
    },
    /** Recomputes the repair figures (slower: a nearest rotation per frame). */
    updateRepair(
      /** @type {import('../../setup.js').Settings} */ settings,
      /** @type {{ rotations: import('../../../math/types.js').Mat3[] }} */ logExp,
      /** @type {{ frames: import('../../../math/path.js').Frames, diag: import('../../../state/derived.js').Diagnostics }} */ shown,
    ) {
      if (state.figures?.frames !== shown.frames) this.update(settings, shown);
      const figures = /** @type {ReturnType<typeof directRFigures>} */ (state.figures);
      const r = repairFigures(figures, logExp);
      repair.dataset.largestAngle = String(r.largestAngle);
      repair.textContent =
        `For the current keyframes, repaired direct-R differs from log-exp by up to ` +
        `${fmt(r.largestAngle * RAD2DEG, 3)}° (at t = ${fmt(r.at * figures.frames.step, 4)}); ` +
        `the smallest det of the unrepaired matrices is ${fmt(r.smallestDet, 4)}` +
        (r.smallestDet <= 0.05
          ? ': close to singular, where the nearest rotation is no longer well defined.'
          : '.');
    },
  };
}

/**
 * The one panel of a store, shared by its two figures (the frames and their repair).
 * @type {WeakMap<import('../../../app.js').PoseApp, ReturnType<typeof createDirectR>>}
 */
const panels = new WeakMap();
/** @param {import('../../../app.js').PoseApp} app */
const panelOf = (app) => {
  const panel = panels.get(app) ?? createDirectR();
  panels.set(app, panel);
  return panel;
};
/** The store's direct-R frames and diagnostics. @param {import('../../../app.js').PoseApp} app */
const directRShown = (app) => ({ frames: app.framesOf('direct-r'), diag: app.diagnosticsOf('direct-r') }); // prettier-ignore

/** @type {import('../slots.js').MakeFigure} */
export const directRFigure = ({ app }) => {
  const panel = panelOf(app);
  return {
    element: panel.element,
    update: () => panel.update(readSettings(app), directRShown(app)),
  };
};

/** @type {import('../slots.js').MakeFigure} */
export const repairFigure = ({ app }) => {
  const panel = panelOf(app);
  return {
    element: panel.repairElement,
    update: () => panel.updateRepair(readSettings(app), app.framesOf('log-exp'), directRShown(app)),
  };
};
