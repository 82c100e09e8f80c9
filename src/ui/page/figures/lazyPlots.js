// The live plots as a separate chunk (uPlot): createPlots() returns at once the interface of
// plots.js's createPlots, with an element that reserves the plots' room; uPlot and the plots
// are loaded when that element nears the viewport or the browser is idle (src/ui/lazy.js),
// then shown with the latest data and time. plots.js is imported only dynamically (loadPlots,
// also used by accelerationPlot.js), so uPlot stays out of the write-up's chunk.
import { loadPart } from '../../lazy.js';
import { nextTask } from '../../../tasks.js';

/** @type {Promise<typeof import('./plots.js')> | null} */
let chunk = null;
/**
 * plots.js and uPlot, loaded once. uPlot makes an Intl.NumberFormat as its module is
 * evaluated, and the first one in a page sets up the browser's number formatting: 85–97 ms
 * of a 106 ms task at 4× CPU (bench/longTasks.js). It is made first, in a task of its own.
 */
export function loadPlots() {
  chunk ??= nextTask().then(async () => {
    new Intl.NumberFormat(navigator.language);
    await nextTask();
    return import('./plots.js');
  });
  return chunk;
}

/** Same as plots.js's createPlots(): { element, update(data), setTime(t), resize(), plots }. */
export function createPlots() {
  const element = document.createElement('div');
  element.className = 'plots-slot';
  element.id = 'plots-slot';
  /** @type {any} */
  let real = null;
  /** @type {any} */
  let lastData = null;
  /** @type {number | null} */
  let lastT = null;
  const ready = new Promise((resolve) => requestAnimationFrame(resolve));
  loadPart(
    element,
    'plots',
    () =>
      // The chunk's evaluation, the plots' making and their first drawing are a task each
      // (one task of them all is 200 ms on a phone-class CPU: bench/longTasks.js).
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
    update(/** @type {any} */ data) {
      lastData = data;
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
