// The self-check panel: the student's code, its results and its animated path. The checks
// themselves are in src/selfcheck/.
export { initSelfCheck } from './panel.js';
