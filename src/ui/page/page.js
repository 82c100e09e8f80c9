// The class page around the sketch: "Save and share", the live views (plots, φ-ball) and the
// write-up (sections 1–6) with its live parts. One entry point, initPage(app), called from
// src/main.js once `app` exists. Everything it shows is derived from `app` after each change.
import 'katex/dist/katex.min.css';
import '../../styles/page.css';
import './tex.js';
import { PHI_SCHEMES, RELATIVE_SCHEMES, SCHEMES } from '../../math/path.js';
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
import { browserStorage } from '../../state/storage.js';
import { listWords, messageOf } from '../../state/messages.js';
import {
  createSavedWorkBanners,
  createSharingToolbar,
  createStatus,
  download,
  startSavedWork,
} from '../sharing/index.js';
import { h } from '../dom.js';
import { computeFacts, slowFactsSteps } from './facts.js';
import { createAntipodalFigure } from './figures/antipodalFigure.js';
import { createColumnsFigure } from './figures/columnsFigure.js';
import {
  createCrossingsNote,
  createNearPiTable,
  createReDerivingNote,
} from './figures/factTables.js';
import { createGeodesicFigure } from './figures/geodesicFigure.js';
import { createVelocityFigure } from './figures/velocityFigure.js';
import { renderSectionsBeforeJumps } from './jumps.js';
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

/** The labels of `ids` as one phrase ("Linear, 4-point and 6-point"). */
const labelsOf = (ids) => listWords(ids.map((id) => SCHEMES.find((s) => s.id === id).label));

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
      `: the ${labelsOf(PHI_SCHEMES)} schemes, which average φ, swing the object round there; ` +
      `${labelsOf(RELATIVE_SCHEMES)} do not.`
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
 * Computes the write-up's slower figures in small batches between frames, so the page stays
 * responsive, once the reader comes near either of their notes (a page load never pays for
 * them), and fills the notes; sets `root.dataset.slowFacts` to 'ready' when done.
 */
function fillSlowFactsWhenNear(root, notes, status) {
  const targets = [notes.crossingsNote.element, notes.reDerivingNote.element];
  if (typeof IntersectionObserver !== 'function') {
    fillSlowFacts(root, notes, status);
    return;
  }
  const observer = new IntersectionObserver(
    (entries) => {
      if (!entries.some((e) => e.isIntersecting)) return;
      observer.disconnect();
      fillSlowFacts(root, notes, status);
    },
    { rootMargin: '600px 0px' },
  );
  for (const target of targets) observer.observe(target);
}

/** Computes the slower figures in batches between frames and fills their notes. */
function fillSlowFacts(root, { crossingsNote, reDerivingNote }, status) {
  const steps = slowFactsSteps();
  const next = () => {
    try {
      const step = steps.next();
      if (!step.done) {
        setTimeout(next, 0);
        return;
      }
      crossingsNote.fill(step.value.crossings, step.value.angles);
      reDerivingNote.fill(step.value.reDeriving, step.value.sets);
      root.dataset.slowFacts = 'ready';
    } catch (err) {
      status.error(
        `The write-up's figures on random keyframes could not be computed: ${err.message}`,
      );
    }
  };
  setTimeout(next, 0);
}

/**
 * Builds the page into `root` (default #writeup), goes on saving the setup that main.js
 * restored (`restored`, from restoreSetup; without it the setup is restored here), and keeps
 * every live part in step with `app`. Returns the parts and `stats` ({ updateMs }).
 */
export function initPage(
  app,
  {
    root = document.getElementById('writeup'),
    storage = browserStorage(),
    location = window.location,
    history = window.history,
    restored = null,
    status = createStatus(),
    savedWork = null,
  } = {},
) {
  const toolbar = createSharingToolbar(app, {
    status,
    location,
    savingOff: !storage,
    extras: [createPresentToggle(storage)],
  });
  const plots = createPlots();
  const ball = createPhiBall();
  const step = createStepThrough(app);
  const directR = createDirectR();
  const invariance = createInvariance(app);
  const sideBySide = createSideBySide(app, status);
  const smoothness = createSmoothnessTable(app);
  const acceleration = createAccelerationPlot(app);
  const detours = h('p', { id: 'keyframe-detours', class: 'live-note', 'aria-live': 'polite' });
  const facts = computeFacts();
  const geodesic = createGeodesicFigure();
  const columns = createColumnsFigure();
  const antipodal = createAntipodalFigure();
  const velocity = createVelocityFigure();
  const crossingsNote = createCrossingsNote();
  const reDerivingNote = createReDerivingNote();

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
  const sections = buildSections(
    {
      rodriguesTable: createRodriguesTable(),
      nearPiTable: createNearPiTable(facts.nearPi),
      geodesic: geodesic.element,
      columns: columns.element,
      antipodal: antipodal.element,
      velocity: velocity.element,
      crossings: crossingsNote.element,
      reDeriving: reDerivingNote.element,
      showSameAxis: h(
        'p',
        {},
        h(
          'button',
          {
            type: 'button',
            id: 'show-same-axis',
            onclick: () => {
              app.loadPreset('same-axis');
              app.setScheme('four-point');
              status.info('Loaded “Same axis” with 4-point: see the angular-speed plot.');
            },
          },
          'Show it: load “Same axis” with 4-point',
        ),
      ),
      stepThrough: step.element,
      directR: directR.element,
      repair: directR.repairElement,
      invariance: invariance.element,
      detours,
      sideBySide: sideBySide.element,
      smoothnessTable: smoothness.element,
      acceleration: acceleration.element,
    },
    facts,
  );
  root.replaceChildren(toolbar, live, h('article', { class: 'writeup' }, contents, ...sections));
  antipodal.show(150);
  renderSectionsBeforeJumps(root);
  fillSlowFactsWhenNear(root, { crossingsNote, reDerivingNote }, status);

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
    const longWays = app.keyframeDetours.filter((d) => d.longWay);
    const shaded = [settings.scheme, settings.compareScheme].some((s) => PHI_SCHEMES.includes(s));
    plots.update({
      current,
      compare,
      longWays: shaded ? longWays.map((d) => [d.index, d.index + 1]) : [],
    });
    acceleration.update({ label: current.label });
    ball.update({
      current: { label: current.label, ...currentDiag },
      compare: compare && { label: compare.label, ...compare.diag },
      keyframePhi: settings.keyframes.map((k) => RToPhiUnchecked(k.rotation, new Float64Array(3))),
    });
    directR.update(settings, directRShown());
    describeDetours(detours, app.keyframeDetours, settings.keyframes.length);
    geodesic.update(settings.keyframes);
    columns.update(settings.keyframes);
    velocity.update(app.frames, current.label);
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
  // A heavy refresh waits for the end of a drag (not only a pause in it), so that the sketch
  // keeps its frame rate while a keyframe is held at the limits of src/math/limits.js.
  const fastLater = () => {
    if (app.inGesture) fastTimer = setTimeout(fastLater, PAUSE_DELAY);
    else {
      fastPending = false;
      dirty = true;
    }
  };
  const slowLater = () => {
    if (app.inGesture && Math.max(stats.updateMs, stats.slowMs) > FRAME_BUDGET) {
      slowTimer = setTimeout(slowLater, PAUSE_DELAY);
    } else refreshSlow();
  };
  const markDirty = () => {
    const heavy = stats.updateMs > FRAME_BUDGET;
    clearTimeout(fastTimer);
    if (heavy) {
      fastPending = true;
      fastTimer = setTimeout(fastLater, PAUSE_DELAY);
    } else dirty = true;
    clearTimeout(slowTimer);
    slowTimer = setTimeout(slowLater, heavy ? 2 * PAUSE_DELAY : SLOW_DELAY);
  };

  // main.js starts the saved-work session before the write-up; started here only without it.
  if (!savedWork) {
    savedWork = startSavedWork(app, { storage, location, history, status, win: window, restored });
    (document.getElementById('app') ?? root).before(
      createSavedWorkBanners(savedWork, { download }),
    );
  }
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
        status.error(`The live figures could not be updated. ${messageOf(err)}`);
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

  return { status, plots, ball, step, directR, invariance, sideBySide, stats, refresh, savedWork };
}
