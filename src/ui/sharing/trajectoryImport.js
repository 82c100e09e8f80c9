// Keyframes from a TUM or CSV trajectory file (src/state/trajectory.js), for "Import
// keyframes…": loaded with the first such file or trajectory export, so that the page's first
// bundle stays as it was.
import { keyframesFromTrajectory, MAX_TRAJECTORY_LENGTH, ordinal, readTrajectoryKeyframes } from '../../state/trajectory.js'; // prettier-ignore

export { framesToTrajectoryCsv, framesToTum, ordinal } from '../../state/trajectory.js';

/** Largest trajectory file read, in bytes (UTF-8 may take up to 4 bytes a character). */
export const MAX_TRAJECTORY_FILE_BYTES = 4 * MAX_TRAJECTORY_LENGTH;

/**
 * An import that needs a choice first: a trajectory with more rows than the page takes.
 * `offer.accept()` imports its every `stride`-th row and returns what to say.
 */
export class ImportOffer extends Error {
  /**
   * @param {string} message
   * @param {{ stride: number, count: number, accept: () => string }} offer
   */
  constructor(message, offer) {
    super(message);
    this.name = 'ImportOffer';
    this.offer = offer;
    /** How the offer names its rows: "16th". */
    this.ordinal = ordinal(offer.stride);
  }
}

/**
 * Replaces the keyframes with the rows of a TUM or CSV trajectory and returns what to say.
 * Throws, changing nothing, an InputError naming the line of a bad row, or an ImportOffer
 * for a file with more rows than the keyframe limit.
 * @param {{ setKeyframes(keyframes: { position: number[], rotation: number[] }[]): unknown }} app
 * @param {string} text
 * @param {string} fileName
 * @returns {string}
 */
export function applyTrajectoryImport(app, text, fileName) {
  const read = readTrajectoryKeyframes(text, `The file “${fileName}”`);
  const source = `${read.trajectory.format.toUpperCase()} file “${fileName}”`;
  if ('keyframes' in read) {
    app.setKeyframes(read.keyframes);
    return `Loaded ${read.keyframes.length} keyframes from the ${source}.`;
  }
  const { stride, count, message } = read.tooMany;
  throw new ImportOffer(message, {
    stride,
    count,
    accept() {
      app.setKeyframes(keyframesFromTrajectory(read.trajectory, stride));
      return `Loaded ${count} keyframes, every ${ordinal(stride)} row of the ${source}.`;
    },
  });
}
