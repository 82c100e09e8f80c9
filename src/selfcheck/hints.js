/**
 * The short lessons shown under a failed check: what usually causes the failure and what to
 * do instead, with a link to the write-up's section on it (#rodrigues for the formulas and
 * small angles, #near-pi for the numerical care at θ ≈ π). Keyed by check id, then by the function that
 * failed ('phiToR', 'RTophi'), with 'any' as the fallback.
 */

/** The write-up's anchors the hints link to (sections made by the write-up). */
export const ANCHORS = Object.freeze({
  rodrigues: '#rodrigues',
  nearPi: '#near-pi',
});

const FORMULAS = { anchor: ANCHORS.rodrigues, linkText: 'Rodrigues’ formula and its inverse' };
const NEAR_PI = { anchor: ANCHORS.nearPi, linkText: 'Numerical care near θ = π' };

const HINTS = {
  'known-values': {
    phiToR: {
      text:
        'Compare with eq. (6.2): R = I + sin θ [u]× + (1 − cos θ) [u]×², with u = φ/θ. ' +
        'A 90° turn about z must send x to y, so R[1][0] = 1 and R[0][1] = −1; if you get the ' +
        'transpose, a sign in [u]× is flipped (row 0 of [u]× is 0, −u_z, u_y). R[i][j] is row i, column j.',
      ...FORMULAS,
    },
    RTophi: {
      text:
        'θ = acos((trace R − 1)/2) (eq. 5.8) and u = (R[2][1] − R[1][2], R[0][2] − R[2][0], ' +
        'R[1][0] − R[0][1]) / (2 sin θ) (eq. 6.8); then φ = θu. A sign error in one difference ' +
        'turns the axis the wrong way.',
      ...FORMULAS,
    },
  },
  orthogonality: {
    any: {
      text:
        'A rotation keeps lengths and handedness: RᵀR = I and det R = 1 for every φ, also for ' +
        '|φ| > π. If this fails, a term of Rodrigues’ formula is off (often (1 − cos θ) written as ' +
        '(1 + cos θ) or cos θ) or u was not divided by θ to make it a unit vector.',
      ...FORMULAS,
    },
  },
  'round-trip': {
    any: {
      text:
        'RTophi(phiToR(φ)) should give φ back for |φ| < π, and phiToR(RTophi(R)) should give R ' +
        'back. If known values pass but this fails, one function is not the inverse of the other ' +
        'at general angles: look for an axis sign, or an angle outside [0, π].',
      ...FORMULAS,
    },
  },
  'small-angles': {
    phiToR: {
      text:
        'For tiny θ, u = φ/θ and sin θ / θ are fine, but code that returns I below some threshold ' +
        'throws the rotation away. Write R = I + A[φ]× + B[φ]×² with A = sin θ/θ and ' +
        'B = (1 − cos θ)/θ², and below θ ≈ 1e-4 use their Taylor series A ≈ 1 − θ²/6, ' +
        'B ≈ 1/2 − θ²/24: no division by a small number, and φ = 0 works too.',
      ...FORMULAS,
    },
    RTophi: {
      text:
        'acos of the trace loses small angles: for θ = 1e-8, (trace R − 1)/2 = 1 − 5·10⁻¹⁷ rounds ' +
        'to exactly 1 and acos gives 0. The angle is still there, in R − Rᵀ = 2 sin θ [u]×. Take ' +
        's = |vee(R − Rᵀ)|/2 = sin θ and c = (trace R − 1)/2, then θ = atan2(s, c), accurate at ' +
        'every angle; for small θ use φ = vee(R − Rᵀ)/2 · θ/sin θ with θ/sin θ ≈ 1 + θ²/6.',
      ...FORMULAS,
    },
  },
  'near-pi': {
    phiToR: {
      text:
        'phiToR has no trouble near π in exact arithmetic; check that you do not reduce θ into ' +
        '[0, π) by hand in a way that flips u, and that every entry uses the same θ.',
      ...NEAR_PI,
    },
    RTophi: {
      text:
        'Near θ = π, sin θ → 0 and R − Rᵀ → 0, so u = vee(R − Rᵀ)/(2 sin θ) divides rounding ' +
        'noise by almost 0. Use the symmetric part instead: R + Rᵀ − 2cos θ I = 2(1 − cos θ) uuᵀ, ' +
        'so uuᵀ = (R + Rᵀ − 2cos θ I)/(2(1 − cos θ)). Take its column with the largest diagonal ' +
        'entry, normalise it, and pick its sign from R − Rᵀ. Clamp the acos argument to [−1, 1] ' +
        '(rounding can push it below −1: NaN).',
      ...NEAR_PI,
    },
  },
  'half-turn': {
    phiToR: {
      text:
        'At θ = π, R = 2uuᵀ − I: sin θ is 1.2e-16, not 0, and (1 − cos θ) is 2. Make sure nothing ' +
        'divides by sin θ in phiToR.',
      ...NEAR_PI,
    },
    RTophi: {
      text:
        'At θ = π exactly, R is symmetric: R − Rᵀ = 0, and the axis formula of eq. (6.8) is 0/0. ' +
        'Get u from the symmetric part, uuᵀ = (R + I)/2: the column with the largest diagonal ' +
        'entry, normalised. Both φ = πu and −πu are the same rotation, and both are accepted.',
      ...NEAR_PI,
    },
  },
  'zero-vector': {
    phiToR: {
      text:
        'φ = (0, 0, 0) has θ = 0, so u = φ/θ is 0/0 = NaN. phiToR(0) must be the identity: ' +
        'handle θ = 0 (better, use the Taylor series of sin θ/θ and (1 − cos θ)/θ² for small θ).',
      ...FORMULAS,
    },
    RTophi: {
      text:
        'R = I has θ = 0 and sin θ = 0, so dividing by 2 sin θ gives 0/0 = NaN. RTophi(I) must be ' +
        '(0, 0, 0): for small θ use φ = vee(R − Rᵀ)/2, which needs no division.',
      ...FORMULAS,
    },
  },
  shapes: {
    phiToR: {
      text:
        'phiToR(phi) gets phi as an array of 3 numbers and must return R as 3 rows of 3 numbers, ' +
        '[[R00, R01, R02], [R10, R11, R12], [R20, R21, R22]], with every entry a finite number.',
      ...FORMULAS,
    },
    RTophi: {
      text:
        'RTophi(R) gets R as 3 rows of 3 numbers (R[i][j] is row i, column j) and must return φ as ' +
        '[x, y, z], three finite numbers. A NaN at an ordinary angle usually means acos got an ' +
        'argument outside [−1, 1] or a formula divides by zero.',
      ...FORMULAS,
    },
  },
};

/**
 * Returns the hint `{ text, anchor, linkText }` for a failed check, choosing the one for the
 * function that failed, or the check's general hint.
 * @param {string} checkId
 * @param {string} fn
 */
export function hintFor(checkId, fn) {
  /** @type {Record<string, { text: string, anchor: string, linkText: string }> | undefined} */
  const byFn = /** @type {Record<string, typeof byFn>} */ (HINTS)[checkId];
  if (!byFn) return null;
  return byFn[fn] ?? byFn.any ?? byFn.RTophi ?? null;
}

/** The ids of the checks that have hints (every check should). */
export const HINTED_CHECKS = Object.freeze(Object.keys(HINTS));
