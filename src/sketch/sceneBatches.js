// What the line layer draws, rebuilt only when the frames or the overlays change: the path
// through every dense frame, ghost triads at a subset of frames, and the overlays' paths and
// ghosts in their own colours. The ground grid is written once.
import { parseColor } from '../state/overlays.js';
import { SKETCH } from '../styles/palette.js';
import { clearBatch, createLineBatch } from './lineBatch.js';
import {
  ghostStride,
  rewritePathFlat,
  rewriteTriadsFlat,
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
const PATH_COLOR = [...parseColor(SKETCH.path), 0.9];
const GRID_COLOR = [...parseColor(SKETCH.grid), 0.35];
const GHOST_SIZE = 0.42;

/**
 * @typedef {import('./lineBatch.js').LineBatch} LineBatch
 * @typedef {import('../math/path.js').Frames} Frames
 * @typedef {{ grid: LineBatch, path: LineBatch, ghosts: LineBatch, overlays: LineBatch,
 *   ghostStride: number }} SceneBatches
 * @typedef {import('../app.js').Overlay} Overlay
 */

/**
 * Creates the batches; `grid` is filled now, the others by the rebuild functions.
 * @returns {SceneBatches}
 */
export function createSceneBatches() {
  const batches = {
    grid: createLineBatch(128),
    path: createLineBatch(8192),
    ghosts: createLineBatch(2048),
    overlays: createLineBatch(2048),
    ghostStride: 1,
  };
  writeGrid(batches.grid, { half: 6, step: 1, color: GRID_COLOR, width: 1 });
  writeWorldAxes(batches.grid, { length: 1.5, width: 2 });
  return batches;
}

const PATH_STYLE = { color: PATH_COLOR, width: 2.5 };
/** @param {number} stride */
const ghostStyle = (stride) => ({ stride, size: GHOST_SIZE, width: 1.6, alpha: 0.75, tint: 0.45 });

/**
 * Rewrites the path and ghost batches from densify's `frames` (read from its flat arrays).
 * @param {SceneBatches} batches
 * @param {Frames} frames
 * @param {boolean} closed
 */
export function rebuildFrames(batches, frames, closed) {
  const { positionData, rotationData, count } = frames;
  clearBatch(batches.path);
  writePathFlat(batches.path, positionData, count, { ...PATH_STYLE, closed });
  clearBatch(batches.ghosts);
  const stride = ghostStride(count, MAX_GHOSTS);
  batches.ghostStride = stride;
  writeTriadsFlat(batches.ghosts, positionData, rotationData, count, ghostStyle(stride));
}

/**
 * Rewrites only the segments of the frames `changed` ([[from, to], …], as densifyUpdate names
 * them) in the batches rebuildFrames wrote for frames of the same count: the path segments
 * that start or end at a changed frame, and the ghosts at changed frames.
 * @param {SceneBatches} batches
 * @param {Frames} frames
 * @param {boolean} closed
 * @param {number[][]} changed
 */
export function updateFrames(batches, frames, closed, changed) {
  const { positionData, rotationData, count } = frames;
  const last = (closed ? count : count - 1) - 1;
  const style = ghostStyle(batches.ghostStride);
  /** @param {number} first @param {number} end */
  const path = (first, end) =>
    rewritePathFlat(batches.path, positionData, count, PATH_STYLE, first, end);
  for (const [from, to] of changed) {
    // Segment k joins frames k and k + 1; on a closed path the last one joins back to 0.
    path(Math.max(0, from - 1), Math.min(to, last));
    if (from === 0 && closed) path(last, last);
    rewriteTriadsFlat(batches.ghosts, positionData, rotationData, style, from, to);
  }
}

/**
 * Rewrites the overlay batch from the store's overlays ([id, { frames, color, closed }]).
 * @param {SceneBatches} batches
 * @param {[string, Overlay][]} overlays
 */
export function rebuildOverlays(batches, overlays) {
  clearBatch(batches.overlays);
  for (const [, { frames, color, closed }] of overlays) {
    const path = { color: [...color, 0.9], width: 2.5, closed };
    const count = frames.positions.length;
    const ghosts = {
      stride: ghostStride(count, MAX_OVERLAY_GHOSTS),
      size: GHOST_SIZE * 0.8,
      width: 1.4,
      alpha: 0.6,
      tint: 0.3,
      color,
    };
    // Frames from densify carry flat arrays; overlays built by hand may only have the lists.
    const { positionData, rotationData } = frames;
    if (positionData?.length === 3 * count && rotationData?.length === 9 * count) {
      writePathFlat(batches.overlays, positionData, count, path);
      writeTriadsFlat(batches.overlays, positionData, rotationData, count, ghosts);
    } else {
      writePath(batches.overlays, frames.positions, path);
      writeTriads(batches.overlays, frames.positions, frames.rotations, ghosts);
    }
  }
}
