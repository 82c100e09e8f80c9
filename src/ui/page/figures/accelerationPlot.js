// The angular-acceleration view of "Smoother than 4-point": |ω̇| and the angle between
// consecutive ω against t for the scheme shown, with a cursor that follows the animation like
// the speed plot's, and its own level slider (the sketch's level until the reader moves it),
// with the largest |ω̇| at that level beside it. Spikes that grow with the level are the
// corners of a C⁰ or C¹ path; a C² path's stay bounded.
import { MAX_LEVELS } from '../../../math/limits.js';
import { angularAcceleration } from '../../../math/smoothness.js';
import { RAD2DEG } from '../../../math/angles.js';
import { schemeLabel } from '../../../math/path.js';
import { controlRow, cssColor, fmt, h } from '../../dom.js';
import { loadPart, whenNeeded } from '../../lazy.js';
import { nextTask } from '../../../tasks.js';
import { loadPlots } from './lazyPlots.js';
const theme = () => ({
  fg: cssColor('--fg'),
  grid: cssColor('--grid'),
  current: cssColor('--current'),
  compare: cssColor('--compare'),
  warn: cssColor('--warn'),
});

/**
 * The angular acceleration of the shown scheme's path at `levels` passes, for the current
 * keyframes (the store's frames, computed once per change): angularAcceleration's result
 * with the frames.
 * @param {{ scheme: string, framesOf(scheme: string, levels?: number): import('../../../math/path.js').Frames }} app
 * @param {number} levels
 */
export function accelerationAt(app, levels) {
  const frames = app.framesOf(app.scheme, levels);
  return { frames, ...angularAcceleration(frames) };
}

/**
 * The plots and their level slider. Returns { element, update({ label }), setTime(t),
 * setLevel(levels), plotsReady } (setLevel: as if the reader moved the slider). The slider
 * and the largest |ω̇| are there at once; the two plots come with uPlot (./plots.js, the
 * plots' own chunk, fetched once the figure nears the viewport or the browser is idle) at the
 * first update, and `plotsReady` resolves then (or, where uPlot's chunk cannot be loaded, once
 * the figure says so). (The page updates a figure when its section
 * nears the viewport: a plot made in a section the browser skips would have it compute the
 * style of the whole section at once.)
 * @param {import('../../../app.js').PoseApp} app the store
 */
export function createAccelerationPlot(app) {
  const accelerationHost = h('div', { class: 'plot-host' });
  const turnHost = h('div', { class: 'plot-host' });
  const caption = h('figcaption', {});
  const slider = h('input', {
    id: 'acceleration-level',
    type: 'range',
    min: '0',
    max: String(MAX_LEVELS),
    step: '1',
    value: String(app.levels),
  });
  const largestText = h('output', {
    id: 'acceleration-largest',
    for: 'acceleration-level',
    'aria-live': 'polite',
  });
  const followNote = h('span', { class: 'toolbar-note', id: 'acceleration-level-note' });
  const follow = h(
    'button',
    { type: 'button', id: 'acceleration-follow', disabled: true },
    'Follow the sketch’s level',
  );
  const element = h(
    'figure',
    { class: 'plots no-compare', id: 'plot-acceleration' },
    controlRow(
      'Level of these plots',
      'acceleration-level',
      slider,
      largestText,
      followNote,
      follow,
    ),
    accelerationHost,
    turnHost,
    caption,
  );
  // null: the plots follow the sketch's level; a number once the reader moved the slider.
  /** @type {number | null} */
  let chosen = null;
  let label = '';
  let range = [0, 1];
  const common = { log: false, theme, markers: () => [], bands: () => [], xRange: () => range };
  /** @type {{ plot: import('uplot'), cursor: HTMLElement } | null} */
  let acceleration = null;
  /** @type {{ plot: import('uplot'), cursor: HTMLElement } | null} */
  let turn = null;
  let lastT = 0;
  const place = (/** @type {{ plot: import('uplot'), cursor: HTMLElement } | null} */ p) => {
    if (!p) return;
    const x = p.plot.valToPos(lastT, 'x');
    p.cursor.style.transform = `translateX(${Number.isFinite(x) ? x : -10}px)`;
  };
  // The plots follow their box's width, as the speed plot does (phones included).
  const resize = () => {
    for (const [p, host] of /** @type {const} */ ([
      [acceleration, accelerationHost],
      [turn, turnHost],
    ])) {
      if (!p) continue;
      const width = Math.max(240, Math.floor(host.clientWidth));
      p.plot.setSize({ width, height: Math.round(Math.min(240, Math.max(160, width * 0.5))) });
      place(p);
    }
  };
  const plotsChunk = whenNeeded(element, Promise.resolve()).then(loadPlots);
  // A chunk that cannot be loaded is said in the figure when the plots are made (below).
  plotsChunk.catch(() => {});
  /** @type {(value?: unknown) => void} */
  let firstUpdate = () => {};
  const updated = new Promise((resolve) => (firstUpdate = resolve));
  // Made after the first update; a chunk that cannot be loaded (offline, a site missing it)
  // is checked as the page's other parts are, and said where the first plot would be.
  const plotsReady = loadPart(
    accelerationHost,
    'plots',
    async () => {
      const { makePlot } = await plotsChunk;
      // A task for each plot (bench/longTasks.js).
      await nextTask();
      acceleration = makePlot(accelerationHost, { ...common, title: 'Angular acceleration |ω̇|', yLabel: 'rad per interval²' }); // prettier-ignore
      await nextTask();
      turn = makePlot(turnHost, { ...common, title: 'Angle between consecutive ω', yLabel: '°' }); // prettier-ignore
      new ResizeObserver(resize).observe(element);
      if (label) draw();
    },
    updated,
  );
  const draw = () => {
    const levels = chosen ?? app.levels;
    slider.value = String(levels);
    slider.setAttribute('aria-valuetext', `${levels} levels`);
    const a = accelerationAt(app, levels);
    const { frames } = a;
    const t = Array.from(a.t);
    range = t.length > 1 ? [t[0], t[t.length - 1]] : [0, 1];
    acceleration?.plot.setData([t, Array.from(a.acceleration), t.map(() => null)]);
    turn?.plot.setData([t, Array.from(a.turn, (x) => x * RAD2DEG), t.map(() => null)]);
    caption.textContent =
      `${label} at ${frames.levels} levels: largest |ω̇| ${a.largest.toFixed(2)} at t = ` +
      `${a.largestAt.toFixed(3)}. Move the level: the spikes of linear and 4-point rules ` +
      'grow; those of the C² rules settle where what they average is smooth (not 6-point on φ near θ = π).';
    largestText.textContent = `largest |ω̇| = ${fmt(a.largest, 2)} rad per interval²`;
    largestText.dataset.value = String(a.largest);
    largestText.dataset.levels = String(frames.levels);
    followNote.textContent =
      chosen === null ? '(the sketch’s level)' : `(the sketch shows ${app.levels})`;
    follow.disabled = chosen === null;
    element.dataset.value = String(a.largest);
    element.dataset.levels = String(frames.levels);
    for (const p of [acceleration, turn]) {
      if (!p) continue;
      p.plot.root.setAttribute('role', 'img');
      p.plot.root.setAttribute('aria-label', caption.textContent);
      place(p);
    }
  };
  slider.addEventListener('input', () => {
    chosen = Number(slider.value);
    if (label) draw();
  });
  follow.addEventListener('click', () => {
    chosen = null;
    if (label) draw();
    slider.focus();
  });
  return {
    element,
    plotsReady,
    /** Shows the scheme shown (`label` its name) at the slider's level. */
    update(/** @type {{ label: string }} */ { label: name }) {
      label = name;
      draw();
      firstUpdate();
    },
    /** Shows `levels` (0 … MAX_LEVELS) as if the reader had moved the slider there. */
    setLevel(/** @type {number} */ levels) {
      slider.value = String(levels);
      slider.dispatchEvent(new Event('input'));
    },
    /** Moves the cursor line to parameter t. */
    setTime(/** @type {number} */ t) {
      if (t === lastT) return;
      lastT = Math.min(range[1], Math.max(range[0], t));
      place(acceleration);
      place(turn);
    },
  };
}

/** @type {import('../slots.js').MakeFigure} */
export const accelerationFigure = ({ app }) => {
  const acceleration = createAccelerationPlot(app);
  return {
    element: acceleration.element,
    update: () => acceleration.update({ label: schemeLabel(app.scheme) }),
    setTime: (t) => acceleration.setTime(t),
  };
};
