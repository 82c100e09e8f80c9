// Setups shared by the state tests: keyframes with large turns, and a snapshot of them.

/** Column-major rotation about z by `a` radians. */
export const rotZ = (a) => [Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a), 0, 0, 0, 1];
/** Column-major rotation about x by `a` radians. */
export const rotX = (a) => [1, 0, 0, 0, Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a)];

export const keyframes = () => [
  { position: [0, 0, 0], rotation: rotZ(0.1) },
  { position: [1, 2, 3], rotation: rotX(2.9) },
  { position: [-1, 0.5, 1e-9], rotation: rotZ(Math.PI) },
];

export const snapshot = () => ({
  keyframes: keyframes(),
  scheme: 'four-point',
  levels: 4,
  compare: 'log-exp',
  closed: false,
  view: { ghosts: true, path: false },
});

export const PAGE = 'https://example.org/class/pose/index.html';
