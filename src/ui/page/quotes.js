// Every number the write-up's Markdown quotes (`{{name}}` in writeup/*.md), formatted for the
// text and computed from the pure functions of ./facts/quoted.js, in Node by the build
// (build/writeup.js) with the page's own src/math. A name used in the text and missing here
// stops the build.
import { fmt } from '../dom.js';
import { computeFacts } from './facts/quoted.js';
import { ROUNDING_ACCELERATION } from './figures/smoothnessTable.js';

/** Degrees with `digits` decimals, as "1.5°". @param {number} x @param {number} [digits] */
const deg = (x, digits = 1) => `${fmt(x, digits)}°`;
/** An angle that is rounding, as "0° (rounding)", checked. @param {number} x */
const roundingDeg = (x) => {
  if (!(Math.abs(x) < 1e-9)) throw new Error(`quotes: ${x}° is not rounding`);
  return '0° (rounding)';
};
/** The one value of `xs`, checked to be the same for all. @param {number[]} xs @param {number} digits */
const sameAtEvery = (xs, digits) => {
  if (xs.some((x) => x !== xs[0]))
    throw new Error(`quotes: ${xs.join(', ')} are not all one value`);
  return fmt(xs[0], digits);
};
/** @param {number} x @param {number} [digits] */
const num = (x, digits = 2) => fmt(x, digits);
/** A power of ten as 10⁻³. @param {number} x */
const decade = (x) => fmt(x, 2).replace(/^1\.0 × /, '');

/** "a, b and c". @param {string[]} items */
const listOf = (items) =>
  items.length < 2 ? items.join('') : `${items.slice(0, -1).join(', ')} and ${items.at(-1)}`;

/**
 * A number for a formula: TeX, as `1.2 \\cdot 10^{-16}`.
 * @param {number} x
 * @param {number} [digits] significant digits
 */
export const tex = (x, digits = 2) => {
  const [mantissa, exponent] = x.toExponential(digits - 1).split('e');
  return `${mantissa} \\cdot 10^{${Number(exponent)}}`;
};

/** A power of ten for a formula, as `10^{-8}` (other numbers as tex()). @param {number} x */
export const texPower = (x) => {
  const exponent = Math.round(Math.log10(x));
  return x === 10 ** exponent ? `10^{${exponent}}` : tex(x, 2);
};

/**
 * The quotes by name, from `facts` (computeFacts() by default).
 * @param {ReturnType<typeof computeFacts>} [facts]
 * @returns {Record<string, string>}
 */
export function quotes(facts = computeFacts()) {
  const f = facts;
  // Log-exp 6-point's turns per interval just below the whole-turn edge, at it and above.
  const [below, at, above] = f.logExp6Sensitivity.uniform;
  const aside = [below, above];
  /** @type {Record<string, string>} */
  const q = {
    'phiToRNearZero.largest': num(f.phiToRNearZero.largest),
    'phiToRNearZero.from': decade(f.phiToRNearZero.from),
    'phiToRNearZero.to': decade(f.phiToRNearZero.to),
    'phiToRNearZero.atPi': num(f.phiToRNearZero.atPi),
    'RToPhiNearZero.relative': num(f.RToPhiNearZero.relative),
    'RToPhiNearZero.from': num(f.RToPhiNearZero.from),
    'RToPhiNearZero.to': decade(f.RToPhiNearZero.to),
    'RToPhiNearZero.traceThree': num(f.RToPhiNearZero.traceThree),
    'RToPhiNearZero.alwaysThree': num(f.RToPhiNearZero.alwaysThree),
    'RToPhiNearZero.count': String(f.RToPhiNearZero.count),
    atan2AxisAtPi: deg(f.atan2AxisAtPi, 0),
    'fourPointEnd.firstInserted': num(f.fourPointEnd.firstInserted, 4),
    'fourPointEnd.firstInserted16ths': String(f.fourPointEnd.firstInserted * 16),
    'fourPointEnd.exponent': num(f.fourPointEnd.exponent, 2),
    'fourPointEnd.overshootPercent': `${num((f.fourPointEnd.overshoot - 1) * 100, 1)}%`,
    'fourPointEnd.overshootAt': num(f.fourPointEnd.overshootAt, 2),
    'fourPointEnd.levels': String(f.fourPointEnd.levels),
    'sameAxis.uniform': deg(f.sameAxis.uniform, 0),
    'sameAxis.levels': String(f.sameAxis.levels),
    'sameAxis.atEnds': deg(f.sameAxis.atEnds),
    'sameAxis.peak': deg(f.sameAxis.peak),
    'directR.at170': deg(f.directR.at170, 2),
    'directR.phiAt170': deg(f.directR.phiAt170, 1),
    'directR.nudge': num(f.directR.nudge, 0),
    'directR.below': deg(f.directR.below, 0),
    'directR.above': deg(f.directR.above, 0),
    'negativeDet.det': num(f.negativeDet.det, 3),
    'negativeDet.label': f.negativeDet.label,
    'negativeDet.levels': String(f.negativeDet.levels),
    'reversal.thirty': deg(f.reversal.thirty, 3),
    'reversal.nonCommuting': deg(f.reversal.nonCommuting, 2),
    'reversal.levels': String(f.reversal.levels),
    'longWay.phiDistance': deg(f.longWay.phiDistance, 0),
    'longWay.turn': deg(f.longWay.turn, 0),
    'fullTurns.turns': f.fullTurns.turns.map((x) => deg(x, 0)).join(', '),
    'fullTurns.principal': f.fullTurns.principal.map((x) => deg(x, 0)).join(', '),
    'fullTurns.oneAlternative': f.fullTurns.oneAlternative.map((x) => deg(x, 0)).join(', '),
    'fullTurns.nearest': f.fullTurns.nearest.map((x) => deg(x, 0)).join(', '),
    'fullTurns.fromUniform': deg(f.fullTurns.fromUniform, 2),
    'frames.conjugated': deg(f.frames.conjugated, 2),
    'frames.left': deg(f.frames.left, 1),
    'frames.levels': String(f.frames.levels),
    'velocity.before': deg(f.velocity.before, 1),
    'velocity.turn': deg(f.velocity.turn, 1),
    'velocity.elsewhere': deg(f.velocity.elsewhere, 1),
    'velocity.levels': String(f.velocity.levels),
  };
  Object.assign(q, {
    phiToRUnderflow: num(f.phiToRUnderflow, 2),
    'nearPiLaw.lawError': num(f.nearPiLaw.lawError, 3),
    'nearPiLaw.lawPredicted': decade(f.nearPiLaw.lawPredicted),
    'nearPiLaw.edge': decade(f.nearPiLaw.edge),
    'nearPiLaw.within': num(f.nearPiLaw.within, 0),
    'nearPiLaw.edgeSteps': num(f.nearPiLaw.edgeSteps, 1),
    traceStep: num(f.nearPiLaw.above.tracePlusOne, 2),
    'nearPiLaw.clamped.delta': texPower(f.nearPiLaw.clamped.delta),
    'nearPiLaw.clamped.step': tex(-f.nearPiLaw.clamped.tracePlusOne, 2),
    'nearPiLaw.clamped.error': num(f.nearPiLaw.clamped.lengthError, 2),
    'nearPiLaw.clamped.predicted': num(f.nearPiLaw.clamped.predicted, 2),
    'nearPiLaw.minusOne.delta': texPower(f.nearPiLaw.minusOne.delta),
    'nearPiLaw.minusOne.error': num(f.nearPiLaw.minusOne.lengthError, 2),
    'nearPiLaw.minusOne.predicted': num(f.nearPiLaw.minusOne.predicted, 2),
    'nearPiLaw.above.delta': texPower(f.nearPiLaw.above.delta),
    'nearPiLaw.above.step': tex(f.nearPiLaw.above.tracePlusOne, 2),
    'nearPiLaw.above.thetaGap': tex(f.nearPiLaw.above.thetaGap, 2),
    'nearPiLaw.above.error': num(Math.abs(f.nearPiLaw.above.lengthError), 3),
    sinPi: tex(Math.sin(Math.PI), 2),
    'arccosNearZero.errors': listOf(
      f.arccosNearZero.map((r, k) => `${num(r.error, 2)} at ${k ? '' : 'θ = '}${decade(r.theta)}`),
    ),
    'logExpOuterReach.ratio': num(f.logExpOuterReach.ratio, 2),
    'logExpOuterReach.reachesPi': deg(f.logExpOuterReach.reachesPi, 0),
    'fourPointGrowth.previous': String(f.fourPointGrowth.previous),
    'fourPointGrowth.levels': String(f.fourPointGrowth.levels),
    'fourPointGrowth.wholeRatio': num(f.fourPointGrowth.wholeRatio, 2),
    'fourPointGrowth.insideStep': `+${num(f.fourPointGrowth.insideStep, 1)}`,
    'fourPointGrowth.closedStep': `+${num(f.fourPointGrowth.closedStep, 1)}`,
    'sixPointQuintic.exactFrom': String(f.sixPointQuintic.exactFrom),
    'sixPointQuintic.setup': `x = ((t − ${num(f.sixPointQuintic.centre, 1)})/${num(f.sixPointQuintic.centre, 1)})⁵ on ${f.sixPointQuintic.keyframes} keyframes at ${f.sixPointQuintic.levels} levels`,
    'sixPointDifferences.previous': String(f.sixPointDifferences.previous),
    'sixPointDifferences.levels': String(f.sixPointDifferences.levels),
    'sixPointDifferences.secondGrowth': num(f.sixPointDifferences.secondGrowth, 3),
    'sixPointDifferences.thirdGrowth': num(f.sixPointDifferences.thirdGrowth, 3),
    'sixPointDifferences.holderOfSecond': num(1 - Math.log2(f.sixPointDifferences.thirdGrowth), 2),
    'crossingSixPoint.from': String(f.crossingSixPoint.levels[0]),
    'crossingSixPoint.to': String(f.crossingSixPoint.levels[1]),
    'crossingSixPoint.first': num(f.crossingSixPoint.largest[0], 0),
    'crossingSixPoint.last': num(f.crossingSixPoint.largest[1], 4),
    'crossingLogExp6.first': num(f.crossingLogExp6.largest[0], 2),
    'crossingLogExp6.last': num(f.crossingLogExp6.largest[1], 2),
    'logExp6Sensitivity.nudge': deg(f.logExp6Sensitivity.nudge, 2),
    'logExp6Sensitivity.wrapStep': deg(f.logExp6Sensitivity.wrapStep, 1),
    'logExp6Sensitivity.aside': listOf(aside.map((r) => deg(r.perInterval, 1))),
    'logExp6Sensitivity.asideOff': `at most ${deg(Math.max(...aside.map((r) => r.off)), 1)}`,
    'logExp6Sensitivity.asideMoved': deg(Math.max(...aside.map((r) => r.moved)), 4),
    'logExp6Sensitivity.continued361': deg(f.logExp6Sensitivity.continued361, 0),
    'logExp6Sensitivity.unevenTurns': listOf(
      ['', '', '', 'x', '', '', ''].map((t) => t || deg(f.logExp6Sensitivity.uneven.around, 0)),
    ).replace(/ and /, ', '),
    'logExp6Sensitivity.unevenKeyframes': String(f.logExp6Sensitivity.uneven.keyframes),
    largeTurns: listOf(f.largeTurns.map((x) => deg(x, 0))),
    'logExp6Sensitivity.at': deg(at.perInterval, 0),
    'logExp6Sensitivity.atOff': deg(at.off, 2),
    'logExp6Sensitivity.unevenBelow': deg(f.logExp6Sensitivity.uneven.x[0], 2),
    'logExp6Sensitivity.unevenAbove': deg(f.logExp6Sensitivity.uneven.x[1], 2),
    'logExp6Sensitivity.unevenMoved': deg(f.logExp6Sensitivity.uneven.moved, 2),
    'crossingFrames.fromLogExp6': deg(f.crossingFrames.fromLogExp6, 0),
    'crossingFrames.adjacent': deg(f.crossingFrames.adjacent, 0),
    'crossingFrames.levels': String(f.crossingFrames.levels),
    'kink.largest': sameAtEvery(f.kink.largest, 4),
    'kink.from': String(f.kink.levels[0]),
    'kink.to': String(f.kink.levels.at(-1)),
    'sixPointConvergence.largest': listOf(f.sixPointConvergence.largest.map((x) => num(x, 2))),
    'sixPointConvergence.levels': listOf(f.sixPointConvergence.levels.map(String)),
    'sixPointConvergence.stepRatio': `${num(Math.min(...f.sixPointConvergence.stepRatios), 3)} to ${num(Math.max(...f.sixPointConvergence.stepRatios), 3)}`,
    'fourPointEnd.growth': num(2 ** (2 - f.fourPointEnd.exponent), 2),
    'fourPointGrowth.insideFrom': num(f.fourPointGrowth.inside[0], 1),
    'fourPointGrowth.insideTo': num(f.fourPointGrowth.inside[1], 1),
    'endRules.levels': String(f.endRules.levels),
    'endRules.clampedCubicFrom': String(f.endRules.clampedCubicFrom),
    'endRules.clampedLine': num(f.endRules.clampedLine, 3),
    'endRules.clampedParabola': num(f.endRules.clampedParabola, 2),
    'endRules.reflectedLine': num(f.endRules.reflectedLine, 2),
    'endRules.reflectedParabola': num(f.endRules.reflectedParabola, 2),
    'endRules.bSplineParabola': num(f.endRules.bSplineParabola, 2),
    roundingFloor: num(ROUNDING_ACCELERATION, 0),
    'expOfSum.degrees': deg(f.expOfSum.degrees, 0),
    'expOfSum.apart': deg(f.expOfSum.apart, 1),
    'expOfSum.parallel': deg(f.expOfSum.parallel, 0),
    'expOfSum.fullTurns': roundingDeg(f.expOfSum.fullTurns),
    'expOfSum.fullTurnsInside': deg(f.expOfSum.fullTurnsInside, 2),
    'expOfSum.shortenedBy': `${num(f.expOfSum.shortenedBy * 100, 0)}%`,
    'omegaFrames.speedGap': num(f.omegaFrames.speedGap, 1),
    'omegaFrames.accelerationGap': num(f.omegaFrames.accelerationGap, 2),
    'omegaFrames.levels': String(f.omegaFrames.levels),
    'logExpUniform.setup': `${f.logExpUniform[0].n} keyframes at ${f.logExpUniform[0].levels} levels`,
    'logExpUniform.turns': listOf(f.logExpUniform.map((r) => deg(r.perInterval, 1))),
    'logExpUniform.inside': `at most ${deg(Math.max(...f.logExpUniform.map((r) => r.inside)), 1)}`,
    'logExpUniform.ends': listOf(f.logExpUniform.map((r) => deg(r.ends, 1))),
    'logExpUniform.second': listOf(f.logExpUniform.map((r) => deg(r.second, 2))),
    'anchoredAtRi.nonCommuting': deg(f.anchoredAtRi.nonCommuting, 2),
    'anchoredAtRi.default': deg(f.anchoredAtRi.default, 2),
    'anchoredAtRi.levels': String(f.anchoredAtRi.levels),
  });
  // A negative number in the text gets a minus sign, not a hyphen (TeX quotes keep theirs).
  for (const [name, value] of Object.entries(q))
    if (!value.includes('\\')) q[name] = value.replace(/(^|[^\w.])-(?=\d)/g, '$1\u2212');
  return q;
}
