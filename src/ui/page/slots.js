// The page's figures, one registry: the live views above the write-up and every figure its
// Markdown places with `{{figure name}}` (writeup/*.md; the build accepts these names:
// build/writeup.js). Each entry says what the figure shows, loads the module that makes it
// (a chunk of its own, loaded when its place goes into the page), what of the store it follows
// and how costly its update is; the page's scheduler (scheduler.js) runs each figure from
// this alone. No imports: the build reads the names in Node.

/**
 * What a figure follows: the store's keyframes (and `closed`), its settings (scheme, levels,
 * comparison), the playback time.
 * @typedef {'keyframes' | 'settings' | 'time'} Dependency
 */

/**
 * The one figure contract: its element, `update()` when what it follows of the keyframes and
 * settings changed, `setTime(t)` the playback time, t in keyframe intervals. Each figure reads
 * what it shows from the store (which derives and caches the frames and diagnostics).
 * @typedef {object} Figure
 * @property {HTMLElement} element
 * @property {() => void} [update]
 * @property {(t: number) => void} [setTime]
 */

/**
 * What a figure is made with: the store and the page's status line.
 * @typedef {{ app: import('../../app.js').PoseApp,
 *   status: import('../sharing/sharing.js').Status }} FigureContext
 * @typedef {(context: FigureContext) => Figure} MakeFigure
 */

/**
 * @typedef {object} FigureEntry
 * @property {string} description what the figure shows
 * @property {() => Promise<MakeFigure>} load its module's maker
 * @property {readonly Dependency[]} follows
 * @property {'fast' | 'slow'} cost `fast`: updated at the next animation frame after a change
 *   (after a drag when it is slow); `slow`: after a pause in the changes
 * @property {boolean} [live] a live view above the write-up, not a slot of its text
 */

const KEYFRAMES = Object.freeze(/** @type {const} */ (['keyframes']));
const PATH = Object.freeze(/** @type {const} */ (['keyframes', 'settings']));
const PATH_AND_TIME = Object.freeze(/** @type {const} */ (['keyframes', 'settings', 'time']));
const NOTHING = Object.freeze(/** @type {const} */ ([]));

/** @type {Readonly<Record<string, FigureEntry>>} */
export const FIGURES = Object.freeze({
  plots: {
    description: 'the angular speed, φ and the jumps of the shown path, with the time',
    load: () => import('./figures/liveViews.js').then((m) => m.plotsFigure),
    follows: PATH_AND_TIME,
    cost: 'fast',
    live: true,
  },
  ball: {
    description: 'the shown path in the ball of rotation vectors, with the time',
    load: () => import('./figures/liveViews.js').then((m) => m.ballFigure),
    follows: PATH_AND_TIME,
    cost: 'fast',
    live: true,
  },
  columns: {
    description: 'the columns of a keyframe’s R under G·R and R·G',
    load: () => import('./figures/columnsFigure.js').then((m) => m.columnsFigure),
    follows: KEYFRAMES,
    cost: 'fast',
  },
  geodesic: {
    description: 'φ-linear against SLERP for two consecutive keyframes',
    load: () => import('./figures/geodesicFigure.js').then((m) => m.geodesicFigure),
    follows: KEYFRAMES,
    cost: 'fast',
  },
  rodriguesTable: {
    description: 'the textbook conversions against the page’s, angle by angle',
    load: () => import('./figures/rodriguesTable.js').then((m) => m.rodriguesTableFigure),
    follows: NOTHING,
    cost: 'fast',
  },
  nearPiTable: {
    description: 'the textbook RTophi near θ = π',
    load: () => import('./figures/factTables.js').then((m) => m.nearPiTableFigure),
    follows: NOTHING,
    cost: 'fast',
  },
  showSameAxis: {
    description: 'a button that loads “Same axis” with 4-point',
    load: () => import('./figures/showSameAxis.js').then((m) => m.showSameAxisFigure),
    follows: NOTHING,
    cost: 'fast',
  },
  reDeriving: {
    description: 're-deriving φ at every pass, measured on random near-π keyframes',
    load: () => import('./figures/factTables.js').then((m) => m.reDerivingFigure),
    follows: NOTHING,
    cost: 'fast',
  },
  stepThrough: {
    description: 'one inserted frame, its parents and weights',
    load: () => import('./figures/stepThrough.js').then((m) => m.stepThroughFigure),
    follows: PATH_AND_TIME,
    cost: 'fast',
  },
  directR: {
    description: 'direct-R’s frames for the current keyframes',
    load: () => import('./figures/directR.js').then((m) => m.directRFigure),
    follows: PATH,
    cost: 'fast',
  },
  repair: {
    description: 'direct-R repaired by the nearest rotation, against log-exp',
    load: () => import('./figures/directR.js').then((m) => m.repairFigure),
    follows: PATH,
    cost: 'slow',
  },
  antipodal: {
    description: 'a steady turn and its φ, glued at the ball’s surface',
    load: () => import('./figures/antipodalFigure.js').then((m) => m.antipodalFigure),
    follows: NOTHING,
    cost: 'fast',
  },
  crossings: {
    description: 'jumps across θ = π on random near-π keyframes',
    load: () => import('./figures/factTables.js').then((m) => m.crossingsFigure),
    follows: NOTHING,
    cost: 'fast',
  },
  detours: {
    description: 'where φ takes the long way for the current keyframes',
    load: () => import('./figures/detours.js').then((m) => m.detoursFigure),
    follows: KEYFRAMES,
    cost: 'fast',
  },
  invariance: {
    description: 'S(G·R) against G·S(R) for every scheme',
    load: () => import('./figures/invariance.js').then((m) => m.invarianceFigure),
    follows: PATH,
    cost: 'slow',
  },
  velocity: {
    description: 'angular velocity against angular speed',
    load: () => import('./figures/velocityFigure.js').then((m) => m.velocityFigure),
    follows: PATH,
    cost: 'fast',
  },
  sideBySide: {
    description: 'two schemes side by side',
    load: () => import('./figures/sideBySide.js').then((m) => m.sideBySideFigure),
    follows: NOTHING,
    cost: 'fast',
  },
  acceleration: {
    description: 'the angular acceleration with its own level slider',
    load: () => import('./figures/accelerationPlot.js').then((m) => m.accelerationFigure),
    follows: PATH_AND_TIME,
    cost: 'fast',
  },
  smoothnessTable: {
    description: 'the largest angular acceleration as the levels grow',
    load: () => import('./figures/smoothnessTable.js').then((m) => m.smoothnessTableFigure),
    follows: KEYFRAMES,
    cost: 'slow',
  },
});

/** The names of the live views above the write-up. */
export const LIVE_NAMES = Object.freeze(Object.keys(FIGURES).filter((n) => FIGURES[n].live));

/** The slot names, as the build takes them: the figures the write-up's text may place. */
export const SLOT_NAMES = Object.freeze(Object.keys(FIGURES).filter((n) => !FIGURES[n].live));
