// An orbit camera around a target in a z-up world: yaw about z, pitch above the ground plane,
// distance from the target. Pure numbers; sceneCamera.js turns them into the view matrix.
import { orbitAxes } from './fitView.js';

/** Pitch stays this far from straight up/down, where the up vector would be undefined. */
const PITCH_LIMIT = Math.PI / 2 - 0.02;
/** Radians of turn per CSS pixel of drag. */
export const ORBIT_SENSITIVITY = 0.008;
/**
 * Nearest and farthest camera distances, in world units: the far end frames keyframes
 * spread over the whole allowed region (±50 on every axis) on a narrow phone canvas.
 */
export const DISTANCE_RANGE = [1.5, 400];

/**
 * @typedef {object} Orbit
 * @property {number} yaw radians about z
 * @property {number} pitch radians above the ground plane
 * @property {number} distance from the target, world units
 * @property {number[]} target [x, y, z]
 */

/**
 * A camera looking at the origin from the front-right, slightly above.
 * @param {{ yaw?: number, pitch?: number, distance?: number, target?: ArrayLike<number> }} [start]
 * @returns {Orbit}
 */
export function createOrbit({
  yaw = -1.15,
  pitch = 0.52,
  distance = 10,
  target = [0, 0, 0.8],
} = {}) {
  return { yaw, pitch, distance, target: Array.from(target) };
}

/**
 * Keeps the pitch and the distance of `orbit` within their ranges; returns `orbit`.
 * @param {Orbit} orbit
 */
export function limitOrbit(orbit) {
  orbit.pitch = Math.max(-PITCH_LIMIT, Math.min(PITCH_LIMIT, orbit.pitch));
  orbit.distance = Math.max(DISTANCE_RANGE[0], Math.min(DISTANCE_RANGE[1], orbit.distance));
  return orbit;
}

/**
 * Turns the camera for a drag of (dx, dy) CSS pixels; returns `orbit`.
 * @param {Orbit} orbit
 * @param {number} dx
 * @param {number} dy
 */
export function orbitBy(orbit, dx, dy) {
  orbit.yaw -= dx * ORBIT_SENSITIVITY;
  orbit.pitch += dy * ORBIT_SENSITIVITY;
  return limitOrbit(orbit);
}

/**
 * Moves the camera nearer (factor < 1) or farther (factor > 1), within DISTANCE_RANGE.
 * @param {Orbit} orbit
 * @param {number} factor
 */
export function zoomBy(orbit, factor) {
  orbit.distance *= factor;
  return limitOrbit(orbit);
}

/**
 * Moves the target in the view plane for a drag of (dx, dy) CSS pixels on a canvas
 * `height` pixels high with vertical field of view `fovY`: the scene follows the pointer
 * at the target's depth. Returns `orbit`.
 * @param {Orbit} orbit
 * @param {number} dx
 * @param {number} dy
 * @param {number} height
 * @param {number} fovY
 */
export function panBy(orbit, dx, dy, height, fovY) {
  const { yaw, pitch, distance, target } = orbit;
  const perPixel = (2 * distance * Math.tan(fovY / 2)) / height;
  const { right, up } = orbitAxes(yaw, pitch);
  for (let k = 0; k < 3; k++) target[k] += perPixel * (-dx * right[k] + dy * up[k]);
  return orbit;
}

/**
 * The eye position of `orbit`.
 * @param {Orbit} orbit
 * @param {Float64Array} [out]
 */
export function eyeOf(orbit, out = new Float64Array(3)) {
  const { yaw, pitch, distance, target } = orbit;
  out[0] = target[0] + distance * Math.cos(pitch) * Math.cos(yaw);
  out[1] = target[1] + distance * Math.cos(pitch) * Math.sin(yaw);
  out[2] = target[2] + distance * Math.sin(pitch);
  return out;
}
