import { describe, expect, it } from 'vitest';
import { mat4, vec4 } from 'gl-matrix';
import { createSceneCamera } from '../../src/sketch/sceneCamera.js';
import { expectClose } from '../helpers/close.js';

/** Normalized device coordinates [x, y, z] of world point `point` under `viewProj`. */
function ndc(viewProj, point) {
  const clip = vec4.transformMat4(new Float64Array(4), [...point, 1], viewProj);
  return [clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]];
}

/** A camera on a canvas of 800 × 500 CSS pixels, looking from +x at `target`. */
function cameraFromX(target = [1, 2, 3]) {
  const size = { width: 800, height: 500 };
  const camera = createSceneCamera(size);
  camera.set({ yaw: 0, pitch: 0, distance: 10, target });
  return { camera, size };
}

describe('createSceneCamera', () => {
  it('puts the target at the centre of the picture', () => {
    const { camera } = cameraFromX();
    const [x, y] = ndc(camera.matrices.viewProj, [1, 2, 3]);
    expectClose(x, 0, 1e-12);
    expectClose(y, 0, 1e-12);
  });

  it('draws the world right-handed with z up: seen from +x, +y is to the right', () => {
    const { camera } = cameraFromX([0, 0, 0]);
    const right = ndc(camera.matrices.viewProj, [0, 1, 0]);
    const up = ndc(camera.matrices.viewProj, [0, 0, 1]);
    expect(right[0]).toBeGreaterThan(0);
    expectClose(right[1], 0, 1e-12);
    expect(up[1]).toBeGreaterThan(0);
    expectClose(up[0], 0, 1e-12);
  });

  it('spans the vertical field of view of 0.72 rad and keeps square pixels', () => {
    const { camera } = cameraFromX([0, 0, 0]);
    const halfHeight = 10 * Math.tan(0.36);
    const top = ndc(camera.matrices.viewProj, [0, 0, halfHeight]);
    const side = ndc(camera.matrices.viewProj, [0, halfHeight, 0]);
    expectClose(top[1], 1, 1e-12);
    expectClose(side[0], 500 / 800, 1e-12);
  });

  it('keeps the view a rigid motion that takes the eye to the origin', () => {
    const { camera } = cameraFromX([1, 2, 3]);
    const { view } = camera.matrices;
    const eye = vec4.transformMat4(new Float64Array(4), [11, 2, 3, 1], view);
    for (let k = 0; k < 3; k++) expectClose(eye[k], 0, 1e-12);
    const R = mat4.clone(view);
    R[12] = R[13] = R[14] = 0;
    const RtR = mat4.multiply(new Float64Array(16), mat4.transpose(mat4.create(), R), R);
    const identity = mat4.identity(new Float64Array(16));
    for (let k = 0; k < 16; k++) expectClose(RtR[k], identity[k], 1e-12);
  });

  it('keeps inverse the inverse of viewProj', () => {
    const { camera } = cameraFromX();
    const product = mat4.multiply(
      new Float64Array(16),
      camera.matrices.inverse,
      camera.matrices.viewProj,
    );
    const identity = mat4.identity(new Float64Array(16));
    for (let k = 0; k < 16; k++) expectClose(product[k], identity[k], 1e-9);
  });

  it('follows a resize at the next update, and counts only changes', () => {
    const { camera, size } = cameraFromX([0, 0, 0]);
    const version = camera.matrices.version;
    camera.update();
    expect(camera.matrices.version).toBe(version);
    size.width = 400;
    camera.update();
    expect(camera.matrices.version).toBe(version + 1);
    expect(camera.matrices.width).toBe(400);
    const halfHeight = 10 * Math.tan(0.36);
    expectClose(ndc(camera.matrices.viewProj, [0, halfHeight, 0])[0], 500 / 400, 1e-12);
  });
});

describe('createSceneCamera onChange', () => {
  it('is called once for each change of the matrices and never when nothing changed', () => {
    const size = { width: 800, height: 500 };
    let calls = 0;
    const camera = createSceneCamera(size, { onChange: () => calls++ });
    expect(calls).toBe(1);
    camera.update();
    expect(calls).toBe(1);
    camera.orbitBy(10, 0);
    expect(calls).toBe(2);
    camera.update();
    expect(calls).toBe(2);
    size.width = 640;
    camera.update();
    expect(calls).toBe(3);
    camera.set(camera.orbit);
    expect(calls).toBe(3);
  });
});
