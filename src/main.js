// Wiring: create the state, the sketch and the controls, and expose them as window.app
// (the handle the other parts of the page and the browser tests use; docs/ARCHITECTURE.md).
// The parts below the sketch (the write-up with KaTeX, its uPlot plots, the self-check and the
// recorder) are separate chunks, loaded after the sketch's first frame (src/ui/lazy.js). It is
// itself loaded by src/boot.js (with the page's stylesheets) after the page's first paint.
import { createStore } from './state/store.js';
import { createAppHandle } from './state/appHandle.js';
import { createSketch } from './sketch/sketch.js';
import {
  createControls,
  createKeyframePanel,
  createLegend,
  followInput,
  installShortcuts,
  pointerHint,
} from './ui/controls/index.js';
import { idle, loadPart } from './ui/lazy.js';
import { afterNextFrame, nextTask } from './tasks.js';
import { browserStorage } from './state/storage.js';
import { messageOf } from './state/messages.js';
import {
  createSavedWorkBanners,
  createStatus,
  download,
  restoreSetup,
  startSavedWork,
} from './ui/sharing/index.js';
import { REGISTER_DELAY_MS, startOffline } from './ui/offline/index.js';

// The page's code has started: src/boot.js has public/cache-repair.js check the kept copy when
// it has not.
document.documentElement.dataset.started = 'true';
// The service worker this code came with (startOffline, much later, compares).
const controllerAtStart = navigator.serviceWorker?.controller ?? null;

/**
 * The element of index.html with `id`.
 * @param {string} id
 * @returns {HTMLElement}
 */
function byId(id) {
  const element = document.getElementById(id);
  if (!element) throw new Error(`index.html has no #${id}`);
  return element;
}

const message = byId('app-message');
/**
 * Shows a short message under the sketch; kind 'error' marks a refusal.
 * @param {string} text
 * @param {string} [kind]
 */
function say(text, kind = 'info') {
  message.textContent = text;
  message.dataset.kind = kind;
}

// The first path is computed in a task of its own, not in the one that evaluates this chunk.
await nextTask();
const store = createStore();
// The saved or linked setup is restored before the sketch's first frame (the messages about
// it wait for the write-up's status line). `storage` is null when the browser blocks site
// data; every part then works without saving.
const restored = restoreSetup(store, {
  storage: browserStorage(),
  tabStorage: browserStorage(window, 'sessionStorage'),
  location: window.location,
  history: window.history,
});
const storage = restored.storage;
/** @param {string | null} mode */
const onTouchMode = (mode) => {
  if (mode === 'turn') say('Turning the keyframe: drag to turn it, lift the finger to stop.');
};
const sketchElement = byId('sketch');
// The start-up runs in several tasks, so that none holds the main thread for long on a slow
// phone (bench/longTasks.js): this module's evaluation, p5's setup, then the controls, each
// part in its own task. Playback and the first frame wait for none of them.
await nextTask();
const view = await createSketch(store, sketchElement, { say, onTouchMode }).catch((err) => {
  // No sketch (a browser without WebGL 2, or with it turned off): the first screen's pointer
  // hint, in the HTML, must not speak of keyframes that are not there.
  say(`The sketch could not start: ${messageOf(err)} This page cannot run in this browser; one with WebGL 2 turned on can run it.`, 'error'); // prettier-ignore
  throw err;
});
// The canvas is in place at its size: the room src/styles/app.css kept for it is let go.
sketchElement.dataset.sized = 'true';
const app = createAppHandle(store, view);
store.bindHandle(app);
window.app = app;
// A person who asked their system for reduced motion gets a still object until they press Play
// (before the sketch's first animation frame).
if (window.matchMedia?.('(prefers-reduced-motion: reduce)').matches) app.pause();

// Saving starts here, in the task that made the sketch and before any control exists, not
// with the write-up: no edit is made before it, and if the write-up's chunk cannot be loaded,
// every change is still saved. Its status line goes into the write-up's toolbar, or above the
// sketch when the write-up is missing.
const status = createStatus();
const savedWork = startSavedWork(app, {
  storage,
  location: window.location,
  history: window.history,
  status,
  win: window,
  restored,
});
byId('app').before(createSavedWorkBanners(savedWork, { download }));

await nextTask();
createLegend(app, byId('app-legend'));
await nextTask();
createControls(app, byId('controls'), say);
// The controls and the keyframe panel are laid out in frames of their own (one frame of both
// is a long task at 4× CPU throttling: docs/benchmarks.json: longTasks.paused.longest).
await afterNextFrame();
createKeyframePanel(app, byId('keyframe-panel'), say);
installShortcuts(app, say);
const input = followInput((next, previous) => {
  // Swap the pointer hint for the other input's, unless another message replaced it.
  if (message.textContent === pointerHint(previous)) say(pointerHint(next));
});
say(pointerHint(input));

// The parts of the page around the sketch: one chunk each, built after the sketch's first
// frame. The write-up comes at once after it, the self-check and the recorder when they near
// the viewport or the browser is idle.
loadPart(
  byId('writeup'),
  'write-up',
  () => import('./ui/page/index.js').then((m) => m.initPage(app, { storage, status, savedWork })),
  view.firstFrame,
  { soon: true },
).then((page) => {
  if (!page) byId('app').before(status.element);
  // Offline after one visit: the service worker precaches the built page REGISTER_DELAY_MS
  // after the write-up is in (or failed), when the browser is idle; started at the first
  // frame, and then at the first idle moment, its thread took a core from the GPU process and
  // the page's frames (a two-core phone) during the load.
  // None on the dev server (MODE, not PROD, which follows NODE_ENV and so is false in the
  // build the browser tests make).
  if (import.meta.env.MODE === 'production') {
    setTimeout(() => idle(() => startOffline({ controllerAtStart })), REGISTER_DELAY_MS);
  }
});
loadPart(
  byId('self-check'),
  'self-check',
  () => import('./ui/selfcheck/index.js').then((m) => m.initSelfCheck(app, { storage })),
  view.firstFrame,
);
loadPart(
  byId('record'),
  'recorder',
  () => import('./ui/recorder/index.js').then((m) => m.initRecorder(app)),
  view.firstFrame,
);
