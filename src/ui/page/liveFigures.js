// The page's live figures, each in the one figure contract page.js drives: a Figure is
// { element, update?(app), updateSlow?(app), setTime?(t) }. `update` follows a change of the
// keyframes or settings (once per animation frame, after a drag when it is slow), `updateSlow`
// the slower measurements (after a pause in the changes), `setTime(t)` the playback time, t in
// keyframe intervals. Each figure reads what it shows from `app` (the store derives and caches
// the frames and diagnostics), so the page only forwards the store's events.
import { PHI_SCHEMES, RELATIVE_SCHEMES, schemeLabel } from '../../math/path.js';
import { RAD2DEG } from '../../math/angles.js';
import { RToPhiUnchecked } from '../../math/rotation.js';
import { listWords } from '../../state/messages.js';
import { h } from '../dom.js';
import { readSettings } from '../setup.js';
import {
  createAccelerationPlot,
  createDirectR,
  createInvariance,
  createPhiBall,
  createPlots,
  createRodriguesTable,
  createSideBySide,
  createSmoothnessTable,
  createStepThrough,
} from './figures/index.js';
import { createAntipodalFigure } from './figures/antipodalFigure.js';
import { createColumnsFigure } from './figures/columnsFigure.js';
import {
  createCrossingsNote,
  createNearPiTable,
  createReDerivingNote,
} from './figures/factTables.js';
import { createGeodesicFigure } from './figures/geodesicFigure.js';
import { createVelocityFigure } from './figures/velocityFigure.js';
import figureData from 'virtual:figure-data';

/**
 * @typedef {object} Figure
 * @property {HTMLElement} element
 * @property {(app: import('../../app.js').PoseApp) => void} [update] after a change of the keyframes or settings
 * @property {(app: import('../../app.js').PoseApp) => void} [updateSlow] the slower measurements, after a pause
 * @property {(t: number) => void} [setTime] playback time, in keyframe intervals
 */

/** The labels of `ids` as one phrase ("Linear, 4-point and 6-point"). @param {readonly string[]} ids */
const labelsOf = (ids) => listWords(ids.map(schemeLabel));

/** The frame index at time t of the shown path. @param {import('../../app.js').PoseApp} app @param {number} t */
const frameAt = (app, t) => Math.round(t * 2 ** app.levels);

/**
 * Says, for the current keyframes, where averaging φ takes the long way round, and where
 * consecutive keyframes are nearly a half turn apart (the shortest arc is then ambiguous).
 * @param {HTMLElement} element
 * @param {{ index: number, longWay: boolean, nearHalfTurn: boolean, phiDistance: number, angle: number }[]} detours
 * @param {number} keyframeCount
 */
export function describeDetours(element, detours, keyframeCount) {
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

/** Diagnostics of the shown scheme and of the compared one. @param {import('../../app.js').PoseApp} app */
function shownDiagnostics(app) {
  const settings = readSettings(app);
  const current = { label: schemeLabel(settings.scheme), diag: app.diagnosticsOf(settings.scheme) };
  const compare = settings.compareScheme
    ? {
        label: schemeLabel(settings.compareScheme),
        diag: app.diagnosticsOf(settings.compareScheme),
      }
    : null;
  return { settings, current, compare };
}

/**
 * The live figures: `live`, the views above the write-up (plots, φ-ball), made at once, and
 * `factories`, one per slot name of src/ui/page/slots.js, each making its Figure when its
 * section goes into the page.
 * @param {import('../../app.js').PoseApp} app the store
 * @param {{ status: import('../sharing/sharing.js').Status, onShowSameAxis: () => void }} options
 * @returns {{ live: { plots: Figure, ball: Figure }, factories: Record<string, () => Figure> }}
 */
export function createLiveFigures(app, { status, onShowSameAxis }) {
  const plots = createPlots();
  const ball = createPhiBall();
  // The store's direct-R frames and diagnostics (the shown ones when the sketch shows direct-R).
  const directRShown = () => ({ frames: app.framesOf('direct-r'), diag: app.diagnosticsOf('direct-r') }); // prettier-ignore
  /** @type {ReturnType<typeof createDirectR> | null} */
  let directR = null;
  const sharedDirectR = () => (directR ??= createDirectR());

  const live = {
    plots: {
      element: plots.element,
      update() {
        const { settings, current, compare } = shownDiagnostics(app);
        const shaded = [settings.scheme, settings.compareScheme].some((s) => s !== null && PHI_SCHEMES.includes(s)); // prettier-ignore
        const longWays = app.keyframeDetours.filter((d) => d.longWay);
        plots.update({
          current,
          compare,
          longWays: shaded ? longWays.map((d) => [d.index, d.index + 1]) : [],
        });
      },
      setTime: (/** @type {number} */ t) => plots.setTime(t),
    },
    ball: {
      element: ball.element,
      update() {
        const { settings, current, compare } = shownDiagnostics(app);
        ball.update({
          current: { label: current.label, ...current.diag },
          compare: compare && { label: compare.label, ...compare.diag },
          keyframePhi: settings.keyframes.map((k) => RToPhiUnchecked(k.rotation, new Float64Array(3))), // prettier-ignore
        });
      },
      setTime: (/** @type {number} */ t) => ball.setFrame(frameAt(app, t)),
    },
  };

  /** @type {Record<string, () => Figure>} */
  const factories = {
    columns() {
      const columns = createColumnsFigure();
      return { element: columns.element, update: () => columns.update(app.keyframes) };
    },
    geodesic() {
      const geodesic = createGeodesicFigure();
      return { element: geodesic.element, update: () => geodesic.update(app.keyframes) };
    },
    rodriguesTable: () => ({ element: createRodriguesTable(figureData.rodrigues) }),
    nearPiTable: () => ({
      element: createNearPiTable(figureData.nearPi.rows, figureData.nearPi.law),
    }),
    showSameAxis: () => ({
      element: h(
        'p',
        {},
        h(
          'button',
          { type: 'button', id: 'show-same-axis', onclick: onShowSameAxis },
          'Show it: load “Same axis” with 4-point',
        ),
      ),
    }),
    reDeriving: () => ({ element: createReDerivingNote(figureData.nearPiSets) }),
    crossings: () => ({ element: createCrossingsNote(figureData.nearPiSets) }),
    stepThrough() {
      const step = createStepThrough(app);
      return {
        element: step.element,
        update: () => step.update(),
        setTime: (t) => step.followFrame(frameAt(app, t)),
      };
    },
    directR() {
      const figure = sharedDirectR();
      return {
        element: figure.element,
        update: () => figure.update(readSettings(app), directRShown()),
      };
    },
    repair() {
      const figure = sharedDirectR();
      return {
        element: figure.repairElement,
        updateSlow: () =>
          figure.updateRepair(readSettings(app), app.framesOf('log-exp'), directRShown()),
      };
    },
    antipodal() {
      const antipodal = createAntipodalFigure();
      antipodal.show(150);
      return { element: antipodal.element };
    },
    detours() {
      const element = h('p', { id: 'keyframe-detours', class: 'live-note', 'aria-live': 'polite' }); // prettier-ignore
      return {
        element,
        update: () => describeDetours(element, app.keyframeDetours, app.keyframes.length),
      };
    },
    invariance() {
      const invariance = createInvariance(app);
      return { element: invariance.element, updateSlow: () => invariance.update() };
    },
    velocity() {
      const velocity = createVelocityFigure();
      return {
        element: velocity.element,
        update: () => velocity.update(app.frames, schemeLabel(app.scheme)),
      };
    },
    sideBySide: () => ({ element: createSideBySide(app, status).element }),
    acceleration() {
      const acceleration = createAccelerationPlot(app);
      return {
        element: acceleration.element,
        update: () => acceleration.update({ label: schemeLabel(app.scheme) }),
        setTime: (t) => acceleration.setTime(t),
      };
    },
    smoothnessTable() {
      const smoothness = createSmoothnessTable(app);
      return { element: smoothness.element, updateSlow: () => smoothness.update() };
    },
  };
  return { live, factories };
}
