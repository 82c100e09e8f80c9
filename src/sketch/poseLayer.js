// The solid planes: the keyframes (orange; yellow under the pointer, darker when selected),
// the moving object at the current frame, and each overlay's object in its colour. They are
// written as instances of meshLayer.js (one draw call for all of them).
import { INTERPOLATING } from '../math/path.js';
import { parseColor } from '../state/overlays.js';
import { frameIndexAt } from '../state/playback.js';
import { LIGHT, SKETCH } from '../styles/palette.js';
import { INSTANCE_FLOATS, writeInstance } from './meshLayer.js';
import { MODEL_SCALE } from './poseModel.js';

/** The body colours ([r, g, b] in 0..1) of the palette's keyframe, hovered, selected and object. */
export const KEYFRAME_COLOR = parseColor(LIGHT.keyframe);
const HOVER_COLOR = parseColor(SKETCH.hovered);
const SELECTED_COLOR = parseColor(SKETCH.selected);
export const OBJECT_COLOR = parseColor(SKETCH.object);

/**
 * Grows `instances` to hold `count` instances; returns it or a new one.
 * @param {Float32Array} instances
 * @param {number} count
 */
function ensureRoom(instances, count) {
  if (instances.length >= count * INSTANCE_FLOATS) return instances;
  const grown = new Float32Array(2 * count * INSTANCE_FLOATS);
  grown.set(instances);
  return grown;
}

/**
 * Writes the instances to draw: the keyframes when `showKeyframes` (`hovered` is the index
 * under the pointer or −1), then the moving object and the overlays' objects at the current
 * playback time when `showObjects`. Returns { instances (maybe grown), count }.
 * @param {Float32Array} instances
 * @param {import('../state/appHandle.js').Store} store
 * @param {{ hovered: number, showKeyframes: boolean, showObjects: boolean }} show
 * @returns {{ instances: Float32Array, count: number }}
 */
export function writePoses(instances, store, { hovered, showKeyframes, showObjects }) {
  let count = 0;
  const overlays = showObjects
    ? store.overlays.map(
        ([, overlay]) => /** @type {import('./sceneBatches.js').Overlay} */ (overlay),
      )
    : [];
  const keyframeCount = showKeyframes ? store.keyframeCount : 0;
  const out = ensureRoom(instances, keyframeCount + (showObjects ? 1 + overlays.length : 0));
  // Keyframe i is dense frame i·2^levels in every interpolating scheme: read it there, with no
  // copy. The B-spline's path misses its inner keyframes: they are drawn where they are (where
  // they are picked and dragged), apart from the path.
  const { positionData, rotationData, scheme } = store.frames;
  const own = INTERPOLATING.includes(scheme) || !keyframeCount ? null : store.keyframes;
  const stride = 2 ** store.levels;
  const selected = store.selected;
  for (let i = 0; i < keyframeCount; i++) {
    let color = KEYFRAME_COLOR;
    if (i === hovered) color = HOVER_COLOR;
    else if (i === selected) color = SELECTED_COLOR;
    const scale = (i === selected ? 1.08 : 1) * MODEL_SCALE;
    const f = i * stride;
    if (own) writeInstance(out, count++, own[i].rotation, 0, own[i].position, 0, scale, color);
    else writeInstance(out, count++, rotationData, f * 9, positionData, f * 3, scale, color);
  }
  if (showObjects) {
    const k = store.frameIndex;
    writeInstance(
      out,
      count++,
      rotationData,
      k * 9,
      positionData,
      k * 3,
      MODEL_SCALE,
      OBJECT_COLOR,
    );
    for (const { frames, color, closed } of overlays) {
      const j = frameIndexAt(store.time, frames.positions.length, closed);
      const scale = 0.9 * MODEL_SCALE;
      writeInstance(out, count++, frames.rotations[j], 0, frames.positions[j], 0, scale, color);
    }
  }
  return { instances: out, count };
}
