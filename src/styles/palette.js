// The page's colours, one per role, written once. The sketch, its legend and the write-up's
// figures import them; the CSS custom properties (--bg, --compare, …) are generated from them
// at build time (build/palette-css.js, `import 'virtual:palette.css'` in main.js), so no
// stylesheet holds a second copy (the stylesheets write only white and black, for overlays
// and shadows: tests/styles/palette.test.js). The sketch's stage stays light in both schemes (page.css),
// so the sketch reads LIGHT and SKETCH and its panel's CSS STAGE; the page's own text and
// figures follow the system's scheme. Contrast against the page background (WCAG: 4.5:1 for
// text, 3:1 for marks) is checked by tests/styles/palette.test.js.

/** The light scheme, by role ('#rrggbb', or '#rrggbbaa' for the translucent grid). */
export const LIGHT = Object.freeze({
  bg: '#fbfbf8',
  fg: '#1d1d1f',
  muted: '#55595f',
  panel: '#f0f1ec',
  border: '#c9ccc3',
  link: '#0b57a4',
  /** The scheme shown (plots, φ-ball). */
  current: '#0a5fbf',
  /** The compared scheme: the sketch's compare path and every plot, one colour in both schemes. */
  compare: '#d6336c',
  /** Near-π warnings: the plots' shaded bands and the warning text. */
  warn: '#a35200',
  errorBg: '#fde8e6',
  errorFg: '#8a1c10',
  /** The self-check: a passing check's text, and the edge of a hint. */
  ok: '#1f6f2c',
  hint: '#e8590c',
  grid: '#0000001f',
  /** The keyframes: the sketch's models, the legend and the figures' keyframe marks. */
  keyframe: '#fd7e14',
  /** The body axes x, y, z: the sketch's triads and the figures' axes and their labels. */
  axisX: '#d0312d',
  axisY: '#22892f',
  axisZ: '#2a5bd7',
});

/** The dark scheme: the roles whose light colour does not read on a dark page. */
export const DARK = Object.freeze({
  bg: '#17181b',
  fg: '#e8e8e3',
  muted: '#a9adb3',
  panel: '#23252a',
  border: '#41454c',
  link: '#8cc4ff',
  current: '#5aa9ff',
  warn: '#ffb35c',
  errorBg: '#47201b',
  errorFg: '#ffd2cb',
  ok: '#69db7c',
  hint: '#ff922b',
  grid: '#ffffff24',
  keyframe: '#ffb02e',
  axisX: '#ff6b66',
  axisY: '#5fd46e',
  axisZ: '#7fa2ff',
});

/** The sketch's own roles ('#rrggbb'), drawn on its light stage in both schemes. */
export const SKETCH = Object.freeze({
  /** The canvas background. */
  canvas: '#f8f9fa',
  /** The interpolated path. */
  path: '#343a40',
  /** The moving object. */
  object: '#a8ccf2',
  /** A keyframe under the pointer, and the selected keyframe. */
  hovered: '#ffd43b',
  selected: '#e8590c',
  /** The legend's swatch for the ghost triads (drawn in lightened axis colours). */
  ghosts: '#c5ccd3',
  /** The ground grid. */
  grid: '#8c949e',
  /** The lines and tags from each keyframe to an approximating path (keyframeMisses.js). */
  misses: '#9c36b5',
  /** The student's own path and object, drawn by the self-check's "Animate with my functions". */
  student: '#1098ad',
  /** An overlay path given no colour (app.setOverlay). */
  overlay: '#7048e8',
  /** The invariance figure's two paths in the sketch: S(G·R), turned first, and G·S(R), after. */
  turnedFirst: '#8e44ad',
  turnedAfter: '#16a085',
});

/**
 * The sketch panel's own UI on its light stage (app.css, devices.css), as --stage-… custom
 * properties.
 */
export const STAGE = Object.freeze({
  bg: LIGHT.bg,
  fg: LIGHT.fg,
  /** Notes, captions, the legend and the message line. */
  muted: '#495057',
  /** A refusal in the message line. */
  error: '#c92a2a',
  /** Focus rings of the canvas and the controls. */
  focus: '#4dabf7',
  /** The stage's frames and rules. */
  border: '#dee2e6',
  /** The canvas's room before the sketch has made its canvas: the canvas's own background. */
  canvas: SKETCH.canvas,
  /** Buttons: their border and face. */
  control: '#adb5bd',
  button: '#f8f9fa',
  /** The selected keyframe's row in the table: the sketch's selected keyframe. */
  selected: SKETCH.selected,
  /** The keyframe numbers over the canvas. */
  label: '#d9480f',
});

/**
 * The CSS custom property of `role` ('compare' → '--compare', 'errorBg' → '--error-bg').
 * @param {string} role a key of LIGHT
 * @returns {string}
 */
export function cssProperty(role) {
  return `--${role.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)}`;
}

/** @param {Readonly<Record<string, string>>} colors @param {string} indent */
const declarations = (colors, indent) =>
  Object.entries(colors)
    .map(([role, color]) => `${indent}${cssProperty(role)}: ${color};\n`)
    .join('');

/**
 * The stylesheet of the palette: LIGHT's roles and STAGE's (as --stage-…) on :root, DARK's
 * under `prefers-color-scheme: dark` (the stage stays light).
 * @returns {string}
 */
export function paletteCss() {
  const stage = Object.fromEntries(Object.entries(STAGE).map(([r, c]) => [`stage-${r}`, c]));
  return (
    `:root {\n${declarations(LIGHT, '  ')}${declarations(stage, '  ')}}\n\n` +
    `@media (prefers-color-scheme: dark) {\n  :root {\n${declarations(DARK, '    ')}  }\n}\n`
  );
}
