// The camera of the scene, driven by an orbit (yaw, pitch, distance) in a z-up world: the view
// and projection matrices the line and mesh layers draw with and picking inverts. p5 draws
// nothing in 3D here (the layers do), so the matrices are gl-matrix's lookAt and perspective,
// OpenGL's conventions: clip y points up, so the world is drawn right-handed, as in the
// assignment's figures (p5's own camera flips y, screen y down, which mirrors the world).
import { mat4 } from 'gl-matrix';
import { fitOrbit } from './fitView.js';
import { MESSAGES, refuse } from '../state/messages.js';
import { createOrbit, eyeOf, limitOrbit, orbitBy, panBy, zoomBy } from './orbitCamera.js';

/** Vertical field of view, radians. */
const FOV = 0.72;
/** Near and far planes, as shares of the orbit distance (within NEAR_RANGE and from FAR). */
const NEAR_SHARE = 0.01;
const NEAR_RANGE = [0.05, 1];
const FAR_SHARE = 4;
const FAR = 400;

/** The world's up direction (z up), which the camera keeps upright. */
const UP = [0, 0, 1];

/**
 * @typedef {object} CameraMatrices
 * @property {Float64Array} view world → camera, column-major
 * @property {Float64Array} viewProj world → clip space (projection · view), column-major
 * @property {Float64Array} inverse the inverse of viewProj (picking's rays)
 * @property {number} width canvas width in CSS pixels
 * @property {number} height canvas height in CSS pixels
 * @property {number} version increases whenever the matrices change
 */

/** @typedef {ReturnType<typeof createSceneCamera>} SceneCamera */

/**
 * Creates the camera of a canvas whose size in CSS pixels `size` reads (p5's `width` and
 * `height`); the matrices follow the orbit and the size at every `update()`, which calls
 * `onChange` when they changed.
 * @param {{ readonly width: number, readonly height: number }} size
 * @param {{ onChange?: () => void }} [options]
 */
export function createSceneCamera(size, { onChange } = {}) {
  const orbit = createOrbit();
  const projection = new Float64Array(16);
  /** @type {CameraMatrices} */
  const matrices = {
    view: new Float64Array(16),
    viewProj: new Float64Array(16),
    inverse: new Float64Array(16),
    width: 1,
    height: 1,
    /** Increases whenever the matrices change. */
    version: 0,
  };
  const eye = new Float64Array(3);
  /** Whether the person moved the camera (orbit, zoom, pan) since the last fit. */
  let movedByUser = false;

  let drawn = '';
  function update() {
    const [tx, ty, tz] = orbit.target;
    const { width, height } = size;
    const key = `${orbit.yaw},${orbit.pitch},${orbit.distance},${tx},${ty},${tz},${width},${height}`;
    if (key === drawn) return;
    drawn = key;
    matrices.version++;
    matrices.width = width;
    matrices.height = height;
    const near = Math.min(NEAR_RANGE[1], Math.max(NEAR_RANGE[0], orbit.distance * NEAR_SHARE));
    const far = Math.max(FAR, orbit.distance * FAR_SHARE);
    mat4.perspective(projection, FOV, width / height, near, far);
    eyeOf(orbit, eye);
    mat4.lookAt(matrices.view, eye, orbit.target, UP);
    mat4.multiply(matrices.viewProj, projection, matrices.view);
    mat4.invert(matrices.inverse, matrices.viewProj);
    onChange?.();
  }

  update();
  return {
    matrices,
    update,
    /**
     * Turns the camera for a drag of (dx, dy) CSS pixels.
     * @param {number} dx
     * @param {number} dy
     */
    orbitBy(dx, dy) {
      orbitBy(orbit, dx, dy);
      movedByUser = true;
      update();
    },
    /**
     * Zooms by `factor` (< 1 nearer).
     * @param {number} factor
     */
    zoomBy(factor) {
      zoomBy(orbit, factor);
      movedByUser = true;
      update();
    },
    /**
     * Moves the target in the view plane for a drag of (dx, dy) CSS pixels.
     * @param {number} dx
     * @param {number} dy
     */
    panBy(dx, dy) {
      panBy(orbit, dx, dy, size.height, FOV);
      movedByUser = true;
      update();
    },
    /**
     * Frames the points of `data` (flat x, y, z, `count` of them) for the canvas's aspect
     * ratio, keeping the camera's yaw and pitch. Returns whether the camera changed.
     * @param {ArrayLike<number>} data
     * @param {number} count
     */
    fit(data, count) {
      const framing = fitOrbit(data, count, {
        yaw: orbit.yaw,
        pitch: orbit.pitch,
        fovY: FOV,
        aspect: size.width / size.height,
      });
      movedByUser = false;
      if (!framing) return false;
      orbit.target = framing.target;
      orbit.distance = framing.distance;
      limitOrbit(orbit);
      update();
      return true;
    },
    /**
     * Puts the camera at `next` ({ yaw, pitch, distance, target }, as `orbit` gives it), with
     * the pitch and distance kept within their ranges; counts as a move by the person.
     * @param {{ yaw: number, pitch: number, distance: number, target: number[] }} next
     */
    set(next) {
      const { yaw, pitch, distance, target } = next ?? {};
      const numbers = [yaw, pitch, distance, ...(Array.isArray(target) ? target : [])];
      if (numbers.length !== 6 || !numbers.every(Number.isFinite))
        refuse(MESSAGES.cameraNotOrbit());
      limitOrbit(Object.assign(orbit, { yaw, pitch, distance, target: [...target] }));
      movedByUser = true;
      update();
    },
    /** Whether the person moved the camera since the last fit. */
    get movedByUser() {
      return movedByUser;
    },
    /** A copy of the orbit: { yaw, pitch, distance, target }. */
    get orbit() {
      return { ...orbit, target: [...orbit.target] };
    },
  };
}
