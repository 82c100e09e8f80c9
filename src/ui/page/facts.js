// The figures the write-up quotes in its text, each computed by the page's math when the
// write-up is built (never typed in). Pure functions: no DOM, so the tests run in Node.
import { subdividePhiKept, nearerOfTwo, nearestBranch, unwrapPhi } from '../../math/branches.js';
import { diagnose, keyframeDetours } from '../../math/diagnostics.js';
import { angularVelocities, turningAngles } from '../../math/geodesic.js';
import { densify } from '../../math/path.js';
import {
  angleBetween,
  det,
  multiply,
  nearestRotation,
  phiToR,
  RToPhi,
  transpose,
} from '../../math/rotation.js';
import { FOUR_POINT_TENSION, subdivide } from '../../math/subdivision.js';
import { PRESETS } from '../../state/presets.js';
import { atan2RToPhi, textbookPhiToR, textbookRToPhi } from './figures/rodriguesTable.js';

const DEG = Math.PI / 180;
/** The oblique axis of the write-up's numerical examples, as in the Rodrigues table. */
const AXIS = [2, -3, 6].map((x) => x / 7);
const along = (theta) => AXIS.map((x) => x * theta);
const about = (axis, degrees) => Array.from(phiToR(axis.map((x) => x * degrees * DEG)));
const pose = (position, rotation) => ({ position, rotation });
const presetKeyframes = (id) => PRESETS.find((p) => p.id === id).keyframes();
const relError = (a, b) => Math.hypot(...a.map((x, k) => x - b[k])) / Math.hypot(...b);
const largestEntryDifference = (A, B) => Math.max(...Array.from(A, (x, e) => Math.abs(x - B[e])));

/** Angles from 10^from down to 10^to, `perDecade` a decade. */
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
 * RTophi as written for small angles: { relative, from, to, traceThree } where `relative` is
 * the largest relative error of φ for θ from `from` up to `to`, `from` the smallest angle of
 * the sweep at which the trace still differs from 3, and `traceThree` the largest angle of the
 * sweep at which the trace rounds to exactly 3 (and φ comes out as 0/0).
 */
export function RToPhiNearZero(to = 1e-4) {
  let relative = 0;
  let from = to;
  let traceThree = 0;
  for (const theta of logSweep(Math.log10(to), -12, 50)) {
    const phi = along(theta);
    const R = phiToR(phi);
    if (R[0] + R[4] + R[8] === 3) {
      traceThree = Math.max(traceThree, theta);
      continue;
    }
    if (theta < traceThree) continue;
    relative = Math.max(relative, relError(textbookRToPhi(R), phi));
    from = Math.min(from, theta);
  }
  return { relative, from, to, traceThree };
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
    (w) => w / DEG,
  );
  const peak = Math.max(...speed);
  return {
    uniform: angleBetween(keyframes[0].rotation, keyframes[1].rotation) / DEG,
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
  const repaired = (alpha) => {
    const A = phiToR([0, 0, alpha]);
    const B = phiToR([0, 0, -alpha]);
    return angleBetween(nearestRotation(A.map((x, e) => (x + B[e]) / 2)), phiToR([0, 0, 0])) / DEG;
  };
  const A = phiToR([0, 0, 170 * DEG]);
  const B = phiToR([0, 0, 190 * DEG]);
  const right = phiToR([0, 0, Math.PI]);
  const mid = A.map((x, e) => (x + B[e]) / 2);
  const phiMid = Array.from(RToPhi(A), (x, k) => (x + RToPhi(B)[k]) / 2);
  return {
    nudge,
    below: repaired(Math.PI / 2 - nudge),
    above: repaired(Math.PI / 2 + nudge),
    at170: angleBetween(nearestRotation(mid), right) / DEG,
    phiAt170: angleBetween(phiToR(phiMid), right) / DEG,
  };
}

/** The smallest det of direct-R's matrices over the presets at `levels`: { det, label }. */
export function smallestDirectRDet(levels = 4) {
  let best = { det: Infinity, label: '' };
  for (const preset of PRESETS) {
    const frames = densify(preset.keyframes(), {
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

/** A small seeded generator (mulberry32), so the random sets are the same at every build. */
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

/** Jumps of φ across θ = π ({ scheme: count }) over `sets` at `levels`. */
export function crossingCounts(sets, levels = 3, schemes = ['linear', 'four-point']) {
  const out = { sets: sets.length, levels };
  for (const scheme of schemes) {
    out[scheme] = sets.reduce(
      (sum, keyframes) => sum + diagnose(densify(keyframes, { scheme, levels })).crossings.length,
      0,
    );
  }
  return out;
}

/**
 * Re-deriving φ at every pass (the seed's subdivide) against keeping the φ of the keyframes and
 * subdividing them: the largest angle (degrees) between the two paths, for linear and 4-point,
 * over `sets` at `levels`.
 */
export function reDerivingPhi(sets, levels = 3) {
  const gap = (scheme, w) => {
    let largest = 0;
    for (const keyframes of sets) {
      const rederived = densify(keyframes, { scheme, levels }).rotations;
      const phi = unwrapPhi(
        keyframes.map((k) => k.rotation),
        (p, _ref, out) => out.set(p),
      );
      const kept = subdividePhiKept(phi, keyframes.length, levels, w).rotations;
      for (let i = 0; i < rederived.length; i++) {
        largest = Math.max(largest, angleBetween(rederived[i], kept.subarray(i * 9, i * 9 + 9)));
      }
    }
    return largest / DEG;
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
  const zOf = (flat) => Array.from({ length: turns.length }, (_, i) => flat[i * 3 + 2] / DEG);
  const nearest = unwrapPhi(rotations, nearestBranch);
  const kept = subdividePhiKept(nearest, turns.length, levels, 0).rotations;
  const perFrame = (turns[1] - turns[0]) / 2 ** levels;
  let fromUniform = 0;
  for (let i = 0; i < kept.length / 9; i++) {
    const uniform = phiToR([0, 0, (turns[0] + i * perFrame) * DEG]);
    fromUniform = Math.max(fromUniform, angleBetween(kept.subarray(i * 9, i * 9 + 9), uniform));
  }
  return {
    turns,
    principal: zOf(unwrapPhi(rotations, (p, _ref, out) => out.set(p))),
    oneAlternative: zOf(unwrapPhi(rotations, nearerOfTwo)),
    nearest: zOf(nearest),
    fromUniform: fromUniform / DEG,
  };
}

/**
 * The 170° → 190° keyframes about z: { turn, phiDistance } in degrees, the true turn and the
 * distance |Δφ| the φ-schemes average across.
 */
export function longWay() {
  const [d] = keyframeDetours([about([0, 0, 1], 170), about([0, 0, 1], 190)]);
  return { turn: d.angle / DEG, phiDistance: d.phiDistance / DEG };
}

/** Largest angle (degrees) between two lists of rotations frame by frame. */
function largestAngle(A, B) {
  let largest = 0;
  for (let i = 0; i < A.length; i++) largest = Math.max(largest, angleBetween(A[i], B[i]));
  return largest / DEG;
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
  const run = (ks) => densify(ks, { scheme: 'four-point', levels }).rotations;
  const plain = run(keyframes);
  const turned = (f) => run(keyframes.map((k) => pose(k.position, Array.from(f(k.rotation)))));
  return {
    conjugated: largestAngle(
      turned((R) => multiply(multiply(G, R), Gt)),
      plain.map((R) => multiply(multiply(G, R), Gt)),
    ),
    left: largestAngle(
      turned((R) => multiply(G, R)),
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
  const speed = (i) => Math.hypot(omega[i * 3], omega[i * 3 + 1], omega[i * 3 + 2]) / DEG;
  let elsewhere = 0;
  turning.forEach((a, i) => {
    if (i !== middle - 1) elsewhere = Math.max(elsewhere, a / DEG);
  });
  return {
    before: speed(middle - 1),
    after: speed(middle),
    turn: turning[middle - 1] / DEG,
    elsewhere,
    levels,
  };
}

/**
 * Log-exp anchored at R_i run forwards and on the reversed keyframes: the largest angle
 * (degrees) between the two paths (the reversed one read backwards), for turns of 30° about
 * x, y, z, x in the body frame (`thirty`) and for the "Non-commuting" preset.
 */
export function logExpReversal(levels = 5) {
  const gap = (keyframes) => {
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
 * The figures above that take a moment (0.1–0.4 s), computed after the page is shown, in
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

/** The slow figures at once (for tests and scripts). */
export function computeSlowFacts() {
  const steps = slowFactsSteps();
  for (;;) {
    const next = steps.next();
    if (next.done) return next.value;
  }
}

/** Every other figure above (a few ms each): the write-up reads them when it is built. */
export function computeFacts() {
  return {
    phiToRNearZero: phiToRNearZero(),
    RToPhiNearZero: RToPhiNearZero(),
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
  };
}
