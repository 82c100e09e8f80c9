/**
 * The short lessons under a failed check of a student's subdivide, each with a link to the
 * write-up section it needs (#subdivision for the rules, their ends and their repetition,
 * #direct-r for averaging R). Keyed by check id; some checks choose among several by what the
 * student's frames look like (see subdivideChecks.js).
 */

/** The write-up's anchors the subdivide hints link to. */
export const SUBDIVIDE_ANCHORS = Object.freeze({
  subdivision: '#subdivision',
  directR: '#direct-r',
});

const RULES = { anchor: SUBDIVIDE_ANCHORS.subdivision, linkText: 'Subdivision: the rules' };
const DIRECT = { anchor: SUBDIVIDE_ANCHORS.directR, linkText: 'Averaging R directly' };

const HINTS = {
  count: {
    text:
      'n + 1 frames in must give 2n + 1 frames out: the n + 1 given ones and one between each ' +
      'two neighbours, returned as { positions, rotations } with as many of each. For four ' +
      'keyframes that is 7. Check the loop bounds: the inserted frames are i = 0 … n − 1.',
    ...RULES,
  },
  even: {
    text:
      'The given frames stay as they are, at the even indices: out[2i] = in[i]. The inserted ' +
      'frame between in[i] and in[i + 1] goes to out[2i + 1].',
    ...RULES,
  },
  values: {
    text:
      'Away from the ends, the frame inserted between i and i + 1 is (−x(i−1) + 9x(i) + ' +
      '9x(i+1) − x(i+2))/16 for x and for φ (eqs. 3, 4), with φ = RTophi(R) of the frames given ' +
      'and R = phiToR(φ) of the result. Compare the index of the first failing frame with your ' +
      'loop: out[2i + 1] belongs between in[i] and in[i + 1].',
    ...RULES,
  },
  'values-linear': {
    text:
      'The frame inserted between i and i + 1 is (x(i) + x(i+1))/2 (eq. 1), and the same for ' +
      'φ = RTophi(R) (eq. 2), turned back with phiToR. Brackets matter: x(i) + x(i+1)/2 is not ' +
      'the midpoint.',
    ...RULES,
  },
  ends: {
    text:
      'At the ends a neighbour is missing: use the end value itself. The first inserted frame ' +
      'is (−x(0) + 9x(0) + 9x(1) − x(2))/16 and the last (−x(n−2) + 9x(n−1) + 9x(n) − x(n))/16, ' +
      'for x and for φ.',
    ...RULES,
  },
  'ends-typo': {
    text:
      'The last line of eqs. (3) and (4) in the assignment writes x(n+1), which is a typo for ' +
      'x(n): there is no frame n + 1, and the rule repeats the end value (compare the last line ' +
      'of eq. 6). Use x(n) and φ(n) there.',
    ...RULES,
  },
  levels: {
    text:
      'Each pass works on the list the previous pass returned, so n grows: 4 frames, then 7, ' +
      '13, 25, … Take n from the lengths of the lists you are given, never from the keyframes ' +
      'or a number written in the code.',
    ...RULES,
  },
  'levels-phi': {
    text:
      'Each pass must turn every R it is given into φ = RTophi(R) again. Keeping the φ of the ' +
      'previous pass is not the same: a φ longer than π names the same rotation as a shorter φ ' +
      'on the other side, which RTophi returns, and the next averages differ. Your subdivide ' +
      'gets only positions and rotations: compute φ from them at every call.',
    ...RULES,
  },
  inputs: {
    text:
      'Build new lists for the result and leave the arguments alone: the page (and your own ' +
      'animation) still uses the frames it passed in. Writing into them, pushing onto them or ' +
      'splicing them changes the caller’s keyframes.',
    ...RULES,
  },
  'averages-r': {
    text:
      'subdivideDirect applies the 4-point weights (−1, 9, 9, −1)/16 to each of the nine ' +
      'entries of R (eq. 6), with the end value repeated at the ends, and no conversion to φ.',
    ...DIRECT,
  },
  'averages-r-phi': {
    text:
      'Your subdivideDirect returns rotations, so it still converts to φ and back. The point of ' +
      'this copy (eq. 6) is to average the nine entries of R directly, and to see that the ' +
      'results are not rotations: apply (−1, 9, 9, −1)/16 to R itself.',
    ...DIRECT,
  },
  lines: {
    text:
      'Midpoints of points on a line lie on the line. If this fails while your linear values ' +
      'pass, your phiToR and RTophi are not inverse to each other for these angles: run the ' +
      'conversion checks first.',
    ...RULES,
  },
  cubics: {
    text:
      'The weights (−1, 9, 9, −1)/16 are those of the cubic through four points, evaluated at ' +
      'the middle, so x(1.5) of keyframes on a cubic lies on it. If the 4-point values pass and ' +
      'this fails, your phiToR and RTophi are not inverse to each other for these angles.',
    ...RULES,
  },
  threw: {
    text:
      'Your function stopped with an error, or returned something of the wrong shape. A read ' +
      'past the end of a list (index i + 2 at the last interval is n + 1, see the typo in ' +
      'eq. 3) gives undefined, and undefined[0] throws.',
    ...RULES,
  },
};

/**
 * Returns the hint `{ text, anchor, linkText }` with key `key`, or null.
 * @param {string} key
 */
export function subdivideHint(key) {
  return (
    /** @type {Record<string, { text: string, anchor: string, linkText: string }>} */ (
      /** @type {unknown} */ (HINTS)
    )[key] ?? null
  );
}

/** The keys of every subdivide hint. */
export const SUBDIVIDE_HINT_KEYS = Object.freeze(Object.keys(HINTS));
