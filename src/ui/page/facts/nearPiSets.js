// The two experiments on random keyframes near θ = π that the write-up's notes report: how often
// φ jumps across θ = π by rule, and how much re-deriving φ at every pass (the seed's subdivide)
// changes the path. Seeded, so the same at every build: computed in Node when the page is
// built (src/ui/page/facts/figureData.js), never in the reader's browser.
import { subdividePhiKept, unwrapPhi } from '../../../math/branches.js';
import { DEG2RAD } from '../../../math/angles.js';
import { diagnose } from '../../../math/diagnostics.js';
import { densify } from '../../../math/path.js';
import { randomAxis, seededRandom } from '../../../math/random.js';
import { angleBetween } from '../../../math/rotation.js';
import { FOUR_POINT_TENSION } from '../../../math/subdivision.js';
import { about, keepPrincipal, pose } from './shared.js';

/** @typedef {import('../../../math/types.js').Keyframe} Keyframe */

/** The angles (degrees) of the keyframes of the near-π sets. */
export const NEAR_PI_ANGLES = Object.freeze({ from: 165, to: 180 });

/** How many near-π sets the notes report, and the seed they are drawn with. */
export const NEAR_PI_SETS = Object.freeze({ count: 200, seed: 13 });

/** The near-π sets: 4 keyframes each, random axes, angles in NEAR_PI_ANGLES. */
export function nearPiSets(count = NEAR_PI_SETS.count, seed = NEAR_PI_SETS.seed) {
  if (!(Number.isInteger(count) && count >= 1))
    throw new Error(`facts: ${count} near-π sets: the count is a whole number of at least 1`);
  const random = seededRandom(seed);
  const { from, to } = NEAR_PI_ANGLES;
  return Array.from({ length: count }, () =>
    Array.from({ length: 4 }, (_, k) =>
      pose([k, 0, 0], about(randomAxis(random), from + (to - from) * random())),
    ),
  );
}

/**
 * Jumps of φ across θ = π ({ scheme: count }) over `sets` at `levels`.
 * @param {Keyframe[][]} sets
 * @param {number} [levels]
 * @param {string[]} [schemes]
 * @returns {{ sets: number, levels: number, [scheme: string]: number }}
 */
export function crossingCounts(sets, levels = 3, schemes = ['linear', 'four-point']) {
  /** @type {{ sets: number, levels: number, [scheme: string]: number }} */
  const out = { sets: sets.length, levels };
  for (const scheme of schemes) {
    out[scheme] = sets.reduce(
      (/** @type {number} */ sum, keyframes) =>
        sum + diagnose(densify(keyframes, { scheme, levels })).crossings.length,
      0,
    );
  }
  return out;
}

/**
 * Re-deriving φ at every pass (the seed's subdivide) against keeping the φ of the keyframes and
 * subdividing them: the largest angle (degrees) between the two paths, for linear and 4-point,
 * over `sets` at `levels`.
 * @param {Keyframe[][]} sets
 * @param {number} [levels]
 */
export function reDerivingPhi(sets, levels = 3) {
  /** @param {string} scheme @param {number} w */
  const gap = (scheme, w) => {
    let largest = 0;
    for (const keyframes of sets) {
      const rederived = densify(keyframes, { scheme, levels }).rotations;
      const phi = unwrapPhi(
        keyframes.map((k) => k.rotation),
        keepPrincipal,
      );
      const kept = subdividePhiKept(phi, keyframes.length, levels, w).rotations;
      for (let i = 0; i < rederived.length; i++) {
        largest = Math.max(largest, angleBetween(rederived[i], kept.subarray(i * 9, i * 9 + 9)));
      }
    }
    return largest / DEG2RAD;
  };
  return { linear: gap('linear', 0), fourPoint: gap('four-point', FOUR_POINT_TENSION), levels };
}

/**
 * Both experiments on the near-π sets, as the notes show them: { sets, angles, crossings
 * (crossingCounts), reDeriving (reDerivingPhi) }.
 */
export function nearPiExperiments(count = NEAR_PI_SETS.count, seed = NEAR_PI_SETS.seed) {
  const sets = nearPiSets(count, seed);
  return {
    sets: sets.length,
    angles: { ...NEAR_PI_ANGLES },
    crossings: crossingCounts(sets),
    reDeriving: reDerivingPhi(sets),
  };
}
