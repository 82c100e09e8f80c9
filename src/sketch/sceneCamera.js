// The p5 camera of the scene, driven by an orbit (yaw, pitch, distance) in a z-up world, and
// the matrices picking needs. p5 flips y in its projection (screen y down, a mirror image of
// a right-handed world); yScale = −1 undoes that so the world is drawn right-handed, as in
// the assignment's figures.
import { mat4 } from 'gl-matrix';
import { createOrbit, eyeOf, orbitBy, zoomBy } from './orbitCamera.js';

/** Vertical field of view, radians. */
const FOV = 0.72;
const NEAR = 0.1;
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

  let drawn = '';
  function update() {
    const key = `${orbit.yaw},${orbit.pitch},${orbit.distance},${p.width},${p.height}`;
    if (key === drawn) return;
    drawn = key;
    matrices.version++;
    matrices.width = p.width;
    matrices.height = p.height;
    cam.perspective(FOV, p.width / p.height, NEAR, FAR);
    eyeOf(orbit, eye);
    const [tx, ty, tz] = orbit.target;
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
      update();
    },
    /** Zooms by `factor` (< 1 nearer). */
    zoomBy(factor) {
      zoomBy(orbit, factor);
      update();
    },
    /** A copy of the orbit: { yaw, pitch, distance, target }. */
    get orbit() {
      return { ...orbit, target: [...orbit.target] };
    },
  };
}
