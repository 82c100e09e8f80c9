// What the line layer shows, written into line batches: the path through the dense
// positions, ghost triads (each frame's R applied to the body axes) and the ground grid.
import { parseColor } from '../state/overlays.js';
import { LIGHT } from '../styles/palette.js';
import { markRewritten, packColor, pushSegment, reserve, SEGMENT_BYTES } from './lineBatch.js';

const FLOATS = SEGMENT_BYTES / 4;

/**
 * @typedef {import('./lineBatch.js').LineBatch} LineBatch
 * @typedef {object} PathStyle
 * @property {number[]} color [r, g, b, a] in 0..1
 * @property {number} width CSS pixels
 * @property {boolean} [closed] whether the last frame joins the first
 * @typedef {object} TriadStyle
 * @property {number} [stride] a triad at every stride-th frame
 * @property {number} size the length of a unit column, world units
 * @property {number} width CSS pixels
 * @property {number} alpha 0..1
 * @property {number} [tint] mixes each colour toward white (0 = pure, 1 = white)
 * @property {ArrayLike<number> | null} [color] one [r, g, b] for all three axes
 */

/** Axis colours of the triads ([r, g, b] in 0..1, the palette's): x red, y green, z blue. */
export const AXIS_COLORS = [LIGHT.axisX, LIGHT.axisY, LIGHT.axisZ].map(parseColor);

/**
 * Appends the polyline through `positions` (a closed loop also joins the last to the first).
 * @param {LineBatch} batch
 * @param {ArrayLike<number>[]} positions
 * @param {PathStyle} style
 */
export function writePath(batch, positions, { color, width, closed = false }) {
  const n = positions.length;
  const segments = closed ? n : n - 1;
  reserve(batch, batch.count + Math.max(0, segments));
  const [r, g, b, a] = color;
  for (let k = 0; k < segments; k++) {
    const p = positions[k];
    const q = positions[(k + 1) % n];
    pushSegment(batch, p[0], p[1], p[2], q[0], q[1], q[2], width, r, g, b, a);
  }
}

/**
 * How many frames apart the drawn ghosts are so that at most `maxGhosts` are drawn:
 * 1 (every frame) when they fit, else the smallest power of two that fits, so the ghosts
 * shown always include every keyframe (keyframes sit at multiples of 2^levels).
 */
/**
 * @param {number} frameCount
 * @param {number} maxGhosts
 * @returns {number}
 */
export function ghostStride(frameCount, maxGhosts) {
  let stride = 1;
  while (Math.ceil(frameCount / stride) > maxGhosts) stride *= 2;
  return stride;
}

/**
 * The three axis colours of a triad style, [r, g, b] each: the axis colours or `color`,
 * mixed toward white by `tint`.
 * @param {TriadStyle} style
 * @returns {number[][]}
 */
function triadColors({ tint = 0, color = null }) {
  return AXIS_COLORS.map((c) => Array.from(color ?? c, (x) => x + (1 - x) * tint));
}

/**
 * Appends a triad at every `stride`-th frame: from the position, the three columns of R
 * times `size` (so a matrix that is not a rotation shows its shrinking and shear).
 * @param {LineBatch} batch
 * @param {ArrayLike<number>[]} positions
 * @param {ArrayLike<number>[]} rotations column-major 3×3 matrices
 * @param {TriadStyle} style
 */
export function writeTriads(batch, positions, rotations, style) {
  const { stride = 1, size, width, alpha } = style;
  const n = positions.length;
  reserve(batch, batch.count + 3 * Math.ceil(n / stride));
  const palette = triadColors(style);
  for (let k = 0; k < n; k += stride) {
    const p = positions[k];
    const R = rotations[k];
    for (let axis = 0; axis < 3; axis++) {
      const c = palette[axis];
      pushSegment(
        batch,
        p[0],
        p[1],
        p[2],
        p[0] + size * R[axis * 3],
        p[1] + size * R[axis * 3 + 1],
        p[2] + size * R[axis * 3 + 2],
        width,
        c[0],
        c[1],
        c[2],
        alpha,
      );
    }
  }
}

/**
 * Appends a square grid in the z = 0 plane, `half` units each way, `step` apart.
 * @param {LineBatch} batch
 * @param {{ half: number, step: number, color: number[], width: number }} style
 */
export function writeGrid(batch, { half, step, color, width }) {
  const [r, g, b, a] = color;
  for (let x = -half; x <= half + 1e-9; x += step) {
    pushSegment(batch, x, -half, 0, x, half, 0, width, r, g, b, a);
    pushSegment(batch, -half, x, 0, half, x, 0, width, r, g, b, a);
  }
}

/**
 * Appends the world axes from the origin, `length` units long, in the triad colours.
 * @param {LineBatch} batch
 * @param {{ length: number, width: number }} style
 */
export function writeWorldAxes(batch, { length, width }) {
  AXIS_COLORS.forEach(([r, g, b], axis) => {
    const e = [0, 0, 0];
    e[axis] = length;
    pushSegment(batch, 0, 0, 0.002, e[0], e[1], e[2] + 0.002, width, r, g, b, 1);
  });
}

/**
 * The packed colour of a path style.
 * @param {PathStyle} style
 */
const pathColor = ({ color }) => packColor(color[0], color[1], color[2], color[3]);

/**
 * Like writePath, for positions stored flat (3 numbers a frame, as densify's `positionData`):
 * one tight loop over one typed array, for the 4,865-frame paths of a drag.
 * @param {LineBatch} batch
 * @param {ArrayLike<number>} data
 * @param {number} count frames
 * @param {PathStyle} style
 */
export function writePathFlat(batch, data, count, style) {
  const segments = style.closed ? count : count - 1;
  if (segments <= 0) return;
  reserve(batch, batch.count + segments);
  fillPath(batch, batch.count, data, count, pathColor(style), style.width, 0, segments - 1);
  batch.count += segments;
}

/**
 * Rewrites, in place, segments first … last of a path that writePathFlat wrote at segment
 * `at` of `batch` with the same options (segment k joins frames k and k + 1), and marks them
 * for upload: what a drag changes, without the rest of the path.
 * @param {LineBatch} batch
 * @param {ArrayLike<number>} data
 * @param {number} count frames
 * @param {PathStyle} style
 * @param {number} first
 * @param {number} last
 * @param {number} [at]
 */
export function rewritePathFlat(batch, data, count, style, first, last, at = 0) {
  fillPath(batch, at, data, count, pathColor(style), style.width, first, last);
  markRewritten(batch, at + first, at + last);
}

/**
 * @param {LineBatch} batch
 * @param {number} at
 * @param {ArrayLike<number>} data
 * @param {number} count
 * @param {number} colour packed
 * @param {number} width
 * @param {number} first
 * @param {number} last
 */
function fillPath(batch, at, data, count, colour, width, first, last) {
  const f = batch.f32;
  const u32 = batch.u32;
  let i = (at + first) * FLOATS;
  for (let k = first; k <= last; k++) {
    const a = 3 * k;
    const b = k + 1 === count ? 0 : a + 3;
    f[i] = data[a];
    f[i + 1] = data[a + 1];
    f[i + 2] = data[a + 2];
    f[i + 3] = data[b];
    f[i + 4] = data[b + 1];
    f[i + 5] = data[b + 2];
    f[i + 6] = width;
    u32[i + 7] = colour;
    i += FLOATS;
  }
}

/**
 * Like writeTriads, for frames stored flat (densify's `positionData`, 3 numbers a frame, and
 * `rotationData`, 9 a frame).
 * @param {LineBatch} batch
 * @param {ArrayLike<number>} positionData
 * @param {ArrayLike<number>} rotationData
 * @param {number} count frames
 * @param {TriadStyle} options
 */
export function writeTriadsFlat(batch, positionData, rotationData, count, options) {
  const stride = options.stride ?? 1;
  const triads = Math.ceil(count / stride);
  reserve(batch, batch.count + 3 * triads);
  fillTriads(batch, batch.count, positionData, rotationData, options, 0, triads - 1);
  batch.count += 3 * triads;
}

/**
 * Rewrites, in place, the triads of frames from … to of triads that writeTriadsFlat wrote at
 * segment `at` of `batch` with the same options, and marks them for upload.
 * @param {LineBatch} batch
 * @param {ArrayLike<number>} positionData
 * @param {ArrayLike<number>} rotationData
 * @param {TriadStyle} options
 * @param {number} from
 * @param {number} to
 * @param {number} [at]
 */
export function rewriteTriadsFlat(batch, positionData, rotationData, options, from, to, at = 0) {
  const stride = options.stride ?? 1;
  const first = Math.ceil(from / stride);
  const last = Math.floor(to / stride);
  if (last < first) return;
  fillTriads(batch, at, positionData, rotationData, options, first, last);
  markRewritten(batch, at + 3 * first, at + 3 * last + 2);
}

/**
 * @param {LineBatch} batch
 * @param {number} at
 * @param {ArrayLike<number>} positionData
 * @param {ArrayLike<number>} rotationData
 * @param {TriadStyle} style
 * @param {number} first
 * @param {number} last
 */
function fillTriads(batch, at, positionData, rotationData, style, first, last) {
  const { stride = 1, size, width, alpha } = style;
  const colours = triadColors(style).map(([r, g, b]) => packColor(r, g, b, alpha));
  const f = batch.f32;
  const u32 = batch.u32;
  let i = (at + 3 * first) * FLOATS;
  for (let j = first; j <= last; j++) {
    const k = j * stride;
    const p = 3 * k;
    const r = 9 * k;
    for (let axis = 0; axis < 3; axis++) {
      const c = r + 3 * axis;
      f[i] = positionData[p];
      f[i + 1] = positionData[p + 1];
      f[i + 2] = positionData[p + 2];
      f[i + 3] = positionData[p] + size * rotationData[c];
      f[i + 4] = positionData[p + 1] + size * rotationData[c + 1];
      f[i + 5] = positionData[p + 2] + size * rotationData[c + 2];
      f[i + 6] = width;
      u32[i + 7] = colours[axis];
      i += FLOATS;
    }
  }
}
