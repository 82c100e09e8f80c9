// The p5 camera of the scene, driven by an orbit (yaw, pitch, distance) in a z-up world, and
// the matrices picking needs. p5 flips y in its projection (screen y down, a mirror image of
// a right-handed world); yScale = −1 undoes that so the world is drawn right-handed, as in
// the assignment's figures.
import { mat4 } from 'gl-matrix';
import { fitOrbit } from './fitView.js';
import { createOrbit, eyeOf, limitOrbit, orbitBy, panBy, zoomBy } from './orbitCamera.js';

/** Vertical field of view, radians. */
const FOV = 0.72;
/** Near and far planes, as shares of the orbit distance (within NEAR_RANGE and from FAR). */
const NEAR_SHARE = 0.01;
const NEAR_RANGE = [0.05, 1];
const FAR_SHARE = 4;
const FAR = 400;

/** Creates the camera on sketch `p` and makes it current. */
export function createSceneCamera(p) {
  const orbit = createOrbit();
  const cam = p.createCamera();
  p.setCamera(cam);
  cam.yScale = -1;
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
    const key = `${orbit.yaw},${orbit.pitch},${orbit.distance},${tx},${ty},${tz},${p.width},${p.height}`;
    if (key === drawn) return;
    drawn = key;
    matrices.version++;
    matrices.width = p.width;
    matrices.height = p.height;
    const near = Math.min(NEAR_RANGE[1], Math.max(NEAR_RANGE[0], orbit.distance * NEAR_SHARE));
    cam.perspective(FOV, p.width / p.height, near, Math.max(FAR, orbit.distance * FAR_SHARE));
    eyeOf(orbit, eye);
    cam.camera(eye[0], eye[1], eye[2], tx, ty, tz, 0, 0, 1);
    matrices.view.set(cam.cameraMatrix.mat4);
    mat4.multiply(matrices.viewProj, cam.projMatrix.mat4, cam.cameraMatrix.mat4);
    mat4.invert(matrices.inverse, matrices.viewProj);
  }

  update();
  return {
    matrices,
    update,
    /** Turns the camera for a drag of (dx, dy) CSS pixels. */
    orbitBy(dx, dy) {
      orbitBy(orbit, dx, dy);
      movedByUser = true;
      update();
    },
    /** Zooms by `factor` (< 1 nearer). */
    zoomBy(factor) {
      zoomBy(orbit, factor);
      movedByUser = true;
      update();
    },
    /** Moves the target in the view plane for a drag of (dx, dy) CSS pixels. */
    panBy(dx, dy) {
      panBy(orbit, dx, dy, p.height, FOV);
      movedByUser = true;
      update();
    },
    /**
     * Frames the points of `data` (flat x, y, z, `count` of them) for the canvas's aspect
     * ratio, keeping the camera's yaw and pitch. Returns whether the camera changed.
     */
    fit(data, count) {
      const framing = fitOrbit(data, count, {
        yaw: orbit.yaw,
        pitch: orbit.pitch,
        fovY: FOV,
        aspect: p.width / p.height,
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
     */
    set(next) {
      const { yaw, pitch, distance, target } = next ?? {};
      const numbers = [yaw, pitch, distance, ...(Array.isArray(target) ? target : [])];
      if (numbers.length !== 6 || !numbers.every(Number.isFinite)) {
        throw new TypeError('a camera needs finite yaw, pitch, distance and a target [x, y, z]');
      }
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
