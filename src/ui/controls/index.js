// The controls under the sketch: scheme, levels and playback, the legend, the keyframe
// panel and the keyboard shortcuts.
export { createControls } from './controls.js';
export { createLegend } from './legend.js';
export { createKeyframePanel } from './keyframePanel.js';
export { installShortcuts } from './shortcuts.js';
export { followInput, pointerHint } from './inputHints.js';
