// Shared drawing helpers of the write-up's small canvas figures.
/** @typedef {(...xyz: number[]) => number[]} Projection φ (x, y, z) to canvas [u, v] */
/** @typedef {ReturnType<typeof figureColours>} Colours */
import { project } from './phiBall.js';
import { cssColor } from '../../dom.js';

/** The theme colours the figures draw with, read from the page's CSS. */
export function figureColours() {
  return {
    fg: cssColor('--fg'),
    muted: cssColor('--muted'),
    grid: cssColor('--grid'),
    current: cssColor('--current'),
    compare: cssColor('--compare'),
    warn: cssColor('--warn'),
    keyframe: cssColor('--keyframe'),
    axes: [cssColor('--axis-x'), cssColor('--axis-y'), cssColor('--axis-z')],
  };
}

/**
 * Sizes `canvas` to `width` × `height` CSS pixels at the device's pixel ratio and returns its
 * 2D context, cleared, with CSS-pixel coordinates.
 * @param {HTMLCanvasElement} canvas
 * @param {number} width
 * @param {number} height
 * @returns {CanvasRenderingContext2D}
 */
export function prepareCanvas(canvas, width, height) {
  const dpr = globalThis.devicePixelRatio || 1;
  if (canvas.width !== Math.round(width * dpr)) canvas.width = Math.round(width * dpr);
  if (canvas.height !== Math.round(height * dpr)) canvas.height = Math.round(height * dpr);
  // Shown at its CSS size, shrinking with a narrow column and keeping its proportions.
  canvas.style.width = `${width}px`;
  canvas.style.maxWidth = '100%';
  canvas.style.height = 'auto';
  canvas.style.aspectRatio = `${width} / ${height}`;
  const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, width, height);
  return ctx;
}

/**
 * The φ-ball's default view: a function from φ (x, y, z) to canvas [u, v] around (cx, cy).
 * @param {number} cx
 * @param {number} cy
 * @param {number} scale
 * @param {number} [yaw]
 * @param {number} [pitch]
 * @returns {Projection}
 */
export function ballView(cx, cy, scale, yaw = -0.6, pitch = 0.35) {
  return (/** @type {number} */ x, /** @type {number} */ y, /** @type {number} */ z) => {
    const [u, v] = project(x, y, z, yaw, pitch);
    return [cx + u * scale, cy - v * scale];
  };
}

/**
 * Draws the sphere |φ| = π and the three coordinate axes of the ball, as the φ-ball does.
 * @param {CanvasRenderingContext2D} ctx
 * @param {Projection} view
 * @param {Colours} colours
 */
export function drawBall(ctx, view, colours) {
  const [cx, cy] = view(0, 0, 0);
  const [ex] = view(Math.PI, 0, 0);
  const [, ey] = view(0, 0, Math.PI);
  const radius = Math.max(Math.hypot(ex - cx, 0), Math.abs(ey - cy), 1);
  ctx.strokeStyle = colours.fg;
  ctx.lineWidth = 1.2;
  ctx.beginPath();
  ctx.arc(cx, cy, radius, 0, 2 * Math.PI);
  ctx.stroke();
  ['x', 'y', 'z'].forEach((name, k) => {
    const e = [0, 0, 0];
    e[k] = Math.PI;
    const [x, y] = view(...e);
    ctx.strokeStyle = colours.axes[k];
    ctx.globalAlpha = 0.5;
    ctx.beginPath();
    ctx.moveTo(cx, cy);
    ctx.lineTo(x, y);
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.fillStyle = colours.axes[k];
    ctx.fillText(name, x + 3, y - 3);
  });
}

/**
 * Draws the polyline of flat 3-vectors `phi` through `view`, breaking it where it jumps by more than π.
 * @param {CanvasRenderingContext2D} ctx
 * @param {Projection} view
 * @param {ArrayLike<number>} phi
 * @param {string} colour
 * @param {number} [width]
 * @param {number[]} [dash]
 */
export function drawPhiPath(ctx, view, phi, colour, width = 2, dash = []) {
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.setLineDash(dash);
  ctx.beginPath();
  const n = phi.length / 3;
  for (let i = 0; i < n; i++) {
    const [x, y] = view(phi[i * 3], phi[i * 3 + 1], phi[i * 3 + 2]);
    const jump =
      i > 0 &&
      Math.hypot(
        phi[i * 3] - phi[i * 3 - 3],
        phi[i * 3 + 1] - phi[i * 3 - 2],
        phi[i * 3 + 2] - phi[i * 3 - 1],
      ) > Math.PI;
    if (i === 0 || jump) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  ctx.stroke();
  ctx.setLineDash([]);
}

/**
 * Draws an arrow from (x0, y0) to (x1, y1).
 * @param {CanvasRenderingContext2D} ctx
 * @param {number} x0
 * @param {number} y0
 * @param {number} x1
 * @param {number} y1
 * @param {string} colour
 * @param {number} [width]
 */
export function drawArrow(ctx, x0, y0, x1, y1, colour, width = 2) {
  const a = Math.atan2(y1 - y0, x1 - x0);
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = width;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - 9 * Math.cos(a - 0.4), y1 - 9 * Math.sin(a - 0.4));
  ctx.lineTo(x1 - 9 * Math.cos(a + 0.4), y1 - 9 * Math.sin(a + 0.4));
  ctx.closePath();
  ctx.fill();
}

/**
 * Draws the three columns of the 3×3 matrix R as body axes from `origin`, coloured x, y, z.
 * @param {CanvasRenderingContext2D} ctx
 * @param {Projection} view
 * @param {ArrayLike<number>} R column-major
 * @param {Colours} colours
 * @param {{ origin?: number[], length?: number, width?: number, alpha?: number }} [options]
 */
export function drawTriad(
  ctx,
  view,
  R,
  colours,
  { origin = [0, 0, 0], length = 1, width = 3, alpha = 1 } = {},
) {
  const [ox, oy] = view(...origin);
  ctx.globalAlpha = alpha;
  for (let c = 0; c < 3; c++) {
    const tip = [0, 1, 2].map((r) => origin[r] + length * R[c * 3 + r]);
    const [x, y] = view(...tip);
    drawArrow(ctx, ox, oy, x, y, colours.axes[c], width);
  }
  ctx.globalAlpha = 1;
}
