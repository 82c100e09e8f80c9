// The live figures the write-up's Markdown places with `{{figure name}}` (writeup/*.md): the
// names the build accepts (build/writeup.js), each one built by src/ui/page/page.js.

/** Each figure slot's name, with what the figure shows. */
export const FIGURE_SLOTS = Object.freeze({
  columns: 'the columns of a keyframe’s R under G·R and R·G',
  geodesic: 'φ-linear against SLERP for two consecutive keyframes',
  rodriguesTable: 'the textbook conversions against the page’s, angle by angle',
  nearPiTable: 'the textbook RTophi near θ = π',
  showSameAxis: 'a button that loads “Same axis” with 4-point',
  reDeriving: 're-deriving φ at every pass, measured on random near-π keyframes',
  stepThrough: 'one inserted frame, its parents and weights',
  directR: 'direct-R’s frames for the current keyframes',
  repair: 'direct-R repaired by the nearest rotation, against log-exp',
  antipodal: 'a steady turn and its φ, glued at the ball’s surface',
  crossings: 'jumps across θ = π on random near-π keyframes',
  detours: 'where φ takes the long way for the current keyframes',
  invariance: 'S(G·R) against G·S(R) for every scheme',
  velocity: 'angular velocity against angular speed',
  sideBySide: 'two schemes side by side',
  acceleration: 'the angular acceleration with its own level slider',
  smoothnessTable: 'the largest angular acceleration as the levels grow',
});

/** The slot names, as the build takes them. */
export const SLOT_NAMES = Object.freeze(Object.keys(FIGURE_SLOTS));
