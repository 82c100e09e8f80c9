// Screen-space math for picking and dragging: projecting world points to CSS pixels, casting
// the ray under the pointer, moving a point in the plane facing the camera and turning a
// keyframe with a trackball. Matrices are 4×4 column-major (m[col * 4 + row]), as p5 and
// gl-matrix store them; screen y grows downward, view-space y upward.
import { mat4 } from 'gl-matrix';
import { multiply, phiToR } from '../math/rotation.js';

/** out = a · b for 4×4 column-major matrices. */
export function multiplyMat4(a, b, out = new Float64Array(16)) {
  return mat4.multiply(out, a, b);
}

/** The inverse of a 4×4 matrix, or null when it is singular. */
export function invertMat4(m, out = new Float64Array(16)) {
  return mat4.invert(out, m);
}

/**
 * Projects world point p with viewProj to CSS pixels of a width × height canvas.
 * Returns [x, y, depth] (depth: NDC z in −1..1, smaller is nearer), or null behind the camera.
 */
export function projectToScreen(viewProj, p, width, height, out = new Float64Array(3)) {
  const m = viewProj;
  const x = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
  const y = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
  const z = m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14];
  const w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
  if (!(w > 1e-9)) return null;
  out[0] = ((x / w + 1) / 2) * width;
  out[1] = ((1 - y / w) / 2) * height;
  out[2] = z / w;
  return out;
}

function unproject(inv, nx, ny, nz) {
  const m = inv;
  const x = m[0] * nx + m[4] * ny + m[8] * nz + m[12];
  const y = m[1] * nx + m[5] * ny + m[9] * nz + m[13];
  const z = m[2] * nx + m[6] * ny + m[10] * nz + m[14];
  const w = m[3] * nx + m[7] * ny + m[11] * nz + m[15];
  return [x / w, y / w, z / w];
}

/**
 * The world ray under CSS pixel (x, y): { origin (on the near plane), direction (unit) }.
 * `invViewProj` is the inverse of projection · view.
 */
export function screenRay(invViewProj, x, y, width, height) {
  const nx = (2 * x) / width - 1;
  const ny = 1 - (2 * y) / height;
  const near = unproject(invViewProj, nx, ny, -1);
  const far = unproject(invViewProj, nx, ny, 1);
  const d = [far[0] - near[0], far[1] - near[1], far[2] - near[2]];
  const length = Math.hypot(d[0], d[1], d[2]);
  return { origin: near, direction: [d[0] / length, d[1] / length, d[2] / length] };
}

/** Where `ray` meets the plane through `point` with normal `normal`, or null if parallel. */
export function intersectRayPlane(ray, point, normal) {
  const { origin, direction } = ray;
  const denom = direction[0] * normal[0] + direction[1] * normal[1] + direction[2] * normal[2];
  if (Math.abs(denom) < 1e-12) return null;
  const t =
    ((point[0] - origin[0]) * normal[0] +
      (point[1] - origin[1]) * normal[1] +
      (point[2] - origin[2]) * normal[2]) /
    denom;
  return [origin[0] + t * direction[0], origin[1] + t * direction[1], origin[2] + t * direction[2]];
}

/**
 * The camera's viewing direction in world space (unit), from a view matrix: the third row
 * of its rotation part, negated (the camera looks down its −z axis).
 */
export function viewDirection(view) {
  const d = [-view[2], -view[6], -view[10]];
  const length = Math.hypot(d[0], d[1], d[2]);
  return [d[0] / length, d[1] / length, d[2] / length];
}

/**
 * Index of the candidate under the pointer, or −1: among the screen points [x, y, depth]
 * (null for hidden ones) within `radius` CSS pixels of (mx, my), the nearest to the camera.
 * `radius` may be a number or an array with one radius per candidate.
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
 */
export function trackballRotation(a, b, view) {
  const axis = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const s = Math.hypot(axis[0], axis[1], axis[2]);
  const c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const angle = Math.atan2(s, c);
  if (s < 1e-12) return phiToR([0, 0, 0]);
  // World axis = Vᵀ · view axis; V's rows are view[0,4,8], view[1,5,9], view[2,6,10].
  const w = [0, 1, 2].map(
    (k) => view[k * 4] * axis[0] + view[k * 4 + 1] * axis[1] + view[k * 4 + 2] * axis[2],
  );
  const k = angle / s;
  return phiToR([w[0] * k, w[1] * k, w[2] * k]);
}

/** R turned by the world rotation Q: Q · R (the keyframe turns about its own centre). */
export function turnedBy(Q, R) {
  return multiply(Q, R);
}
