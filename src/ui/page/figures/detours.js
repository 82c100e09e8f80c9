// Where averaging φ takes the long way round for the current keyframes, and where consecutive
// keyframes are nearly a half turn apart (the shortest arc is then ambiguous).
import { RAD2DEG } from '../../../math/angles.js';
import { PHI_SCHEMES, RELATIVE_SCHEMES, schemeLabel } from '../../../math/path.js';
import { listWords } from '../../../state/messages.js';
import { h } from '../../dom.js';

/** The labels of `ids` as one phrase ("Linear, 4-point and 6-point"). @param {readonly string[]} ids */
const labelsOf = (ids) => listWords(ids.map(schemeLabel));

/**
 * Says it in `element`, for `detours` (the store's keyframeDetours) of `keyframeCount` keyframes.
 * @param {HTMLElement} element
 * @param {{ index: number, longWay: boolean, nearHalfTurn: boolean, phiDistance: number, angle: number }[]} detours
 * @param {number} keyframeCount
 */
function describeDetours(element, detours, keyframeCount) {
  const next = (/** @type {number} */ i) => ((i + 1) % keyframeCount) + 1;
  const longWays = detours.filter((d) => d.longWay);
  element.dataset.count = String(longWays.length);
  element.textContent = longWays.length
    ? 'For the current keyframes, φ takes the long way ' +
      longWays
        .map(
          (d) =>
            `from keyframe ${d.index + 1} to ${next(d.index)} (|Δφ| = ${(d.phiDistance * RAD2DEG).toFixed(0)}° ` +
            `for a turn of ${(d.angle * RAD2DEG).toFixed(0)}°)`,
        )
        .join('; ') +
      `: the ${labelsOf(PHI_SCHEMES)} schemes, which average φ, swing the object round there; ` +
      `${labelsOf(RELATIVE_SCHEMES)} do not.`
    : 'For the current keyframes, φ takes the short way between every two keyframes: load the ' +
      '“Crossing θ = π” preset to see the long way.';
  const halfTurns = detours.filter((d) => d.nearHalfTurn);
  element.dataset.halfTurns = String(halfTurns.length);
  if (halfTurns.length) {
    const pairs = halfTurns.map(
      (d) => `${d.index + 1} to ${next(d.index)} (${(d.angle * RAD2DEG).toFixed(1)}°)`,
    );
    element.textContent +=
      ` Keyframes ${pairs.join('; ')} are nearly a half turn apart: the shortest arc between ` +
      'them is almost ambiguous, so every scheme, SLERP and log-exp too, can swing round the ' +
      'other way at a small turn of either (shaded in the plots).';
  }
}

/** @type {import('../slots.js').MakeFigure} */
export const detoursFigure = ({ app }) => {
  const element = h('p', { id: 'keyframe-detours', class: 'live-note', 'aria-live': 'polite' });
  return {
    element,
    update: () => describeDetours(element, app.keyframeDetours, app.keyframes.length),
  };
};
