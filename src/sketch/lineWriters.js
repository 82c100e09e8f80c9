// What the line layer shows, written into line batches: the path through the dense
// positions, ghost triads (each frame's R applied to the body axes) and the ground grid.
import { pushSegment, reserve } from './lineBatch.js';

/** Axis colours of the triads: x red, y green, z blue. */
export const AXIS_COLORS = [
  [0.86, 0.16, 0.16],
  [0.12, 0.62, 0.2],
  [0.15, 0.35, 0.9],
];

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
