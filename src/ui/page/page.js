// The class page around the sketch: "Save and share", the live views (plots, φ-ball) and the
// write-up (sections 1–6) with its live parts. One entry point, initPage(app), called from
// src/main.js once `app` exists. Everything it shows is derived from `app` after each change.
import 'katex/dist/katex.min.css';
import '../../styles/page.css';
import { SCHEMES } from '../../math/path.js';
import { RToPhiUnchecked } from '../../math/rotation.js';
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
import {
  createSharingToolbar,
  createStatus,
  restoreOnLoad,
  startAutosave,
} from '../sharing/index.js';
import { h } from '../dom.js';
import { createPresentToggle } from './present.js';
import { buildSections } from './sections/index.js';
import { readSettings } from '../setup.js';

/** Milliseconds of quiet after a change before the slower figures are recomputed. */
const SLOW_DELAY = 150;
/**
 * A refresh of the live views that took longer than this (ms) is too slow to repeat at every
 * animation frame of a drag (at 20 keyframes it takes about 20 ms at 5 levels and 100–300 ms
 * at 8 here, mostly diagnosing the direct-R frames); the views then wait for a pause of
 * PAUSE_DELAY ms in the changes instead, and the sketch keeps its frame rate.
 */
const FRAME_BUDGET = 6;
const PAUSE_DELAY = 150;

const labelOf = (id) => SCHEMES.find((s) => s.id === id)?.label ?? id;

/** localStorage, or null where the browser blocks it. */
function browserStorage() {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

const CONTENTS = [
  ['problem', 'The problem'],
  ['rodrigues', 'Rotation matrix ⇄ rotation vector'],
  ['subdivision', 'Subdivision'],
  ['direct-r', 'What goes wrong with direct-R'],
  ['strange-movements', 'Strange movements'],
  ['smoothness', 'Linear vs 4-point'],
  ['smoother', 'Smoother than 4-point'],
];

const DEG = 180 / Math.PI;

/**
 * Says, for the current keyframes, where averaging φ takes the long way round, and where
 * consecutive keyframes are nearly a half turn apart (the shortest arc is then ambiguous).
 */
function describeDetours(element, detours, keyframeCount) {
  const longWays = detours.filter((d) => d.longWay);
  element.dataset.count = String(longWays.length);
  element.textContent = longWays.length
    ? 'For the current keyframes, φ takes the long way ' +
      longWays
        .map(
          (d) =>
            `from keyframe ${d.index + 1} to ${((d.index + 1) % keyframeCount) + 1} (|Δφ| = ${(d.phiDistance * DEG).toFixed(0)}° ` +
            `for a turn of ${(d.angle * DEG).toFixed(0)}°)`,
        )
        .join('; ') +
      ': the linear and 4-point schemes swing the object round there, SLERP and log-exp do not.'
    : 'For the current keyframes, φ takes the short way between every two keyframes: load the ' +
      '“Crossing θ = π” preset to see the long way.';
  const halfTurns = detours.filter((d) => d.nearHalfTurn);
  element.dataset.halfTurns = String(halfTurns.length);
  if (halfTurns.length) element.textContent += ' ' + halfTurnNote(halfTurns, keyframeCount);
}

/** The note on keyframes nearly a half turn apart, where no scheme can promise a side. */
function halfTurnNote(halfTurns, n) {
  const pairs = halfTurns.map(
    (d) => `${d.index + 1} to ${((d.index + 1) % n) + 1} (${(d.angle * DEG).toFixed(1)}°)`,
  );
  return (
    `Keyframes ${pairs.join('; ')} are nearly a half turn apart: the shortest arc between ` +
    'them is almost ambiguous, so every scheme, SLERP and log-exp too, can swing round the ' +
    'other way at a small turn of either (shaded in the plots).'
  );
}

/**
 * Builds the page into `root` (default #writeup), restores the saved or linked setup, and
 * keeps every live part in step with `app`. Returns the parts and `stats` ({ updateMs }).
 */
export function initPage(
  app,
  {
    root = document.getElementById('writeup'),
    storage = browserStorage(),
    location = window.location,
    history = window.history,
  } = {},
) {
  const status = createStatus();
  const toolbar = createSharingToolbar(app, {
    status,
    location,
    extras: [createPresentToggle(storage)],
  });
  const plots = createPlots();
  const ball = createPhiBall();
  const step = createStepThrough(app);
  const directR = createDirectR();
  const invariance = createInvariance(app);
  const sideBySide = createSideBySide(app, status);
  const smoothness = createSmoothnessTable(app);
  const acceleration = createAccelerationPlot();
  const detours = h('p', { id: 'keyframe-detours', class: 'live-note', 'aria-live': 'polite' });

  const live = h(
    'section',
    { id: 'live', class: 'live', 'aria-labelledby': 'live-title' },
    h('h2', { id: 'live-title' }, 'Live views'),
    h(
      'p',
      { class: 'toolbar-note' },
      'For the scheme shown in the sketch (and the comparison scheme in compare mode). ',
      'The lines follow the animation; dashed lines mark jumps across θ = π.',
    ),
    h('div', { class: 'live-grid' }, plots.element, ball.element),
  );
  const contents = h(
    'nav',
    { class: 'contents', 'aria-label': 'Sections' },
    h(
      'ol',
      {},
      CONTENTS.map(([id, title]) => h('li', {}, h('a', { href: `#${id}` }, title))),
    ),
  );
  const sections = buildSections({
    rodriguesTable: createRodriguesTable(),
    stepThrough: step.element,
    directR: directR.element,
    repair: directR.repairElement,
    invariance: invariance.element,
    detours,
    sideBySide: sideBySide.element,
    smoothnessTable: smoothness.element,
    acceleration: acceleration.element,
  });
  root.replaceChildren(toolbar, live, h('article', { class: 'writeup' }, contents, ...sections));

  const stats = { updateMs: 0, slowMs: 0 };
  // The store's direct-R frames and diagnostics (the shown ones when the sketch shows direct-R).
  const directRShown = () => ({
    frames: app.framesOf('direct-r'),
    diag: app.diagnosticsOf('direct-r'),
  });

  /** Recomputes what depends on the keyframes and settings (once per animation frame). */
  const refresh = () => {
    const start = performance.now();
    const settings = readSettings(app);
    const currentDiag = app.diagnosticsOf(settings.scheme);
    let compare = null;
    if (settings.compareScheme) {
      compare = {
        label: labelOf(settings.compareScheme),
        diag: app.diagnosticsOf(settings.compareScheme),
      };
    }
    const current = { label: labelOf(settings.scheme), diag: currentDiag };
    plots.update({ current, compare });
    acceleration.update({ label: current.label, frames: app.frames });
    ball.update({
      current: { label: current.label, ...currentDiag },
      compare: compare && { label: compare.label, ...compare.diag },
      keyframePhi: settings.keyframes.map((k) => RToPhiUnchecked(k.rotation, new Float64Array(3))),
    });
    directR.update(settings, directRShown());
    describeDetours(detours, app.keyframeDetours, settings.keyframes.length);
    step.update();
    stats.updateMs = performance.now() - start;
    root.dataset.updateMs = stats.updateMs.toFixed(2);
  };

  /** The slower figures: invariance for five schemes, the repaired direct-R. */
  const refreshSlow = () => {
    // The repair reuses the direct-R frames of the fast refresh: bring those up to date first.
    if (dirty || fastPending) {
      clearTimeout(fastTimer);
      fastPending = false;
      dirty = false;
      refresh();
    }
    const start = performance.now();
    const settings = readSettings(app);
    invariance.update();
    smoothness.update();
    directR.updateRepair(settings, app.framesOf('log-exp'), directRShown());
    stats.slowMs = performance.now() - start;
    root.dataset.slowMs = stats.slowMs.toFixed(2);
    root.dataset.updated = String(Number(root.dataset.updated ?? 0) + 1);
  };

  let dirty = true;
  let slowTimer = null;
  let fastTimer = null;
  let fastPending = false;
  const markDirty = () => {
    const heavy = stats.updateMs > FRAME_BUDGET;
    clearTimeout(fastTimer);
    if (heavy) {
      fastPending = true;
      fastTimer = setTimeout(() => {
        fastPending = false;
        dirty = true;
      }, PAUSE_DELAY);
    } else dirty = true;
    clearTimeout(slowTimer);
    slowTimer = setTimeout(refreshSlow, heavy ? 2 * PAUSE_DELAY : SLOW_DELAY);
  };

  restoreOnLoad(app, { storage, location, history, status });
  if (storage) startAutosave(app, storage, status);
  // Only keyframes and settings change what the page shows; view changes include the page's
  // own overlays, which must not trigger a recomputation of themselves.
  app.subscribe((_app, change) => {
    if (change?.kind !== 'playback' && change?.kind !== 'view') markDirty();
  });
  markDirty();

  const tick = () => {
    if (dirty) {
      dirty = false;
      try {
        refresh();
      } catch (err) {
        status.error(`The live figures could not be updated: ${err.message}`);
      }
    }
    const i = app.frameIndex ?? 0;
    plots.setTime(i / 2 ** app.levels);
    acceleration.setTime(i / 2 ** app.levels);
    ball.setFrame(i);
    step.followFrame(i);
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);

  return { status, plots, ball, step, directR, invariance, sideBySide, stats, refresh };
}
