/**
 * The self-check: a student's phiToR and RTophi (already wrapped by the bridge, so they take
 * and return the page's column-major layout) are run on the cases that break naive code and
 * compared with the page's own functions (src/math/rotation.js). Each check gives one row:
 * pass or fail, the worst error, the input that produced it, and a hint when it fails.
 */
import { identity, phiToR, RFromQuaternion, RToPhi, toRows } from '../math/rotation.js';
import { clip, StudentCodeError } from './bridge.js';
/**
 * @typedef {{ phiToR: (phi: ArrayLike<number>) => ArrayLike<number>,
 *   RToPhi: (R: ArrayLike<number>) => ArrayLike<number> }} ProbeConversions the functions a probe runs
 * @typedef {{ fn: string, label: string, input: { phi?: ArrayLike<number>, R?: ArrayLike<number> },
 *   run: (s: ProbeConversions) => number }} Probe one input of a check and how to score it
 * @typedef {(typeof CHECKS)[number]} Check one check of the conversions: its probes and texts
 * @typedef {ReturnType<typeof runCheck>} RunRow a check's row as the worker computes it
 */
import {
  beyondPiCases,
  halfTurnCases,
  knownCases,
  nearPiCases,
  randomPhis,
  smallAngleCases,
} from './cases.js';
import { hintFor } from './hints.js';
import {
  matrixDistance,
  phiDistanceModHalfTurn,
  rotationDefect,
  smallRotationError,
  vectorDistance,
} from './measures.js';
import { seededRandom } from '../math/random.js';
import { SELF_CHECK_RANDOM_COUNT as RANDOM_COUNT } from '../state/limits.js';

/** Largest error a check accepts: absolute, or relative to θ for the small angles. */
export const TOLERANCE = 1e-9;

/**
 * A probe of phiToR at φ, scored by `measure(R)`.
 * @param {string} label
 * @param {ArrayLike<number>} phi
 * @param {(R: ArrayLike<number>) => number} measure
 * @returns {Probe}
 */
function phiProbe(label, phi, measure) {
  return { fn: 'phiToR', label, input: { phi }, run: (s) => measure(s.phiToR(phi)) };
}

/**
 * A probe of RTophi at R, scored by `measure(phi)`.
 * @param {string} label
 * @param {ArrayLike<number>} R
 * @param {(phi: ArrayLike<number>) => number} measure
 * @returns {Probe}
 */
function rProbe(label, R, measure) {
  return { fn: 'RTophi', label, input: { R }, run: (s) => measure(s.RToPhi(R)) };
}

/**
 * Random rotation matrices, uniform over all rotations (normalised Gaussian quaternions).
 * @param {number} count
 * @param {number} seed
 */
function randomRotations(count, seed) {
  const random = seededRandom(seed);
  const gauss = () => Math.sqrt(-2 * Math.log(1 - random())) * Math.cos(2 * Math.PI * random());
  return Array.from({ length: count }, (_, k) => {
    const q = [gauss(), gauss(), gauss(), gauss()];
    const n = Math.hypot(...q);
    return { label: `random rotation #${k + 1}`, R: RFromQuaternion(q.map((c) => c / n)) };
  });
}

/** The checks, in the order they are shown. `probes()` lists the inputs of each. */
export const CHECKS = Object.freeze([
  {
    id: 'known-values',
    title: 'Known values',
    what: '90° about x, y and z; 120° about (1, 1, 1)/√3, which permutes the axes',
    probes: () =>
      knownCases().flatMap(({ label, phi, R }) => [
        phiProbe(label, phi, (Rs) => matrixDistance(Rs, phiToR(phi))),
        rProbe(label, R, (phis) => vectorDistance(phis, RToPhi(R))),
      ]),
  },
  {
    id: 'orthogonality',
    title: 'RᵀR = I and det R = 1',
    what: `phiToR on the known values and ${RANDOM_COUNT} random φ with |φ| up to 2π`,
    probes: () =>
      [...knownCases(), ...randomPhis(RANDOM_COUNT, 2 * Math.PI, 11)].map(({ label, phi }) =>
        phiProbe(label, phi, rotationDefect),
      ),
  },
  {
    id: 'round-trip',
    title: 'Round trips',
    what: `RTophi(phiToR(φ)) = φ and phiToR(RTophi(R)) = R over ${RANDOM_COUNT} random rotations each`,
    probes: () => [
      ...randomPhis(RANDOM_COUNT, Math.PI - 1e-3).map(({ label, phi }) => ({
        fn: 'both',
        label: `RTophi(phiToR(φ)), ${label}`,
        input: { phi },
        run: (/** @type {ProbeConversions} */ s) => vectorDistance(s.RToPhi(s.phiToR(phi)), phi),
      })),
      ...randomRotations(RANDOM_COUNT, 7).map(({ label, R }) => ({
        fn: 'both',
        label: `phiToR(RTophi(R)), ${label}`,
        input: { R },
        run: (/** @type {ProbeConversions} */ s) => matrixDistance(s.phiToR(s.RToPhi(R)), R),
      })),
    ],
  },
  {
    id: 'small-angles',
    title: 'Small angles',
    what: 'θ from 1e-4 down to 1e-12, on coordinate and oblique axes (error relative to θ)',
    probes: () =>
      smallAngleCases().flatMap(({ label, phi, theta, R }) => [
        phiProbe(label, phi, (Rs) => smallRotationError(Rs, R, theta)),
        rProbe(label, R, (phis) => vectorDistance(phis, RToPhi(R)) / theta),
      ]),
  },
  {
    id: 'near-pi',
    title: 'Near π',
    what: 'θ within 1e-8 of π (π − 1e-8 … π − 1e-12, and π + 1e-9 for phiToR)',
    probes: () => [
      ...nearPiCases().flatMap(({ label, phi, R }) => [
        phiProbe(label, phi, (Rs) => matrixDistance(Rs, R)),
        rProbe(label, R, (phis) => phiDistanceModHalfTurn(phis, RToPhi(R))),
      ]),
      ...beyondPiCases().map(({ label, phi }) =>
        phiProbe(label, phi, (Rs) => matrixDistance(Rs, phiToR(phi))),
      ),
    ],
  },
  {
    id: 'half-turn',
    title: 'Exactly π',
    what: 'half turns, R = 2uuᵀ − I, on coordinate and oblique axes (φ and −φ both accepted)',
    probes: () =>
      halfTurnCases().flatMap(({ label, phi, R }) => [
        phiProbe(label, phi, (Rs) => matrixDistance(Rs, phiToR(phi))),
        rProbe(label, R, (phis) => phiDistanceModHalfTurn(phis, RToPhi(R))),
      ]),
  },
  {
    id: 'zero-vector',
    title: 'The zero vector',
    what: 'phiToR(0, 0, 0) = I and RTophi(I) = (0, 0, 0)',
    probes: () => [
      phiProbe('φ = (0, 0, 0)', [0, 0, 0], (Rs) => matrixDistance(Rs, identity())),
      rProbe('R = I', identity(), (phis) => vectorDistance(phis, [0, 0, 0])),
    ],
  },
  {
    id: 'shapes',
    title: 'Output shapes and NaN',
    what: 'phiToR returns 3 rows of 3 finite numbers, RTophi 3 finite numbers (ordinary angles)',
    probes: () =>
      [...knownCases(), ...randomPhis(20, Math.PI - 1e-3, 3)].flatMap(({ label, phi }) => {
        const R = phiToR(phi);
        return [phiProbe(label, phi, () => 0), rProbe(label, R, () => 0)];
      }),
  },
]);

/**
 * Returns the hint of a failed check: the one for the function that failed, RTophi's when
 * both did (its near-π and small-angle care is the usual cause), else the check's general one.
 * @param {string} checkId
 * @param {string[]} failedFns
 */
export function hintForFailure(checkId, failedFns) {
  const fns = failedFns.filter((fn) => fn !== 'both');
  const fn = fns.length === 1 ? fns[0] : fns.includes('RTophi') ? 'RTophi' : fns[0];
  return hintFor(checkId, fn ?? 'any');
}

/**
 * Runs one check against the wrapped student functions and returns its row:
 * `{ id, title, what, tolerance, count, failures, status, worst, failedFns, hint }` (count
 * and failures in inputs), where `worst` is
 * `{ index, error, label, fn, input, message? }` (the first exception, else the largest
 * error; index is the probe's place in `check.probes()`).
 * @param {Check} check
 * @param {ProbeConversions} student
 */
export function runCheck(check, student, tolerance = TOLERANCE) {
  const probes = check.probes();
  let worst = null;
  let thrown = null;
  const failedFns = new Set();
  let failures = 0;
  for (let index = 0; index < probes.length; index++) {
    const probe = probes[index];
    let error;
    try {
      error = probe.run(student);
    } catch (caught) {
      if (!(caught instanceof StudentCodeError)) throw caught;
      failedFns.add(caught.fn ?? probe.fn);
      failures++;
      thrown ??= {
        index,
        error: null,
        label: probe.label,
        fn: caught.fn ?? probe.fn,
        input: reportable(probe.input),
        message: caught.message,
      };
      continue;
    }
    const failed = !(error <= tolerance);
    if (failed) {
      failedFns.add(probe.fn);
      failures++;
    }
    if (worst === null || isWorse(error, worst.error)) {
      worst = { index, error, label: probe.label, fn: probe.fn, input: reportable(probe.input) };
    }
  }
  const status = failedFns.size === 0 ? 'pass' : 'fail';
  return {
    id: check.id,
    title: check.title,
    what: check.what,
    tolerance,
    count: probes.length,
    failures,
    status,
    worst: thrown ?? worst,
    failedFns: [...failedFns],
    hint: status === 'fail' ? hintForFailure(check.id, [...failedFns]) : null,
  };
}

/**
 * NaN is worse than any number; otherwise the larger error is worse.
 * @param {number} error
 * @param {number} than
 */
function isWorse(error, than) {
  if (Number.isNaN(than)) return false;
  return Number.isNaN(error) || error > than;
}

/**
 * Returns an input as the student sees it: φ as 3 numbers, R as 3 rows.
 * @param {{ phi?: ArrayLike<number>, R?: ArrayLike<number> }} input
 */
export function reportable({ phi, R }) {
  return phi ? { phi: Array.from(phi) } : { R: toRows(/** @type {ArrayLike<number>} */ (R)) };
}

/**
 * Runs every check and returns the rows, in order.
 * @param {ProbeConversions} student
 */
export function runChecks(student, tolerance = TOLERANCE) {
  return CHECKS.map((check) => runCheck(check, student, tolerance));
}

/**
 * Returns the facts of a row that only the worker knows, as it sends them to the page:
 * `{ id, count, failures, status, failedFns, worst: { index, error, fn, message? } }`. The page
 * adds the rest from its own tables (protocol.js).
 * @param {RunRow} row
 */
export function rowFacts(row) {
  const worst = row.worst && {
    index: row.worst.index,
    error: row.worst.error,
    fn: row.worst.fn,
    ...(row.worst.message === undefined ? {} : { message: clip(row.worst.message, 600) }),
  };
  return {
    id: row.id,
    count: row.count,
    failures: row.failures,
    status: row.status,
    failedFns: row.failedFns,
    worst,
  };
}
