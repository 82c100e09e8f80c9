// The live plots as a separate chunk (uPlot): createPlots() returns at once the interface of
// plots.js's createPlots, with an element that reserves the plots' room. The chunk is loaded
// when that element nears the viewport or the browser is idle (src/ui/lazy.js; the write-up's
// acceleration plot loads it so too), and then marks the element `data-chunk="loaded"`. The
// plots are made after their first update, which the page gives once the live views near the
// viewport (src/ui/page/shownSections.js), on an in-page jump, before printing or at the
// quiet-time catch-up, then shown with the latest data and time: on a phone the live views are
// two screens down, and the plots' making was a long task of the load. Before printing, which
// prints what the `beforeprint` handlers leave, they are made at once. plots.js is imported
// only dynamically (loadPlots, also used by accelerationPlot.js), so uPlot stays out of the
// write-up's chunk.
import { loadPart, whenNeeded } from '../../lazy.js';
import { nextTask } from '../../../tasks.js';

/** @type {Promise<typeof import('./plots.js')> | null} */
let chunk = null;
/** @type {typeof import('./plots.js') | null} plots.js once loaded: the plots made before printing */
let loaded = null;
/**
 * plots.js and uPlot, loaded once, in a task after the one that asks. (uPlot's load-time
 * Intl formatters are made lazy at build time, build/uplot-lazy-intl.js: the first one in a
 * page set up its locale data in a long task at 4× CPU.)
 */
export function loadPlots() {
  chunk ??= nextTask()
    .then(() => import('./plots.js'))
    .then((m) => (loaded = m));
  return chunk;
}

/** @typedef {Awaited<ReturnType<typeof import('./plots.js').createPlots>>} Plots */

/** Same as plots.js's createPlots(): { element, update(data), setTime(t), resize(), plots }. */
export function createPlots() {
  const element = document.createElement('div');
  element.className = 'plots-slot';
  element.id = 'plots-slot';
  /** @type {Plots | null} */
  let real = null;
  /** @type {Parameters<Plots['update']>[0] | null} */
  let lastData = null;
  /** @type {number | null} */
  let lastT = null;
  /** Shows the latest data and time in the plots made. */
  const show = () => {
    if (lastData) real?.update(lastData);
    if (lastT !== null) real?.setTime(lastT);
  };
  /**
   * Puts `made` in as the plots; plots made meanwhile (before printing) stay, and `made` is
   * dropped. @param {Plots} made
   */
  const adopt = (made) => {
    if (real) {
      for (const plot of made.plots) plot.destroy();
      return;
    }
    real = made;
    element.append(made.element);
  };
  whenNeeded(element, Promise.resolve())
    .then(loadPlots)
    .then(
      () => (element.dataset.chunk = 'loaded'),
      // A chunk that fails to load says so when the plots are made (loadPart below).
      () => {},
    );
  // Made after the first update, not at the first idle moment.
  /** @type {() => void} */
  let updated = () => {};
  const ready = new Promise((resolve) => (updated = () => resolve(undefined))).then(
    () => new Promise((resolve) => requestAnimationFrame(resolve)),
  );
  loadPart(
    element,
    'plots',
    () =>
      // The chunk's evaluation, the plots' making and their first drawing are a task each
      // (in one task, a long task on a phone-class CPU:
      // docs/benchmarks.json: longTasks.writeupShare.longest).
      loadPlots().then(async (m) => {
        await nextTask();
        if (real) return real;
        adopt(await m.createPlots());
        await nextTask();
        show();
        return real;
      }),
    ready,
  );
  // The page brings the live views' data up to date before printing too (src/ui/page/page.js),
  // after or before this: either way the plots show it.
  window.addEventListener('beforeprint', () => {
    if (real || !loaded) return;
    const made = loaded.createPlotsNow();
    adopt(made);
    element.dataset.loaded = 'true';
    // Sized to the live views' column now, not at the next frame.
    made.resize();
    show();
  });
  return {
    element,
    update(/** @type {Parameters<Plots['update']>[0]} */ data) {
      lastData = data;
      updated();
      real?.update(data);
    },
    setTime(/** @type {number} */ t) {
      lastT = t;
      real?.setTime(t);
    },
    resize() {
      real?.resize();
    },
    get plots() {
      return real ? real.plots : [];
    },
  };
}
