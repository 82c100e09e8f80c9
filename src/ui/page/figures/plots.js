// The two plots beside the sketch (uPlot): angular speed and |det R − 1| against t, for the
// current scheme and, in compare mode, the comparison scheme; a cursor line that follows the
// animation; dashed markers where φ jumps across θ = π; shaded bands over the keyframe
// intervals whose keyframes are nearly a half turn apart (the shortest arc is ambiguous).
import { RAD2DEG } from '../../../math/angles.js';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { cssColor, h } from '../../dom.js';
import { tickLabel } from '../../numbers.js';
import { nextTask } from '../../../tasks.js';

/** |det R − 1| below this is drawn at this value, so the log scale shows rounding level. */
export const DET_FLOOR = 1e-17;

/** Theme colours, re-read when the system theme changes. */
function readTheme() {
  return {
    fg: cssColor('--fg'),
    grid: cssColor('--grid'),
    current: cssColor('--current'),
    compare: cssColor('--compare'),
    warn: cssColor('--warn'),
  };
}

/**
 * The plot data of one diagnosed path: speed (degrees per keyframe interval) against the
 * midpoints speedT, and log10 |det R − 1| (floored at DET_FLOOR) against t. A closed path
 * ends where it started: its first frame is repeated at the end of t, one step on.
 * @param {import('../../../state/derived.js').Diagnostics} diag diagnose()'s result
 */
export function plotSeries(diag) {
  const speed = Array.from(diag.angularSpeed, (w) => w * RAD2DEG);
  const detDeviation = Array.from(diag.det, (d) => Math.max(DET_FLOOR, Math.abs(d - 1)));
  const t = Array.from(diag.t);
  if (diag.closed && t.length > 1) {
    t.push(2 * t[t.length - 1] - t[t.length - 2]);
    detDeviation.push(detDeviation[0]);
  }
  const logDet = detDeviation.map(Math.log10);
  return { speedT: Array.from(diag.speedT), speed, t, detDeviation, logDet };
}

/**
 * The keyframe intervals [t0, t1] to shade: nearly a half turn apart, in either path.
 * @param {import('../../../state/derived.js').Diagnostics} current diagnose()'s result
 * @param {import('../../../state/derived.js').Diagnostics | null} [compare]
 * @returns {number[][]}
 */
export function halfTurnBands(current, compare) {
  const bands = new Map();
  for (const diag of [current, compare]) {
    for (const b of diag?.nearHalfTurns ?? []) bands.set(b.index, [b.t0, b.t1]);
  }
  return [...bands.values()];
}

/**
 * Creates one uPlot in `host`.
 * @param {HTMLElement} host
 * @param {{ title: string, yLabel: string, log: boolean, theme: () => Record<string, string>,
 *   markers: () => number[], xRange: () => number[], bands?: () => number[][] }} options
 */
export function makePlot(host, { title, yLabel, log, theme, markers, xRange, bands = () => [] }) {
  // Every value uPlot shows is formatted here: uPlot's own formatting uses an Intl.NumberFormat,
  // made at its first use (build/uplot-lazy-intl.js), which then never comes.
  /** The legend's value (it is not live: it shows none while the cursor is away). */
  const legendValue = (/** @type {uPlot} */ _u, /** @type {number | null} */ v) =>
    v == null ? '' : tickLabel(v, 1e-3);
  /** @param {string} label @param {string} key */
  const series = (label, key) => ({
    label,
    stroke: () => theme()[key],
    width: 2,
    points: { show: false },
    value: legendValue,
  });
  /** Tick labels with as many decimals as their spacing needs. */
  const ticks = (
    /** @type {uPlot} */ _u,
    /** @type {number[]} */ splits,
    /** @type {number} */ _axis,
    /** @type {number} */ _space,
    /** @type {number} */ step,
  ) => splits.map((v) => (v == null ? '' : tickLabel(v, step)));
  /** @type {uPlot.Options} */
  const opts = {
    title,
    width: 400,
    height: 200,
    scales: {
      x: { time: false, range: () => /** @type {[number, number]} */ (xRange()) },
      // log10 values from the rounding floor up to at least 1, so rotations lie flat at the bottom.
      y: log
        ? {
            range: (
              /** @type {uPlot} */ _u,
              /** @type {number} */ _min,
              /** @type {number} */ max,
            ) => [Math.log10(DET_FLOOR), Math.max(0, Math.ceil(max))],
          }
        : {},
    },
    legend: { live: false },
    cursor: { drag: { x: false, y: false } },
    axes: [
      {
        label: 't (keyframe intervals)',
        stroke: () => theme().fg,
        values: ticks,
        grid: { stroke: () => theme().grid },
        ticks: { stroke: () => theme().grid },
      },
      {
        label: yLabel,
        stroke: () => theme().fg,
        incrs: log ? [1, 2, 4, 8] : undefined,
        values: log
          ? (/** @type {uPlot} */ _u, /** @type {number[]} */ splits) =>
              splits.map((v) => (v === 0 ? '1' : `1e${v}`))
          : ticks,
        grid: { stroke: () => theme().grid },
        ticks: { stroke: () => theme().grid },
        size: 60,
      },
    ],
    series: [{ value: legendValue }, series('current', 'current'), series('compare', 'compare')],
    hooks: {
      draw: [
        (/** @type {uPlot} */ u) => {
          const { ctx } = u;
          ctx.save();
          // Shaded: keyframes nearly a half turn apart, and where a φ-scheme takes the long way.
          ctx.fillStyle = theme().warn;
          ctx.globalAlpha = 0.14;
          for (const [t0, t1] of bands()) {
            const x0 = u.valToPos(t0, 'x', true);
            ctx.fillRect(x0, u.bbox.top, u.valToPos(t1, 'x', true) - x0, u.bbox.height);
          }
          ctx.globalAlpha = 1;
          ctx.strokeStyle = theme().warn;
          ctx.setLineDash([4, 4]);
          ctx.lineWidth = 1.5 * devicePixelRatio;
          for (const t of markers()) {
            const x = u.valToPos(t, 'x', true);
            ctx.beginPath();
            ctx.moveTo(x, u.bbox.top);
            ctx.lineTo(x, u.bbox.top + u.bbox.height);
            ctx.stroke();
          }
          ctx.restore();
        },
      ],
    },
  };
  const plot = new uPlot(
    opts,
    [
      [0, 1],
      [0, 0],
      [null, null],
    ],
    host,
  );
  const cursor = h('div', { class: 'plot-time', 'aria-hidden': 'true' });
  plot.over.appendChild(cursor);
  return { plot, cursor };
}

/**
 * Creates the plots, one a task (a uPlot's making and first drawing is a long task on a
 * phone-class CPU: docs/benchmarks.json: longTasks.writeupShare.longest). Resolves to
 * { element, update({ current, compare }),
 * setTime(t) } where current/compare are { scheme, label, diag } (compare may be null).
 */
export async function createPlots() {
  const steps = plotSteps();
  for (let step = steps.next(); ; step = steps.next()) {
    if (step.done) return step.value;
    await nextTask();
  }
}

/**
 * The same plots as createPlots, made at once: before printing, which prints what the
 * `beforeprint` handlers leave (src/ui/page/figures/lazyPlots.js).
 */
export function createPlotsNow() {
  const steps = plotSteps();
  for (let step = steps.next(); ; step = steps.next()) if (step.done) return step.value;
}

/** The plots' making, in steps: it yields between the two plots. */
function* plotSteps() {
  let theme = readTheme();
  /** @type {number[]} */
  let crossingTimes = [];
  /** @type {number[][]} */
  let halfTurns = [];
  const markers = () => crossingTimes;
  /** @type {number[][]} */
  let longWays = [];
  const bands = () => halfTurns.concat(longWays);
  const speedHost = h('div', { class: 'plot-host' });
  const detHost = h('div', { class: 'plot-host' });
  const speedCaption = h('figcaption', {});
  const detCaption = h('figcaption', {});
  const element = h(
    'div',
    { class: 'plots', id: 'plots' },
    h('figure', { class: 'plot', id: 'plot-speed' }, speedHost, speedCaption),
    h('figure', { class: 'plot', id: 'plot-det' }, detHost, detCaption),
  );
  let lastT = 0;
  let range = [0, 1];
  const speed = makePlot(speedHost, {
    title: 'Angular speed',
    yLabel: '° per interval',
    log: false,
    theme: () => theme,
    markers,
    bands,
    xRange: () => range,
  });
  yield;
  const detPlot = makePlot(detHost, {
    title: '|det R − 1| (log scale)',
    yLabel: '|det R − 1|',
    log: true,
    theme: () => theme,
    markers,
    bands: () => halfTurns,
    xRange: () => range,
  });

  const placeCursor = (/** @type {{ plot: uPlot, cursor: HTMLElement }} */ { plot, cursor }) => {
    const x = plot.valToPos(lastT, 'x');
    cursor.style.transform = `translateX(${Number.isFinite(x) ? x : -10}px)`;
  };

  const resize = () => {
    /** @type {[ReturnType<typeof makePlot>, HTMLElement][]} */
    const hosts = [
      [speed, speedHost],
      [detPlot, detHost],
    ];
    for (const [p, host] of hosts) {
      const width = Math.max(240, Math.floor(host.clientWidth));
      p.plot.setSize({ width, height: Math.round(Math.min(240, Math.max(160, width * 0.5))) });
      placeCursor(p);
    }
  };
  new ResizeObserver(resize).observe(element);
  matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => {
    theme = readTheme();
    speed.plot.redraw(false);
    detPlot.plot.redraw(false);
  });

  return {
    element,
    /**
     * Shows the diagnostics of the current (and compare) path; `longWays` lists [t0, t1]
     * intervals to shade on the speed plot.
     */
    update(
      /** @type {{ current: { label: string, diag: import('../../../state/derived.js').Diagnostics }, compare: { label: string, diag: import('../../../state/derived.js').Diagnostics } | null, longWays?: number[][] }} */ {
        current,
        compare,
        longWays: bands = [],
      },
    ) {
      longWays = bands;
      theme = readTheme();
      const a = plotSeries(current.diag);
      const b = compare ? plotSeries(compare.diag) : null;
      crossingTimes = current.diag.crossings.map((/** @type {{ t: number }} */ c) => c.t);
      if (compare) {
        crossingTimes = crossingTimes.concat(
          compare.diag.crossings.map((/** @type {{ t: number }} */ c) => c.t),
        );
      }
      halfTurns = halfTurnBands(current.diag, compare?.diag);
      range = [a.t[0], a.t[a.t.length - 1]];
      element.classList.toggle('no-compare', !compare);
      for (const p of [speed.plot, detPlot.plot]) {
        p.series[1].label = current.label;
        p.series[2].label = compare ? compare.label : 'compare off';
        p.setSeries(2, { show: Boolean(compare) });
        p.root
          .querySelectorAll('.u-legend .u-label')
          .forEach((/** @type {Element} */ el, /** @type {number} */ k) => {
            el.textContent = String(p.series[k + 1]?.label ?? el.textContent);
          });
      }
      speed.plot.setData([a.speedT, a.speed, b ? b.speed : a.speed.map(() => null)]);
      detPlot.plot.setData([a.t, a.logDet, b ? b.logDet : a.t.map(() => null)]);
      const maxSpeed = Math.max(...a.speed);
      const maxDet = Math.max(...a.detDeviation);
      const crossings = current.diag.crossings.length;
      speedCaption.textContent =
        `Angular speed of ${current.label}` +
        (compare ? ` (blue) and ${compare.label} (red)` : '') +
        ` against t; largest ${maxSpeed.toFixed(1)}° per interval` +
        (crossings ? `; ${crossings} jump${crossings > 1 ? 's' : ''} across θ = π (dashed)` : '') +
        (halfTurns.length
          ? `; keyframes nearly a half turn apart (shaded, ${halfTurns.length} interval${halfTurns.length > 1 ? 's' : ''}): the shortest arc is ambiguous there`
          : '') +
        (bands.length
          ? `; shaded: ${bands.length} interval${bands.length > 1 ? 's' : ''} where φ takes the long way`
          : '') +
        '.';
      detCaption.textContent =
        `How far det R is from 1 for ${current.label}: largest ${maxDet.toExponential(1)}` +
        (maxDet <= 1e-12 ? ' (rounding only: every frame is a rotation).' : '.');
      speed.plot.root.setAttribute('role', 'img');
      speed.plot.root.setAttribute('aria-label', speedCaption.textContent);
      detPlot.plot.root.setAttribute('role', 'img');
      detPlot.plot.root.setAttribute('aria-label', detCaption.textContent);
      placeCursor(speed);
      placeCursor(detPlot);
    },
    /** Moves the cursor line to parameter t. */
    setTime(/** @type {number} */ t) {
      if (t === lastT) return;
      lastT = Math.min(range[1], Math.max(range[0], t));
      placeCursor(speed);
      placeCursor(detPlot);
    },
    resize,
    plots: [speed.plot, detPlot.plot],
  };
}
