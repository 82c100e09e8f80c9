/**
 * The inputs the self-check feeds to a student's phiToR and RTophi, grouped by what they
 * probe. Each case has a label a student can read ("θ = π − 1e-10 about (1, 2, 3)/√14") and
 * the exact numbers. Matrices here are column-major mat3 (the bridge turns them into rows).
 */
import { phiToR } from '../math/rotation.js';
import { randomPhi, seededRandom } from '../math/random.js';
import { SELF_CHECK_RANDOM_COUNT as RANDOM_COUNT } from '../state/limits.js';

/** Seed of the random rotations, fixed so that every run checks the same inputs. */
export const RANDOM_SEED = 2605;

/** Axes the edge cases turn about: the coordinate axes and oblique ones. */
export const AXES = Object.freeze([
  { label: 'x', u: [1, 0, 0] },
  { label: 'y', u: [0, 1, 0] },
  { label: 'z', u: [0, 0, 1] },
  { label: '(1, 1, 1)/√3', u: normalize([1, 1, 1]) },
  { label: '(1, −2, 3)/√14', u: normalize([1, -2, 3]) },
  { label: '(0.6, 0.8, 0)', u: [0.6, 0.8, 0] },
]);

/** Small angles, down to 1e-12, where acos of the trace loses every digit. */
export const SMALL_ANGLES = Object.freeze([
  { label: '1e-4', theta: 1e-4 },
  { label: '1e-6', theta: 1e-6 },
  { label: '1e-8', theta: 1e-8 },
  { label: '1e-10', theta: 1e-10 },
  { label: '1e-12', theta: 1e-12 },
]);

/** Angles within 1e-8 of π (below it, and one beyond it for phiToR), where sin θ ≈ 0. */
export const NEAR_PI_ANGLES = Object.freeze([
  { label: 'π − 1e-8', theta: Math.PI - 1e-8 },
  { label: 'π − 1e-9', theta: Math.PI - 1e-9 },
  { label: 'π − 1e-10', theta: Math.PI - 1e-10 },
  { label: 'π − 1e-12', theta: Math.PI - 1e-12 },
]);

/**
 * Returns v / |v|.
 * @param {ArrayLike<number>} v
 */
export function normalize(v) {
  const n = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / n, v[1] / n, v[2] / n];
}

/**
 * Returns θ·u.
 * @param {ArrayLike<number>} u
 * @param {number} theta
 */
export function scale(u, theta) {
  return [theta * u[0], theta * u[1], theta * u[2]];
}

/**
 * Returns the rotation by exactly π about the unit axis u, 2uuᵀ − I, column-major.
 * @param {ArrayLike<number>} u
 */
export function halfTurn(u) {
  const R = new Float64Array(9);
  for (let col = 0; col < 3; col++) {
    for (let row = 0; row < 3; row++)
      R[col * 3 + row] = 2 * u[row] * u[col] - (row === col ? 1 : 0);
  }
  return R;
}

/** The known values: 90° about each axis and 120° about (1, 1, 1)/√3 (which permutes the axes). */
export function knownCases() {
  const quarter = Math.PI / 2;
  const third = (2 * Math.PI) / 3;
  const diagonal = normalize([1, 1, 1]);
  return [
    { label: '90° about x', phi: [quarter, 0, 0] },
    { label: '90° about y', phi: [0, quarter, 0] },
    { label: '90° about z', phi: [0, 0, quarter] },
    { label: '120° about (1, 1, 1)/√3', phi: scale(diagonal, third) },
  ].map((c) => ({ ...c, R: phiToR(c.phi) }));
}

/** Random rotation vectors, the same on every run: angles in [0, maxAngle). */
export function randomPhis(count = RANDOM_COUNT, maxAngle = Math.PI, seed = RANDOM_SEED) {
  const random = seededRandom(seed);
  return Array.from({ length: count }, (_, k) => ({
    label: `random rotation #${k + 1}`,
    phi: randomPhi(random, 0, maxAngle),
  }));
}

/** Small-angle cases on every axis. */
export function smallAngleCases() {
  return SMALL_ANGLES.flatMap(({ label, theta }) =>
    AXES.map((axis) => {
      const phi = scale(axis.u, theta);
      return { label: `θ = ${label} about ${axis.label}`, phi, theta, R: phiToR(phi) };
    }),
  );
}

/** Cases within 1e-8 of π on every axis. */
export function nearPiCases() {
  return NEAR_PI_ANGLES.flatMap(({ label, theta }) =>
    AXES.map((axis) => {
      const phi = scale(axis.u, theta);
      return { label: `θ = ${label} about ${axis.label}`, phi, theta, R: phiToR(phi) };
    }),
  );
}

/** Rotation vectors just beyond π, valid input to phiToR (the same as a turn just below π). */
export function beyondPiCases() {
  return AXES.map((axis) => {
    const phi = scale(axis.u, Math.PI + 1e-9);
    return { label: `θ = π + 1e-9 about ${axis.label}`, phi, theta: Math.PI + 1e-9 };
  });
}

/** Half turns, θ = π exactly, on every axis; R is built as 2uuᵀ − I. */
export function halfTurnCases() {
  return AXES.map((axis) => ({
    label: `θ = π about ${axis.label}`,
    phi: scale(axis.u, Math.PI),
    theta: Math.PI,
    R: halfTurn(axis.u),
  }));
}
