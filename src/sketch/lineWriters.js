// What the line layer shows, written into line batches: the path through the dense
// positions, ghost triads (each frame's R applied to the body axes) and the ground grid.
import { parseColor } from '../state/overlays.js';
import { LIGHT } from '../styles/palette.js';
import { markRewritten, packColor, pushSegment, reserve, SEGMENT_BYTES } from './lineBatch.js';

const FLOATS = SEGMENT_BYTES / 4;

/** Axis colours of the triads ([r, g, b] in 0..1, the palette's): x red, y green, z blue. */
export const AXIS_COLORS = [LIGHT.axisX, LIGHT.axisY, LIGHT.axisZ].map(parseColor);

/**
 * Appends the polyline through `positions` (a closed loop also joins the last to the first).
 * `color` is [r, g, b, a] in 0..1.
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
export function ghostStride(frameCount, maxGhosts) {
  let stride = 1;
  while (Math.ceil(frameCount / stride) > maxGhosts) stride *= 2;
  return stride;
}

/**
 * Appends a triad at every `stride`-th frame: from the position, the three columns of R
 * times `size` (so a matrix that is not a rotation shows its shrinking and shear).
 * `tint` mixes each axis colour toward white (0 = pure, 1 = white); `colors` replaces the
 * axis colours by one [r, g, b] for all three.
 */
export function writeTriads(
  batch,
  positions,
  rotations,
  { stride = 1, size, width, alpha, tint = 0, color = null, skip = 0 },
) {
  const n = positions.length;
  reserve(batch, batch.count + 3 * Math.ceil(n / stride));
  const palette = AXIS_COLORS.map((c) => {
    const base = color ?? c;
    return base.map((x) => x + (1 - x) * tint);
  });
  for (let k = 0; k < n; k += stride) {
    if (skip > 0 && k % skip === 0) continue;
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

/** Appends a square grid in the z = 0 plane, `half` units each way, `step` apart. */
export function writeGrid(batch, { half, step, color, width }) {
  const [r, g, b, a] = color;
  for (let x = -half; x <= half + 1e-9; x += step) {
    pushSegment(batch, x, -half, 0, x, half, 0, width, r, g, b, a);
    pushSegment(batch, -half, x, 0, half, x, 0, width, r, g, b, a);
  }
}

/** Appends the world axes from the origin, `length` units long, in the triad colours. */
export function writeWorldAxes(batch, { length, width }) {
  AXIS_COLORS.forEach(([r, g, b], axis) => {
    const e = [0, 0, 0];
    e[axis] = length;
    pushSegment(batch, 0, 0, 0.002, e[0], e[1], e[2] + 0.002, width, r, g, b, 1);
  });
}

/**
 * Like writePath, for positions stored flat (3 numbers a frame, as densify's `positionData`):
 * one tight loop over one typed array, for the 4,865-frame paths of a drag.
 */
export function writePathFlat(batch, data, count, { color, width, closed = false }) {
  const segments = closed ? count : count - 1;
  if (segments <= 0) return;
  reserve(batch, batch.count + segments);
  fillPath(batch, batch.count, data, count, packColor(...color), width, 0, segments - 1);
  batch.count += segments;
}

/**
 * Rewrites, in place, segments first … last of a path that writePathFlat wrote at segment
 * `at` of `batch` with the same options (segment k joins frames k and k + 1), and marks them
 * for upload: what a drag changes, without the rest of the path.
 */
export function rewritePathFlat(batch, data, count, { color, width }, first, last, at = 0) {
  fillPath(batch, at, data, count, packColor(...color), width, first, last);
  markRewritten(batch, at + first, at + last);
}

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
 */
export function rewriteTriadsFlat(batch, positionData, rotationData, options, from, to, at = 0) {
  const stride = options.stride ?? 1;
  const first = Math.ceil(from / stride);
  const last = Math.floor(to / stride);
  if (last < first) return;
  fillTriads(batch, at, positionData, rotationData, options, first, last);
  markRewritten(batch, at + 3 * first, at + 3 * last + 2);
}

function fillTriads(
  batch,
  at,
  positionData,
  rotationData,
  { stride = 1, size, width, alpha, tint = 0, color = null },
  first,
  last,
) {
  const colours = AXIS_COLORS.map((c) =>
    packColor(...(color ?? c).map((x) => x + (1 - x) * tint), alpha),
  );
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
