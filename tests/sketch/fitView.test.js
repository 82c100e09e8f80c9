import fc from 'fast-check';
import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { FIT_FILL, fitOrbit, orbitAxes } from '../../src/sketch/fitView.js';
import { createOrbit, eyeOf, panBy } from '../../src/sketch/orbitCamera.js';
import { projectToScreen } from '../../src/sketch/picking.js';
import { expectClose } from '../helpers/close.js';

const FOV = 0.72;

/** Screen positions (CSS pixels) of the flat points through an orbit camera. */
function project(orbit, data, width, height) {
  const view = mat4.lookAt(new Float64Array(16), eyeOf(orbit), orbit.target, [0, 0, 1]);
  const proj = mat4.perspective(new Float64Array(16), FOV, width / height, 0.01, 1e4);
  const viewProj = mat4.multiply(new Float64Array(16), proj, view);
  const out = [];
  for (let i = 0; i < data.length / 3; i++) {
    out.push(projectToScreen(viewProj, data.subarray(i * 3, i * 3 + 3), width, height, [0, 0, 0]));
  }
  return out;
}

const coordinate = fc.double({ min: -50, max: 50, noNaN: true });
const cloud = fc.array(fc.tuple(coordinate, coordinate, coordinate), {
  minLength: 1,
  maxLength: 30,
});
const framing = fc.record({
  yaw: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  pitch: fc.double({ min: -1.5, max: 1.5, noNaN: true }),
  width: fc.integer({ min: 200, max: 3800 }),
  height: fc.integer({ min: 240, max: 1100 }),
});

describe('orbitAxes', () => {
  it('gives a right-handed orthonormal frame looking from the orbit eye to the target', () => {
    const orbit = createOrbit({ yaw: 0.7, pitch: 0.3, distance: 5, target: [0, 0, 0] });
    const { forward, right, up } = orbitAxes(orbit.yaw, orbit.pitch);
    const eye = eyeOf(orbit);
    expectClose(
      forward,
      Array.from(eye, (x) => -x / 5),
      1e-15,
    );
    const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    expectClose([dot(forward, right), dot(forward, up), dot(right, up)], [0, 0, 0], 1e-15);
    expectClose([dot(right, right), dot(up, up)], [1, 1], 1e-15);
    expect(up[2]).toBeGreaterThan(0);
  });
});

describe('fitOrbit', () => {
  it('puts every point inside the picture, for any view direction and aspect ratio', () => {
    fc.assert(
      fc.property(cloud, framing, (points, { yaw, pitch, width, height }) => {
        const data = Float64Array.from(points.flat());
        const fit = fitOrbit(data, points.length, {
          yaw,
          pitch,
          fovY: FOV,
          aspect: width / height,
        });
        const orbit = createOrbit({ yaw, pitch, ...fit });
        for (const s of project(orbit, data, width, height)) {
          expect(s).not.toBeNull();
          expect(s[0]).toBeGreaterThanOrEqual(0);
          expect(s[0]).toBeLessThanOrEqual(width);
          expect(s[1]).toBeGreaterThanOrEqual(0);
          expect(s[1]).toBeLessThanOrEqual(height);
        }
      }),
    );
  });

  it('fills the picture: without padding, the widest point reaches the fill line', () => {
    // Two points on the camera's right axis of a camera looking along −x: x = ±10 on screen.
    const data = Float64Array.of(0, -10, 0, 0, 10, 0);
    const fit = fitOrbit(data, 2, { yaw: 0, pitch: 0, fovY: FOV, aspect: 2, padding: 0 });
    expectClose(fit.target, [0, 0, 0], 1e-12);
    const orbit = createOrbit({ yaw: 0, pitch: 0, ...fit });
    const [a, b] = project(orbit, data, 800, 400);
    // The half-width times FIT_FILL either side of the centre.
    expectClose(
      [a[0], b[0]].sort((p, q) => p - q),
      [400 - 400 * FIT_FILL, 400 + 400 * FIT_FILL],
      1e-9,
    );
  });

  it('frames a tall portrait canvas farther away than a wide one', () => {
    const data = Float64Array.of(-38, 0, 0, 38, 0, 0);
    const options = { yaw: -1.15, pitch: 0.52, fovY: FOV };
    const wide = fitOrbit(data, 2, { ...options, aspect: 1200 / 540 });
    const tall = fitOrbit(data, 2, { ...options, aspect: 370 / 407 });
    expect(tall.distance).toBeGreaterThan(2 * wide.distance);
  });

  it('returns null for no points', () => {
    expect(fitOrbit(new Float64Array(0), 0, { yaw: 0, pitch: 0, fovY: FOV, aspect: 1 })).toBeNull();
  });
});

describe('panBy', () => {
  it('moves the scene with the fingers: a point at the target follows the drag', () => {
    const orbit = createOrbit({ yaw: 0.4, pitch: 0.5, distance: 10, target: [1, 2, 3] });
    const point = Float64Array.from(orbit.target);
    const [before] = project(orbit, point, 600, 400);
    panBy(orbit, 30, -20, 400, FOV);
    const [after] = project(orbit, point, 600, 400);
    expectClose([after[0] - before[0], after[1] - before[1]], [30, -20], 1e-9);
  });
});
