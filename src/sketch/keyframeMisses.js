// The B-spline's price in the sketch: an approximating path does not pass through its
// keyframes, so each keyframe gets a thin line to the frame at its own parameter t = k (where
// the object is when the animation reaches that keyframe's time), and a tag beside it with
// that distance and the angle between the two orientations. The store computes the misses
// (app.keyframeDistances); this layer only draws them, over the models (no depth test), so
// that a keyframe's model or the moving object never hides its line.
import { RAD2DEG } from '../math/angles.js';
import { parseColor } from '../state/overlays.js';
import { SKETCH } from '../styles/palette.js';
import { clearBatch, createLineBatch, pushSegment } from './lineBatch.js';

/** A miss shorter than this (world units) and smaller than MIN_ANGLE gets neither line nor tag. */
const MIN_DISTANCE = 1e-9;
const MIN_ANGLE = 1e-9;
const LINE_WIDTH = 2;
/** The dot at the frame the line ends at (a segment of length 0 is drawn as a square). */
const DOT_WIDTH = 7;
const COLOR = parseColor(SKETCH.misses);

/**
 * @typedef {import('../math/smoothness.js').KeyframeMiss} KeyframeMiss
 * @typedef {import('../state/derived.js').KeyframeDistances} KeyframeDistances
 */

/**
 * Whether a keyframe's miss is large enough to show.
 * @param {{ distance: number, angle: number }} miss
 */
const shown = (miss) => miss.distance > MIN_DISTANCE || miss.angle > MIN_ANGLE;

/**
 * The tag of one miss: distance (3 decimals) and angle (1 decimal, degrees).
 * @param {{ distance: number, angle: number }} miss
 * @returns {string}
 */
export function missText(miss) {
  return `${miss.distance.toFixed(3)} · ${(miss.angle * RAD2DEG).toFixed(1)}°`;
}

/**
 * Appends, for each miss in `distances` (app.keyframeDistances, or null for none) that is
 * large enough to see, the segment from the keyframe's position to the frame at its time.
 * with a dot at that frame. Returns the number of keyframes marked.
 * @param {ReturnType<typeof createLineBatch>} batch
 * @param {{ misses: { index: number, point: ArrayLike<number>, distance: number,
 *   angle: number }[] } | null} distances
 * @param {{ position: ArrayLike<number> }[]} keyframes
 * @returns {number}
 */
export function writeKeyframeMisses(batch, distances, keyframes) {
  if (!distances) return 0;
  const [r, g, b] = COLOR;
  let written = 0;
  for (const miss of distances.misses) {
    if (!shown(miss)) continue;
    const k = keyframes[miss.index].position;
    const p = miss.point;
    pushSegment(batch, k[0], k[1], k[2], p[0], p[1], p[2], LINE_WIDTH, r, g, b, 1);
    pushSegment(batch, p[0], p[1], p[2], p[0], p[1], p[2], DOT_WIDTH, r, g, b, 1);
    written++;
  }
  return written;
}

/**
 * Creates the layer: its line batch and its tags over the canvas in `container` (which must be
 * positioned). Returns { batch, rebuild(store), draw(lines, gl, viewProj, density),
 * place(version, screenPosition, visible) }.
 * @param {HTMLElement} container
 */
export function createKeyframeMisses(container) {
  const batch = createLineBatch(32);
  const layer = document.createElement('div');
  layer.className = 'keyframe-labels keyframe-misses';
  layer.setAttribute('aria-hidden', 'true');
  container.append(layer);
  /** @type {HTMLSpanElement[]} */
  const tags = [];
  /** @type {KeyframeDistances | null} */
  let distances = null;
  /** @type {import('../math/types.js').Keyframe[]} */
  let keyframes = [];
  let key = '';

  return {
    batch,
    /**
     * Draws the lines with the line layer `lines` over everything drawn so far.
     * @param {ReturnType<typeof import('./lineLayer.js').createLineLayer>} lines
     * @param {WebGLRenderingContext | WebGL2RenderingContext} gl
     * @param {ArrayLike<number>} viewProj
     * @param {number} density
     */
    draw(lines, gl, viewProj, density) {
      if (batch.count === 0) return;
      const depth = gl.isEnabled(gl.DEPTH_TEST);
      gl.disable(gl.DEPTH_TEST);
      lines.draw(batch, viewProj, density);
      if (depth) gl.enable(gl.DEPTH_TEST);
    },
    /**
     * Rewrites the lines and tag texts from the store's current misses.
     * @param {import('../state/appHandle.js').Store} store
     */
    rebuild(store) {
      distances = store.keyframeDistances;
      keyframes = store.keyframes;
      clearBatch(batch);
      writeKeyframeMisses(batch, distances, keyframes);
      const misses = distances ? distances.misses : [];
      while (tags.length < misses.length) {
        const span = document.createElement('span');
        span.className = 'keyframe-label keyframe-miss';
        span.style.color = SKETCH.misses;
        span.style.fontWeight = '400';
        layer.append(span);
        tags.push(span);
      }
      tags.forEach((span, i) => {
        const miss = misses[i];
        span.dataset.show = String(Boolean(miss && shown(miss)));
        if (miss) span.textContent = missText(miss);
      });
      key = '';
    },
    /**
     * Places each tag below its keyframe; `screenPosition(point)` gives [x, y] CSS pixels or
     * null. `version` identifies the camera and frames: nothing is done when it has not changed.
     * @param {string} version
     * @param {(point: ArrayLike<number>) => ArrayLike<number> | null} screenPosition
     * @param {boolean} visible
     */
    place(version, screenPosition, visible) {
      if (version === key) return;
      key = version;
      tags.forEach((span, i) => {
        const s =
          visible && span.dataset.show === 'true' ? screenPosition(keyframes[i].position) : null;
        span.hidden = !s;
        if (s)
          span.style.transform = `translate(${Math.round(s[0] + 14)}px, ${Math.round(s[1] + 6)}px)`;
      });
    },
  };
}
