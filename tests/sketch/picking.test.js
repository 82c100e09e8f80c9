import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4 } from 'gl-matrix';
import {
  intersectRayPlane,
  pickNearest,
  projectToScreen,
  screenRay,
  trackballRotation,
  trackballVector,
  viewDirection,
} from '../../src/sketch/picking.js';
import { apply } from '../../src/math/rotation.js';
import { isRotation } from '../helpers/rotations.js';
import { expectClose } from '../helpers/close.js';

const W = 800;
const H = 500;

/** A camera at `eye` looking at the origin, z up, with a standard GL perspective. */
function cameraAt(eye) {
  const view = mat4.lookAt(new Float64Array(16), eye, [0, 0, 0], [0, 0, 1]);
  const proj = mat4.perspective(new Float64Array(16), 0.8, W / H, 0.1, 100);
  const viewProj = mat4.multiply(new Float64Array(16), proj, view);
  return { view, viewProj, inverse: mat4.invert(new Float64Array(16), viewProj) };
}

const coordinate = fc.double({ min: -3, max: 3, noNaN: true });
const point = fc.tuple(coordinate, coordinate, coordinate);

describe('projectToScreen', () => {
  it('puts the point looked at in the middle of the canvas', () => {
    const { viewProj } = cameraAt([5, -5, 3]);
    const [x, y] = projectToScreen(viewProj, [0, 0, 0], W, H);
    expectClose([x, y], [W / 2, H / 2], 1e-9);
  });

  it('draws world up as screen up (smaller y)', () => {
    const { viewProj } = cameraAt([8, 0, 0]);
    const [, y0] = projectToScreen(viewProj, [0, 0, 0], W, H);
    const [, y1] = projectToScreen(viewProj, [0, 0, 1], W, H);
    expect(y1).toBeLessThan(y0);
  });

  it('keeps the world right-handed: from +x, +y points to the screen right', () => {
    const { viewProj } = cameraAt([8, 0, 0]);
    const [x0] = projectToScreen(viewProj, [0, 0, 0], W, H);
    const [x1] = projectToScreen(viewProj, [0, 1, 0], W, H);
    expect(x1).toBeGreaterThan(x0);
  });

  it('returns null for a point behind the camera', () => {
    const { viewProj } = cameraAt([5, 0, 0]);
    expect(projectToScreen(viewProj, [10, 0, 0], W, H)).toBeNull();
  });
});

describe('screenRay', () => {
  it('passes through the world point that projects to that pixel', () => {
    const { viewProj, inverse } = cameraAt([6, -4, 3]);
    fc.assert(
      fc.property(point, (p) => {
        const [x, y] = projectToScreen(viewProj, p, W, H);
        const { origin, direction } = screenRay(inverse, x, y, W, H);
        const d = p.map((v, k) => v - origin[k]);
        const t = d[0] * direction[0] + d[1] * direction[1] + d[2] * direction[2];
        const closest = origin.map((v, k) => v + t * direction[k]);
        expectClose(closest, p, 1e-6);
      }),
    );
  });
});

describe('intersectRayPlane', () => {
  it('finds where a ray meets a plane', () => {
    const hit = intersectRayPlane(
      { origin: [0, 0, 5], direction: [0, 0, -1] },
      [3, 3, 1],
      [0, 0, 1],
    );
    expectClose(hit, [0, 0, 1], 1e-15);
  });

  it('returns null for a ray parallel to the plane', () => {
    expect(
      intersectRayPlane({ origin: [0, 0, 5], direction: [1, 0, 0] }, [0, 0, 0], [0, 0, 1]),
    ).toBeNull();
  });

  it('moves a dragged point in the plane facing the camera, keeping its depth', () => {
    const { view, viewProj, inverse } = cameraAt([6, -4, 3]);
    const normal = viewDirection(view);
    const start = [0.5, 0.2, 1];
    const [x, y] = projectToScreen(viewProj, start, W, H);
    const hit = intersectRayPlane(screenRay(inverse, x + 40, y - 25, W, H), start, normal);
    const moved = hit.map((v, k) => v - start[k]);
    expectClose(moved[0] * normal[0] + moved[1] * normal[1] + moved[2] * normal[2], 0, 1e-12);
    const [x1, y1] = projectToScreen(viewProj, hit, W, H);
    expectClose([x1, y1], [x + 40, y - 25], 1e-6);
  });
});

describe('viewDirection', () => {
  it('points from the eye toward the target', () => {
    const { view } = cameraAt([3, 0, 0]);
    expectClose(viewDirection(view), [-1, 0, 0], 1e-15);
  });
});

describe('pickNearest', () => {
  it('picks the point within the radius that is nearest the camera', () => {
    const points = [
      [100, 100, 0.5],
      [104, 100, 0.2],
      [300, 300, 0.1],
    ];
    expect(pickNearest(points, 102, 101, 10)).toBe(1);
  });

  it('returns -1 when nothing is within the radius and skips hidden points', () => {
    expect(pickNearest([null, [0, 0, 0]], 50, 50, 10)).toBe(-1);
  });

  it('uses one radius per point when given an array', () => {
    expect(
      pickNearest(
        [
          [0, 0, 0.5],
          [30, 0, 0.9],
        ],
        20,
        0,
        [5, 15],
      ),
    ).toBe(1);
  });
});

describe('trackballVector', () => {
  it('is the ball top at the centre and on the rim outside the ball', () => {
    expectClose(trackballVector(50, 50, 50, 50, 10), [0, 0, 1], 0);
    expectClose(trackballVector(50, 20, 50, 50, 10), [0, 1, 0], 1e-15);
  });
});

describe('trackballRotation', () => {
  it('turns the first vector onto the second in view space', () => {
    const identityView = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1]);
    const a = trackballVector(0, 0, 0, 0, 10);
    const b = trackballVector(5, 0, 0, 0, 10);
    const Q = trackballRotation(a, b, identityView);
    expect(isRotation(Q)).toBe(true);
    expectClose(apply(Q, a), b, 1e-15);
  });

  it('expresses the turn in world space through the view rotation', () => {
    const { view } = cameraAt([0, -6, 0]); // looking along +y: view x = world x, view y = world z
    const Q = trackballRotation([0, 0, 1], [1, 0, 0], view); // a turn about view y
    // A quarter turn about world z takes world −y to world +x.
    expectClose(apply(Q, [0, -1, 0]), [1, 0, 0], 1e-12);
  });

  it('is the identity for no movement', () => {
    const { view } = cameraAt([3, 3, 3]);
    expectClose(trackballRotation([0, 0, 1], [0, 0, 1], view), [1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
  });
});
