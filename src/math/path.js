/**
 * Densifying keyframes: `levels` steps of subdivision of the positions and orientations.
 *
 * Schemes (positions / orientations):
 *   linear      eq. 1 / eq. 2: at each level every R is turned into phi, the midpoints of
 *               consecutive phi are taken, and turned back into rotations (the seed's subdivide)
 *   four-point  eq. 3 / eq. 4: the same with the 4-point rule on phi
 *   direct-r    eq. 3 / eq. 6: the 4-point rule on the nine entries of R, with no repair. The
 *               results are not rotations: that is the mistake the page explains.
 *   slerp       eq. 1 / the midpoint of the shortest arc, R_i exp(½ log(R_iᵀ R_{i+1}))
 *   log-exp     eq. 3 / M exp(Σ_j w_j log(Mᵀ R_j)) over the 4-point neighbours j with the
 *               4-point weights w_j, anchored at M = R_i exp(½ log(R_iᵀ R_{i+1})), the SLERP
 *               midpoint, so that reversed keyframes give the reversed path (rules.js). Always
 *               a rotation; unchanged by turning every keyframe by the same G on either side
 *               (log(Mᵀ R_j) does not see a left G, and conjugates by a right G).
 *   six-point   the 6-point rule (rules.js) on x / on phi, as four-point does with 4 points
 *   log-exp-6   the 6-point rule / through relative rotations from the SLERP midpoint (rules.js)
 *   b-spline    the cubic B-spline on x / with geodesic averages on SO(3) (rules.js): it does
 *               not pass through the keyframes, so they are not at k·2^levels (but the ends are)
 *
 * Where each guarantee ends. The logarithm of a relative rotation has many values, the
 * representatives ψ + 2πk ψ/|ψ|; the principal one (|ψ| ≤ π) is the right one only for
 * rotations less than π apart. The adjacent relative rotations R_iᵀ R_{i±1} are taken
 * principal, so SLERP and log-exp need consecutive frames less than π apart. The
 * outer parents are 1½ intervals from the midpoint M: Mᵀ R_{i+2} = (Mᵀ R_{i+1})(R_{i+1}ᵀ R_{i+2})
 * is more than π away whenever the half turn and the next turn add up past π; its logarithm is
 * taken on the branch that continues the arcs: the product of their unit quaternions (each
 * with w ≥ 0, the short arcs) is the quaternion of Mᵀ R_{i+2} reached continuously along
 * them, and 2 atan2(|v|, w) of it is below π when w ≥ 0 and between π and 2π when w < 0, the
 * representative ψ − 2π ψ/|ψ| that continues them (likewise Mᵀ R_{i−1}). Then:
 *   - log-exp is continuous in the keyframes wherever consecutive keyframes are less than π
 *     apart, open or closed; the outer logarithms stay below 1½ π, away from a full turn,
 *     and a keyframe turned by δ moves no frame by more than δ for turns about one axis up to
 *     179.9° (measured; anchored at R_i, R_iᵀR_{i+2} came near a full turn and frames moved
 *     by up to 10δ at 179°);
 *   - uniform rotation about a fixed axis at any angle below π per interval is reproduced
 *     to rounding on the interior (frames whose 4-point stencil reaches no clamped open end)
 *     and everywhere on a closed loop; log-exp-6 reproduces it everywhere (rules.js);
 *   - at consecutive keyframes exactly π apart the shortest arc is not unique, for SLERP as
 *     for log-exp, and near π a small turn of a keyframe can flip it (diagnostics.js flags
 *     such intervals).
 * The φ-schemes (linear, four-point) average φ itself and take the long way round wherever
 * consecutive φ are far apart in the ball, though the rotations are close (θ near π).
 *
 * How the levels run. The rotations are not rebuilt as matrices at every level: the φ-schemes
 * keep each frame's φ from level to level (phiLevels), the relative-rotation schemes keep unit
 * quaternions (quaternionLevels, rules.js), and the matrices are made once, at the end. The
 * frames are those of the level-by-level matrix steps to rounding (tests/math/path.test.js
 * checks them against such steps, tests/helpers/matrixLevels.js), at a fraction of the cost.
 *
 * The keyframes stay exactly at indices k·2^levels (but for the B-spline's inner ones). Frames
 * are returned as views into two flat Float64Arrays (`positionData`, 3 numbers a frame;
 * `rotationData`, 9 a frame).
 */
import { InputError } from './errors.js';
import { quatNormalize, quatToR } from './quaternion.js';
import {
  assertRotation,
  assertVector3,
  phiToRUnchecked,
  RToPhiUnchecked,
  scaledQuaternionOfR,
} from './rotation.js';
import {
  adjacentQuaternions,
  bSplineFlat,
  bSplineQuaternionStep,
  fourPointWeights,
  relativeQuaternionStep,
  SIX_POINT_WEIGHTS,
  sixPointFlat,
  slerpQuaternionStep,
} from './rules.js';
import { subdividedCount, subdivideFlat, validateTension } from './subdivision.js';
import { MAX_KEYFRAMES, MAX_LEVELS, MIN_KEYFRAMES, MIN_KEYFRAMES_CLOSED } from './limits.js';

/**
 * @typedef {import('./types.js').Keyframe} Keyframe
 * @typedef {{ readonly positions: Float64Array[], readonly rotations: Float64Array[],
 *   positionData: Float64Array, rotationData: Float64Array, count: number, step: number,
 *   scheme: string, levels: number, closed: boolean }} Frames the dense frames of densify
 */

/**
 * The schemes, in the order the page lists them, with their labels, the subdivision rule
 * and what it averages (φ as in the assignment, the entries of R, or relative rotations).
 */
export const SCHEMES = Object.freeze([
  { id: 'linear', label: 'Linear', rule: 'linear', averages: 'phi' },
  { id: 'four-point', label: '4-point', rule: 'four-point', averages: 'phi' },
  { id: 'direct-r', label: 'Direct R', rule: 'four-point', averages: 'entries' },
  { id: 'slerp', label: 'SLERP', rule: 'linear', averages: 'relative' },
  { id: 'log-exp', label: 'Log-exp 4-point', rule: 'four-point', averages: 'relative' },
  { id: 'six-point', label: '6-point', rule: 'six-point', averages: 'phi' },
  { id: 'log-exp-6', label: 'Log-exp 6-point', rule: 'six-point', averages: 'relative' },
  { id: 'b-spline', label: 'B-spline', rule: 'b-spline', averages: 'relative' },
]);

/** The rules of SCHEMES, with their labels and what kind of rule they are. */
export const SCHEME_RULES = Object.freeze([
  { id: 'linear', label: 'Linear (C⁰)' },
  { id: 'four-point', label: '4-point (C¹)' },
  { id: 'six-point', label: '6-point (C²)' },
  { id: 'b-spline', label: 'B-spline (C², approximating)' },
]);

/** What the rules of SCHEMES average, with labels. */
export const SCHEME_AVERAGES = Object.freeze([
  { id: 'phi', label: 'φ' },
  { id: 'entries', label: 'entries of R' },
  { id: 'relative', label: 'relative rotations' },
]);

/** The schemes whose paths pass through the keyframes (all but the approximating B-spline). */
export const INTERPOLATING = Object.freeze(
  SCHEMES.map((s) => s.id).filter((id) => id !== 'b-spline'),
);

const SCHEME_IDS = SCHEMES.map((s) => s.id);

/** The most subdivision levels and keyframes densify accepts (reasons in limits.js). */
export { MAX_KEYFRAMES, MAX_LEVELS };

/**
 * Returns the number of frames `levels` steps make of n keyframes.
 * @param {number} n
 * @param {number} levels
 * @param {boolean} [closed]
 * @returns {number}
 */
export function frameCount(n, levels, closed = false) {
  return closed ? n * 2 ** levels : (n - 1) * 2 ** levels + 1;
}

/**
 * Throws a clear Error unless `keyframes` is a valid list; returns it.
 * @param {*} keyframes any value
 * @param {{ closed?: boolean }} [options]
 * @returns {Keyframe[]}
 */
export function validateKeyframes(keyframes, { closed = false } = {}) {
  if (!Array.isArray(keyframes)) throw new TypeError('keyframes must be an array');
  const least = closed ? MIN_KEYFRAMES_CLOSED : MIN_KEYFRAMES;
  if (keyframes.length < least) {
    throw new InputError(
      `at least ${least} keyframes are needed${closed ? ' for a closed path' : ''}, got ${keyframes.length}`,
    );
  }
  if (keyframes.length > MAX_KEYFRAMES) {
    throw new InputError(`at most ${MAX_KEYFRAMES} keyframes are allowed, got ${keyframes.length}`);
  }
  keyframes.forEach((k, i) => {
    if (k == null || typeof k !== 'object')
      throw new TypeError(`keyframe ${i + 1} is not an object`);
    assertVector3(k.position, `keyframe ${i + 1}: position`);
    assertRotation(k.rotation, `keyframe ${i + 1}: rotation`);
  });
  return keyframes;
}

/**
 * Throws a clear RangeError unless `levels` is an integer in [0, MAX_LEVELS].
 * @param {*} levels any value
 * @returns {number}
 */
export function validateLevels(levels) {
  if (!Number.isInteger(levels) || levels < 0 || levels > MAX_LEVELS) {
    throw new InputError(`levels must be a whole number from 0 to ${MAX_LEVELS}, got ${levels}`);
  }
  return levels;
}

/**
 * Throws a clear RangeError unless `scheme` is one of SCHEMES' ids.
 * @param {*} scheme any value
 * @returns {string}
 */
export function validateScheme(scheme) {
  if (!SCHEME_IDS.includes(scheme)) {
    throw new InputError(`unknown scheme "${scheme}"; expected one of ${SCHEME_IDS.join(', ')}`);
  }
  return scheme;
}

/**
 * Returns the dense frames of `keyframes` ([{ position: [x, y, z], rotation: R }]):
 * { positions, rotations, positionData, rotationData, count, step, scheme, levels, closed },
 * with (n − 1)·2^levels + 1 frames (n·2^levels when closed); `step` is the parameter step
 * between frames in keyframe units. Throws a clear Error for bad input.
 * @param {Keyframe[]} keyframes
 * @param {{ scheme?: string, levels?: number, tension?: number, closed?: boolean }} [options]
 *   scheme and levels are required (checked here)
 * @returns {Frames}
 */
export function densify(keyframes, { scheme, levels, tension, closed = false } = {}) {
  validateScheme(scheme);
  validateLevels(levels);
  validateKeyframes(keyframes, { closed });
  const w = validateTension(tension);
  const positionWeight = scheme === 'linear' || scheme === 'slerp' ? 0 : w;
  const rotationWeight = scheme === 'linear' ? 0 : w;

  const n0 = keyframes.length;
  const keyPos = new Float64Array(n0 * 3);
  const keyRot = new Float64Array(n0 * 9);
  keyframes.forEach((k, i) => {
    keyPos.set(k.position, i * 3);
    keyRot.set(k.rotation, i * 9);
  });
  const n = frameCount(n0, levels, closed);
  const pos = densifyPositions(keyPos, n0, scheme, positionWeight, levels, closed);
  const rot = densifyRotations(keyRot, n0, scheme, rotationWeight, levels, closed);

  // The per-frame views are made on first use: the sketch reads the flat data directly.
  let positions, rotations;
  return {
    get positions() {
      return (positions ??= views(pos, 3, n));
    },
    get rotations() {
      return (rotations ??= views(rot, 9, n));
    },
    positionData: pos,
    rotationData: rot,
    count: n,
    step: 1 / 2 ** levels,
    scheme,
    levels,
    closed,
  };
}

function views(data, dim, n) {
  const list = new Array(n);
  for (let i = 0; i < n; i++) list[i] = data.subarray(i * dim, (i + 1) * dim);
  return list;
}

/**
 * Scratch buffers, grown as needed and reused across levels and calls: densify allocates
 * only its two outputs (and small arrays near open ends of the wide rules).
 */
const scratch = { a: new Float64Array(0), b: new Float64Array(0), c: new Float64Array(0) };

function grown(name, length) {
  if (scratch[name].length < length) scratch[name] = new Float64Array(length);
  return scratch[name];
}

/** The position steps of the schemes whose rule is not the 4-point family's. */
const POSITION_STEP = {
  'six-point': (src, n, dim, _w, closed, out) => sixPointFlat(src, n, dim, closed, out),
  'log-exp-6': (src, n, dim, _w, closed, out) => sixPointFlat(src, n, dim, closed, out),
  'b-spline': (src, n, dim, _w, closed, out) => bSplineFlat(src, n, dim, closed, out),
};

/**
 * Runs `levels` steps of `step(src, n, dim, w, closed, out)` on n0 values of `dim` numbers,
 * between two scratch buffers, the last level into a new array, which it returns.
 */
function levelsOf(step, values, n0, dim, w, levels, closed, names = ['a', 'b']) {
  const total = frameCount(n0, levels, closed);
  let src = values;
  let n = n0;
  for (let level = 0; level < levels; level++) {
    const count = subdividedCount(n, closed);
    const out = level === levels - 1 ? new Float64Array(total * dim) : grown(names[level % 2], count * dim); // prettier-ignore
    step(src, n, dim, w, closed, out);
    src = out;
    n = count;
  }
  return levels === 0 ? values : src;
}

function densifyPositions(keyPos, n0, scheme, w, levels, closed) {
  return levelsOf(POSITION_STEP[scheme] ?? subdivideFlat, keyPos, n0, 3, w, levels, closed);
}

function densifyRotations(keyRot, n0, scheme, w, levels, closed) {
  if (levels === 0) return keyRot;
  if (scheme === 'direct-r') return levelsOf(subdivideFlat, keyRot, n0, 9, w, levels, closed);
  const rot = PHI_RULE[scheme]
    ? phiLevels(keyRot, n0, PHI_RULE[scheme], w, levels, closed)
    : quaternionLevels(keyRot, n0, QUATERNION_STEP[scheme], w, levels, closed);
  // The keyframes stay exactly (the B-spline keeps only its open ends): their matrices are
  // copied rather than rebuilt from φ or q, which would change them by rounding.
  const stride = 2 ** levels;
  for (let i = 0; i < n0; i++) {
    if (scheme === 'b-spline' && (closed || (i > 0 && i < n0 - 1))) continue;
    for (let k = 0; k < 9; k++) rot[i * stride * 9 + k] = keyRot[i * 9 + k];
  }
  return rot;
}

/** The rules on φ of the φ-schemes, as steps on n vectors of 3 numbers. */
const PHI_RULE = {
  linear: subdivideFlat,
  'four-point': subdivideFlat,
  'six-point': POSITION_STEP['six-point'],
};

/**
 * Below this |φ| a frame's φ is its own principal logarithm: log(exp(φ)) = φ to rounding,
 * far from the half turn where RToPhi would wrap it or flip its sign.
 */
const PRINCIPAL_PHI = Math.PI - 1e-6;

/**
 * The seed's method, R → φ, the rule on φ, φ → R for the new frames at every level, done
 * without the matrices in between: each frame keeps the φ it was made from (C, the
 * keyframes' RToPhi), and a level's rule reads the principal φ of every frame, log(exp(C)),
 * which is C itself below PRINCIPAL_PHI; only frames near or past a half turn go through the
 * matrix, as before. The matrices are built once at the end, R = exp(C), the same matrices
 * as each level's φ → R gave.
 */
function phiLevels(keyRot, n0, rule, w, levels, closed) {
  const total = frameCount(n0, levels, closed);
  let made = grown('a', total * 3);
  let next = grown('b', total * 3);
  const principal = grown('c', total * 3);
  for (let i = 0; i < n0; i++) RToPhiUnchecked(keyRot, made, i * 9, i * 3);
  let n = n0;
  for (let level = 0; level < levels; level++) {
    const stride = 2 ** level;
    for (let i = 0; i < n; i++) {
      const o = i * 3;
      const x = made[o], y = made[o + 1], z = made[o + 2]; // prettier-ignore
      if (x * x + y * y + z * z < PRINCIPAL_PHI * PRINCIPAL_PHI || i % stride === 0) {
        // Keyframes hold RToPhi of their matrix already.
        principal[o] = x;
        principal[o + 1] = y;
        principal[o + 2] = z;
      } else {
        phiToRUnchecked(x, y, z, rotScratch);
        RToPhiUnchecked(rotScratch, principal, 0, o);
      }
    }
    rule(principal, n, 3, w, closed, next);
    for (let i = 0; i < n; i++) {
      next[6 * i] = made[3 * i];
      next[6 * i + 1] = made[3 * i + 1];
      next[6 * i + 2] = made[3 * i + 2];
    }
    [made, next] = [next, made];
    n = subdividedCount(n, closed);
  }
  const rot = new Float64Array(total * 9);
  for (let k = 0; k < total; k++) {
    phiToRUnchecked(made[3 * k], made[3 * k + 1], made[3 * k + 2], rot, k * 9);
  }
  return rot;
}

const rotScratch = new Float64Array(9);

/** The rotation rules' steps on unit quaternions (rules.js). */
const QUATERNION_STEP = {
  slerp: (Q, _A, n, _w, closed, out) => slerpQuaternionStep(Q, n, closed, out),
  'log-exp': (Q, A, n, w, closed, out) =>
    relativeQuaternionStep(Q, A, n, closed, fourPointWeights(w), -1, 'clamp', out),
  'log-exp-6': (Q, A, n, _w, closed, out) =>
    relativeQuaternionStep(Q, A, n, closed, SIX_POINT_WEIGHTS, -2, 'reflect', out),
  'b-spline': (Q, A, n, _w, closed, out) => bSplineQuaternionStep(Q, A, n, closed, out),
};

/**
 * The relative-rotation schemes on unit quaternions from level to level (quaternion.js):
 * the keyframes' quaternions (Shepperd's method, rotation.js), `levels` steps, and the
 * matrices once at the end.
 */
function quaternionLevels(keyRot, n0, step, w, levels, closed) {
  const total = frameCount(n0, levels, closed);
  let Q = grown('a', total * 4);
  let next = grown('b', total * 4);
  const A = grown('c', total * 4);
  for (let i = 0; i < n0; i++) {
    scaledQuaternionOfR(keyRot, rotScratch, i * 9);
    for (let c = 0; c < 4; c++) Q[i * 4 + c] = rotScratch[c];
    quatNormalize(Q, i * 4);
  }
  let n = n0;
  for (let level = 0; level < levels; level++) {
    adjacentQuaternions(Q, n, closed, A);
    step(Q, A, n, w, closed, next);
    [Q, next] = [next, Q];
    n = subdividedCount(n, closed);
  }
  const rot = new Float64Array(total * 9);
  for (let k = 0; k < total; k++) quatToR(Q, k * 4, rot, k * 9);
  return rot;
}
