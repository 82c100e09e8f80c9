/**
 * The `linear` and `four-point` schemes run on a student's functions: densify with the
 * student's conversions (src/math/path.js), the algorithm of the assignment's subdivide(),
 * where at every level each frame's R is converted to φ (RTophi), the rule is applied to the
 * φ (eq. 2 or 4) and to the positions (eq. 1 or 3), and the new φ are converted back
 * (phiToR); the frames already there keep their R. The rule itself is the page's; only the
 * conversions are the student's.
 */
import { densify } from '../math/path.js';
import { SCHEMES } from '../math/schemes.js';

/** The schemes that can run on a student's phiToR and RTophi, with their subdivision rule. */
export const STUDENT_SCHEMES = Object.freeze(
  Object.fromEntries(SCHEMES.filter((s) => s.exercise?.conversions).map((s) => [s.id, s.rule])),
);

/**
 * Returns the frames (densify's, `{ positions, rotations, … }`) of `keyframes`
 * (`[{ position, rotation }]`, rotation a column-major mat3) densified by `scheme` over
 * `levels` levels, converting with `convert.phiToR` and `convert.RToPhi` (page layout: wrap a
 * student's functions with wrapStudentFunctions first), or their list forms `phiToRAll` and
 * `RToPhiAll` when it has them (one trip into the engine for each level).
 * @param {import('../math/types.js').Keyframe[]} keyframes
 * @param {{ scheme: string, levels: number, closed?: boolean, tension?: number }} options
 * @param {import('../math/path.js').Conversions} convert
 * @returns {import('../math/path.js').Frames}
 */
export function densifyWith(keyframes, { scheme, levels, closed = false, tension }, convert) {
  if (!Object.hasOwn(STUDENT_SCHEMES, scheme)) {
    throw new RangeError(`"${scheme}" cannot run on your functions; use linear or four-point`);
  }
  return densify(keyframes, { scheme, levels, closed, tension, convert });
}

/**
 * Returns the largest difference between two equally long frame lists, over every position
 * coordinate and rotation entry, with the frame where it occurs: `{ deviation, frame }`.
 * @param {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }} frames
 * @param {{ positions: ArrayLike<number>[], rotations: ArrayLike<number>[] }} reference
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
