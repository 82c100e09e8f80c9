// The live plots as a separate chunk (uPlot): createPlots() returns at once the interface of
// plots.js's createPlots, with an element that reserves the plots' room; uPlot and the plots
// are loaded after the first update, when that element nears the viewport or the browser is
// idle (src/ui/lazy.js), then shown with the latest data and time. plots.js is imported only dynamically (loadPlots,
// also used by accelerationPlot.js), so uPlot stays out of the write-up's chunk.
import { loadPart } from '../../lazy.js';
import { nextTask } from '../../../tasks.js';

/** @type {Promise<typeof import('./plots.js')> | null} */
let chunk = null;
/**
 * plots.js and uPlot, loaded once, in a task after the one that asks. (uPlot's load-time
 * Intl formatters are made lazy at build time, build/uplot-lazy-intl.js: the first one in a
 * page set up its locale data in a long task at 4× CPU.)
 */
export function loadPlots() {
  chunk ??= nextTask().then(() => import('./plots.js'));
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
  // Loaded after the first update, which the page gives once the live views near the viewport
  // (src/ui/page/shownSections.js), not at the first idle moment: on a phone they are two
  // screens down, and uPlot's evaluation and the plots' making were a long task of the load.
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
        real = await m.createPlots();
        element.append(real.element);
        await nextTask();
        if (lastData) real.update(lastData);
        if (lastT !== null) real.setTime(lastT);
        return real;
      }),
    ready,
  );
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
