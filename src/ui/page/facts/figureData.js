// The data the write-up's figures show that depends on nothing the reader does: computed in
// Node when the page is built and shipped as the module 'virtual:figure-data'
// (build/figure-data.js), so that the reader's browser runs none of these experiments.
import { nearPiExperiments } from './nearPiSets.js';
import { nearPiLaw, nearPiRows, rodriguesRows } from './tables.js';

/**
 * { rodrigues: the Rodrigues table's rows, nearPi: { rows, law } of the near-π table,
 * nearPiSets: the two experiments on the seeded near-π sets }.
 */
export function figureData() {
  return {
    rodrigues: rodriguesRows(),
    nearPi: { rows: nearPiRows(), law: nearPiLaw() },
    nearPiSets: nearPiExperiments(),
  };
}

/** @typedef {ReturnType<typeof figureData>} FigureData */
