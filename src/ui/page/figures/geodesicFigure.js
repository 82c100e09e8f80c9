// What the right answer is: between two keyframes, the φ-linear path (straight in φ) against
// SLERP (constant angular velocity ω along the shortest arc), drawn in the φ-ball with the ω
// arrow, for any pair of consecutive keyframes of the current setup.
import { RAD2DEG } from '../../../math/angles.js';
import { angularVelocities, slerp, worldTurn } from '../../../math/geodesic.js';
import { angleBetween, phiToR, RToPhiUnchecked } from '../../../math/rotation.js';
import { controlRow, fmt, h, m, replace } from '../../dom.js';
import { rotationsKey } from './columnsFigure.js';
import {
  ballView,
  drawArrow,
  drawBall,
  drawPhiPath,
  figureColours,
  prepareCanvas,
} from './canvas.js';

/**
 * Compares the two paths from R0 to R1 at `samples` values of t in [0, 1]: { linear, slerp }
 * (flat φ, 3 numbers a sample), `omega` = log(R1 R0ᵀ) (world angular velocity, radians per
 * interval), `largestAngle` (radians, between the two frames at the same t), `at` (that t),
 * `parallel` (φ0 ∥ φ1, where the straight line is the geodesic), and the spread of SLERP's
 * angular velocity (largest |ω_k − ω|, radians per interval: rounding for a geodesic).
 * @param {import('../../../math/types.js').Mat3} R0
 * @param {import('../../../math/types.js').Mat3} R1
 * @param {number} [samples]
 */
export function geodesicComparison(R0, R1, samples = 33) {
  const phi0 = RToPhiUnchecked(R0, new Float64Array(3));
  const phi1 = RToPhiUnchecked(R1, new Float64Array(3));
  const linear = new Float64Array(samples * 3);
  const slerpPhi = new Float64Array(samples * 3);
  const slerpFrames = [];
  let largestAngle = 0;
  let at = 0;
  for (let k = 0; k < samples; k++) {
    const t = k / (samples - 1);
    const phi = [0, 1, 2].map((c) => (1 - t) * phi0[c] + t * phi1[c]);
    linear.set(phi, k * 3);
    const S = slerp(R0, R1, t);
    slerpFrames.push(S);
    RToPhiUnchecked(S, slerpPhi, 0, k * 3);
    const angle = angleBetween(phiToR(phi), S);
    if (angle > largestAngle) {
      largestAngle = angle;
      at = t;
    }
  }
  const omega = worldTurn(R0, R1);
  const velocities = angularVelocities(slerpFrames, 1 / (samples - 1));
  let spread = 0;
  for (let k = 0; k < velocities.length; k++) {
    spread = Math.max(spread, Math.abs(velocities[k] - omega[k % 3]));
  }
  const cross = Math.hypot(
    phi0[1] * phi1[2] - phi0[2] * phi1[1],
    phi0[2] * phi1[0] - phi0[0] * phi1[2],
    phi0[0] * phi1[1] - phi0[1] * phi1[0],
  );
  const scale = Math.max(Math.hypot(...phi0) * Math.hypot(...phi1), 1e-300);
  return {
    phi0,
    phi1,
    linear,
    slerp: slerpPhi,
    omega,
    largestAngle,
    at,
    parallel: cross / scale < 1e-9,
    spread,
  };
}

/** A rotation vector in degrees, as text. @param {ArrayLike<number>} v */
const vec = (v) => `(${Array.from(v, (x) => fmt(x * RAD2DEG, 1)).join(', ')})°`;

/** The figure. Returns { element, update(keyframes) }. */
export function createGeodesicFigure() {
  const select = h('select', { id: 'geodesic-interval' });
  // Labelled from the start (a screen reader may reach it before its first drawing).
  const canvas = h('canvas', {
    class: 'figure-canvas',
    role: 'img',
    'aria-label': 'Between two keyframes: the straight line in φ beside the shortest arc.',
  });
  const caption = h('figcaption', { id: 'geodesic-caption', 'aria-live': 'polite' });
  const element = h(
    'figure',
    { class: 'live-figure', id: 'geodesic-figure' },
    controlRow('Between keyframes', 'geodesic-interval', select),
    canvas,
    caption,
  );
  /** @type {{ rotation: import('../../../math/types.js').Mat3 }[]} */
  let keyframes = [];
  // First shown: keyframes 2 and 3, since a path from R = I (φ = 0) is straight in φ.
  let chosen = 1;
  /** @type {string | null} */
  let drawnKey = null;

  const draw = () => {
    const i = Math.min(chosen, keyframes.length - 2);
    const [A, B] = [keyframes[i].rotation, keyframes[i + 1].rotation];
    const c = geodesicComparison(A, B);
    const colours = figureColours();
    const ctx = prepareCanvas(canvas, 300, 300);
    ctx.font = '12px system-ui, sans-serif';
    const view = ballView(150, 150, 130 / Math.PI);
    drawBall(ctx, view, colours);
    drawPhiPath(ctx, view, c.linear, colours.compare, 2, [5, 4]);
    drawPhiPath(ctx, view, c.slerp, colours.current, 2.5);
    const [ox, oy] = view(0, 0, 0);
    const [wx, wy] = view(...c.omega);
    drawArrow(ctx, ox, oy, wx, wy, colours.warn, 2.5);
    ctx.fillStyle = colours.warn;
    ctx.fillText('ω', wx + 5, wy + 4);
    ctx.fillStyle = colours.keyframe;
    for (const p of [c.phi0, c.phi1]) {
      const [x, y] = view(...p);
      ctx.beginPath();
      ctx.arc(x, y, 4.5, 0, 2 * Math.PI);
      ctx.fill();
    }
    element.dataset.largestAngle = String(c.largestAngle * RAD2DEG);
    element.dataset.parallel = String(c.parallel);
    const omegaDeg = Math.hypot(...c.omega) * RAD2DEG;
    replace(
      caption,
      `Keyframe ${i + 1} to ${i + 2} in the φ-ball: the φ-linear path (red, dashed) and SLERP `,
      `(blue), whose world angular velocity ω = log(R${i + 2} R${i + 1}ᵀ)`,
      ` = ${vec(c.omega)} per interval (arrow; ${fmt(omegaDeg, 1)}° per interval) is the same `,
      `at every t, to ${fmt(c.spread * RAD2DEG, 2)}°. `,
      c.parallel && c.largestAngle < 1e-9
        ? [
            'Here ',
            m('\\vec\\phi_i \\parallel \\vec\\phi_{i+1}'),
            ': the straight line is the geodesic, and the two paths agree (largest angle ',
            `between them ${fmt(c.largestAngle * RAD2DEG, 2)}°).`,
          ]
        : c.parallel
          ? [
              'Here ',
              m('\\vec\\phi_i \\parallel \\vec\\phi_{i+1}'),
              ' but the straight line goes the long way round, through φ = 0: the two paths ',
              `differ by up to ${fmt(c.largestAngle * RAD2DEG, 3)}°.`,
            ]
          : `The two disagree by up to ${fmt(c.largestAngle * RAD2DEG, 3)}° (at t = ${fmt(c.at, 3)}): ` +
            'a straight line in φ is not the shortest arc.',
    );
    canvas.setAttribute('aria-label', caption.textContent);
  };

  select.addEventListener('change', () => {
    chosen = Number(select.value);
    draw();
  });
  return {
    element,
    /** Redraws for new keyframes ([{ rotation }]). */
    update(/** @type {{ rotation: import('../../../math/types.js').Mat3 }[]} */ next) {
      const key = rotationsKey(next);
      if (key === drawnKey) return;
      drawnKey = key;
      keyframes = next;
      const options = keyframes.slice(0, -1).map((_, k) => [String(k), `${k + 1} and ${k + 2}`]);
      if (select.options.length !== options.length) {
        replace(
          select,
          options.map(([value, label]) => h('option', { value }, label)),
        );
      }
      select.value = String(Math.min(chosen, options.length - 1));
      draw();
    },
  };
}

/** @type {import('../slots.js').MakeFigure} */
export const geodesicFigure = ({ app }) => {
  const geodesic = createGeodesicFigure();
  return { element: geodesic.element, update: () => geodesic.update(app.keyframes) };
};
