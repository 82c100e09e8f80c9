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
 *     and a keyframe turned by δ moves frames by about δ, not more (measured: by at most δ
 *     for turns of 0, 0, θ, θ about one axis with the last keyframe turned about another, θ
 *     up to 179.9°; by up to 1.006δ on a uniform turn of 179.9° with one keyframe turned
 *     across the axis; anchored at R_i, R_iᵀR_{i+2} came near a full turn and frames moved by
 *     up to 10δ at 179°);
 *   - uniform rotation about a fixed axis at any angle below π per interval is reproduced
 *     to rounding two keyframe intervals or more from a clamped open end (the end's bent
 *     frames are parents at the next level: the second interval is bent from level 2 on,
 *     0.16° at 40° per interval, though no stencil there reaches the end) and everywhere
 *     on a closed loop; log-exp-6 reproduces it everywhere but at exactly 144° per interval
 *     (rules.js);
 *   - at consecutive keyframes exactly π apart the shortest arc is not unique, for SLERP as
 *     for log-exp, and near π a small turn of a keyframe can flip it (diagnostics.js flags
 *     such intervals).
 * The φ-schemes (PHI_SCHEMES: linear, four-point, six-point) average φ itself and take the long way round wherever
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
import { InputError, MATH_MESSAGES } from './errors.js';
import { quatNormalize, quatToR } from './quaternion.js';
import { phiToRUnchecked, RToPhiUnchecked, scaledQuaternionOfR } from './rotation.js';
import { adjacentQuaternions } from './rules.js';
import { subdividedCount, validateTension } from './subdivision.js';
import { MAX_KEYFRAMES, MAX_LEVELS, MIN_KEYFRAMES, MIN_KEYFRAMES_CLOSED } from './limits.js';
import {
  AVERAGES,
  INTERPOLATING,
  PHI_SCHEMES,
  RELATIVE_SCHEMES,
  ruleOf,
  RULES,
  schemeLabel,
  schemeOf,
  SCHEMES,
  validateScheme,
} from './schemes.js';

/**
 * @typedef {import('./types.js').Keyframe} Keyframe
 * @typedef {import('./schemes.js').RuleId} RuleId
 * @typedef {{ phiToR: (phi: number[]) => ArrayLike<number>,
 *   RToPhi: (R: ArrayLike<number>) => ArrayLike<number>,
 *   phiToRAll?: (phis: number[][]) => ArrayLike<number>[],
 *   RToPhiAll?: (Rs: ArrayLike<number>[]) => ArrayLike<number>[] }} Conversions R ↔ φ for densify's
 *   `convert` (a student's, on the page's layout)
 * @typedef {{ readonly positions: Float64Array[], readonly rotations: Float64Array[],
 *   positionData: Float64Array, rotationData: Float64Array, count: number, step: number,
 *   scheme: string, levels: number, closed: boolean, changed: number[][] | null }} Frames the
 *   dense frames of densify (changed: the frame ranges a local update rewrote, see densifyUpdate)
 */

export { INTERPOLATING, PHI_SCHEMES, RELATIVE_SCHEMES, SCHEMES, schemeLabel };
/** The rules and what they average, as the controls' table lists them (schemes.js). */
export { AVERAGES as SCHEME_AVERAGES, RULES as SCHEME_RULES };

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
 * Throws an InputError unless a path of `count` keyframes (closed or not) is allowed: the one
 * check of the count, for densify and the state alike.
 * @param {number} count
 * @param {boolean} [closed]
 */
export function validateKeyframeCount(count, closed = false) {
  const least = closed ? MIN_KEYFRAMES_CLOSED : MIN_KEYFRAMES;
  if (count < least) throw new InputError(MATH_MESSAGES.tooFewKeyframes(least, count, closed));
  if (count > MAX_KEYFRAMES) {
    throw new InputError(MATH_MESSAGES.tooManyKeyframes(count, MAX_KEYFRAMES));
  }
}

/**
 * Throws an InputError unless `keyframes` is a list of an allowed length; returns it. The
 * keyframes themselves are not checked here: densify takes them as state/keyframes.js's
 * validateKeyframes returns them (finite positions, rotation matrices), the one check of a
 * keyframe, which calls this one for the list.
 * @param {unknown} keyframes any value
 * @param {{ closed?: boolean }} [options]
 * @returns {Keyframe[]}
 */
export function validateKeyframeList(keyframes, { closed = false } = {}) {
  if (!Array.isArray(keyframes)) throw new InputError(MATH_MESSAGES.keyframesNotList());
  validateKeyframeCount(keyframes.length, closed);
  return keyframes;
}

/**
 * Throws an InputError unless `levels` is an integer in [0, MAX_LEVELS]; returns it.
 * @param {unknown} levels any value
 * @returns {number}
 */
export function validateLevels(levels) {
  if (
    typeof levels !== 'number' ||
    !Number.isInteger(levels) ||
    levels < 0 ||
    levels > MAX_LEVELS
  ) {
    throw new InputError(MATH_MESSAGES.levels(MAX_LEVELS));
  }
  return levels;
}

/**
 * Returns the dense frames of `keyframes` ([{ position: [x, y, z], rotation: R }]):
 * { positions, rotations, positionData, rotationData, count, step, scheme, levels, closed },
 * with (n − 1)·2^levels + 1 frames (n·2^levels when closed); `step` is the parameter step
 * between frames in keyframe units. Throws a clear Error for bad input. With `keep`, the
 * frames also keep every level, so that densifyUpdate can recompute only what a change of one
 * keyframe reaches (the levels cost about as much memory again as the frames).
 *
 * With `convert` (a φ-scheme only, and not with `keep`), the rotations take the assignment's
 * steps literally with those conversions: at every level each frame's R → φ by
 * `convert.RToPhi`, the rule on φ, and φ → R of the new frames by `convert.phiToR` (or their
 * list forms `RToPhiAll(Rs)` and `phiToRAll(phis)` when given, one call a level). This is
 * how the self-check runs a student's functions (src/selfcheck/studentPath.js).
 * @param {Keyframe[]} keyframes
 * @param {{ scheme?: string, levels?: number, tension?: number, closed?: boolean,
 *   keep?: boolean, convert?: Conversions }} [options] scheme and levels are required
 * @returns {Frames}
 */
export function densify(keyframes, options = {}) {
  validateScheme(options.scheme);
  validateLevels(options.levels);
  validateKeyframeList(keyframes, { closed: options.closed });
  return densifyUnchecked(keyframes, options);
}

/**
 * densify without the checks of the scheme, the levels and the keyframe count, for the
 * self-check's single passes over the longer frame lists a student's subdivide returns
 * (src/selfcheck/subdivideReference.js). The tension is still checked.
 * @param {Keyframe[]} keyframes
 * @param {{ scheme?: string, levels?: number, tension?: number, closed?: boolean,
 *   keep?: boolean, convert?: Conversions }} options
 * @returns {Frames}
 */
export function densifyUnchecked(
  keyframes,
  { scheme, levels, tension, closed = false, keep = false, convert },
) {
  const w = validateTension(tension);
  const s = /** @type {import('./schemes.js').Scheme} */ (schemeOf(/** @type {string} */ (scheme)));
  if (convert && (s.averages !== 'phi' || keep)) {
    throw new InputError(`densify converts R and φ only for the φ-schemes, without keep`);
  }
  const n0 = keyframes.length;
  const path = createLevels(s.id, /** @type {number} */ (levels), closed, w, n0, keep, convert ?? null); // prettier-ignore
  keyframes.forEach((k, i) => path.setKeyframe(i, k));
  path.run(ALL, ALL);
  return framesOf(path, keep ? path : null);
}

/**
 * The frames of `keyframes` after a change of one keyframe from those of `previous` (made by
 * densify or densifyUpdate with `keep`, same scheme, levels, tension and closedness, and as
 * many keyframes): bit for bit the frames densify gives, with only the frames the changed
 * keyframe reaches recomputed, level by level. The result carries `changed`, the frame ranges
 * [from, to] (inclusive) that differ from `previous`, or null when all may. `previous` keeps
 * its own arrays but can no longer be updated. Returns null when no local update applies (the
 * settings differ, another count, more than one keyframe changed, or `previous` was not kept):
 * call densify then. Throws a clear Error for bad input and changes nothing.
 * @param {Frames} previous
 * @param {Keyframe[]} keyframes
 * @param {{ scheme?: string, levels?: number, tension?: number, closed?: boolean }} [options]
 * @returns {Frames | null}
 */
export function densifyUpdate(
  previous,
  keyframes,
  { scheme, levels, tension, closed = false } = {},
) {
  const path = kept.get(previous);
  if (!path || scheme !== path.scheme || levels !== path.levels || closed !== path.closed) return null; // prettier-ignore
  if (validateTension(tension) !== path.w || keyframes?.length !== path.n0) return null;
  validateKeyframeList(keyframes, { closed });
  let index = -1;
  for (let i = 0; i < path.n0; i++) {
    if (path.holdsPosition(i, keyframes[i]) && path.holdsRotation(i, keyframes[i])) continue;
    if (index >= 0) return null;
    index = i;
  }
  kept.delete(previous);
  if (index < 0) return framesOf(path, path, []);
  const moved = !path.holdsPosition(index, keyframes[index]);
  const turned = !path.holdsRotation(index, keyframes[index]);
  path.copyOutputs(moved, turned);
  path.setKeyframe(index, keyframes[index]);
  const at = { lo: index, hi: index };
  const changed = path.run(moved ? at : null, turned ? at : null);
  return framesOf(path, path, changed);
}

/**
 * @typedef {{ lo: number, hi: number }} Range frames lo … hi of a level (unwrapped when closed)
 * @typedef {Range | null} Reach a range, ALL, or null for none
 * @typedef {ReturnType<typeof createLevels>} Levels
 */

/** @type {WeakMap<Frames, Levels>} The kept levels of frames made with `keep` (the latest frames of each only). */
const kept = new WeakMap();

/** The level ranges "every frame". */
const ALL = Object.freeze({ lo: -Infinity, hi: Infinity });

/**
 * @param {Levels} path
 * @param {Levels | null} keep
 * @param {number[][] | null} [changed]
 * @returns {Frames}
 */
function framesOf(path, keep, changed = null) {
  const n = path.count;
  const pos = path.positionOutput();
  const rot = /** @type {Float64Array} */ (path.rotationOutput());
  // The per-frame views are made on first use: the sketch reads the flat data directly.
  /** @type {Float64Array[] | undefined} */
  let positions;
  /** @type {Float64Array[] | undefined} */
  let rotations;
  /** @type {Frames} */
  const frames = {
    get positions() {
      return (positions ??= views(pos, 3, n));
    },
    get rotations() {
      return (rotations ??= views(rot, 9, n));
    },
    positionData: pos,
    rotationData: rot,
    count: n,
    step: 1 / 2 ** path.levels,
    scheme: path.scheme,
    levels: path.levels,
    closed: path.closed,
    changed,
  };
  if (keep) kept.set(frames, keep);
  return frames;
}

/**
 * @param {Float64Array} data
 * @param {number} dim
 * @param {number} n
 * @returns {Float64Array[]}
 */
function views(data, dim, n) {
  const list = new Array(n);
  for (let i = 0; i < n; i++) list[i] = data.subarray(i * dim, (i + 1) * dim);
  return list;
}

/**
 * Scratch buffers, grown as needed and reused across levels and calls: densify without `keep`
 * allocates only its two outputs (and small arrays near open ends of the wide rules).
 */
const scratch = { a: new Float64Array(0), b: new Float64Array(0), c: new Float64Array(0) };

/**
 * @param {'a' | 'b' | 'c'} name
 * @param {number} length
 * @returns {Float64Array}
 */
function grown(name, length) {
  if (scratch[name].length < length) scratch[name] = new Float64Array(length);
  return scratch[name];
}

/**
 * Below this |φ| a frame's φ is its own principal logarithm: log(exp(φ)) = φ to rounding,
 * far from the half turn where RToPhi would wrap it or flip its sign.
 */
export const PRINCIPAL_PHI = Math.PI - 1e-6;

const rotScratch = new Float64Array(9);

/**
 * The levels of one densify: for each level, the positions and the rotations in the form the
 * scheme's rule works on, each level's made from the one before by `run`, for every frame or
 * only those a change reaches. How the rotations run:
 *   - direct-r: the nine entries, as the positions;
 *   - the φ-schemes: the seed's method, R → φ, the rule on φ, φ → R for the new frames at
 *     every level, done without the matrices in between: each frame keeps the φ it was made
 *     from (made; the keyframes' RToPhi), and a level's rule reads the principal φ of every
 *     frame, log(exp(made)), which is made itself below PRINCIPAL_PHI; only frames near or
 *     past a half turn go through the matrix. R = exp(made) at the end, the same matrices as
 *     each level's φ → R gave;
 *   - the relative-rotation schemes: unit quaternions (Shepperd's method for the keyframes,
 *     rotation.js) and the short arcs between them (adjacentQuaternions), the matrices once
 *     at the end.
 * The keyframes' matrices are copied into the output, never rebuilt from φ or q, which would
 * change them by rounding (the B-spline keeps only its open ends). Without `keep` the inner
 * levels live in shared scratch buffers and only the outputs are new.
 * @param {string} scheme
 * @param {number} levels
 * @param {boolean} closed
 * @param {number} w
 * @param {number} n0
 * @param {boolean} keep
 * @param {Conversions | null} convert
 */
function createLevels(scheme, levels, closed, w, n0, keep, convert) {
  const rule = ruleOf(scheme);
  const { reach } = rule;
  const counts = [n0];
  for (let level = 0; level < levels; level++) counts.push(subdividedCount(counts[level], closed));
  const count = counts[levels];
  const { averages } = /** @type {import('./schemes.js').Scheme} */ (schemeOf(scheme));
  const kind =
    averages === 'entries' ? 'entries' : averages === 'relative' ? 'quaternion' : convert ? 'converted' : 'phi'; // prettier-ignore
  // Level arrays: kept ones are allocated once; otherwise the inner levels alternate between
  // two scratch buffers and only the last (an output) is new.
  /** @type {(l: number, dim: number) => Float64Array} */
  const level = (l, dim) => {
    if (keep || l === 0 || l === levels) return new Float64Array(counts[l] * dim);
    return grown(l % 2 ? 'a' : 'b', counts[l] * dim);
  };
  // The matrices themselves ('entries', 'converted'), φ or unit quaternions.
  const matrices = kind === 'entries' || kind === 'converted';
  const rotDim = matrices ? 9 : kind === 'phi' ? 3 : 4;
  // Per level, the φ-schemes' principal φ and the relative-rotation schemes' short arcs.
  const auxDim = kind === 'quaternion' ? 4 : 3;
  const step = rule.vectorStep;
  let keyRot = new Float64Array(n0 * 9);
  /** @type {Float64Array | null} */
  let rotOut = null;
  const pos = [level(0, 3)];
  const rot = [level(0, rotDim)];
  /** @type {Float64Array[]} */
  const aux = [];

  /** The arrays of level l, made by the first run (the full one) and kept with `keep`. */
  /** @type {(list: Float64Array[], l: number, dim: number) => Float64Array} */
  const at = (list, l, dim) => (list[l] ??= level(l, dim));
  /** @type {(l: number) => Float64Array} */
  const auxAt = (l) =>
    (aux[l] ??= keep ? new Float64Array(counts[l] * auxDim) : grown('c', counts[l] * auxDim));

  /**
   * Runs the levels of one channel (`list`, `dim` numbers a frame) from the frames `range`
   * of level 0 that changed: `stepLevel(l, n, changed, parts, out)` makes the frames of level
   * l + 1 from frames `parts` ([lo, hi] ranges) of level l, whose frames `changed` changed.
   * Returns the changed frames of the last level.
   * @param {Float64Array[]} list
   * @param {number} dim
   * @param {Reach} range
   * @param {(l: number, n: number, changed: Reach, parts: number[][], out: Float64Array) => void} stepLevel
   * @returns {Reach}
   */
  function runLevels(list, dim, range, stepLevel) {
    let changed = range;
    for (let l = 0; l < levels; l++) {
      const n = counts[l];
      const made = spread(changed, n, closed, reach);
      stepLevel(l, n, changed, segments(made, n, closed), at(list, l + 1, dim));
      changed = doubled(made, changed, n, closed);
    }
    return changed;
  }

  /** @param {Reach} range */
  const runPositions = (range) =>
    runLevels(pos, 3, range, (l, n, _changed, parts, out) => {
      for (const [lo, hi] of parts) step(pos[l], n, 3, w, closed, out, lo, hi); // prettier-ignore
    });

  /** @param {Reach} range */
  const runEntries = (range) =>
    runLevels(rot, 9, range, (l, n, _changed, parts, out) => {
      for (const [lo, hi] of parts) step(rot[l], n, 9, w, closed, out, lo, hi); // prettier-ignore
    });

  /** @param {Reach} range */
  const runPhi = (range) =>
    runLevels(rot, 3, range, (l, n, changed, parts, next) => {
      const stride = 2 ** l;
      const made = rot[l];
      const principal = auxAt(l);
      for (const [lo, hi] of segments(keep ? changed : ALL, n, closed)) {
        for (let i = lo; i <= hi; i++) {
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
      }
      for (const [lo, hi] of parts) {
        step(principal, n, 3, w, closed, next, lo, hi);
        for (let i = lo; i <= hi; i++) {
          next[6 * i] = made[3 * i];
          next[6 * i + 1] = made[3 * i + 1];
          next[6 * i + 2] = made[3 * i + 2];
        }
      }
    });

  // The assignment's steps with given conversions: R → φ of every frame, the rule, φ → R of the
  // new frames; the frames already there keep their R.
  /** @param {Reach} range */
  const runConverted = (range) =>
    runLevels(rot, 9, range, (l, n, _changed, parts, next) => {
      const conversions = /** @type {Conversions} */ (convert);
      const Rs = Array.from({ length: n }, (_, i) => rot[l].subarray(i * 9, i * 9 + 9));
      const phis = conversions.RToPhiAll
        ? conversions.RToPhiAll(Rs)
        : Rs.map((R) => conversions.RToPhi(R));
      const principal = auxAt(l);
      phis.forEach((phi, i) => principal.set(phi, i * 3));
      const made = new Float64Array(subdividedCount(n, closed) * 3);
      for (const [lo, hi] of parts) step(principal, n, 3, w, closed, made, lo, hi);
      const inserted = [];
      for (let k = 1; k < made.length / 3; k += 2) inserted.push(Array.from(made.subarray(k * 3, k * 3 + 3))); // prettier-ignore
      const newRs = conversions.phiToRAll
        ? conversions.phiToRAll(inserted)
        : inserted.map((phi) => conversions.phiToR(phi));
      for (let i = 0; i < n; i++) next.set(Rs[i], 2 * i * 9);
      newRs.forEach((R, k) => next.set(R, (2 * k + 1) * 9));
    });

  /** @param {Reach} range */
  const runQuaternions = (range) =>
    runLevels(rot, 4, range, (l, n, changed, parts, next) => {
      const A = auxAt(l);
      // Interval j joins frames j and j + 1: those after a changed frame or ending at one.
      const c = /** @type {Range} */ (changed);
      const intervals = c === ALL ? ALL : { lo: c.lo - 1, hi: c.hi };
      for (const [lo, hi] of segments(keep ? intervals : ALL, n, closed)) {
        adjacentQuaternions(rot[l], n, closed, A, lo, hi);
      }
      for (const [lo, hi] of parts) {
        rule.quaternionStep(rot[l], A, n, w, closed, next, lo, hi);
      }
    });

  /**
   * Writes the output matrices of the frames in `range` (last level) from the rule's values.
   * @param {Reach} range
   */
  function finishRotations(range) {
    const values = rot[levels];
    const out = (rotOut ??= new Float64Array(count * 9));
    for (const [lo, hi] of segments(range, count, closed)) {
      if (kind === 'phi') {
        for (let k = lo; k <= hi; k++) {
          phiToRUnchecked(values[3 * k], values[3 * k + 1], values[3 * k + 2], out, k * 9);
        }
      } else {
        for (let k = lo; k <= hi; k++) quatToR(values, k * 4, out, k * 9);
      }
    }
    copyKeyframeMatrices(range);
  }

  /** @param {Reach} range */
  function copyKeyframeMatrices(range) {
    const stride = 2 ** levels;
    const out = /** @type {Float64Array} */ (matrices ? rot[levels] : rotOut);
    for (let i = 0; i < n0; i++) {
      if (!rule.interpolating && (closed || (i > 0 && i < n0 - 1))) continue;
      if (!inRange(range, i * stride, count, closed)) continue;
      for (let k = 0; k < 9; k++) out[i * stride * 9 + k] = keyRot[i * 9 + k];
    }
  }

  /**
   * Whether every number of `values` is the one held at data[o …] (−0 is not 0).
   * @param {Float64Array} data
   * @param {number} o
   * @param {ArrayLike<number>} values
   * @param {number} length
   */
  function holds(data, o, values, length) {
    for (let d = 0; d < length; d++) if (!Object.is(data[o + d], values[d])) return false;
    return true;
  }

  return {
    scheme,
    levels,
    closed,
    w,
    n0,
    count,
    /**
     * Puts keyframe i in level 0: its position, its matrix and the rule's values of it.
     * @param {number} i
     * @param {Keyframe} k
     */
    setKeyframe(i, k) {
      pos[0].set(k.position, i * 3);
      keyRot.set(k.rotation, i * 9);
      if (matrices) rot[0].set(k.rotation, i * 9);
      else if (kind === 'phi') RToPhiUnchecked(keyRot, rot[0], i * 9, i * 3);
      else {
        scaledQuaternionOfR(keyRot, rotScratch, i * 9);
        for (let c = 0; c < 4; c++) rot[0][i * 4 + c] = rotScratch[c];
        quatNormalize(rot[0], i * 4);
      }
    },
    /** @type {(i: number, k: Keyframe) => boolean} */
    holdsPosition: (i, k) => holds(pos[0], i * 3, k.position, 3),
    /** @type {(i: number, k: Keyframe) => boolean} */
    holdsRotation: (i, k) => holds(keyRot, i * 9, k.rotation, 9),
    /**
     * Recomputes the levels from the keyframes whose position changed (`moved`, a range of
     * keyframes, ALL or null) and whose rotation changed (`turned`); returns the changed
     * frame ranges [[from, to], …] of the output.
     * @param {Reach} moved
     * @param {Reach} turned
     * @returns {number[][]}
     */
    run(moved, turned) {
      const changedPositions = moved && levels > 0 ? runPositions(moved) : moved;
      let changedRotations = turned;
      if (turned && levels > 0) {
        if (matrices) {
          changedRotations = kind === 'entries' ? runEntries(turned) : runConverted(turned);
          copyKeyframeMatrices(changedRotations);
        } else {
          changedRotations = kind === 'phi' ? runPhi(turned) : runQuaternions(turned);
          finishRotations(changedRotations);
        }
      }
      return joinRanges([
        ...segments(changedPositions, count, closed),
        ...segments(changedRotations, count, closed),
      ]);
    },
    /**
     * Gives the outputs about to change new arrays (copies), so that the frames made before
     * keep theirs: the positions when `moved`, the rotations when `turned` (an output that
     * does not change is shared with them, and nothing writes it).
     * @param {boolean} moved
     * @param {boolean} turned
     */
    copyOutputs(moved, turned) {
      if (moved || levels === 0) pos[levels] = pos[levels].slice();
      if (levels === 0) {
        keyRot = keyRot.slice();
        rot[0] = rot[0].slice();
      } else if (!turned) return;
      else if (matrices) rot[levels] = rot[levels].slice();
      else rotOut = /** @type {Float64Array} */ (rotOut).slice();
    },
    positionOutput: () => pos[levels],
    /** The output matrices: direct-r's entries, the keyframes' own at level 0, or rotOut. */
    rotationOutput: () => (levels === 0 ? keyRot : matrices ? rot[levels] : rotOut),
  };
}

/**
 * The frames i whose made frames (2i and 2i + 1 of the next level) can change when the frames
 * in `range` of a level of n change, for a rule of reach r (its `reach`, schemes.js); ALL,
 * or a range in unwrapped indices (taken mod n when closed), clamped to the level when open.
 * @param {Reach} range
 * @param {number} n
 * @param {boolean} closed
 * @param {number} reach
 * @returns {Reach}
 */
function spread(range, n, closed, reach) {
  if (range === null || range === ALL) return range;
  const lo = range.lo - 1 - reach;
  const hi = range.hi + reach;
  if (closed) return hi - lo + 1 >= n ? ALL : { lo, hi };
  return { lo: Math.max(0, lo), hi: Math.min(n - 1, hi) };
}

/**
 * The frames of the next level that can change when the frames `changed` of a level of n
 * changed and the frames `spread` of it (spread(changed)) are made again: the odd frames
 * between them, and the even ones (copies) from `changed` (the B-spline moves its even frames
 * too, but never beyond the odd ones around them).
 * @param {Reach} spread
 * @param {Reach} changed
 * @param {number} n
 * @param {boolean} closed
 * @returns {Reach}
 */
function doubled(spread, changed, n, closed) {
  if (spread === null || spread === ALL || changed === null) return spread;
  const lo = spread.lo < changed.lo ? 2 * spread.lo + 1 : 2 * changed.lo;
  const hi = 2 * spread.hi + 1;
  const next = subdividedCount(n, closed);
  if (closed) return hi - lo + 1 >= next ? ALL : { lo, hi };
  return { lo, hi: Math.min(next - 1, hi) };
}

/**
 * A range of a level of n as plain index ranges [lo, hi] within 0 … n − 1 (none for null).
 * @param {Reach} range
 * @param {number} n
 * @param {boolean} closed
 * @returns {number[][]}
 */
function segments(range, n, closed) {
  if (range === null) return [];
  if (range === ALL) return [[0, n - 1]];
  if (!closed) return range.lo <= range.hi ? [[range.lo, range.hi]] : [];
  const shift = Math.floor(range.lo / n) * n;
  const lo = range.lo - shift;
  const hi = range.hi - shift;
  return hi < n
    ? [[lo, hi]]
    : [
        [lo, n - 1],
        [0, hi - n],
      ];
}

/**
 * The ranges [lo, hi] of `parts`, sorted, with those that overlap or touch joined.
 * @param {number[][]} parts
 * @returns {number[][]}
 */
export function joinRanges(parts) {
  const sorted = parts.slice().sort((a, b) => a[0] - b[0]);
  const out = [];
  for (const [lo, hi] of sorted) {
    const last = out[out.length - 1];
    if (last && lo <= last[1] + 1) last[1] = Math.max(last[1], hi);
    else out.push([lo, hi]);
  }
  return out;
}

/**
 * Whether frame k of a level of n is in `range`.
 * @param {Reach} range
 * @param {number} k
 * @param {number} n
 * @param {boolean} closed
 * @returns {boolean}
 */
function inRange(range, k, n, closed) {
  return segments(range, n, closed).some(([lo, hi]) => k >= lo && k <= hi);
}
