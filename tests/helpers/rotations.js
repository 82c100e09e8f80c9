// The shared edge-case fixture for rotations: angles where naive code breaks,
// about axis-aligned and oblique axes, and fast-check generators.
import fc from 'fast-check';
import { rotationProblem } from '../../src/math/rotation.js';

export const EDGE_ANGLES = [
  ['0', 0],
  ['1e-12', 1e-12],
  ['1e-8', 1e-8],
  ['1e-5', 1e-5],
  ['pi/2', Math.PI / 2],
  ['pi - 1e-10', Math.PI - 1e-10],
  ['pi', Math.PI],
];

const s3 = Math.sqrt(3);
const s14 = Math.sqrt(14);
export const EDGE_AXES = [
  ['x', [1, 0, 0]],
  ['y', [0, 1, 0]],
  ['z', [0, 0, 1]],
  ['(1,1,1)/√3', [1 / s3, 1 / s3, 1 / s3]],
  ['(1,-2,3)/√14', [1 / s14, -2 / s14, 3 / s14]],
];

/** Every [name, theta, axis] of the edge-case fixture. */
export const EDGE_CASES = EDGE_ANGLES.flatMap(([an, theta]) =>
  EDGE_AXES.map(([xn, axis]) => [`theta = ${an} about ${xn}`, theta, axis]),
);

/** A unit axis from fast-check (a non-degenerate random direction). */
export const unitAxis = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-3)
  .map(([x, y, z]) => {
    const n = Math.hypot(x, y, z);
    return [x / n, y / n, z / n];
  });

/** A rotation vector with |phi| in [0, maxAngle]. */
export const rotationVector = (maxAngle = Math.PI) =>
  fc
    .tuple(unitAxis, fc.double({ min: 0, max: maxAngle, noNaN: true }))
    .map(([u, t]) => u.map((c) => c * t));

/** A uniformly random unit quaternion [w, x, y, z] (4 normal samples, normalised). */
export const unitQuaternion = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter((q) => Math.hypot(...q) > 1e-3)
  .map((q) => {
    const n = Math.hypot(...q);
    return q.map((c) => c / n);
  });

/** Whether M is a rotation matrix within the documented tolerances (rotationProblem). */
export const isRotation = (M) => rotationProblem(M) === null;
