// The ball of rotation vectors is glued at its surface: φ and −φ with |φ| = π are the same
// rotation. A slider turns the object 0–360° about one axis; its φ = log R runs out to the
// surface, leaves the ball at 180° and comes back at the opposite point, while the object turns
// on smoothly.
import { DEG2RAD } from '../../../math/angles.js';
import { phiToR, RToPhiUnchecked } from '../../../math/rotation.js';
import { controlRow, fmt, h, m, replace } from '../../dom.js';
import {
  ballView,
  drawArrow,
  drawBall,
  drawPhiPath,
  drawTriad,
  figureColours,
  prepareCanvas,
} from './canvas.js';

/** The axis of the figure: oblique, and seen side-on in the φ-ball's default view. */
export const ANTIPODAL_AXIS = [1, 2, 2].map((x) => x / 3);

/**
 * The object turned by `degrees` about the unit `axis`: { R, phi (log R, |φ| ≤ π), theta
 * (degrees, |φ|), flipped (φ points along −axis: the point came back on the other side) }.
 * @param {number} degrees
 * @param {number[]} [axis]
 */
export function antipodalState(degrees, axis = ANTIPODAL_AXIS) {
  const R = phiToR(axis.map((x) => x * degrees * DEG2RAD));
  const phi = RToPhiUnchecked(R, new Float64Array(3));
  const along = phi[0] * axis[0] + phi[1] * axis[1] + phi[2] * axis[2];
  return { R, phi, theta: Math.hypot(...phi) / DEG2RAD, flipped: along < 0 };
}

/**
 * The φ of the turns 0°, 1°, … up to `degrees` about `axis`, flat (3 numbers a degree).
 * @param {number} degrees
 * @param {number[]} [axis]
 */
export function antipodalTrail(degrees, axis = ANTIPODAL_AXIS) {
  const n = Math.floor(degrees) + 1;
  const out = new Float64Array(n * 3);
  for (let d = 0; d < n; d++) out.set(antipodalState(d, axis).phi, d * 3);
  return out;
}

/** The figure. Returns { element, show(degrees) }. */
export function createAntipodalFigure() {
  const slider = h('input', {
    id: 'antipodal-angle',
    type: 'range',
    min: '0',
    max: '360',
    step: '1',
    value: '150',
  });
  const output = h('output', { for: 'antipodal-angle', id: 'antipodal-angle-text' }, '150°');
  // Labelled from the start (a screen reader may reach it before its first drawing).
  const canvas = h('canvas', {
    class: 'figure-canvas wide',
    role: 'img',
    'aria-label': 'The rotation vector φ as the angle passes the half turn.',
  });
  const caption = h('figcaption', { id: 'antipodal-caption', 'aria-live': 'polite' });
  const element = h(
    'figure',
    { class: 'live-figure', id: 'antipodal-figure' },
    controlRow('Turn about u = (1, 2, 2)/3 by', 'antipodal-angle', slider, output),
    canvas,
    caption,
  );

  const show = (/** @type {number} */ degrees) => {
    const d = Math.max(0, Math.min(360, Math.round(degrees)));
    const state = antipodalState(d);
    const colours = figureColours();
    const ctx = prepareCanvas(canvas, 520, 260);
    ctx.font = '12px system-ui, sans-serif';
    const ball = ballView(130, 130, 110 / Math.PI);
    drawBall(ctx, ball, colours);
    // The axis through the ball: φ lies on this diameter at every angle.
    const [ax, ay] = ball(...ANTIPODAL_AXIS.map((x) => x * Math.PI));
    const [bx, by] = ball(...ANTIPODAL_AXIS.map((x) => -x * Math.PI));
    ctx.strokeStyle = colours.muted;
    ctx.setLineDash([3, 4]);
    ctx.beginPath();
    ctx.moveTo(ax, ay);
    ctx.lineTo(bx, by);
    ctx.stroke();
    ctx.setLineDash([]);
    drawPhiPath(ctx, ball, antipodalTrail(d), colours.current, 2.5);
    const [px, py] = ball(...state.phi);
    ctx.fillStyle = colours.keyframe;
    ctx.beginPath();
    ctx.arc(px, py, 6, 0, 2 * Math.PI);
    ctx.fill();
    ctx.fillStyle = colours.fg;
    ctx.fillText('φ-ball', 10, 16);
    // The object: its axes, turning smoothly all the way round.
    const body = ballView(390, 140, 85);
    const [ux, uy] = body(...ANTIPODAL_AXIS.map((x) => x * 1.25));
    const [cx, cy] = body(0, 0, 0);
    drawArrow(ctx, cx, cy, ux, uy, colours.muted, 1.5);
    ctx.fillStyle = colours.muted;
    ctx.fillText('u', ux + 4, uy);
    drawTriad(ctx, body, state.R, colours, { width: 3 });
    ctx.fillStyle = colours.fg;
    ctx.fillText('the object', 340, 16);

    slider.value = String(d);
    output.textContent = `${d}°`;
    slider.setAttribute('aria-valuetext', `${d} degrees`);
    element.dataset.flipped = String(state.flipped);
    element.dataset.theta = String(state.theta);
    const theta = fmt(state.theta, 2);
    replace(
      caption,
      `Turned by ${d}° about u. `,
      d === 180 || d === 0 || d === 360
        ? d === 180
          ? [
              'Half a turn: φ is on the surface of the ball, and ',
              m('\\pm\\pi\\mathbf{u}'),
              ' are the same rotation.',
            ]
          : 'No turn at all: φ = 0, the centre of the ball.'
        : state.flipped
          ? [
              `Past 180°, RTophi gives the same rotation as ${theta}° about −u: `,
              m('\\vec\\phi'),
              ' left the ball at the surface and came back at the opposite point, while the ',
              'object turned on smoothly.',
            ]
          : [
              `RTophi gives θ = ${theta}° about u: `,
              m('\\vec\\phi'),
              ' moves out from the centre.',
            ],
    );
    canvas.setAttribute('aria-label', caption.textContent);
  };

  slider.addEventListener('input', () => show(Number(slider.value)));
  return { element, show };
}

/** @type {import('../slots.js').MakeFigure} */
export const antipodalFigure = () => {
  const antipodal = createAntipodalFigure();
  antipodal.show(150);
  return { element: antipodal.element };
};
