// The live views above the write-up, for the scheme the sketch shows and the compared one: the
// plots (angular speed, φ, jumps; uPlot, a lazy chunk) and the φ-ball, both following the time.
import { PHI_SCHEMES, schemeLabel } from '../../../math/path.js';
import { RToPhiUnchecked } from '../../../math/rotation.js';
import { readSettings } from '../../setup.js';
import { createPlots } from './lazyPlots.js';
import { createPhiBall } from './phiBall.js';
import { frameAt } from './playback.js';

/** @typedef {import('../slots.js').MakeFigure} MakeFigure */

/** Diagnostics of the shown scheme and of the compared one. @param {import('../../../app.js').PoseApp} app */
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
 * The plots, with the keyframe intervals where φ takes the long way shaded when the shown or
 * compared scheme averages φ.
 * @type {MakeFigure}
 */
export const plotsFigure = ({ app }) => {
  const plots = createPlots();
  return {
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
    setTime: (t) => plots.setTime(t),
  };
};

/** @type {MakeFigure} */
export const ballFigure = ({ app }) => {
  const ball = createPhiBall();
  return {
    element: ball.element,
    update() {
      const { settings, current, compare } = shownDiagnostics(app);
      ball.update({
        current: { label: current.label, ...current.diag },
        compare: compare && { label: compare.label, ...compare.diag },
        keyframePhi: settings.keyframes.map((k) => RToPhiUnchecked(k.rotation, new Float64Array(3))), // prettier-ignore
      });
    },
    setTime: (t) => ball.setFrame(frameAt(app, t)),
  };
};
