// Screen-space math for picking and dragging: projecting world points to CSS pixels, casting
// the ray under the pointer, moving a point in the plane facing the camera and turning a
// keyframe with a trackball. Matrices are 4×4 column-major (m[col * 4 + row]), as p5 and
// gl-matrix store them; screen y grows downward, view-space y upward.
import { mat3, vec3, vec4 } from 'gl-matrix';
import { phiToR } from '../math/rotation.js';

const clip = new Float64Array(4);

/**
 * @typedef {Float64Array | Float32Array | number[]} Point3 [x, y, z]
 * @typedef {Float64Array | number[]} Mat4 4×4, column-major
 * @typedef {{ origin: Point3, direction: Point3 }} Ray
 */

/**
 * Projects world point p with viewProj to CSS pixels of a width × height canvas.
 * Returns [x, y, depth] (depth: NDC z in −1..1, smaller is nearer), or null behind the camera.
 * @param {Mat4} viewProj
 * @param {ArrayLike<number>} p
 * @param {number} width
 * @param {number} height
 * @param {Float64Array | number[]} [out]
 * @returns {Float64Array | number[] | null}
 */
export function projectToScreen(viewProj, p, width, height, out = new Float64Array(3)) {
  clip[0] = p[0];
  clip[1] = p[1];
  clip[2] = p[2];
  clip[3] = 1;
  const [x, y, z, w] = vec4.transformMat4(clip, clip, viewProj);
  if (!(w > 1e-9)) return null;
  out[0] = ((x / w + 1) / 2) * width;
  out[1] = ((1 - y / w) / 2) * height;
  out[2] = z / w;
  return out;
}

/**
 * The world ray under CSS pixel (x, y): { origin (on the near plane), direction (unit) }.
 * `invViewProj` is the inverse of projection · view.
 * @param {Mat4} invViewProj
 * @param {number} x
 * @param {number} y
 * @param {number} width
 * @param {number} height
 * @returns {{ origin: number[], direction: number[] }}
 */
export function screenRay(invViewProj, x, y, width, height) {
  const nx = (2 * x) / width - 1;
  const ny = 1 - (2 * y) / height;
  // vec3.transformMat4 divides by w: NDC back to world points on the near and far planes.
  const near = /** @type {number[]} */ (vec3.transformMat4([0, 0, 0], [nx, ny, -1], invViewProj));
  const far = vec3.transformMat4([0, 0, 0], [nx, ny, 1], invViewProj);
  const direction = /** @type {number[]} */ (
    vec3.normalize([0, 0, 0], vec3.subtract([0, 0, 0], far, near))
  );
  return { origin: near, direction };
}

/**
 * Where `ray` meets the plane through `point` with normal `normal`, or null if parallel.
 * @param {Ray} ray
 * @param {Point3} point
 * @param {Point3} normal
 * @returns {number[] | null}
 */
export function intersectRayPlane(ray, point, normal) {
  const { origin, direction } = ray;
  const denom = vec3.dot(direction, normal);
  if (Math.abs(denom) < 1e-12) return null;
  const t = vec3.dot(vec3.subtract([0, 0, 0], point, origin), normal) / denom;
  return /** @type {number[]} */ (vec3.scaleAndAdd([0, 0, 0], origin, direction, t));
}

/**
 * The camera's viewing direction in world space (unit), from a view matrix: the third row
 * of its rotation part, negated (the camera looks down its −z axis).
 * @param {Mat4} view
 * @returns {number[]}
 */
export function viewDirection(view) {
  return /** @type {number[]} */ (vec3.normalize([0, 0, 0], [-view[2], -view[6], -view[10]]));
}

/**
 * Index of the candidate under the pointer, or −1: among the screen points [x, y, depth]
 * (null for hidden ones) within `radius` CSS pixels of (mx, my), the nearest to the camera.
 * `radius` may be a number or an array with one radius per candidate.
 * @param {(ArrayLike<number> | null)[]} points
 * @param {number} mx
 * @param {number} my
 * @param {number | number[]} radius
 * @returns {number}
 */
export function pickNearest(points, mx, my, radius) {
  let best = -1;
  let bestDepth = Infinity;
  points.forEach((p, i) => {
    if (!p) return;
    const r = Array.isArray(radius) ? radius[i] : radius;
    if (Math.hypot(p[0] - mx, p[1] - my) <= r && p[2] < bestDepth) {
      best = i;
      bestDepth = p[2];
    }
  });
  return best;
}

/**
 * The trackball point in view space (x right, y up, z toward the viewer) for CSS pixel
 * (x, y) on a ball of `radius` pixels centred at (cx, cy); outside the ball, on its rim.
 * @param {number} x
 * @param {number} y
 * @param {number} cx
 * @param {number} cy
 * @param {number} radius
 * @returns {number[]}
 */
export function trackballVector(x, y, cx, cy, radius) {
  const vx = (x - cx) / radius;
  const vy = -(y - cy) / radius;
  const r2 = vx * vx + vy * vy;
  if (r2 >= 1) {
    const r = Math.sqrt(r2);
    return [vx / r, vy / r, 0];
  }
  return [vx, vy, Math.sqrt(1 - r2)];
}

/**
 * The rotation (mat3) of the trackball drag from view-space unit vector a to b, expressed in
 * world space through the view matrix's rotation V: Q_world = Vᵀ · Q_view · V.
 * @param {Point3} a
 * @param {Point3} b
 * @param {Mat4} view
 * @returns {import('../math/types.js').Mat3}
 */
export function trackballRotation(a, b, view) {
  const axis = vec3.cross([0, 0, 0], a, b);
  const s = vec3.length(axis);
  const angle = Math.atan2(s, vec3.dot(a, b));
  if (s < 1e-12) return phiToR([0, 0, 0]);
  // World axis = Vᵀ · view axis, V the rotation part of the view matrix.
  const Vt = mat3.transpose(new Float64Array(9), mat3.fromMat4(new Float64Array(9), view));
  const w = vec3.transformMat3([0, 0, 0], axis, Vt);
  return phiToR(/** @type {number[]} */ (vec3.scale(w, w, angle / s)));
}
