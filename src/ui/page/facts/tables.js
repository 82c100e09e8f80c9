// The write-up's fixed tables: the textbook conversions against the page's, angle by angle (the
// Rodrigues table), and the textbook RTophi near θ = π (the near-π table and the law its
// caption states). Computed in Node when the page is built (src/ui/page/facts/figureData.js);
// the section's text quotes some of the same numbers (quoted.js).
import { phiToR, RToPhi } from '../../../math/rotation.js';
import { along, AXIS, logSweep } from './shared.js';
import { atan2RToPhi, phiError, textbookRToPhi } from './textbook.js';

/**
 * The Rodrigues table's angles: tiny, small, ordinary, within 1e-10 of π, and π.
 * @type {[string, number][]}
 */
export const TABLE_ANGLES = [
  ['10⁻¹²', 1e-12],
  ['10⁻⁸', 1e-8],
  ['10⁻⁵', 1e-5],
  ['π/2', Math.PI / 2],
  ['π − 10⁻¹⁰', Math.PI - 1e-10],
  ['π', Math.PI],
];

/**
 * The Rodrigues table: rows { label, theta, textbook, careful }, the error |φ′ − φ| after
 * φ → R → φ′ about AXIS of the textbook RTophi and of the page's RToPhi.
 */
export function rodriguesRows() {
  return TABLE_ANGLES.map(([label, theta]) => {
    const phi = along(theta);
    const R = phiToR(phi);
    const atPi = theta === Math.PI;
    return {
      label,
      theta,
      textbook: phiError(textbookRToPhi(R), phi, atPi),
      careful: phiError(Array.from(RToPhi(R)), phi, atPi),
    };
  });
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
