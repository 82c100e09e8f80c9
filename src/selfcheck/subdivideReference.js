/**
 * What a student's subdivide should return, and the keyframes it is checked on.
 *
 * One pass of each rule on open frames (n + 1 in, 2n + 1 out, the inputs at even indices),
 * densify's own (src/math/path.js):
 *   four-point  x by eq. (3); R → φ with the student's RTophi, φ by eq. (4), φ → R with their
 *               phiToR for the inserted frames (as path.js does with the page's functions);
 *   linear      x by eq. (1), φ by eq. (2), converted the same way;
 *   direct-r    x by eq. (3), the nine entries of R by eq. (6): not rotations.
 * At the ends the missing neighbour is the end value itself: x(−1) = x(0), x(n+1) = x(n).
 * The conversions are the student's own, so that these checks grade the rule alone (the other
 * checks grade the conversions).
 */
import { phiToR } from '../math/rotation.js';
import { densifyUnchecked } from '../math/path.js';
import { ruleById, schemeOf } from '../math/schemes.js';
import { FOUR_POINT_TENSION } from '../math/subdivision.js';
import { PRESETS } from '../state/presets.js';
import { randomPhi, seededRandom } from '../math/random.js';

/**
 * Returns frames `{ positions, rotations }` (Float64Arrays) of keyframes `[{ position, rotation }]`.
 * @param {import('../math/types.js').Keyframe[]} keyframes
 */
export function framesOf(keyframes) {
  return {
    positions: keyframes.map((k) => Float64Array.from(k.position)),
    rotations: keyframes.map((k) => Float64Array.from(k.rotation)),
  };
}

/**
 * Returns one open pass of `scheme` ('four-point', 'linear', 'direct-r') on `frames`, as
 * densify makes it with the student's `convert.RToPhi` / `convert.phiToR` (page layout):
 * `{ positions, rotations }` (no conversions for direct-r, which averages the entries of R).
 * @param {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }} frames
 * @param {string} scheme
 * @param {import('../math/path.js').Conversions} convert
 * @returns {{ positions: Float64Array[], rotations: Float64Array[] }}
 */
export function referencePass(frames, scheme, convert) {
  const keyframes = frames.positions.map((position, i) => ({
    position: Array.from(position),
    rotation: Array.from(frames.rotations[i]),
  }));
  const direct = schemeOf(scheme)?.averages === 'entries';
  const { positions, rotations } = densifyUnchecked(keyframes, {
    scheme,
    levels: 1,
    tension: FOUR_POINT_TENSION,
    convert: direct ? undefined : convert,
  });
  return { positions, rotations };
}

/**
 * The readings of the missing end neighbours a student may have used instead of the end value,
 * for the end-rule hint: x(n+1) (and x(−1)) taken as 0, as the first value (wrapping around), or
 * extrapolated as 2x(n) − x(n−1). Each is `{ id, text, value(values, end) }` with `end` the index
 * of the end value and `values` the list of x or φ.
 */
export const END_READINGS = Object.freeze([
  {
    id: 'zero',
    text: 'as 0 (an entry past the end of the list)',
    value: (/** @type {ArrayLike<number>[]} */ values) => Array.from(values[0], () => 0),
  },
  {
    id: 'wrap',
    text: 'as the value at the other end (wrapping around, as for a closed loop)',
    value: (/** @type {ArrayLike<number>[]} */ values, /** @type {number} */ end) =>
      Array.from(values[end === 0 ? values.length - 1 : 0]),
  },
  {
    id: 'extrapolated',
    text: 'extrapolated, 2x(n) − x(n−1)',
    value: (/** @type {ArrayLike<number>[]} */ values, /** @type {number} */ end) => {
      const inner = values[end === 0 ? 1 : end - 1];
      return Array.from(values[end], (v, d) => 2 * v - inner[d]);
    },
  },
]);

/**
 * Returns the 4-point value inserted next to the end `end` (0 or the last index) of `values`
 * when the missing neighbour is `outside` instead of the end value itself.
 * @param {ArrayLike<number>[]} values
 * @param {number} end
 * @param {ArrayLike<number>} outside
 * @returns {number[]}
 */
export function endValueWith(values, end, outside) {
  const last = values.length - 1;
  const [a, b, c] =
    end === 0
      ? [values[0], values[1], values[2] ?? values[1]]
      : [values[last], values[last - 1], values[last - 2] ?? values[last - 1]];
  const [wo, wa, wb, wc] = ruleById('four-point').stencil.weights(FOUR_POINT_TENSION);
  return Array.from(a, (_, d) => wo * outside[d] + wa * a[d] + wb * b[d] + wc * c[d]);
}

/** The assignment's four keyframes (the page's default set). */
export function assignmentFrames() {
  const preset = /** @type {(typeof PRESETS)[number]} */ (PRESETS.find((p) => p.id === 'default'));
  return framesOf(preset.keyframes());
}

/** Seed of the random keyframe sets, fixed so that every run checks the same inputs. */
export const RANDOM_SEED = 1106;

/** How many random sets of four keyframes the single-pass checks use. */
export const RANDOM_SETS = 12;

/** Random sets of four keyframes: positions in [−4, 4]³, turns below π, the same on every run. */
export function randomFrameSets(count = RANDOM_SETS, seed = RANDOM_SEED) {
  const random = seededRandom(seed);
  return Array.from({ length: count }, (_, s) => ({
    label: `random keyframes #${s + 1}`,
    frames: {
      positions: Array.from({ length: 4 }, () =>
        Float64Array.from({ length: 3 }, () => 8 * random() - 4),
      ),
      rotations: Array.from({ length: 4 }, () => phiToR(randomPhi(random, 0, Math.PI - 0.1))),
    },
  }));
}

/** The single-pass inputs: the assignment's keyframes, then the random sets. */
export function singlePassCases() {
  return [
    { label: 'the assignment’s keyframes', frames: assignmentFrames() },
    ...randomFrameSets(),
  ];
}

/**
 * Four keyframes turning by nearly π about nearby axes (θ = 2.6, 3.13, 3.13, 2.6): the 4-point
 * rule overshoots to |φ| ≈ 3.2 > π in the middle, so at the next pass RTophi gives the same
 * rotation with the shorter φ on the other side. Code that keeps its φ instead of converting the
 * new R again gives other frames from the second pass on.
 */
export function nearHalfTurnFrames() {
  const axes = [
    [0.6, 0.8, 0],
    [0.64, 0.768, 0],
    [0.64, 0.768, 0],
    [0.6, 0.8, 0],
  ];
  const angles = [2.6, 3.13, 3.13, 2.6];
  return {
    positions: [-3, -1, 1, 3].map((x) => Float64Array.of(x, 0.3 * x * x, 1)),
    rotations: axes.map((u, k) => phiToR(u.map((c) => c * angles[k]))),
  };
}

/** How many times the repeated-application check applies a subdivide. */
export const LEVELS = 6;

/**
 * The repeated-application inputs and how many passes each gets: the assignment's keyframes
 * LEVELS times (4 … 193 frames); the near-π ones 3 times, enough for φ to be re-derived twice.
 */
export function repeatedCases() {
  return [
    { label: 'the assignment’s keyframes', frames: assignmentFrames(), levels: LEVELS },
    { label: 'four keyframes turning by nearly π', frames: nearHalfTurnFrames(), levels: 3 },
  ];
}

/** The turn every rotation of a pass's output is given before it goes in again (re-derived φ). */
export const TURN = Object.freeze({
  label: '0.4 rad about (1, 2, 2)/3',
  phi: [0.4 / 3, 0.8 / 3, 0.8 / 3],
});

/**
 * Returns x(t) = a + b t + c t² + d t³ (c = d = 0 for a line) at t for coefficient rows.
 * @param {number[][]} rows
 * @param {number} t
 * @returns {number[]}
 */
export function polynomialAt([a, b, c = [0, 0, 0], d = [0, 0, 0]], t) {
  return a.map((_, k) => a[k] + t * (b[k] + t * (c[k] + t * d[k])));
}

/**
 * Keyframes on polynomial curves, x(t) and φ(t) for t = 0, 1, 2, 3, with |φ| < 2.4 < π so that
 * RTophi gives φ back: `{ label, position, phi, frames }`, `position`/`phi` the coefficient rows.
 * @param {string} kind
 * @param {number} degree
 * @param {number} seed
 */
function curveCases(kind, degree, seed) {
  const random = seededRandom(seed);
  /**
   * @param {number} scale
   */
  const row = (scale) => [0, 1, 2].map(() => scale * (2 * random() - 1));
  return Array.from({ length: 3 }, (_, s) => {
    const position = [row(3), row(1), row(0.5), row(0.2)].slice(0, degree + 1);
    const phi = [row(0.3), row(0.15), row(0.04), row(0.008)].slice(0, degree + 1);
    const ts = [0, 1, 2, 3];
    return {
      label: `${kind} #${s + 1}`,
      position,
      phi,
      frames: {
        positions: ts.map((t) => Float64Array.from(polynomialAt(position, t))),
        rotations: ts.map((t) => phiToR(polynomialAt(phi, t))),
      },
    };
  });
}

/** Keyframes on straight lines in x and in φ (the linear rule keeps every frame on them). */
export function lineCases() {
  return curveCases('straight line', 1, 31);
}

/** Keyframes on cubics in x and in φ (the 4-point rule keeps its middle frames on them). */
export function cubicCases() {
  return curveCases('cubic', 3, 37);
}
