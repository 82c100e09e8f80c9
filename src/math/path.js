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
 * The keyframes stay exactly at indices k·2^levels (but for the B-spline's inner ones). Frames are returned as views into two
 * flat Float64Arrays (`positionData`, 3 numbers a frame; `rotationData`, 9 a frame).
 */
import { InputError } from './errors.js';
import {
  assertRotation,
  assertVector3,
  phiToRUnchecked,
  quaternionToPhiUnchecked,
  RToPhiUnchecked,
  scaledQuaternionOfR,
} from './rotation.js';
import {
  bSplineFlat,
  bSplineRotationStep,
  fourPointWeights,
  relativeRotationStep,
  SIX_POINT_WEIGHTS,
  sixPointFlat,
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

  let n = keyframes.length;
  let pos = new Float64Array(n * 3);
  let rot = new Float64Array(n * 9);
  keyframes.forEach((k, i) => {
    pos.set(k.position, i * 3);
    rot.set(k.rotation, i * 9);
  });

  for (let level = 0; level < levels; level++) {
    const count = subdividedCount(n, closed);
    const nextPos = (POSITION_STEP[scheme] ?? subdivideFlat)(
      pos,
      n,
      3,
      positionWeight,
      closed,
      new Float64Array(count * 3),
    );
    const nextRot = new Float64Array(count * 9);
    ORIENTATION_STEP[scheme](rot, n, rotationWeight, closed, nextRot);
    pos = nextPos;
    rot = nextRot;
    n = count;
  }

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

/** Copies the n input rotations to the even slots of out (a plain loop: no subarray views). */
function copyEven(rot, n, out) {
  for (let i = 0; i < n; i++) {
    const a = i * 9;
    const b = 2 * a;
    for (let k = 0; k < 9; k++) out[b + k] = rot[a + k];
  }
}

/** The position steps of the schemes whose rule is not the 4-point family's. */
const POSITION_STEP = {
  'six-point': (src, n, dim, _w, closed, out) => sixPointFlat(src, n, dim, closed, out),
  'log-exp-6': (src, n, dim, _w, closed, out) => sixPointFlat(src, n, dim, closed, out),
  'b-spline': (src, n, dim, _w, closed, out) => bSplineFlat(src, n, dim, closed, out),
};

/** Scratch φ of one level (before and after the rule), reused across levels and calls. */
let phiScratch = new Float64Array(0);
let densePhiScratch = new Float64Array(0);

/** Subdivision on phi: R -> phi, the rule, phi -> R for the new frames (the seed's method). */
function phiSubdivision(rot, n, w, closed, out, step = subdivideFlat) {
  const count = subdividedCount(n, closed);
  if (phiScratch.length < n * 3) phiScratch = new Float64Array(n * 3);
  if (densePhiScratch.length < count * 3) densePhiScratch = new Float64Array(count * 3);
  const phi = phiScratch;
  for (let i = 0; i < n; i++) RToPhiUnchecked(rot, phi, i * 9, i * 3);
  const dense = step(phi, n, 3, w, closed, densePhiScratch);
  copyEven(rot, n, out);
  for (let k = 1; k < count; k += 2) {
    phiToRUnchecked(dense[k * 3], dense[k * 3 + 1], dense[k * 3 + 2], out, k * 9);
  }
}

const rel = new Float64Array(9);
const scratchQ = new Float64Array(4);
const E = new Float64Array(9);

/** Writes R_iᵀ R_j of the rotations at offsets a = 9i and b = 9j of `rot` into `out`. */
function relativeRotation(rot, a, b, out) {
  for (let col = 0; col < 3; col++) {
    const bx = rot[b + col * 3], by = rot[b + col * 3 + 1], bz = rot[b + col * 3 + 2]; // prettier-ignore
    for (let row = 0; row < 3; row++) {
      out[col * 3 + row] =
        rot[a + row * 3] * bx + rot[a + row * 3 + 1] * by + rot[a + row * 3 + 2] * bz;
    }
  }
  return out;
}

/** Writes R_i · exp([x, y, z]x) into out at frame k, R_i the rotation at frame i of rot. */
function turnBy(rot, i, x, y, z, out, k) {
  phiToRUnchecked(x, y, z, E);
  const a = i * 9;
  const o = k * 9;
  for (let col = 0; col < 3; col++) {
    const ex = E[col * 3], ey = E[col * 3 + 1], ez = E[col * 3 + 2]; // prettier-ignore
    for (let row = 0; row < 3; row++) {
      out[o + col * 3 + row] = rot[a + row] * ex + rot[a + 3 + row] * ey + rot[a + 6 + row] * ez;
    }
  }
}

/**
 * The adjacent relative rotations of one level: for each interval i (n − 1 open, n closed)
 * the scaled quaternion q_i of R_iᵀ R_{i+1} (w ≥ 0, 4 numbers from i·4) and its principal
 * logarithm L_i (3 numbers from i·3). Grown as needed, reused across calls.
 */
let adjacentQ = new Float64Array(0);
let adjacentL = new Float64Array(0);

function adjacentLogs(rot, n, closed) {
  const m = closed ? n : n - 1;
  if (adjacentQ.length < m * 4) {
    adjacentQ = new Float64Array(m * 4);
    adjacentL = new Float64Array(m * 3);
  }
  for (let i = 0; i < m; i++) {
    relativeRotation(rot, i * 9, ((i + 1) % n) * 9, rel);
    scaledQuaternionOfR(rel, scratchQ);
    adjacentQ.set(scratchQ, i * 4);
    quaternionToPhiUnchecked(scratchQ[0], scratchQ[1], scratchQ[2], scratchQ[3], adjacentL, i * 3);
  }
  return m;
}

const ORIENTATION_STEP = {
  linear: phiSubdivision,
  'four-point': phiSubdivision,
  'six-point': (rot, n, w, closed, out) =>
    phiSubdivision(rot, n, w, closed, out, POSITION_STEP['six-point']),
  'log-exp-6': (rot, n, _w, closed, out) =>
    relativeRotationStep(rot, n, closed, SIX_POINT_WEIGHTS, -2, 'reflect', out),
  'b-spline': (rot, n, _w, closed, out) => bSplineRotationStep(rot, n, closed, out),
  'direct-r': (rot, n, w, closed, out) => subdivideFlat(rot, n, 9, w, closed, out),
  slerp: (rot, n, _w, closed, out) => {
    copyEven(rot, n, out);
    const m = adjacentLogs(rot, n, closed);
    const L = adjacentL;
    for (let i = 0; i < m; i++) {
      turnBy(rot, i, 0.5 * L[i * 3], 0.5 * L[i * 3 + 1], 0.5 * L[i * 3 + 2], out, 2 * i + 1);
    }
  },
  'log-exp': (rot, n, w, closed, out) =>
    relativeRotationStep(rot, n, closed, fourPointWeights(w), -1, 'clamp', out),
};
