// Loading the parts of the page below the sketch after its first frame: each part is a
// separate chunk (a dynamic import), requested when its element nears the viewport or when
// the browser is next idle after the first frame, whichever comes first. When a part is built
// its element gets data-loaded (the signal tests wait for); a part that fails to load says
// so in its element, and the rest of the page keeps working. A chunk that fails to load
// (importChunk) has the page's kept copy checked and repaired (public/cache-repair.js), the
// page then reloading once; a tab whose code the site no longer has says to reload.
import { InputError } from '../state/messages.js';

/** How near the viewport (CSS pixels) a part's element must come for it to load at once. */
const NEAR_VIEWPORT = '800px';
/** Longest wait (ms) for an idle moment before a part is loaded anyway. */
const IDLE_TIMEOUT = 1500;

/**
 * Runs `fn` when the browser is next idle (at the latest IDLE_TIMEOUT ms from now).
 * @param {() => void} fn
 */
export const idle = (fn) =>
  window.requestIdleCallback
    ? window.requestIdleCallback(fn, { timeout: IDLE_TIMEOUT })
    : setTimeout(fn, 1);

/**
 * Resolves once `after` has resolved and then either `element` comes within NEAR_VIEWPORT of
 * the viewport or the browser is idle; with `soon`, in the next task after `after` (which,
 * after the first frame's draw(), runs once that frame is painted).
 * @param {Element} element
 * @param {Promise<unknown>} after
 * @param {{ soon?: boolean }} [options]
 * @returns {Promise<void>}
 */
export function whenNeeded(element, after, { soon = false } = {}) {
  if (soon) return after.then(() => new Promise((resolve) => setTimeout(resolve, 0)));
  return after.then(
    () =>
      /** @type {Promise<void>} */ (
        new Promise((resolve) => {
          let done = false;
          const finish = () => {
            if (done) return;
            done = true;
            observer?.disconnect();
            resolve();
          };
          const observer = window.IntersectionObserver
            ? new IntersectionObserver(
                (entries) => entries.some((e) => e.isIntersecting) && finish(),
                {
                  rootMargin: NEAR_VIEWPORT,
                },
              )
            : null;
          observer?.observe(element);
          idle(finish);
        })
      ),
  );
}

/**
 * What an older tab says when a part of its version is no longer on the site.
 * @param {string} what the part ("the trajectory import")
 */
export const olderTab = (what) =>
  `This tab is an older version of the page: reload to use ${what}.`;

/**
 * Whether `err` is a chunk that could not be loaded (not fetched, or not JavaScript).
 * @param {unknown} err
 */
const isChunkFailure = (err) =>
  err instanceof SyntaxError ||
  (err instanceof TypeError && /dynamically imported module|importing a module script/i.test(err.message)); // prettier-ignore

/**
 * @typedef {{ repair(): Promise<{ repaired: string[], missing: string[], unreached: string[] }>,
 *   reloadOnce(repaired: string[]): boolean, isOlderTab(): Promise<boolean>,
 *   checkStart(): Promise<void> }} CacheRepair
 *   what public/cache-repair.js puts on window (window.poseCacheRepair)
 */

/** The check of the kept copy under way, if any. @type {ReturnType<CacheRepair['repair']> | null} */
let repairing = null;

/**
 * Runs `load` (a dynamic import and what is done with it). When the chunk cannot be loaded,
 * the page's kept copy is checked: damaged files are put back from the site and the page
 * reloads once (the promise then never settles); when the site no longer has this tab's
 * version, it rejects with an InputError saying to reload to use `what`; otherwise with the
 * error.
 * @template T
 * @param {string} what
 * @param {() => Promise<T>} load
 * @returns {Promise<T>}
 */
export async function importChunk(what, load) {
  try {
    return await load();
  } catch (err) {
    const repairer = /** @type {Window & { poseCacheRepair?: CacheRepair }} */ (window).poseCacheRepair; // prettier-ignore
    if (!isChunkFailure(err) || !repairer) throw err;
    // Chunks that fail together (the write-up's figures, offline) share one check of the copy.
    repairing ??= repairer.repair().finally(() => (repairing = null));
    const { repaired } = await repairing;
    if (repaired.length && repairer.reloadOnce(repaired)) return new Promise(() => {});
    if (await repairer.isOlderTab()) throw new InputError(olderTab(what));
    throw err;
  }
}

/**
 * Loads the part shown in `element` once it is needed (see whenNeeded; `options.soon`): `load()`
 * imports the chunk and builds the part. Sets element.dataset.loaded when it is built.
 * Resolves to what `load` returned, or null after showing why it failed.
 * @template T
 * @param {HTMLElement} element
 * @param {string} what the part's name in the failure's sentence
 * @param {() => Promise<T>} load
 * @param {Promise<unknown>} after
 * @param {{ soon?: boolean }} [options]
 * @returns {Promise<T | null>}
 */
export async function loadPart(element, what, load, after, options) {
  await whenNeeded(element, after, options);
  try {
    const part = await importChunk(`the ${what}`, load);
    element.dataset.loaded = 'true';
    return part;
  } catch (err) {
    const message = err instanceof Error ? err.message : String(err);
    const note = document.createElement('p');
    note.className = 'part-error';
    note.setAttribute('role', 'alert');
    note.textContent = `The ${what} could not be loaded (${message}). Reload the page to try again.`;
    element.append(note);
    element.dataset.loadError = message;
    console.error(err);
    return null;
  }
}
