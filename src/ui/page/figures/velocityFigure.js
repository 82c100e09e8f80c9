// Angular velocity against angular speed, for the path the sketch shows: the speed |ω| (what
// the speed plot shows) and the angle by which ω turns from one dense interval to the next.
// At a linear path's keyframe ω can turn abruptly while the speed stays the same.
import { RAD2DEG } from '../../../math/angles.js';
import { schemeLabel } from '../../../math/path.js';
import { angularVelocities, turningAngles } from '../../../math/geodesic.js';
import { fmt, h, replace } from '../../dom.js';
import { figureColours, prepareCanvas } from './canvas.js';

/**
 * The series of `frames` ({ rotations, step }): { speedT, speed } (degrees per keyframe
 * interval at the middle of each dense interval), { turnT, turning } (degrees ω turns between
 * consecutive intervals, at the frame between them), and the largest turn { largest, at }.
 * @param {{ rotations: import('../../../math/types.js').Mat3[], step?: number }} frames
 */
export function velocitySeries(frames) {
  const step = frames.step ?? 1;
  const omega = angularVelocities(frames.rotations, step);
  const n = omega.length / 3;
  const speedT = Array.from({ length: n }, (_, i) => (i + 0.5) * step);
  const speed = speedT.map(
    (_, i) => Math.hypot(omega[i * 3], omega[i * 3 + 1], omega[i * 3 + 2]) * RAD2DEG,
  );
  const turning = Array.from(turningAngles(omega), (a) => a * RAD2DEG);
  const turnT = turning.map((_, i) => (i + 1) * step);
  let largest = 0;
  let at = 0;
  turning.forEach((a, i) => {
    if (a > largest) {
      largest = a;
      at = turnT[i];
    }
  });
  return { speedT, speed, turnT, turning, largest, at };
}

/** @typedef {{ x: number, y: number, w: number, h: number }} Box */

/**
 * Draws one series as a polyline in the box { x, y, w, h } scaled to [0, tMax] × [0, yMax].
 * @param {CanvasRenderingContext2D} ctx
 * @param {Box} box
 * @param {number[]} ts
 * @param {number[]} ys
 * @param {number} tMax
 * @param {number} yMax
 * @param {string} colour
 */
function drawSeries(ctx, box, ts, ys, tMax, yMax, colour) {
  ctx.strokeStyle = colour;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ts.forEach((/** @type {number} */ t, /** @type {number} */ i) => {
    const x = box.x + (t / tMax) * box.w;
    const y = box.y + box.h - (ys[i] / yMax) * box.h;
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  });
  ctx.stroke();
}

/** The figure. Returns { element, update(frames, label) }. */
export function createVelocityFigure() {
  // Labelled before its first drawing too (a far section's figures are drawn when it nears
  // the viewport, and a screen reader reads them before that).
  const canvas = h('canvas', {
    class: 'figure-canvas wide',
    role: 'img',
    'aria-label': 'The angular velocity ω along the path the sketch shows.',
  });
  const caption = h('figcaption', { id: 'velocity-caption', 'aria-live': 'polite' });
  const element = h('figure', { class: 'live-figure', id: 'velocity-figure' }, canvas, caption);

  return {
    element,
    /** Redraws for the frames the sketch shows. */
    update(
      /** @type {{ rotations: import('../../../math/types.js').Mat3[], step?: number }} */ frames,
      /** @type {string} */ label,
    ) {
      const s = velocitySeries(frames);
      const colours = figureColours();
      const ctx = prepareCanvas(canvas, 520, 230);
      ctx.font = '12px system-ui, sans-serif';
      const tMax = s.speedT.length * (frames.step ?? 1);
      const top = { x: 48, y: 20, w: 460, h: 80 };
      const bottom = { x: 48, y: 128, w: 460, h: 80 };
      const speedMax = Math.max(1, ...s.speed) * 1.1;
      const turnMax = Math.max(1, ...s.turning) * 1.1;
      for (const [box, title, yMax] of /** @type {[Box, string, number][]} */ ([
        [top, 'angular speed |ω|, ° per interval', speedMax],
        [bottom, 'turn of ω between consecutive frames, °', turnMax],
      ])) {
        ctx.strokeStyle = colours.grid;
        ctx.lineWidth = 1;
        ctx.strokeRect(box.x, box.y, box.w, box.h);
        // Keyframes: vertical lines at whole t.
        for (let k = 0; k <= Math.round(tMax); k++) {
          const x = box.x + (k / tMax) * box.w;
          ctx.beginPath();
          ctx.moveTo(x, box.y);
          ctx.lineTo(x, box.y + box.h);
          ctx.stroke();
        }
        ctx.fillStyle = colours.fg;
        ctx.fillText(title, box.x, box.y - 5);
        ctx.fillStyle = colours.muted;
        ctx.fillText(fmt(yMax, 0), 4, box.y + 10);
        ctx.fillText('0', 4, box.y + box.h);
      }
      drawSeries(ctx, top, s.speedT, s.speed, tMax, speedMax, colours.current);
      drawSeries(ctx, bottom, s.turnT, s.turning, tMax, turnMax, colours.warn);
      ctx.fillStyle = colours.muted;
      ctx.fillText(
        't (keyframe intervals; grey lines: keyframes)',
        bottom.x,
        bottom.y + bottom.h + 16,
      );
      element.dataset.largestTurn = String(s.largest);
      replace(
        caption,
        `${label}: the angular speed runs from ${fmt(Math.min(...s.speed), 1)}° to `,
        `${fmt(Math.max(...s.speed), 1)}° per interval; the direction of ω turns by at most `,
        `${fmt(s.largest, 2)}° from one dense interval to the next (at t = ${fmt(s.at, 4)}).`,
      );
      canvas.setAttribute('aria-label', caption.textContent);
    },
  };
}

/** @type {import('../slots.js').MakeFigure} */
export const velocityFigure = ({ app }) => {
  const velocity = createVelocityFigure();
  return {
    element: velocity.element,
    update: () => velocity.update(app.frames, schemeLabel(app.scheme)),
  };
};
