// The figures' scheduler: makes each figure from its entry of the registry (slots.js) when its
// place goes into the page, and runs it from the store's events and nothing else:
// 'keyframes' and 'settings' make due the figures that follow them, whose `update` then runs
// at the next animation frame (`fast`) or after a pause in the changes (`slow`); 'playback'
// gives `setTime` to the figures that follow the time; 'gesture' (the end of a drag) releases
// what a drag held back. A figure in a part the browser skips (a section, the live views) is
// not run but owed (`data-figures-owed` on its part), and paid when the part nears the
// viewport, before printing, or after a quiet time anyway (src/ui/page/shownSections.js says
// which are shown).
import { nextTask } from '../../tasks.js';
import { messageOf } from '../../state/messages.js';
import { idle, importChunk } from '../lazy.js';
import { FIGURES } from './slots.js';
import { PART_SELECTOR } from './shownSections.js';

/**
 * @typedef {import('./slots.js').Figure} Figure
 * @typedef {import('./slots.js').FigureEntry} FigureEntry
 * @typedef {import('./slots.js').MakeFigure} MakeFigure
 * @typedef {import('./slots.js').Dependency} Dependency
 */

/** Milliseconds of quiet after a change before the slower figures are recomputed. */
const SLOW_DELAY = 150;
/**
 * A refresh of the live views that took longer than this (ms) is too slow to repeat at every
 * animation frame of a drag (a long path's takes far longer, mostly diagnosing the direct-R
 * frames: docs/benchmarks.json: limits.16x8.writeup); the views then wait for the end of the
 * drag (the store's 'gesture' event) or, outside a drag, for a pause of PAUSE_DELAY ms in the
 * changes, and the sketch keeps its frame rate.
 */
const FRAME_BUDGET = 6;
const PAUSE_DELAY = 150;

/**
 * A pass over the figures yields to the browser once it has run this long (ms), so that no
 * task of the write-up holds the main thread for long (the bench: bench/longTasks.js).
 */
const SLICE = 12;
/** Milliseconds without a change after which far figures catch up anyway (catchUpLater). */
const CATCH_UP = 5000;

/**
 * Which of the figures that follow the playback time are on the screen. While playing, only
 * those are drawn each frame: a canvas redrawn near but off the screen (the φ-ball's) adds to
 * every playing frame (at 4× CPU it added a large share to a playing load's total blocking
 * time, docs/benchmarks.json: longTasks.page.blocking). `onShown(figure)` is called when one
 * comes on the screen.
 * @param {(figure: Figure) => void} onShown
 */
function watchOnScreen(onShown) {
  /** @type {WeakSet<Figure>} */
  const visible = new WeakSet();
  /** @type {WeakMap<Element, Figure>} */
  const figureOf = new WeakMap();
  const observer =
    typeof IntersectionObserver === 'undefined'
      ? null
      : new IntersectionObserver((entries) => {
          for (const entry of entries) {
            const figure = figureOf.get(entry.target);
            if (!figure) continue;
            // A figure without a box of its own (display: contents, the plots) is taken as
            // on the screen: its parts are not watched.
            const { width, height } = entry.boundingClientRect;
            if (!entry.isIntersecting && (width > 0 || height > 0)) visible.delete(figure);
            else if (!visible.has(figure)) {
              visible.add(figure);
              onShown(figure);
            }
          }
        });
  return {
    /** @param {Figure} figure */
    watch(figure) {
      if (figureOf.has(figure.element)) return;
      figureOf.set(figure.element, figure);
      if (observer) observer.observe(figure.element);
      else visible.add(figure);
    },
    /** @param {Figure} figure */
    has: (figure) => visible.has(figure),
  };
}

/**
 * Refuses `figure`, made for entry `name`, when it does not fit what the entry says it follows:
 * an `update` exactly when it follows the keyframes or settings, a `setTime` exactly when it
 * follows the time.
 * @param {string} name
 * @param {FigureEntry} entry
 * @param {Figure} figure
 */
export function checkFigure(name, entry, figure) {
  if (!figure?.element) {
    throw new Error(`The figure "${name}" was made without an element`);
  }
  const changes = entry.follows.some((d) => d === 'keyframes' || d === 'settings');
  if (changes !== (typeof figure.update === 'function')) {
    throw new Error(
      changes
        ? `The figure "${name}" follows ${entry.follows.join(' and ')} but has no update()`
        : `The figure "${name}" has an update() but follows neither the keyframes nor the settings`,
    );
  }
  if (entry.follows.includes('time') !== (typeof figure.setTime === 'function')) {
    throw new Error(
      figure.setTime
        ? `The figure "${name}" has a setTime() but does not follow the time`
        : `The figure "${name}" follows the time but has no setTime()`,
    );
  }
}

/**
 * The scheduler of the page's figures.
 * @param {{ app: import('../../app.js').PoseApp, status: import('../sharing/sharing.js').Status,
 *   root: HTMLElement, shown: import('./shownSections.js').ShownSections,
 *   fields: { release: (section: Element | null) => void, releaseNext: () => boolean } }} options
 *   `root` holds the live views and the sections and gets the refresh signals
 *   (`data-updated`, `data-update-ms`, `data-slow-ms`); `fields` the sections' held form
 *   fields (sections.js).
 */
export function createScheduler({ app, status, root, shown, fields }) {
  const context = { app, status };
  /** @type {Map<string, Promise<MakeFigure>>} */
  const loads = new Map();
  /** @type {Map<string, Figure>} the figures made, by name */
  const figures = new Map();
  /** @type {Map<Figure, FigureEntry>} */
  const entryOf = new Map();
  /** The figures whose `update` has not run since what they follow changed. */
  const due = /** @type {Set<Figure>} */ (new Set());
  /** The due figures a pass skipped, their section not shown: paid when it is (payOwed). */
  const owed = /** @type {Set<Figure>} */ (new Set());
  let started = false;
  const stats = { updateMs: 0, slowMs: 0 };

  const onScreen = watchOnScreen((figure) => {
    if (app.playing && shown.isShown(figure.element)) figure.setTime?.(playbackTime());
  });

  /** The registry's entry named `name`, or throws. @param {string} name */
  const entryNamed = (name) => {
    if (!Object.hasOwn(FIGURES, name)) {
      throw new Error(`The write-up places a figure "${name}" the page does not have`);
    }
    return FIGURES[name];
  };
  /** Starts loading the module of figure `name` (once). @param {string} name */
  const preload = (name) => {
    if (!Object.hasOwn(FIGURES, name) || loads.has(name)) return;
    // A chunk that fails to load has the kept copy checked, as the page's other parts do.
    const load = importChunk(`the figure “${FIGURES[name].description}”`, FIGURES[name].load);
    // Its failure is reported where the figure is placed (sectionElement), not as unhandled.
    load.catch(() => {});
    loads.set(name, load);
  };
  /**
   * Resolves to the figure `name`, made (and due) the first time, the same one after.
   * @param {string} name
   */
  async function figureOf(name) {
    const entry = entryNamed(name);
    preload(name);
    const make = await loads.get(name);
    const made = figures.get(name);
    if (made) return made;
    if (typeof make !== 'function') throw new Error(`The module of the figure "${name}" makes none`); // prettier-ignore
    const figure = make(context);
    checkFigure(name, entry, figure);
    figures.set(name, figure);
    entryOf.set(figure, entry);
    if (figure.update) due.add(figure);
    // A figure made once the page runs (a section saved on the dev server) is run at once.
    if (started) markDirty(null);
    return figure;
  }
  /** After a section is in the page: its figures that follow the time are watched. */
  const placed = () => {
    for (const figure of figures.values()) if (figure.setTime) onScreen.watch(figure);
  };

  /** @type {Record<'fast' | 'slow', number>} */
  const generation = { fast: 0, slow: 0 };
  /**
   * Runs the update of every due figure of `cost`, yielding between figures once a slice of
   * SLICE ms is used (a new pass of the same cost started meanwhile replaces this one).
   * Resolves to the milliseconds the figures took, or null when replaced.
   * @param {'fast' | 'slow'} cost
   */
  const runPass = async (cost) => {
    const id = ++generation[cost];
    let slice = performance.now();
    let total = 0;
    for (const figure of [...due]) {
      if (entryOf.get(figure)?.cost !== cost) continue;
      if (!shown.isShown(figure.element)) {
        owe(figure);
        continue;
      }
      if (performance.now() - slice > SLICE) {
        await nextTask();
        if (id !== generation[cost]) return null;
        slice = performance.now();
      }
      if (!due.has(figure)) continue;
      const start = performance.now();
      runUpdate(figure);
      total += performance.now() - start;
    }
    return id === generation[cost] ? total : null;
  };

  /**
   * The playback time in keyframe intervals, as the figures' setTime takes it. (A declaration:
   * payOwed, which calls it, runs from the first section on.)
   */
  function playbackTime() {
    return (app.frameIndex ?? 0) / 2 ** app.levels;
  }
  /** Runs the update of `figure`; it is then no longer due. @param {Figure} figure */
  function runUpdate(figure) {
    due.delete(figure);
    owed.delete(figure);
    try {
      figure.update?.();
    } catch (err) {
      status.error(`The live figures could not be updated. ${messageOf(err)}`);
    }
  }
  /** Records that `figure`, in a skipped part, has not run. @param {Figure} figure */
  function owe(figure) {
    owed.add(figure);
    figure.element.closest(PART_SELECTOR)?.setAttribute('data-figures-owed', '');
    catchUpLater();
  }
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let catchUpTimer;
  /**
   * After CATCH_UP ms without a change, the figures still owed are brought up to date anyway,
   * one when the browser is idle, so that a far figure's text is true for a reader who does
   * not scroll to it (a screen reader, find-in-page); loading and drags do not pay for it.
   */
  function catchUpLater() {
    clearTimeout(catchUpTimer);
    catchUpTimer = setTimeout(() => idle(catchUpOne), CATCH_UP);
  }
  function catchUpOne() {
    const [figure] = owed;
    if (!figure) {
      if (fields.releaseNext()) idle(catchUpOne);
      return;
    }
    const section = figure.element.closest('.writeup-section');
    if (section) fields.release(section);
    payFigures([figure], { now: true }).then(() => {
      figure.setTime?.(playbackTime());
      // On until no figure is owed and no section holds fields.
      idle(catchUpOne);
    });
  }
  /**
   * Brings the figures of `section` (of every section: null) up to date and gives them the
   * playback time, yielding between figures once a slice of SLICE ms is used (`now`: at once,
   * for printing). A section with no figure owed left loses its `data-figures-owed`.
   * @param {Element | null} section
   * @param {{ now?: boolean }} [options]
   */
  async function payOwed(section, { now = false } = {}) {
    const inSection = (/** @type {Figure} */ f) => !section || section.contains(f.element);
    await payFigures([...owed].filter(inSection), { now });
    const t = playbackTime();
    for (const figure of figures.values()) if (inSection(figure)) figure.setTime?.(t);
  }
  /**
   * Runs the owed updates of `list`, the fast figures first, yielding as payOwed says; then
   * the sections with no figure owed lose their `data-figures-owed`.
   * @param {Figure[]} list
   * @param {{ now: boolean }} options
   */
  async function payFigures(list, { now }) {
    let slice = performance.now();
    for (const cost of /** @type {const} */ (['fast', 'slow'])) {
      for (const figure of list) {
        if (entryOf.get(figure)?.cost !== cost || !owed.has(figure)) continue;
        if (!now && performance.now() - slice > SLICE) {
          await nextTask();
          slice = performance.now();
          if (!owed.has(figure)) continue;
        }
        runUpdate(figure);
      }
    }
    for (const s of Array.from(root.querySelectorAll('[data-figures-owed]'))) {
      if (![...owed].some((f) => s.contains(f.element))) s.removeAttribute('data-figures-owed');
    }
  }

  /** Brings every due fast figure up to date with the keyframes and settings. */
  const refresh = async () => {
    const ms = await runPass('fast');
    if (ms === null) return;
    stats.updateMs = ms;
    root.dataset.updateMs = ms.toFixed(2);
    showTime();
  };
  /** The slow figures: invariance for every scheme, the repaired direct-R, smoothness. */
  const refreshSlow = async () => {
    const ms = await runPass('slow');
    if (ms === null) return;
    stats.slowMs = ms;
    root.dataset.slowMs = ms.toFixed(2);
    root.dataset.updated = String(Number(root.dataset.updated ?? 0) + 1);
  };
  /** Playback time, in keyframe intervals, to every figure that follows it. */
  const showTime = () => {
    timeDue = false;
    const t = playbackTime();
    const playing = app.playing;
    for (const figure of figures.values()) {
      // A figure in a skipped section is given the time when its section is shown (payOwed);
      // while playing, one off the screen when it comes on it, or when playback stops.
      if (!figure.setTime || !shown.isShown(figure.element)) continue;
      if (!playing || onScreen.has(figure)) figure.setTime(t);
    }
  };

  let fastDue = false;
  let slowDue = false;
  let frameRequested = false;
  let timeDue = false;
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let fastTimer;
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let slowTimer;
  const heavy = () => Math.max(stats.updateMs, stats.slowMs) > FRAME_BUDGET;
  // At most one animation frame is requested at a time, and only when something is due.
  const onFrame = () => {
    frameRequested = false;
    if (fastDue && !(app.inGesture && stats.updateMs > FRAME_BUDGET)) {
      fastDue = false;
      clearTimeout(fastTimer);
      refresh();
    } else if (timeDue) showTime();
  };
  const requestFrame = () => {
    if (frameRequested) return;
    frameRequested = true;
    requestAnimationFrame(onFrame);
  };
  const scheduleSlow = () => {
    clearTimeout(slowTimer);
    slowDue = true;
    slowTimer = setTimeout(() => {
      // Held until the gesture's end when it would cost the drag its frame rate.
      if (app.inGesture && heavy()) return;
      slowDue = false;
      refreshSlow();
    }, SLOW_DELAY);
  };
  /**
   * The figures that follow `change` are due (null: none more), and the passes are scheduled.
   * @param {Dependency | null} change
   */
  const markDirty = (change) => {
    if (change) {
      for (const [figure, entry] of entryOf) if (figure.update && entry.follows.includes(change)) due.add(figure); // prettier-ignore
    }
    fastDue = true;
    if (stats.updateMs <= FRAME_BUDGET) requestFrame();
    else if (!app.inGesture) {
      // A slow refresh outside a drag (keys held down, a slider) waits for a pause.
      clearTimeout(fastTimer);
      fastTimer = setTimeout(requestFrame, PAUSE_DELAY);
    }
    scheduleSlow();
  };
  const gestureEnded = () => {
    if (fastDue) requestFrame();
    if (slowDue) scheduleSlow();
  };

  /**
   * From now on the figures follow the store; the figures made so far run their first pass.
   * Only keyframes and settings change what the figures show; view changes include the page's
   * own overlays, which must not trigger a recomputation of themselves.
   */
  const start = () => {
    started = true;
    app.subscribe((_app, change) => {
      if (change.kind === 'keyframes' || change.kind === 'settings') markDirty(change.kind);
      else if (change.kind === 'playback') {
        timeDue = true;
        requestFrame();
      } else if (change.kind === 'gesture') gestureEnded();
    });
    markDirty(null);
  };

  return { figureOf, preload, placed, payOwed, start, refresh, stats, figures };
}
