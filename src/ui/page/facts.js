// The figures the write-up quotes in its text, each computed by the page's math when the
// write-up is built (never typed in). Pure functions: no DOM, so the tests run in Node.
import { subdividePhiKept, nearerOfTwo, nearestBranch, unwrapPhi } from '../../math/branches.js';
import { diagnose, keyframeDetours } from '../../math/diagnostics.js';
import { angularVelocities, turningAngles } from '../../math/geodesic.js';
import { densify } from '../../math/path.js';
import {
  angleBetween,
  continuedRelativeLog,
  det,
  multiply,
  nearestRotation,
  phiToR,
  quaternionToPhiUnchecked,
  RToPhi,
  transpose,
} from '../../math/rotation.js';
import { FOUR_POINT_TENSION, subdivide } from '../../math/subdivision.js';
import { PRESETS } from '../../state/presets.js';
import { DEG2RAD } from '../../math/angles.js';
import { angularAcceleration } from '../../math/smoothness.js';
import { SIX_POINT_WEIGHTS } from '../../math/rules.js';
import { atan2RToPhi, textbookPhiToR, textbookRToPhi } from './figures/rodriguesTable.js';

/** @typedef {import('../../math/types.js').Keyframe} Keyframe */
/** @typedef {ArrayLike<number>} Numbers */

/** The oblique axis of the write-up's numerical examples, as in the Rodrigues table. */
const AXIS = [2, -3, 6].map((x) => x / 7);
/** φ of a turn by `theta` about AXIS. @param {number} theta */
const along = (theta) => AXIS.map((x) => x * theta);
/** R of a turn by `degrees` about `axis`. @param {number[]} axis @param {number} degrees */
const about = (axis, degrees) => Array.from(phiToR(axis.map((x) => x * degrees * DEG2RAD)));
/** @param {number[]} position @param {number[]} rotation @returns {Keyframe} */
const pose = (position, rotation) => /** @type {Keyframe} */ ({ position, rotation });
/** @param {string} id */
const presetOf = (id) => {
  const preset = PRESETS.find((p) => p.id === id);
  if (!preset) throw new Error(`facts: no preset "${id}"`);
  return preset;
};
/** @param {string} id @returns {Keyframe[]} */
const presetKeyframes = (id) => /** @type {Keyframe[]} */ (presetOf(id).keyframes());
/** @param {number[]} a @param {number[]} b */
const relError = (a, b) => Math.hypot(...a.map((x, k) => x - b[k])) / Math.hypot(...b);
/** @param {Numbers} A @param {Numbers} B */
const largestEntryDifference = (A, B) => Math.max(...Array.from(A, (x, e) => Math.abs(x - B[e])));

/**
 * The principal φ itself, as unwrapPhi's choice (RTophi's φ, as the seed takes it).
 * @param {ArrayLike<number>} phi
 * @param {ArrayLike<number>} _reference
 * @param {Float64Array<ArrayBuffer>} [out]
 */
const keepPrincipal = (phi, _reference, out = new Float64Array(3)) => {
  out.set(phi);
  return out;
};

/**
 * Angles from 10^from down to 10^to, `perDecade` a decade.
 * @param {number} from
 * @param {number} to
 * @param {number} perDecade
 */
function logSweep(from, to, perDecade) {
  const out = [];
  for (let k = 0; k <= (from - to) * perDecade; k++) out.push(10 ** (from - k / perDecade));
  return out;
}

/**
 * phiToR as written, near 0 and at π: { largest, from, to, atPi, atZero } where `largest` is
 * the largest entry difference from the page's phiToR for θ from `from` down to `to`, `atPi`
 * the same at θ = π, and `atZero` the textbook's first entry at φ = 0 (NaN: 0/0).
 */
export function phiToRNearZero(from = 1e-3, to = 1e-12) {
  let largest = 0;
  for (const theta of logSweep(Math.log10(from), Math.log10(to), 8)) {
    const phi = along(theta);
    largest = Math.max(largest, largestEntryDifference(textbookPhiToR(phi), phiToR(phi)));
  }
  const atPi = largestEntryDifference(textbookPhiToR(along(Math.PI)), phiToR(along(Math.PI)));
  return { largest, from, to, atPi, atZero: textbookPhiToR([0, 0, 0])[0] };
}

/**
 * RTophi as written for small angles, over a sweep of `perDecade` angles a decade from `to`
 * down to 10⁻¹²: { relative, from, to, count, traceThree, alwaysThree } where `relative` is
 * the largest relative error of φ over the `count` angles of the sweep from `from` up to `to`,
 * `from` the smallest angle of the sweep above which the trace never rounds to 3,
 * `traceThree` the largest angle of the sweep at which the trace rounds to exactly 3 (and φ
 * comes out as 0/0), and `alwaysThree` the largest angle below which it does at every angle
 * of the sweep.
 */
export function RToPhiNearZero(to = 1e-4, perDecade = 500) {
  let relative = 0;
  let from = to;
  let count = 0;
  let traceThree = 0;
  let alwaysThree = 0;
  for (const theta of logSweep(Math.log10(to), -12, perDecade)) {
    const phi = along(theta);
    const R = phiToR(phi);
    const three = R[0] + R[4] + R[8] === 3;
    if (three) {
      traceThree = Math.max(traceThree, theta);
      if (!alwaysThree) alwaysThree = theta;
    } else alwaysThree = 0;
    if (three || traceThree) continue;
    relative = Math.max(relative, relError(textbookRToPhi(R), phi));
    from = theta;
    count++;
  }
  return { relative, from, to, count, traceThree, alwaysThree };
}

/**
 * θ from arccos of the trace (eq. 5.8) at small angles: for each θ of `thetas`, the error of
 * the computed θ ({ theta, error, scaled: error·θ }, the error against 10⁻¹⁶/θ).
 */
export function arccosNearZero(thetas = [1e-4, 1e-6]) {
  return thetas.map((theta) => {
    const R = phiToR(along(theta));
    const error = Math.abs(Math.acos(Math.min(1, (R[0] + R[4] + R[8] - 1) / 2)) - theta);
    return { theta, error, scaled: error * theta };
  });
}

/**
 * The atan2 form's axis, from the skew part alone, at θ = fl(π) about AXIS, where the skew
 * part R − Rᵀ is rounding: the angle (degrees) between it and the true axis, either sign.
 */
export function atan2AxisAtPi() {
  const phi = atan2RToPhi(phiToR(along(Math.PI)));
  const cos = Math.abs(phi.reduce((sum, x, k) => sum + x * AXIS[k], 0)) / Math.hypot(...phi);
  return Math.acos(Math.min(1, cos)) / DEG2RAD;
}

/** The distances δ = π − θ of the near-π table. */
export const NEAR_PI_DELTAS = [1e-4, 1e-6, 1e-8, 1e-10, 1e-12];

/**
 * Near θ = π − δ: rows { delta, lengthError (of the textbook |φ|), scaled (lengthError·δ²),
 * directionError (radians, of the textbook φ), atan2Error, pageError (|φ' − φ|) }.
 */
export function nearPiRows(deltas = NEAR_PI_DELTAS) {
  return deltas.map((delta) => {
    const theta = Math.PI - delta;
    const phi = along(theta);
    const R = phiToR(phi);
    const textbook = textbookRToPhi(R);
    const length = Math.hypot(...textbook);
    const cross = [
      textbook[1] * AXIS[2] - textbook[2] * AXIS[1],
      textbook[2] * AXIS[0] - textbook[0] * AXIS[2],
      textbook[0] * AXIS[1] - textbook[1] * AXIS[0],
    ];
    const dot = textbook.reduce((s, x, k) => s + x * AXIS[k], 0);
    const lengthError = Math.abs(length - theta);
    return {
      delta,
      lengthError,
      scaled: lengthError * delta * delta,
      directionError: Math.atan2(Math.hypot(...cross), dot),
      atan2Error: Math.hypot(...atan2RToPhi(R).map((x, k) => x - phi[k])),
      pageError: Math.hypot(...Array.from(RToPhi(R), (x, k) => x - phi[k])),
    };
  });
}

/**
 * The 4-point rule at an open end, on x = t at t = 0, 1, 2, 3: { firstInserted (x(0.5)),
 * exponent (x ~ t^exponent near t = 0), overshoot (largest speed, the exact speed being 1),
 * overshootAt (its t), levels }.
 */
export function fourPointEnd(levels = 10) {
  let values = [[0], [1], [2], [3]];
  const firstInserted = subdivide(values, 'four-point')[1][0];
  for (let l = 0; l < levels; l++) values = subdivide(values, 'four-point');
  const h = 1 / 2 ** levels;
  // x(2h) / x(h) = 2^exponent for x ~ t^exponent.
  const exponent = Math.log2(values[2][0] / values[1][0]);
  let overshoot = 0;
  let overshootAt = 0;
  for (let i = 0; i + 1 < values.length; i++) {
    const speed = (values[i + 1][0] - values[i][0]) / h;
    if (speed > overshoot) {
      overshoot = speed;
      overshootAt = (i + 0.5) * h;
    }
  }
  return { firstInserted, exponent, overshoot, overshootAt, levels };
}

/**
 * The 4-point rule on the "Same axis" preset (40° a keyframe interval about z): { uniform,
 * atEnds, peak, peakAt, levels } in degrees per interval.
 */
export function sameAxisSpeeds(levels = 5) {
  const keyframes = presetKeyframes('same-axis');
  const speed = Array.from(
    diagnose(densify(keyframes, { scheme: 'four-point', levels })).angularSpeed,
    (w) => w / DEG2RAD,
  );
  const peak = Math.max(...speed);
  return {
    uniform: angleBetween(keyframes[0].rotation, keyframes[1].rotation) / DEG2RAD,
    atEnds: Math.max(speed[0], speed[speed.length - 1]),
    peak,
    peakAt: (speed.indexOf(peak) + 0.5) / 2 ** levels,
    levels,
  };
}

/**
 * Direct-R's average of R_z(α) and R_z(−α), repaired by the nearest rotation: { below, above }
 * are the repaired angles (degrees) at α = 90° ∓ `nudge` radians; { at170, phiAt170 } the
 * repaired direct-R midpoint of 170° and 190° about z and the φ-average's, as the angle from the
 * right midpoint (180°).
 */
export function directRAverages(nudge = 1e-6) {
  const repaired = (/** @type {number} */ alpha) => {
    const A = phiToR([0, 0, alpha]);
    const B = phiToR([0, 0, -alpha]);
    return (
      angleBetween(nearestRotation(A.map((x, e) => (x + B[e]) / 2)), phiToR([0, 0, 0])) / DEG2RAD
    );
  };
  const A = phiToR([0, 0, 170 * DEG2RAD]);
  const B = phiToR([0, 0, 190 * DEG2RAD]);
  const right = phiToR([0, 0, Math.PI]);
  const mid = A.map((x, e) => (x + B[e]) / 2);
  const phiMid = Array.from(RToPhi(A), (x, k) => (x + RToPhi(B)[k]) / 2);
  return {
    nudge,
    below: repaired(Math.PI / 2 - nudge),
    above: repaired(Math.PI / 2 + nudge),
    at170: angleBetween(nearestRotation(mid), right) / DEG2RAD,
    phiAt170: angleBetween(phiToR(phiMid), right) / DEG2RAD,
  };
}

/** The smallest det of direct-R's matrices over the presets at `levels`: { det, label }. */
export function smallestDirectRDet(levels = 4) {
  let best = { det: Infinity, label: '' };
  for (const preset of PRESETS) {
    const frames = densify(presetKeyframes(preset.id), {
      scheme: 'direct-r',
      levels,
      closed: preset.closed,
    });
    for (const M of frames.rotations) {
      const d = det(M);
      if (d < best.det) best = { det: d, label: preset.label };
    }
  }
  return { ...best, levels };
}

/**
 * A small seeded generator (mulberry32), so the random sets are the same at every build.
 * @param {number} seed
 */
export function seededRandom(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The angles (degrees) of the keyframes of the near-π sets. */
export const NEAR_PI_ANGLES = Object.freeze({ from: 165, to: 180 });

/** The near-π sets: 4 keyframes each, random axes, angles in NEAR_PI_ANGLES. */
export function nearPiSets(count = 200, seed = 13) {
  const random = seededRandom(seed);
  const unit = () => {
    for (;;) {
      const v = [random() * 2 - 1, random() * 2 - 1, random() * 2 - 1];
      const n = Math.hypot(...v);
      if (n > 0.1 && n <= 1) return v.map((x) => x / n);
    }
  };
  return Array.from({ length: count }, () =>
    Array.from({ length: 4 }, (_, k) => {
      const { from, to } = NEAR_PI_ANGLES;
      return pose([k, 0, 0], about(unit(), from + (to - from) * random()));
    }),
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
 * Turns about z of 0°, 170°, 340°, 510°: the z component of φ (degrees) chosen by RToPhi, by
 * the nearer of φ and its one alternative, and by the nearest branch (θ + 2πk)u; and the
 * largest angle (degrees) between linear subdivision of the nearest branches, kept between
 * passes, and uniform rotation.
 */
export function fullTurns(turns = [0, 170, 340, 510], levels = 4) {
  const rotations = turns.map((d) => about([0, 0, 1], d));
  const zOf = (/** @type {ArrayLike<number>} */ flat) =>
    Array.from({ length: turns.length }, (_, i) => flat[i * 3 + 2] / DEG2RAD);
  const nearest = unwrapPhi(rotations, nearestBranch);
  const kept = subdividePhiKept(nearest, turns.length, levels, 0).rotations;
  const perFrame = (turns[1] - turns[0]) / 2 ** levels;
  let fromUniform = 0;
  for (let i = 0; i < kept.length / 9; i++) {
    const uniform = phiToR([0, 0, (turns[0] + i * perFrame) * DEG2RAD]);
    fromUniform = Math.max(fromUniform, angleBetween(kept.subarray(i * 9, i * 9 + 9), uniform));
  }
  return {
    turns,
    principal: zOf(unwrapPhi(rotations, keepPrincipal)),
    oneAlternative: zOf(unwrapPhi(rotations, nearerOfTwo)),
    nearest: zOf(nearest),
    fromUniform: fromUniform / DEG2RAD,
  };
}

/**
 * The 170° → 190° keyframes about z: { turn, phiDistance } in degrees, the true turn and the
 * distance |Δφ| the φ-schemes average across.
 */
export function longWay() {
  const [d] = keyframeDetours([about([0, 0, 1], 170), about([0, 0, 1], 190)]);
  return { turn: d.angle / DEG2RAD, phiDistance: d.phiDistance / DEG2RAD };
}

/**
 * Largest angle (degrees) between two lists of rotations frame by frame.
 * @param {import('../../math/types.js').Mat3[]} A
 * @param {import('../../math/types.js').Mat3[]} B
 */
function largestAngle(A, B) {
  let largest = 0;
  for (let i = 0; i < A.length; i++) largest = Math.max(largest, angleBetween(A[i], B[i]));
  return largest / DEG2RAD;
}

/**
 * The 4-point φ-scheme on the default keyframes under a world turn G (90° about (1, 1, 1)/√3):
 * { conjugated } the largest angle between S(G R Gᵀ) and G S(R) Gᵀ, { left } between S(G R)
 * and G S(R), in degrees.
 */
export function phiAveragingFrames(levels = 4) {
  const keyframes = presetKeyframes('default');
  const G = about(
    [1, 1, 1].map((x) => x / Math.sqrt(3)),
    90,
  );
  const Gt = transpose(G);
  const run = (/** @type {Keyframe[]} */ ks) =>
    densify(ks, { scheme: 'four-point', levels }).rotations;
  const plain = run(keyframes);
  /** @param {(R: any) => any} f */
  const turned = (f) =>
    run(keyframes.map((k) => pose(Array.from(k.position), Array.from(f(k.rotation)))));
  return {
    conjugated: largestAngle(
      turned((/** @type {any} */ R) => multiply(multiply(G, R), Gt)),
      plain.map((R) => multiply(multiply(G, R), Gt)),
    ),
    left: largestAngle(
      turned((/** @type {any} */ R) => multiply(G, R)),
      plain.map((R) => multiply(G, R)),
    ),
    levels,
  };
}

/**
 * Keyframes −40° about x, the identity, +40° about y, linear: { before, after } the angular
 * speeds (degrees per interval) of the dense intervals on either side of the middle keyframe,
 * { turn } the angle (degrees) between the angular velocities there, { elsewhere } the largest
 * such angle away from it.
 */
export function velocityCorner(levels = 4) {
  const keyframes = [
    pose([-1, 0, 0], about([1, 0, 0], -40)),
    pose([0, 0, 0], about([1, 0, 0], 0)),
    pose([1, 0, 0], about([0, 1, 0], 40)),
  ];
  const frames = densify(keyframes, { scheme: 'linear', levels });
  const omega = angularVelocities(frames.rotations, frames.step);
  const turning = turningAngles(omega);
  const middle = 2 ** levels;
  const speed = (/** @type {number} */ i) =>
    Math.hypot(omega[i * 3], omega[i * 3 + 1], omega[i * 3 + 2]) / DEG2RAD;
  let elsewhere = 0;
  turning.forEach((a, i) => {
    if (i !== middle - 1) elsewhere = Math.max(elsewhere, a / DEG2RAD);
  });
  return {
    before: speed(middle - 1),
    after: speed(middle),
    turn: turning[middle - 1] / DEG2RAD,
    elsewhere,
    levels,
  };
}

/**
 * Log-exp (anchored at M, the SLERP midpoint of R_i and R_{i+1}) run forwards and on the
 * reversed keyframes: the largest angle
 * (degrees) between the two paths (the reversed one read backwards), for turns of 30° about
 * x, y, z, x in the body frame (`thirty`) and for the "Non-commuting" preset.
 */
export function logExpReversal(levels = 5) {
  const gap = (/** @type {Keyframe[]} */ keyframes) => {
    const a = densify(keyframes, { scheme: 'log-exp', levels }).rotations;
    const b = densify([...keyframes].reverse(), { scheme: 'log-exp', levels }).rotations;
    return largestAngle(a, [...b].reverse());
  };
  const thirty = [pose([0, 0, 0], about([1, 0, 0], 0))];
  [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 0, 0],
  ].forEach((axis, k) => {
    const R = multiply(thirty[k].rotation, about(axis, 30));
    thirty.push(pose([k + 1, 0, 0], Array.from(R)));
  });
  return { thirty: gap(thirty), nonCommuting: gap(presetKeyframes('non-commuting')), levels };
}

/**
 * The figures above that take a moment, computed after the page is shown, in
 * batches of `batch` sets: a generator that yields between batches and returns { sets,
 * crossings, reDeriving } as crossingCounts and reDerivingPhi give them for all the sets.
 */
export function* slowFactsSteps(batch = 20) {
  const sets = nearPiSets();
  let crossings = null;
  let reDeriving = null;
  for (let start = 0; start < sets.length; start += batch) {
    const part = sets.slice(start, start + batch);
    const c = crossingCounts(part);
    const r = reDerivingPhi(part);
    crossings = crossings
      ? { ...c, sets: crossings.sets + c.sets, linear: crossings.linear + c.linear, 'four-point': crossings['four-point'] + c['four-point'] } // prettier-ignore
      : c;
    reDeriving = reDeriving
      ? { ...r, linear: Math.max(reDeriving.linear, r.linear), fourPoint: Math.max(reDeriving.fourPoint, r.fourPoint) } // prettier-ignore
      : r;
    yield start + part.length;
  }
  return { sets: sets.length, angles: NEAR_PI_ANGLES, crossings, reDeriving };
}

/** Every other figure above (a few ms each): the write-up reads them when it is built. */
export function computeFacts() {
  return {
    phiToRNearZero: phiToRNearZero(),
    RToPhiNearZero: RToPhiNearZero(),
    arccosNearZero: arccosNearZero(),
    atan2AxisAtPi: atan2AxisAtPi(),
    nearPi: nearPiRows(),
    fourPointEnd: fourPointEnd(),
    sameAxis: sameAxisSpeeds(),
    directR: directRAverages(),
    negativeDet: smallestDirectRDet(),
    fullTurns: fullTurns(),
    longWay: longWay(),
    frames: phiAveragingFrames(),
    velocity: velocityCorner(),
    reversal: logExpReversal(),
    nearPiLaw: nearPiLaw(),
    phiToRUnderflow: phiToRUnderflow(),
    logExpUniform: logExpUniform(),
    logExpOuterReach: logExpOuterReach(),
    logExp6Sensitivity: logExp6Sensitivity(),
    sixPointDifferences: sixPointDifferences(),
    sixPointQuintic: sixPointQuintic(),
    endRules: endRules(),
    crossingSixPoint: presetAcceleration('crossing-pi', 'six-point'),
    crossingLogExp6: presetAcceleration('crossing-pi', 'log-exp-6'),
    fourPointGrowth: fourPointGrowth(),
    expOfSum: expOfSum(),
    omegaFrames: omegaFrames(),
    anchoredAtRi: anchoredAtRiReversal(),
    kink: kinkSecondDifference(),
    sixPointConvergence: sixPointConvergence(),
    crossingFrames: crossingFrames(),
    largeTurns: presetTurns('large-turns'),
  };
}

/**
 * Keyframes turning uniformly by `perInterval` degrees about z, one a unit apart in x.
 * @param {number} n
 * @param {number} perInterval
 * @param {(k: number) => number} [nudge] degrees added to keyframe k
 */
const uniformTurn = (n, perInterval, nudge = (k) => 0 * k) =>
  Array.from({ length: n }, (_, k) =>
    pose([k, 0, 0], about([0, 0, 1], perInterval * k + nudge(k))),
  );

/**
 * The textbook RTophi at θ = π − δ, as rounding sees it: { delta, tracePlusOne (the computed
 * tr R + 1, δ² in exact arithmetic), cosine (the computed (tr R − 1)/2 before clamping),
 * thetaGap (π − the computed θ), lengthError }.
 * @param {number} delta
 */
export function nearPiRounding(delta) {
  const theta = Math.PI - delta;
  const R = phiToR(along(theta));
  const trace = R[0] + R[4] + R[8];
  const computed = Math.acos(Math.min(1, Math.max(-1, (trace - 1) / 2)));
  return {
    delta,
    tracePlusOne: trace + 1,
    cosine: (trace - 1) / 2,
    thetaGap: Math.PI - computed,
    lengthError: Math.hypot(...textbookRToPhi(R)) - theta,
  };
}

/**
 * The textbook length law near θ = π: { lawDelta, lawError, lawPredicted } at δ = `lawDelta`
 * (the length error and 10⁻¹⁶/δ²); `edge`, the smallest δ of a sweep (20 a decade from 10⁻⁶
 * down) above which at every δ of the sweep the computed cos θ is above −1 and the error is
 * within a factor `within` of the law; and the three ways the table's δ below the edge round:
 * `clamped` (the trace below −1, clamped: θ = π), `minusOne` (the trace −1 exactly: θ = π),
 * each with the length πδ / sin(fl(π)) it predicts, and `above` (one rounding step above −1:
 * θ well short of π, the length collapses), each the first such δ of NEAR_PI_DELTAS.
 */
export function nearPiLaw(lawDelta = 1e-6, within = 10) {
  const law = nearPiRounding(lawDelta);
  const lawOf = (/** @type {number} */ d) => 1e-16 / d ** 2;
  let edge = 1e-6;
  for (const delta of logSweep(-6, -9, 20)) {
    const r = nearPiRounding(delta);
    const ratio = Math.abs(r.lengthError) / lawOf(delta);
    if (!(r.cosine > -1 && ratio < within && ratio > 1 / within)) break;
    edge = delta;
  }
  const below = NEAR_PI_DELTAS.filter((d) => d < edge).map(nearPiRounding);
  /** @param {string} what @param {(r: ReturnType<typeof nearPiRounding>) => boolean} test */
  const first = (what, test) => {
    const r = below.find(test);
    if (!r) throw new Error(`facts: no δ of the near-π table where the trace is ${what}`);
    return { ...r, predicted: (Math.PI * r.delta) / Math.sin(Math.PI) };
  };
  return {
    lawDelta,
    lawError: Math.abs(law.lengthError),
    lawPredicted: lawOf(lawDelta),
    within,
    edge,
    // tr R + 1 ≈ δ² at the edge, in rounding steps of the trace near −1 (2^−52).
    edgeSteps: edge ** 2 / 2 ** -52,
    clamped: first('below −1', (r) => r.tracePlusOne < 0),
    minusOne: first('−1', (r) => r.tracePlusOne === 0),
    above: first('above −1', (r) => r.tracePlusOne > 0),
  };
}

/**
 * phiToR as written, (6.2) with (1 − cos θ)/θ²: the largest θ at which it gives NaN, where θ²
 * underflows to 0 (by bisection between 10⁻¹⁶³ and 10⁻¹⁶¹, to 14 digits).
 */
export function phiToRUnderflow() {
  const isNaNAt = (/** @type {number} */ theta) => Number.isNaN(textbookPhiToR(along(theta))[4]);
  let [lo, hi] = [1e-163, 1e-161];
  if (!isNaNAt(lo) || isNaNAt(hi)) throw new Error('facts: phiToR underflows outside the bracket');
  while (hi - lo > 1e-14 * lo) {
    const mid = (lo + hi) / 2;
    if (isNaNAt(mid)) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * Log-exp on a uniform turn about z, `n` keyframes at `levels`: for each turn per interval
 * (degrees) the largest angle (degrees) from the uniform turn on the first and last interval
 * (`ends`, where the clamped rule repeats the end keyframe), on the second and the one before
 * last (`second`, one interval in), and two intervals or more from either end (`inside`).
 */
export function logExpUniform(turns = [40, 120, 179.9], n = 8, levels = 6) {
  return turns.map((perInterval) => {
    const { rotations } = densify(uniformTurn(n, perInterval), { scheme: 'log-exp', levels });
    let ends = 0;
    let second = 0;
    let inside = 0;
    rotations.forEach((R, i) => {
      const t = i / 2 ** levels;
      const off = angleBetween(R, phiToR([0, 0, perInterval * t * DEG2RAD])) / DEG2RAD;
      if (t <= 1 || t >= n - 2) ends = Math.max(ends, off);
      else if (t <= 2 || t >= n - 3) second = Math.max(second, off);
      if (t >= 2 && t <= n - 3) inside = Math.max(inside, off);
    });
    return { perInterval, ends, second, inside, n, levels };
  });
}

/**
 * How far log-exp's outer parents are from its anchor M on a uniform turn of `perInterval`
 * degrees: { ratio } the angle between M and R_{i+2} over the turn per interval, { reachesPi }
 * the turn per interval (degrees) at which that angle reaches 180°.
 */
export function logExpOuterReach(perInterval = 10) {
  const R = (/** @type {number} */ k) => about([0, 0, 1], perInterval * k);
  const M = about([0, 0, 1], perInterval * 1.5);
  const ratio = angleBetween(M, R(3)) / DEG2RAD / perInterval;
  return { ratio, reachesPi: 180 / ratio };
}

/**
 * Keyframes about z whose consecutive turns are `turns` (degrees), one a unit apart in x.
 * @param {number[]} turns
 */
const turnsAboutZ = (turns) => {
  let angle = 0;
  return [0, ...turns].map((t, k) => pose([k, 0, 0], about([0, 0, 1], (angle += t))));
};

/**
 * Log-exp 6-point where its outer parents, 2.5 intervals from M, reach a whole turn:
 * `uniform`, for each turn per interval of `turns` (degrees, 8 keyframes), the largest angle
 * (degrees) from the uniform turn (`off`) and how far frames move when keyframe 4 is turned
 * by `nudge` degrees more (`moved`); `uneven`, the turns 150°, 150°, 150°, x, 150°, 150°, 150°
 * with x at `uneven.x[0]` and `uneven.x[1]` (on either side of 135°, where the outer parents
 * of the interval before x are a whole turn from M): the largest angle between the two paths
 * (`moved`); `wrapStep`, 3/256 of a 4π wrap of one outer logarithm, in degrees;
 * `continued361`, the z component (degrees) of the logarithm of a turn of 361° about z
 * continued as a quaternion (−359°: the wrap by 4π).
 */
export function logExp6Sensitivity(turns = [143.9, 144, 144.1], nudge = 0.01, levels = 5) {
  const run = (/** @type {Keyframe[]} */ keyframes) =>
    densify(keyframes, { scheme: 'log-exp-6', levels }).rotations;
  const uniform = turns.map((perInterval) => {
    const base = run(uniformTurn(8, perInterval));
    const exact = base.map((_, i) => phiToR([0, 0, ((perInterval * i) / 2 ** levels) * DEG2RAD]));
    const nudged = run(uniformTurn(8, perInterval, (k) => (k === 4 ? nudge : 0)));
    return { perInterval, off: largestAngle(base, exact), moved: largestAngle(nudged, base) };
  });
  const x = [134.99, 135.01];
  const around = 150;
  const turnsWith = (/** @type {number} */ t) => [around, around, around, t, around, around, around]; // prettier-ignore
  const [a, b] = x.map((t) => run(turnsAboutZ(turnsWith(t))));
  // A turn of 361° about z continued as a quaternion: its logarithm is on the branch below 2π.
  const half = (361 / 2) * DEG2RAD;
  const continued = new Float64Array(3);
  quaternionToPhiUnchecked(Math.cos(half), 0, 0, Math.sin(half), continued);
  return {
    uniform,
    nudge,
    uneven: { x, around, keyframes: turnsWith(0).length + 1, moved: largestAngle(a, b) },
    continued361: continued[2] / DEG2RAD,
    wrapStep: (SIX_POINT_WEIGHTS[0] * 4 * Math.PI) / DEG2RAD,
    levels,
  };
}

/**
 * Positions x = p(t) at t = 0 … n − 1 with identity rotations, as keyframes.
 * @param {number} n
 * @param {(t: number) => number} p
 */
const scalarKeyframes = (n, p) =>
  Array.from({ length: n }, (_, k) => pose([p(k), 0, 0], about([0, 0, 1], 0)));

/**
 * Positions (x only) of `scheme` after `levels` passes on x = p(t), t = 0 … n − 1.
 * @param {string} scheme
 * @param {number} n
 * @param {(t: number) => number} p
 * @param {number} levels
 * @param {boolean} [closed]
 */
function scalarPath(scheme, n, p, levels, closed = false) {
  const f = densify(scalarKeyframes(n, p), { scheme, levels, closed });
  return Array.from({ length: f.count }, (_, i) => f.positionData[i * 3]);
}

/**
 * The 6-point rule's divided differences on one bump (x = 1 at one keyframe of a closed loop
 * of 10, 0 elsewhere): the largest |Δ²x|/h² and |Δ³x|/h³ at `levels` − 1 and `levels`, and their
 * growth from one level to the next (`secondGrowth`, `thirdGrowth`).
 */
export function sixPointDifferences(levels = 8) {
  const largest = (/** @type {number} */ L, /** @type {number} */ order) => {
    let x = scalarPath('six-point', 10, (k) => (k === 5 ? 1 : 0), L, true);
    const h = 1 / 2 ** L;
    for (let o = 0; o < order; o++) x = x.map((v, i) => x[(i + 1) % x.length] - v);
    return Math.max(...x.map(Math.abs)) / h ** order;
  };
  const second = [largest(levels - 1, 2), largest(levels, 2)];
  const third = [largest(levels - 1, 3), largest(levels, 3)];
  return {
    previous: levels - 1,
    second,
    third,
    secondGrowth: second[1] / second[0],
    thirdGrowth: third[1] / third[0],
    levels,
  };
}

/**
 * The 6-point rule on a quintic, x = p(t) at t = 0 … 11 (open ends, reflected ghosts), at
 * `levels`: the largest error on each keyframe interval, and `exactFrom`, the number of
 * intervals from an end beyond which the error is rounding (below 1e-9 of the values' size).
 */
export function sixPointQuintic(levels = 6) {
  const n = 12;
  const centre = (n - 1) / 2;
  const p = (/** @type {number} */ t) => ((t - centre) / centre) ** 5;
  const x = scalarPath('six-point', n, p, levels);
  const per = 2 ** levels;
  const errors = Array.from({ length: n - 1 }, (_, k) => {
    let e = 0;
    for (let j = 0; j <= per; j++) e = Math.max(e, Math.abs(x[k * per + j] - p(k + j / per)));
    return e;
  });
  let exactFrom = 0;
  while (exactFrom < errors.length / 2 && errors[exactFrom] > 1e-9) exactFrom++;
  return { errors, exactFrom, keyframes: n, centre, levels };
}

/**
 * End rules on straight lines and parabolas (x = t and x = t², t = 0 … 7, `levels` passes): the
 * largest error of the clamped 4-point rule, of the 6-point rule with reflected ghosts, and of
 * the B-spline on the parabola (`bSplineParabola`, reflected too, but approximating); and
 * `clampedCubicFrom`, the number of intervals from an open end after which the clamped 4-point
 * rule reproduces a cubic to rounding again.
 */
export function endRules(levels = 6) {
  /** @param {string} scheme @param {(t: number) => number} p */
  const err = (scheme, p) => {
    const x = scalarPath(scheme, 8, p, levels);
    return Math.max(...x.map((v, i) => Math.abs(v - p(i / 2 ** levels))));
  };
  const line = (/** @type {number} */ t) => t;
  const parabola = (/** @type {number} */ t) => t * t;
  // The clamped 4-point rule on a cubic over 10 keyframes: the first interval, from an end,
  // from which it is exact to rounding.
  const cubic = (/** @type {number} */ t) => ((t - 4.5) / 4.5) ** 3;
  const x = scalarPath('four-point', 10, cubic, levels);
  const per = 2 ** levels;
  let clampedCubicFrom = 0;
  for (; clampedCubicFrom < 4; clampedCubicFrom++) {
    let e = 0;
    for (let j = 0; j <= per; j++) {
      const i = clampedCubicFrom * per + j;
      e = Math.max(e, Math.abs(x[i] - cubic(i / per)));
    }
    if (e < 1e-12) break;
  }
  return {
    clampedCubicFrom,
    clampedLine: err('four-point', line),
    reflectedLine: err('six-point', line),
    clampedParabola: err('four-point', parabola),
    reflectedParabola: err('six-point', parabola),
    // The B-spline reflects too but does not interpolate: off on t² everywhere, not near the ends.
    bSplineParabola: err('b-spline', parabola),
    levels,
  };
}

/**
 * The largest |ω̇| (radians per interval²) of `scheme` on preset `id` at each of `levels`:
 * { levels, largest }.
 * @param {string} id
 * @param {string} scheme
 * @param {number[]} [levels]
 */
export function presetAcceleration(id, scheme, levels = [3, 8]) {
  const preset = presetOf(id);
  const largest = levels.map(
    (L) =>
      angularAcceleration(
        densify(presetKeyframes(id), { scheme, levels: L, closed: preset.closed }),
      ).largest,
  );
  return { levels, largest };
}

/**
 * The angular velocity in the world frame, log(R_{k+1} R_kᵀ)/h, against the body frame's,
 * log(R_kᵀ R_{k+1})/h, on the default keyframes with 4-point at `levels`: the largest
 * difference of their lengths (`speedGap`, radians per interval) and of the largest |ω̇| of
 * each, relative (`accelerationGap`).
 */
export function omegaFrames(levels = 6) {
  const frames = densify(presetKeyframes('default'), { scheme: 'four-point', levels });
  const world = angularVelocities(frames.rotations, frames.step);
  const body = angularAcceleration(frames);
  let speedGap = 0;
  for (let k = 0; k + 1 < frames.rotations.length; k++) {
    const Rk = frames.rotations[k];
    const rel = multiply(transpose(Rk), frames.rotations[k + 1]);
    const b = Math.hypot(...RToPhi(rel)) / frames.step;
    const w = Math.hypot(world[k * 3], world[k * 3 + 1], world[k * 3 + 2]);
    speedGap = Math.max(speedGap, Math.abs(b - w));
  }
  let worldLargest = 0;
  for (let k = 1; k + 1 < frames.rotations.length; k++) {
    const d = [0, 1, 2].map((j) => world[k * 3 + j] - world[(k - 1) * 3 + j]);
    worldLargest = Math.max(worldLargest, Math.hypot(...d) / frames.step);
  }
  return {
    speedGap,
    accelerationGap: Math.abs(worldLargest - body.largest) / body.largest,
    levels,
  };
}

/**
 * The 4-point rule's largest |ω̇| on the default keyframes at `levels` − 1 and `levels`: over
 * the whole path (where it is largest: at the clamped ends) and off the first and last
 * interval (`inside`), and on the closed loop: the ratio of the whole path's from one level to
 * the next (`wholeRatio`), and the steps of the others (`insideStep`, `closedStep`).
 */
export function fourPointGrowth(levels = 8) {
  /** @param {string} id @param {number} L */
  const largestInside = (id, L) => {
    const preset = presetOf(id);
    const keyframes = presetKeyframes(id);
    const a = angularAcceleration(densify(keyframes, { scheme: 'four-point', levels: L, closed: preset.closed })); // prettier-ignore
    const last = keyframes.length - 1;
    let inside = 0;
    a.t.forEach((t, j) => {
      if (preset.closed || (t >= 1 && t <= last - 1)) inside = Math.max(inside, a.acceleration[j]);
    });
    return { whole: a.largest, inside };
  };
  const [a, b] = [largestInside('default', levels - 1), largestInside('default', levels)];
  const [c, d] = [largestInside('closed-loop', levels - 1), largestInside('closed-loop', levels)];
  return {
    previous: levels - 1,
    inside: [a.inside, b.inside],
    closed: [c.inside, d.inside],
    wholeRatio: b.whole / a.whole,
    insideStep: b.inside - a.inside,
    closedStep: d.inside - c.inside,
    levels,
  };
}

/**
 * exp(a)·exp(b) against exp(a + b), the angle (degrees) between them, for a = 2π·`scale` x̂
 * and b = 2π·`scale` (−½, √3/2, 0): 0 to rounding at scale 1, where a, b and a + b are all
 * whole turns.
 * @param {number} scale
 */
function fullTurnsGap(scale) {
  const a = [2 * Math.PI * scale, 0, 0];
  const b = [-Math.PI * scale, Math.sqrt(3) * Math.PI * scale, 0];
  const sum = a.map((x, k) => x + b[k]);
  return angleBetween(multiply(phiToR(a), phiToR(b)), phiToR(sum)) / DEG2RAD;
}

/**
 * exp(a)·exp(b) against exp(a + b) for a quarter turn about x and one about y: the angle
 * (degrees) between them; the same for two turns about one axis (0 to rounding); and for
 * the two whole turns of fullTurnsGap, exactly (`fullTurns`, rounding) and shortened by the
 * fraction `shortenedBy` (`fullTurnsInside`).
 */
export function expOfSum(degrees = 90, shortenedBy = 0.01) {
  const a = [degrees * DEG2RAD, 0, 0];
  const b = [0, degrees * DEG2RAD, 0];
  const apart = angleBetween(multiply(phiToR(a), phiToR(b)), phiToR([a[0], b[1], 0]));
  const c = [0, 0, 0.5];
  const parallel = angleBetween(multiply(phiToR(c), phiToR(c)), phiToR([0, 0, 1]));
  return {
    degrees,
    apart: apart / DEG2RAD,
    parallel: parallel / DEG2RAD,
    fullTurns: fullTurnsGap(1),
    fullTurnsInside: fullTurnsGap(1 - shortenedBy),
    shortenedBy,
  };
}

/**
 * One pass of log-exp 4-point anchored at R_i instead of M: the frame between R_i and R_{i+1}
 * is R_i exp(Σ_j w_j log(R_iᵀ R_j)), the log of R_iᵀ R_{i+2} on the branch that continues the
 * short arcs, open ends clamped.
 * @param {import('../../math/types.js').Mat3[]} rotations
 */
function anchoredAtRiPass(rotations) {
  const n = rotations.length;
  const w = FOUR_POINT_TENSION;
  /** @type {import('../../math/types.js').Mat3[]} */
  const out = [];
  for (let i = 0; i < n; i++) {
    out.push(rotations[i]);
    if (i === n - 1) break;
    const Ri = rotations[i];
    const log = (/** @type {number} */ j) => RToPhi(multiply(transpose(Ri), rotations[j]));
    const before = log(Math.max(0, i - 1));
    const next = log(i + 1);
    const after =
      i + 2 <= n - 1 ? continuedRelativeLog(Ri, rotations[i + 1], rotations[i + 2]) : next;
    const sum = [0, 1, 2].map((k) => -w * before[k] + (0.5 + w) * next[k] - w * after[k]);
    out.push(multiply(Ri, phiToR(sum)));
  }
  return out;
}

/**
 * Log-exp 4-point anchored at R_i (anchoredAtRiPass) run forwards and on the reversed
 * keyframes, `levels` passes: the largest angle (degrees) between the two paths, the reversed
 * one read backwards, on the "Non-commuting" and "Default" presets.
 */
export function anchoredAtRiReversal(levels = 5) {
  const run = (/** @type {import('../../math/types.js').Mat3[]} */ rotations) => {
    let frames = rotations;
    for (let l = 0; l < levels; l++) frames = anchoredAtRiPass(frames);
    return frames;
  };
  const gap = (/** @type {string} */ id) => {
    const rotations = presetKeyframes(id).map((k) => Float64Array.from(k.rotation));
    return largestAngle(run(rotations), run([...rotations].reverse()).reverse());
  };
  return { nonCommuting: gap('non-commuting'), default: gap('default'), levels };
}

/**
 * f(t) = t|t|, C¹ with no second derivative at 0, sampled with step h = 2^−L on [−1, 1]: the
 * largest |Δ²f|/h² at each of `levels` (2 at every level: bounded, though f″(0) does not exist).
 */
export function kinkSecondDifference(levels = [3, 4, 5, 6, 7, 8, 9, 10]) {
  const f = (/** @type {number} */ t) => t * Math.abs(t);
  const largest = levels.map((L) => {
    const count = 2 ** (L + 1);
    let m = 0;
    for (let k = 0; k + 2 <= count; k++) {
      const t = -1 + k / 2 ** L;
      const h = 1 / 2 ** L;
      m = Math.max(m, Math.abs(f(t + 2 * h) - 2 * f(t + h) + f(t)) / h ** 2);
    }
    return m;
  });
  return { levels, largest };
}

/**
 * The 6-point rule on the default keyframes, its largest |ω̇| (radians per interval²) at each
 * of `levels`, and each step's size over the step before (`stepRatios`: below 1 and steady,
 * the values converge).
 */
export function sixPointConvergence(levels = [3, 4, 5, 6, 7, 8]) {
  const { largest } = presetAcceleration('default', 'six-point', levels);
  const steps = largest.slice(1).map((x, k) => x - largest[k]);
  return { levels, largest, stepRatios: steps.slice(1).map((d, k) => d / steps[k]) };
}

/**
 * On the "Crossing θ = π" preset at `levels`: the largest angle (degrees) between consecutive
 * 6-point frames (`adjacent`) and between the 6-point and the log-exp 6-point frames at the
 * same time (`fromLogExp6`).
 */
export function crossingFrames(levels = 8) {
  const frames = (/** @type {string} */ scheme) =>
    densify(presetKeyframes('crossing-pi'), { scheme, levels }).rotations;
  const six = frames('six-point');
  return {
    adjacent: largestAngle(six.slice(1), six.slice(0, -1)),
    fromLogExp6: largestAngle(six, frames('log-exp-6')),
    levels,
  };
}

/**
 * The angles (degrees) between consecutive keyframes of preset `id`, wrapped round when the
 * preset is closed.
 * @param {string} id
 */
export function presetTurns(id) {
  const keyframes = presetKeyframes(id);
  const count = presetOf(id).closed ? keyframes.length : keyframes.length - 1;
  return Array.from(
    { length: count },
    (_, k) =>
      angleBetween(keyframes[k].rotation, keyframes[(k + 1) % keyframes.length].rotation) / DEG2RAD,
  );
}
