// The page's entry: its stylesheets (linked in the built HTML, so that the first frame is
// styled) and, once that first frame has been painted, the page's code (src/main.js: p5, the
// store, the sketch, the controls; about 240 kB compressed). The first screen's words are in
// index.html (build/first-screen.js), so they are painted while that code is on its way
// rather than after it has arrived and run, and the canvas's room is kept for it
// (src/styles/app.css). The code is requested once the first contentful paint is reported,
// at once in a tab that is not shown, and after PAINT_TIMEOUT ms at the latest.
import 'virtual:palette.css';
import './styles/page.css';
import './styles/app.css';
import './styles/lazy.css';
import './styles/devices.css';

/** Longest wait (ms) for the first paint before the page's code is requested anyway. */
const PAINT_TIMEOUT = 3000;

// The entry ran: public/cache-repair.js checks the kept copy at `load` when it has not. From
// here on the page's code has not started until src/main.js sets 'true'.
document.documentElement.dataset.started = 'entry';

/**
 * Resolves once the browser reports the page's first contentful paint (a shown tab), or at
 * once when the tab is hidden (it paints nothing until shown), or after PAINT_TIMEOUT ms; in a
 * browser that reports no paints, in a task after the first frame.
 * @returns {Promise<void>}
 */
function afterFirstPaint() {
  return new Promise((resolve) => {
    if (document.visibilityState === 'hidden') {
      resolve();
      return;
    }
    /** @type {PerformanceObserver | null} */
    let observer = null;
    const done = () => {
      observer?.disconnect();
      clearTimeout(timer);
      resolve();
    };
    const timer = setTimeout(done, PAINT_TIMEOUT);
    if (globalThis.PerformanceObserver?.supportedEntryTypes?.includes('paint')) {
      observer = new PerformanceObserver((list) => {
        if (list.getEntriesByName('first-contentful-paint').length) done();
      });
      observer.observe({ type: 'paint', buffered: true });
    } else {
      requestAnimationFrame(() => setTimeout(done, 0));
    }
  });
}

/** Has public/cache-repair.js check the kept copy, as it does when the entry fails at `load`. */
function checkKeptCopy() {
  /** @type {Window & { poseCacheRepair?: import('./ui/lazy.js').CacheRepair }} */
  const page = window;
  page.poseCacheRepair?.checkStart();
}

await afterFirstPaint();
try {
  await import('./main.js');
} catch (err) {
  // The page's code failed before it started (src/main.js or a chunk it needs could not be
  // loaded or run): the kept copy is checked, as when the entry itself fails.
  if (document.documentElement.dataset.started !== 'true') {
    checkKeptCopy();
  }
  throw err;
}
// An empty chunk runs nothing and fails nothing.
if (document.documentElement.dataset.started !== 'true') {
  checkKeptCopy();
}
