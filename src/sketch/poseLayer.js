// The solid planes: the keyframes (orange; yellow under the pointer, darker when selected),
// the moving object at the current frame, and each overlay's object in its colour.
import { frameIndexAt } from '../state/playback.js';
import { drawPose } from './poseModel.js';

export const KEYFRAME_COLOR = [0.99, 0.49, 0.08];
export const HOVER_COLOR = [1, 0.83, 0.23];
export const SELECTED_COLOR = [0.91, 0.35, 0.05];
export const OBJECT_COLOR = [0.66, 0.8, 0.95];

/** Draws every keyframe; `hovered` is the index under the pointer or −1. */
export function drawKeyframes(p, store, geometryFor, hovered) {
  const selected = store.selected;
  store.keyframes.forEach((kf, i) => {
    let color = KEYFRAME_COLOR;
    if (i === hovered) color = HOVER_COLOR;
    else if (i === selected) color = SELECTED_COLOR;
    drawPose(p, geometryFor(color), kf.position, kf.rotation, i === selected ? 1.08 : 1);
  });
}

/** Draws the moving object and the overlays' objects at the current playback time. */
export function drawObjects(p, store, geometryFor) {
  const { positions, rotations } = store.frames;
  const k = store.frameIndex;
  drawPose(p, geometryFor(OBJECT_COLOR), positions[k], rotations[k]);
  for (const [, overlay] of store.overlays) {
    const { frames, color, closed } = overlay;
    const j = frameIndexAt(store.time, frames.positions.length, closed);
    drawPose(p, geometryFor(color), frames.positions[j], frames.rotations[j], 0.9);
  }
}
