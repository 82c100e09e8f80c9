// The legend under the sketch: what each colour means, with one entry per overlay and one for
// the marks of an approximating scheme's misses of the keyframes (app.keyframeDistances).
import { RAD2DEG } from '../../math/angles.js';
import { schemeLabel } from '../../math/schemes.js';
import { LIGHT, SKETCH } from '../../styles/palette.js';
import { h } from '../dom.js';

/** @typedef {import('../../sketch/sceneBatches.js').Overlay} Overlay */

/**
 * The sketch's fixed colours, from the palette the sketch draws with (also written into the
 * built index.html, build/first-screen.js).
 * @type {[string, string][]}
 */
export const FIXED = [
  [LIGHT.keyframe, 'keyframes'],
  [SKETCH.path, 'path'],
  [SKETCH.object, 'moving object'],
  [SKETCH.ghosts, 'ghosts: light triads, x red, y green, z blue'],
];

/**
 * [r, g, b] in 0..1 as '#rrggbb'.
 * @param {number[]} rgb
 */
const hex = (rgb) =>
  `#${rgb
    .map((c) =>
      Math.round(c * 255)
        .toString(16)
        .padStart(2, '0'),
    )
    .join('')}`;

/**
 * The legend's entry for the marks from the keyframes to an approximating path, or ''.
 * @param {import('../../state/derived.js').KeyframeDistances | null} distances
 * @returns {string}
 */
export function missesText(distances) {
  if (!distances) return '';
  const label = schemeLabel(distances.scheme);
  const deg = distances.largestAngle * RAD2DEG;
  return (
    `${label} misses the keyframes: thin lines from each keyframe to the frame at its time, ` +
    `up to ${distances.largestDistance.toFixed(3)} away and ${deg.toFixed(1)}° turned; the ` +
    `path passes up to ${distances.largestNearest.toFixed(3)} from a keyframe at its nearest ` +
    `(at ${distances.levels} levels)`
  );
}

/**
 * Builds the legend into `container` and keeps it in step with the overlays.
 * @param {import('../../app.js').PoseApp} app
 * @param {HTMLElement} container
 */
export function createLegend(app, container) {
  // The built page has the list with its fixed entries already (build/first-screen.js).
  const list =
    container.querySelector('ul.app-legend') ??
    container.appendChild(h('ul', { class: 'app-legend', 'aria-label': 'Colours in the sketch' }));
  /** @param {string} color @param {string} text */
  const item = (color, text) =>
    h('li', {}, [
      h('span', { class: 'swatch', style: `background:${color}`, 'aria-hidden': 'true' }),
      text,
    ]);
  let shown = '';
  function update() {
    const misses = missesText(app.keyframeDistances);
    if (`${app.overlaysVersion}:${misses}` === shown) return;
    shown = `${app.overlaysVersion}:${misses}`;
    list.replaceChildren(
      ...FIXED.map(([color, text]) => item(color, text)),
      ...app.overlays.map(([, overlay]) =>
        item(hex(/** @type {Overlay} */ (overlay).color), overlay.label),
      ),
      ...(misses ? [item(SKETCH.misses, misses)] : []),
    );
  }
  app.subscribe((_, change) => {
    if (change.kind !== 'playback') update();
  });
  update();
}
