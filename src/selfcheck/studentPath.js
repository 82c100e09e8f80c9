/**
 * The `linear` and `four-point` schemes run on a student's functions: the algorithm of the
 * assignment's subdivide() and of src/math/path.js, where at every level each frame's R is
 * converted to φ (RTophi), the rule is applied to the φ (eq. 2 or 4) and to the positions
 * (eq. 1 or 3), and the new φ are converted back (phiToR); the frames already there keep
 * their R, as in path.js. The rule itself is the page's `subdivide`; only the conversions
 * are the student's.
 */
import { SCHEMES } from '../math/schemes.js';
import { subdivide } from '../math/subdivision.js';

/** The schemes that can run on a student's phiToR and RTophi, with their subdivision rule. */
export const STUDENT_SCHEMES = Object.freeze(
  Object.fromEntries(SCHEMES.filter((s) => s.exercise?.conversions).map((s) => [s.id, s.rule])),
);

/**
 * Returns `{ positions, rotations }` of `keyframes` (`[{ position, rotation }]`, rotation a
 * column-major mat3) densified by `scheme` over `levels` levels, converting with
 * `convert.phiToR` and `convert.RToPhi` (page layout: wrap a student's functions with
 * wrapStudentFunctions first), or their list forms `phiToRAll` and `RToPhiAll` when it has
 * them (one trip into the engine for each level).
 */
export function densifyWith(keyframes, { scheme, levels, closed = false, tension }, convert) {
  const rule = STUDENT_SCHEMES[scheme];
  if (!rule) {
    throw new RangeError(`"${scheme}" cannot run on your functions; use linear or four-point`);
  }
  if (!Number.isInteger(levels) || levels < 0) {
    throw new RangeError(`levels must be a whole number ≥ 0, got ${levels}`);
  }
  let positions = keyframes.map((k) => Array.from(k.position));
  let rotations = keyframes.map((k) => Float64Array.from(k.rotation));
  for (let level = 0; level < levels; level++) {
    positions = subdivide(positions, rule, { tension, closed });
    const phis = subdivide(
      convert.RToPhiAll ? convert.RToPhiAll(rotations) : rotations.map((R) => convert.RToPhi(R)),
      rule,
      { tension, closed },
    );
    const inserted = phis.filter((_, k) => k % 2 === 1);
    const Rs = convert.phiToRAll
      ? convert.phiToRAll(inserted)
      : inserted.map((phi) => convert.phiToR(phi));
    const previous = rotations;
    rotations = phis.map((phi, k) => (k % 2 === 0 ? previous[k / 2] : Rs[(k - 1) / 2]));
  }
  return {
    positions: positions.map((p) => Float64Array.from(p)),
    rotations,
  };
}

/**
 * Returns the largest difference between two equally long frame lists, over every position
 * coordinate and rotation entry, with the frame where it occurs: `{ deviation, frame }`.
 */
export function largestDeviation(frames, reference) {
  let deviation = 0;
  let frame = 0;
  for (let i = 0; i < frames.rotations.length; i++) {
    const R = frames.rotations[i];
    const Rref = reference.rotations[i];
    const p = frames.positions[i];
    const pref = reference.positions[i];
    let d = 0;
    for (let k = 0; k < 9; k++) d = Math.max(d, Math.abs(R[k] - Rref[k]));
    for (let k = 0; k < 3; k++) d = Math.max(d, Math.abs(p[k] - pref[k]));
    if (!(d <= deviation)) {
      deviation = d;
      frame = i;
      if (Number.isNaN(d)) break;
    }
  }
  return { deviation, frame };
}
