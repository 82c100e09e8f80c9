// Offline after one visit: registers the service worker the build writes (vite.config.js,
// VitePWA), which precaches the built page, and offers a newer version when the course site
// has one. The offer is never forced: the person's setup and code are saved as they go, and
// the page reloads only when they press Reload. Nothing is registered on the dev server,
// from file:// or in a browser without service workers: the page then works as before.
import { Workbox } from 'workbox-window';
import { h } from '../dom.js';

/** The offer of a new build. */
export const UPDATE_READY = 'A new version of this page is available.';
/** What a tab says when another tab took the new build. */
export const UPDATED_ELSEWHERE =
  'This page was updated in another tab; reload to use the new version here too.';
/**
 * Milliseconds after the write-up is in before the service worker is registered (then at the
 * browser's next idle moment). Its precaching reads the whole built page (4 MB) on a thread of
 * the page's own process: started at the first idle moment, its thread took 130–260 ms of CPU
 * while the page was still loading (Lighthouse's mobile traces: bench/lighthouse.js --save),
 * and on two cores the page's frames then waited for it (each then a long task at 4× CPU).
 * A reader who stays a few seconds has the page offline all the same.
 */
export const REGISTER_DELAY_MS = 5000;
/**
 * The most tries of the first registration in a visit (the first and those when the browser
 * came back online or the tab into view): a site without sw.js answers 404 every time.
 */
export const MAX_TRIES = 4;
/** Least time between two checks for a new version when the tab comes back into view. */
export const CHECK_INTERVAL_MS = 10 * 60 * 1000;

/**
 * Registers `./sw.js` (relative to the page, so it works from any sub-folder) and shows the
 * update offer in a status element at the end of the page (tests/e2e/offline.e2e.js).
 * `controllerAtStart` is the service worker that controlled the page when its code started
 * (src/main.js): this runs later, once the write-up is in and the browser is idle, and a
 * newer worker that took over meanwhile (another tab took the new version) has fired its
 * 'controlling' before anything here listened. A first registration that the network
 * failed (sw.js not fetched, or the page's files not, so that the new worker is dropped) is
 * tried again when the browser is back online or the tab comes back into view. Where it
 * stands is `data-offline` on <html>: 'registering', 'registered', 'retry' (waiting to try
 * again, MAX_TRIES tries in all) or 'refused' (not tried again).
 * @param {{ controllerAtStart?: ServiceWorker | null }} [options]
 */
export function startOffline({ controllerAtStart = null } = {}) {
  if (!navigator.serviceWorker || !/^https?:$/.test(location.protocol)) return;
  const reload = () => location.reload();
  const text = h('span', { class: 'update-notice-text' });
  const later = h('button', { type: 'button', text: 'Later', onclick: () => hide() });
  const update = h('button', { type: 'button', text: 'Reload', onclick: () => accept() });
  const notice = h('div', { class: 'update-notice', role: 'status', hidden: true }, [
    text,
    update,
    later,
  ]);
  document.body.append(notice);
  /** 'none' | 'offered' | 'accepted' | 'elsewhere' */
  let state = 'none';
  /**
   * The registration tried last: a new one for each try (Workbox tells its own worker from
   * another tab's by the order of the installs it saw), the earlier ones no longer heard.
   */
  let workbox = new Workbox('./sw.js');

  /** @param {string} sentence */
  function show(sentence) {
    text.textContent = sentence;
    notice.hidden = false;
  }
  function hide() {
    notice.hidden = true;
  }
  function accept() {
    if (state === 'offered') {
      state = 'accepted';
      update.disabled = true;
      // The waiting worker takes over; 'controlling' below then reloads this tab.
      workbox.messageSkipWaiting();
    } else reload();
  }
  /** @param {'registering' | 'registered' | 'retry' | 'refused'} stage */
  const say = (stage) => (document.documentElement.dataset.offline = stage);
  /** Tries made so far (MAX_TRIES at most). */
  let tries = 0;
  /** A try is owed (the browser back online, the tab back into view). */
  let owed = false;

  function register() {
    tries++;
    say('registering');
    const mine = workbox;
    const current = () => mine === workbox;
    mine.addEventListener('waiting', () => {
      if (!current() || state !== 'none') return;
      state = 'offered';
      show(UPDATE_READY);
    });
    mine.addEventListener('controlling', (event) => {
      if (!current()) return;
      if (state === 'accepted') reload();
      else if (event.isUpdate || event.isExternal) {
        // Another tab took the new version: this one runs the old code, whose lazy parts the
        // new cache no longer holds.
        state = 'elsewhere';
        show(UPDATED_ELSEWHERE);
      }
    });
    mine
      .register()
      .then((registration) => {
        if (!current()) return;
        say('registered');
        const controller = navigator.serviceWorker.controller;
        if (
          state === 'none' &&
          controllerAtStart &&
          controller &&
          controller !== controllerAtStart
        ) {
          state = 'elsewhere';
          show(UPDATED_ELSEWHERE);
        }
        // The first worker, this tab's or another's that was installing when this one
        // registered, could not fetch the page's files: the browser drops it and the
        // registration with it.
        const installing = registration?.installing;
        if (installing) {
          installing.addEventListener('statechange', () => {
            if (installing.state === 'redundant' && current() && !navigator.serviceWorker.controller) retry(); // prettier-ignore
          });
        } else if (!registration?.waiting && !registration?.active) retry();
      })
      .catch((err) => {
        if (!current()) return;
        // sw.js not fetched (offline, the site unreachable, a status other than 200) is
        // tried again; a registration the browser refuses (storage blocked, a script that
        // is not JavaScript) leaves the page as it is.
        if (err instanceof TypeError) retry();
        else say('refused');
      });
  }

  /** Tries again once the browser is back online or the tab back into view, MAX_TRIES in all. */
  function retry() {
    if (owed) return;
    if (tries >= MAX_TRIES) {
      say('refused');
      return;
    }
    owed = true;
    say('retry');
    const again = () => {
      if (document.visibilityState !== 'visible') return;
      owed = false;
      window.removeEventListener('online', again);
      document.removeEventListener('visibilitychange', again);
      workbox = new Workbox('./sw.js');
      register();
    };
    window.addEventListener('online', again);
    document.addEventListener('visibilitychange', again);
  }

  let checkedAt = performance.now();
  document.addEventListener('visibilitychange', () => {
    if (document.visibilityState !== 'visible' || performance.now() - checkedAt < CHECK_INTERVAL_MS)
      return;
    checkedAt = performance.now();
    workbox.update().catch(() => {});
  });
  register();
}
