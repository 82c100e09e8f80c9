// The angular-acceleration view of "Smoother than 4-point": |ω̇| and the angle between
// consecutive ω against t for the scheme shown, with a cursor that follows the animation like
// the speed plot's. Spikes that grow with the level are the corners of a C⁰ or C¹ path.
import { angularAcceleration } from '../../../math/smoothness.js';
import { cssColor, h } from '../../dom.js';
import { makePlot } from './plots.js';

const DEG = 180 / Math.PI;
const theme = () => ({
  fg: cssColor('--fg', '#222'),
  grid: cssColor('--grid', 'rgba(0,0,0,0.1)'),
  current: cssColor('--current', '#0a5fbf'),
  compare: cssColor('--compare', '#c0392b'),
  warn: cssColor('--warn', '#b35c00'),
});

/** The plots. Returns { element, update({ label, frames }), setTime(t) }. */
export function createAccelerationPlot() {
  const accelerationHost = h('div', { class: 'plot-host' });
  const turnHost = h('div', { class: 'plot-host' });
  const caption = h('figcaption', {});
  const element = h(
    'figure',
    { class: 'plots no-compare', id: 'plot-acceleration' },
    accelerationHost,
    turnHost,
    caption,
  );
  let range = [0, 1];
  const common = { log: false, theme, markers: () => [], bands: () => [], xRange: () => range };
  const acceleration = makePlot(accelerationHost, { ...common, title: 'Angular acceleration |ω̇|', yLabel: 'rad per interval²' }); // prettier-ignore
  const turn = makePlot(turnHost, { ...common, title: 'Angle between consecutive ω', yLabel: '°' }); // prettier-ignore
  let lastT = 0;
  const place = ({ plot, cursor }) => {
    const x = plot.valToPos(lastT, 'x');
    cursor.style.transform = `translateX(${Number.isFinite(x) ? x : -10}px)`;
  };
  // The plots follow their box's width, as the speed plot does (phones included).
  const resize = () => {
    for (const [p, host] of [
      [acceleration, accelerationHost],
      [turn, turnHost],
    ]) {
      const width = Math.max(240, Math.floor(host.clientWidth));
      p.plot.setSize({ width, height: Math.round(Math.min(240, Math.max(160, width * 0.5))) });
      place(p);
    }
  };
  new ResizeObserver(resize).observe(element);
  return {
    element,
    /** Shows the frames of the scheme shown (`label` its name). */
    update({ label, frames }) {
      const a = angularAcceleration(frames);
      const t = Array.from(a.t);
      range = t.length > 1 ? [t[0], t[t.length - 1]] : [0, 1];
      acceleration.plot.setData([t, Array.from(a.acceleration), t.map(() => null)]);
      turn.plot.setData([t, Array.from(a.turn, (x) => x * DEG), t.map(() => null)]);
      caption.textContent =
        `${label} at ${frames.levels} levels: largest |ω̇| ${a.largest.toFixed(2)} at t = ` +
        `${a.largestAt.toFixed(3)}. Raise the levels: the spikes of linear and 4-point rules ` +
        'grow, those of the 6-point and B-spline rules stay.';
      element.dataset.value = String(a.largest);
      for (const p of [acceleration, turn]) {
        p.plot.root.setAttribute('role', 'img');
        p.plot.root.setAttribute('aria-label', caption.textContent);
        place(p);
      }
    },
    /** Moves the cursor line to parameter t. */
    setTime(t) {
      if (t === lastT) return;
      lastT = Math.min(range[1], Math.max(range[0], t));
      place(acceleration);
      place(turn);
    },
  };
}
