// The φ-ball: every orientation as the point φ = θu of the ball of radius π, drawn on a 2D
// canvas with an orthographic view the user can turn (drag, or arrow keys when focused).
// Opposite points of the sphere |φ| = π are the same rotation, so a path that crosses θ = π
// leaves the picture on one side and comes back on the other: the jump is drawn dashed.
import { cssColor, h } from '../../dom.js';

/**
 * What the ball shows: the shown and compared paths' diagnostics with their labels, and the
 * keyframes' φ.
 * @typedef {{ label: string } & import('../../../state/derived.js').Diagnostics} LabelledDiagnostics
 * @typedef {{ current: LabelledDiagnostics, compare: LabelledDiagnostics | null,
 *   keyframePhi: ArrayLike<number>[] }} BallData
 */

/** Radians the view turns per pixel of drag and per arrow key press. */
const DRAG_RATE = 0.01;
const KEY_STEP = 0.1;

/**
 * Projects φ (x, y, z) for a view turned by `yaw` about the vertical axis and `pitch` about the
 * horizontal one. Returns [u, v, depth]: u to the right, v up, depth towards the viewer.
 * With yaw = pitch = 0 the viewer looks along +y, with x to the right and z up.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} yaw
 * @param {number} pitch
 * @returns {number[]}
 */
export function project(x, y, z, yaw, pitch) {
  const cy = Math.cos(yaw), sy = Math.sin(yaw); // prettier-ignore
  const cp = Math.cos(pitch), sp = Math.sin(pitch); // prettier-ignore
  // Turn about z (up) by yaw, then about the screen's horizontal axis by pitch.
  const x1 = cy * x - sy * y;
  const y1 = sy * x + cy * y;
  const u = x1;
  const v = cp * z - sp * y1;
  const depth = -(sp * z + cp * y1);
  return [u, v, depth];
}

/**
 * Creates the view. Returns { element, canvas, update({ current, compare, keyframePhi }),
 * setFrame(i) }: current/compare are { label, phi (flat, 3 a frame), crossings, closed };
 * a closed path is drawn back from its last frame to its first.
 */
export function createPhiBall() {
  const canvas = h('canvas', {
    class: 'phi-ball-canvas',
    tabindex: '0',
    role: 'img',
    'aria-label': 'The φ-ball: rotation vectors of the keyframes and the dense path.',
  });
  const caption = h('figcaption', {});
  const element = h(
    'figure',
    { class: 'phi-ball', id: 'phi-ball' },
    h('div', { class: 'phi-ball-title' }, 'φ-ball (radius π)'),
    canvas,
    caption,
  );
  let yaw = -0.6;
  let pitch = 0.35;
  /** @type {BallData | null} */
  let data = null;
  let frame = 0;
  /** @type {{ x: number, y: number, yaw: number, pitch: number } | null} */
  let dragging = null;

  // The ball and paths are drawn once per change into `layer`; each animation frame only
  // copies it and adds the ring of the animated frame.
  const layer = document.createElement('canvas');
  /** @type {(...xyz: number[]) => number[]} φ to canvas pixels, set by drawStatic */
  let toScreen = () => [0, 0];
  const drawStatic = () => {
    const dpr = devicePixelRatio || 1;
    const size = Math.max(160, Math.floor(canvas.clientWidth || 280));
    for (const target of [canvas, layer]) {
      if (target.width !== size * dpr) {
        target.width = size * dpr;
        target.height = size * dpr;
      }
    }
    const ctx = /** @type {CanvasRenderingContext2D} */ (layer.getContext('2d'));
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, size, size);
    const scale = (size / 2 - 14) / Math.PI;
    const c = size / 2;
    toScreen = (/** @type {number[]} */ ...[x, y, z]) => {
      const [u, v, d] = project(x, y, z, yaw, pitch);
      return [c + u * scale, c - v * scale, d];
    };
    const fg = cssColor('--fg');
    const grid = cssColor('--grid');

    // The sphere θ = π and three great circles.
    ctx.strokeStyle = fg;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.arc(c, c, Math.PI * scale, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.strokeStyle = grid;
    ctx.lineWidth = 1;
    for (const plane of [0, 1, 2]) {
      ctx.beginPath();
      for (let k = 0; k <= 64; k++) {
        const a = (k / 64) * 2 * Math.PI;
        const p = [Math.PI * Math.cos(a), Math.PI * Math.sin(a)];
        const xyz = plane === 0 ? [p[0], p[1], 0] : plane === 1 ? [0, p[0], p[1]] : [p[0], 0, p[1]];
        const [sx, sy] = toScreen(...xyz);
        if (k === 0) ctx.moveTo(sx, sy);
        else ctx.lineTo(sx, sy);
      }
      ctx.stroke();
    }
    // Axes.
    /** @type {[string, number[], string][]} */
    const axes = [
      ['x', [1, 0, 0], cssColor('--axis-x')],
      ['y', [0, 1, 0], cssColor('--axis-y')],
      ['z', [0, 0, 1], cssColor('--axis-z')],
    ];
    ctx.font = '12px system-ui, sans-serif';
    for (const [name, dir, colour] of axes) {
      const [x0, y0] = toScreen(0, 0, 0);
      const [x1, y1] = toScreen(...dir.map((/** @type {number} */ d) => d * Math.PI));
      ctx.strokeStyle = colour;
      ctx.fillStyle = colour;
      ctx.beginPath();
      ctx.moveTo(x0, y0);
      ctx.lineTo(x1, y1);
      ctx.stroke();
      ctx.fillText(name, x1 + 3, y1 - 3);
    }
    if (!data) return;

    // Segments in three batches (front, behind the centre plane, jumps): three strokes a path.
    const drawPath = (
      /** @type {{ phi: ArrayLike<number>, crossings: { index: number }[], closed: boolean }} */ path,
      /** @type {string} */ colour,
      /** @type {number} */ width,
    ) => {
      const { phi, crossings, closed } = path;
      const jumps = new Set(crossings.map((cr) => cr.index));
      const n = phi.length / 3;
      const segments = closed && n > 1 ? n : n - 1;
      const batches = [new Path2D(), new Path2D(), new Path2D()];
      let a = toScreen(phi[0], phi[1], phi[2]);
      for (let i = 0; i < segments; i++) {
        const j = ((i + 1) % n) * 3;
        const b = toScreen(phi[j], phi[j + 1], phi[j + 2]);
        const batch = batches[jumps.has(i) ? 2 : a[2] < 0 && b[2] < 0 ? 1 : 0];
        batch.moveTo(a[0], a[1]);
        batch.lineTo(b[0], b[1]);
        a = b;
      }
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      [1, 0.45, 0.7].forEach((alpha, k) => {
        ctx.globalAlpha = alpha;
        ctx.setLineDash(k === 2 ? [3, 4] : []);
        ctx.stroke(batches[k]);
      });
      ctx.setLineDash([]);
      ctx.globalAlpha = 1;
    };
    if (data.compare) drawPath(data.compare, cssColor('--compare'), 1.5);
    drawPath(data.current, cssColor('--current'), 2);

    // Keyframes: filled discs with their numbers.
    ctx.fillStyle = cssColor('--keyframe');
    ctx.strokeStyle = fg;
    data.keyframePhi.forEach((/** @type {ArrayLike<number>} */ p, /** @type {number} */ k) => {
      const [sx, sy] = toScreen(p[0], p[1], p[2]);
      ctx.beginPath();
      ctx.arc(sx, sy, 5, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
      ctx.fillStyle = fg;
      ctx.fillText(String(k + 1), sx + 7, sy + 4);
      ctx.fillStyle = cssColor('--keyframe');
    });
  };

  const draw = () => {
    const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.drawImage(layer, 0, 0);
    if (!data || !toScreen) return;
    const dpr = devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const phi = data.current.phi;
    const i = Math.min(frame, phi.length / 3 - 1);
    if (i >= 0) {
      const [sx, sy] = toScreen(phi[i * 3], phi[i * 3 + 1], phi[i * 3 + 2]);
      ctx.strokeStyle = cssColor('--current');
      ctx.lineWidth = 2.5;
      ctx.beginPath();
      ctx.arc(sx, sy, 7, 0, 2 * Math.PI);
      ctx.stroke();
    }
  };

  canvas.addEventListener('pointerdown', (/** @type {PointerEvent} */ e) => {
    dragging = { x: e.clientX, y: e.clientY, yaw, pitch };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', (/** @type {PointerEvent} */ e) => {
    if (!dragging) return;
    yaw = dragging.yaw + (e.clientX - dragging.x) * DRAG_RATE;
    pitch = Math.max(-1.5, Math.min(1.5, dragging.pitch + (e.clientY - dragging.y) * DRAG_RATE));
    drawStatic();
    draw();
  });
  const stop = () => {
    dragging = null;
  };
  canvas.addEventListener('pointerup', stop);
  canvas.addEventListener('pointercancel', stop);
  canvas.addEventListener('keydown', (/** @type {KeyboardEvent} */ e) => {
    /** @type {Record<string, number[]>} */
    const turns = {
      ArrowLeft: [-KEY_STEP, 0],
      ArrowRight: [KEY_STEP, 0],
      ArrowUp: [0, -KEY_STEP],
      ArrowDown: [0, KEY_STEP],
    };
    const turn = turns[e.key];
    if (!turn) return;
    e.preventDefault();
    yaw += turn[0];
    pitch = Math.max(-1.5, Math.min(1.5, pitch + turn[1]));
    drawStatic();
    draw();
  });
  new ResizeObserver(() => {
    drawStatic();
    draw();
  }).observe(canvas);

  return {
    element,
    canvas,
    /** Shows new paths. */
    update(/** @type {BallData} */ next) {
      data = next;
      const jumps = next.current.crossings.length;
      const text =
        `The φ-ball for ${next.current.label}: ${next.keyframePhi.length} keyframes (orange) ` +
        `and ${next.current.phi.length / 3} frames` +
        (next.compare ? `, with ${next.compare.label} in red` : '') +
        (jumps
          ? `. The path jumps across θ = π ${jumps} time${jumps > 1 ? 's' : ''} (dashed).`
          : '. The path does not cross θ = π.') +
        ' Drag or use the arrow keys to turn the view.';
      caption.textContent = text;
      canvas.setAttribute('aria-label', text);
      drawStatic();
      draw();
    },
    /** Marks dense frame i as the animated one. */
    setFrame(/** @type {number} */ i) {
      if (i === frame) return;
      frame = i;
      draw();
    },
    /** The current view angles (for tests). */
    view: () => ({ yaw, pitch }),
  };
}
