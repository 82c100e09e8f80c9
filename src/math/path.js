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
 *   log-exp     eq. 3 / R_i exp(Σ_j w_j log(R_iᵀ R_j)) over the 4-point neighbours j with the
 *               4-point weights w_j. Always a rotation; unchanged by turning every keyframe by
 *               the same G on either side (log(R_iᵀ R_j) does not see a left G, and conjugates
 *               by a right G); and exact for uniform rotation about a fixed axis.
 *
 * The keyframes stay exactly at indices k·2^levels. Frames are returned as views into two
 * flat Float64Arrays (`positionData`, 3 numbers a frame; `rotationData`, 9 a frame).
 */
import { assertRotation, assertVector3, phiToRUnchecked, RToPhiUnchecked } from './rotation.js';
import { FOUR_POINT_TENSION, subdividedCount, subdivideFlat } from './subdivision.js';

/** The schemes, in the order the page lists them, with their labels. */
export const SCHEMES = Object.freeze([
  { id: 'linear', label: 'Linear' },
  { id: 'four-point', label: '4-point' },
  { id: 'direct-r', label: 'Direct R' },
  { id: 'slerp', label: 'SLERP' },
  { id: 'log-exp', label: 'Log-exp 4-point' },
]);

const SCHEME_IDS = SCHEMES.map((s) => s.id);

/** The most subdivision levels densify accepts (20 keyframes × 8 levels = 4,865 frames). */
export const MAX_LEVELS = 8;

/** The most keyframes densify accepts. */
export const MAX_KEYFRAMES = 100;

/** Returns the number of frames `levels` steps make of n keyframes. */
export function frameCount(n, levels, closed = false) {
  return closed ? n * 2 ** levels : (n - 1) * 2 ** levels + 1;
}

/** Throws a clear Error unless `keyframes` is a valid list; returns it. */
export function validateKeyframes(keyframes, { closed = false } = {}) {
  if (!Array.isArray(keyframes)) throw new TypeError('keyframes must be an array');
  const least = closed ? 3 : 2;
  if (keyframes.length < least) {
    throw new RangeError(
      `at least ${least} keyframes are needed${closed ? ' for a closed path' : ''}, got ${keyframes.length}`,
    );
  }
  if (keyframes.length > MAX_KEYFRAMES) {
    throw new RangeError(`at most ${MAX_KEYFRAMES} keyframes are allowed, got ${keyframes.length}`);
  }
  keyframes.forEach((k, i) => {
    if (k == null || typeof k !== 'object')
      throw new TypeError(`keyframe ${i + 1} is not an object`);
    assertVector3(k.position, `keyframe ${i + 1}: position`);
    assertRotation(k.rotation, `keyframe ${i + 1}: rotation`);
  });
  return keyframes;
}

/** Throws a clear RangeError unless `levels` is an integer in [0, MAX_LEVELS]. */
export function validateLevels(levels) {
  if (!Number.isInteger(levels) || levels < 0 || levels > MAX_LEVELS) {
    throw new RangeError(`levels must be a whole number from 0 to ${MAX_LEVELS}, got ${levels}`);
  }
  return levels;
}

/** Throws a clear RangeError unless `scheme` is one of SCHEMES' ids. */
export function validateScheme(scheme) {
  if (!SCHEME_IDS.includes(scheme)) {
    throw new RangeError(`unknown scheme "${scheme}"; expected one of ${SCHEME_IDS.join(', ')}`);
  }
  return scheme;
}

/**
 * Returns the dense frames of `keyframes` ([{ position: [x, y, z], rotation: R }]):
 * { positions, rotations, positionData, rotationData, count, step, scheme, levels, closed },
 * with (n − 1)·2^levels + 1 frames (n·2^levels when closed); `step` is the parameter step
 * between frames in keyframe units. Throws a clear Error for bad input.
 */
export function densify(keyframes, { scheme, levels, tension, closed = false } = {}) {
  validateScheme(scheme);
  validateLevels(levels);
  validateKeyframes(keyframes, { closed });
  const w = tension ?? FOUR_POINT_TENSION;
  if (typeof w !== 'number' || !Number.isFinite(w)) {
    throw new RangeError(`tension must be a finite number, got ${w}`);
  }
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
    const nextPos = subdivideFlat(pos, n, 3, positionWeight, closed, new Float64Array(count * 3));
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

/** Scratch φ of one level (before and after the rule), reused across levels and calls. */
let phiScratch = new Float64Array(0);
let densePhiScratch = new Float64Array(0);

/** Subdivision on phi: R -> phi, the rule, phi -> R for the new frames (the seed's method). */
function phiSubdivision(rot, n, w, closed, out) {
  const count = subdividedCount(n, closed);
  if (phiScratch.length < n * 3) phiScratch = new Float64Array(n * 3);
  if (densePhiScratch.length < count * 3) densePhiScratch = new Float64Array(count * 3);
  const phi = phiScratch;
  for (let i = 0; i < n; i++) RToPhiUnchecked(rot, phi, i * 9, i * 3);
  const dense = subdivideFlat(phi, n, 3, w, closed, densePhiScratch);
  copyEven(rot, n, out);
  for (let k = 1; k < count; k += 2) {
    phiToRUnchecked(dense[k * 3], dense[k * 3 + 1], dense[k * 3 + 2], out, k * 9);
  }
}

const rel = new Float64Array(9);
const relPhi = new Float64Array(3);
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

/** Writes R_i · exp(Σ_j c_j log(R_iᵀ R_j)) for the neighbours j and weights c into out at k. */
function geodesicCombination(rot, i, neighbours, weights, out, k) {
  let x = 0, y = 0, z = 0; // prettier-ignore
  for (let m = 0; m < neighbours.length; m++) {
    const j = neighbours[m];
    if (j === i || weights[m] === 0) continue;
    RToPhiUnchecked(relativeRotation(rot, i * 9, j * 9, rel), relPhi);
    x += weights[m] * relPhi[0];
    y += weights[m] * relPhi[1];
    z += weights[m] * relPhi[2];
  }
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

function neighbourIndices(i, n, closed) {
  if (closed) return [(i + n - 1) % n, i, (i + 1) % n, (i + 2) % n];
  return [i > 0 ? i - 1 : 0, i, i + 1, i + 2 < n ? i + 2 : n - 1];
}

const ORIENTATION_STEP = {
  linear: phiSubdivision,
  'four-point': phiSubdivision,
  'direct-r': (rot, n, w, closed, out) => subdivideFlat(rot, n, 9, w, closed, out),
  slerp: (rot, n, _w, closed, out) => {
    copyEven(rot, n, out);
    const m = closed ? n : n - 1;
    for (let i = 0; i < m; i++) {
      geodesicCombination(rot, i, [(i + 1) % n], [0.5], out, 2 * i + 1);
    }
  },
  'log-exp': (rot, n, w, closed, out) => {
    copyEven(rot, n, out);
    const m = closed ? n : n - 1;
    const weights = [-w, 0.5 + w, 0.5 + w, -w];
    for (let i = 0; i < m; i++) {
      // At an open end a clamped neighbour repeats R_i (log 0) or R_{i+1} (its weights add).
      geodesicCombination(rot, i, neighbourIndices(i, n, closed), weights, out, 2 * i + 1);
    }
  },
};
