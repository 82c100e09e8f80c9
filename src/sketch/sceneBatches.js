// What the line layer draws, rebuilt only when the frames or the overlays change: the path
// through every dense frame, ghost triads at a subset of frames, and the overlays' paths and
// ghosts in their own colours. The ground grid is written once.
import { clearBatch, createLineBatch } from './lineBatch.js';
import {
  ghostStride,
  writeGrid,
  writePath,
  writePathFlat,
  writeTriads,
  writeTriadsFlat,
  writeWorldAxes,
} from './lineWriters.js';

/** Most ghosts drawn for the main path; above this every 2nd, 4th… frame gets one. */
export const MAX_GHOSTS = 320;
/** Most ghosts drawn per overlay. */
export const MAX_OVERLAY_GHOSTS = 130;
const PATH_COLOR = [0.2, 0.23, 0.27, 0.9];
const GHOST_SIZE = 0.42;

/** Creates the batches; `grid` is filled now, the others by the rebuild functions. */
export function createSceneBatches() {
  const batches = {
    grid: createLineBatch(128),
    path: createLineBatch(8192),
    ghosts: createLineBatch(2048),
    overlays: createLineBatch(2048),
    ghostStride: 1,
  };
  writeGrid(batches.grid, { half: 6, step: 1, color: [0.55, 0.58, 0.62, 0.35], width: 1 });
  writeWorldAxes(batches.grid, { length: 1.5, width: 2 });
  return batches;
}

/** Rewrites the path and ghost batches from densify's `frames` (read from its flat arrays). */
export function rebuildFrames(batches, frames, closed) {
  const { positionData, rotationData, count } = frames;
  clearBatch(batches.path);
  writePathFlat(batches.path, positionData, count, { color: PATH_COLOR, width: 2.5, closed });
  clearBatch(batches.ghosts);
  const stride = ghostStride(count, MAX_GHOSTS);
  batches.ghostStride = stride;
  writeTriadsFlat(batches.ghosts, positionData, rotationData, count, {
    stride,
    size: GHOST_SIZE,
    width: 1.6,
    alpha: 0.75,
    tint: 0.45,
  });
}

/** Rewrites the overlay batch from the store's overlays ([id, { frames, color, closed }]). */
export function rebuildOverlays(batches, overlays) {
  clearBatch(batches.overlays);
  for (const [, { frames, color, closed }] of overlays) {
    writePath(batches.overlays, frames.positions, { color: [...color, 0.9], width: 2.5, closed });
    writeTriads(batches.overlays, frames.positions, frames.rotations, {
      stride: ghostStride(frames.positions.length, MAX_OVERLAY_GHOSTS),
      size: GHOST_SIZE * 0.8,
      width: 1.4,
      alpha: 0.6,
      tint: 0.3,
      color,
    });
  }
}
