// The page's live figures: each one a create…() returning { element, update… }.
export { createDirectR } from './directR.js';
export { createInvariance } from './invariance.js';
export { createPhiBall } from './phiBall.js';
export { createPlots } from './lazyPlots.js';
export { createRodriguesTable } from './rodriguesTable.js';
export { createSideBySide } from './sideBySide.js';
export { createStepThrough } from './stepThrough.js';
export { createSmoothnessTable } from './smoothnessTable.js';
export { createAccelerationPlot } from './accelerationPlot.js';
