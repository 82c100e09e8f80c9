// The legend under the sketch: what each colour means, with one entry per overlay.
import { h } from '../dom.js';

const FIXED = [
  ['#fd7e14', 'keyframes'],
  ['#343a40', 'path'],
  ['#a8ccf2', 'moving object'],
  ['#c5ccd3', 'ghosts: light triads, x red, y green, z blue'],
];

const hex = (rgb) =>
  `#${rgb
    .map((c) =>
      Math.round(c * 255)
        .toString(16)
        .padStart(2, '0'),
    )
    .join('')}`;

/** Builds the legend into `container` and keeps it in step with the overlays. */
export function createLegend(app, container) {
  const list = h('ul', { class: 'app-legend', 'aria-label': 'Colours in the sketch' });
  container.append(list);
  const item = (color, text) =>
    h('li', {}, [
      h('span', { class: 'swatch', style: `background:${color}`, 'aria-hidden': 'true' }),
      text,
    ]);
  let shown = -1;
  function update() {
    if (app.overlaysVersion === shown) return;
    shown = app.overlaysVersion;
    list.replaceChildren(
      ...FIXED.map(([color, text]) => item(color, text)),
      ...app.overlays.map(([, overlay]) => item(hex(overlay.color), overlay.label)),
    );
  }
  app.subscribe((_, change) => {
    if (change.kind !== 'playback') update();
  });
  update();
}
