// Keyframes from a TUM or CSV trajectory file (src/state/trajectory.js), for "Import
// keyframes…": loaded with the first such file or trajectory export, so that the page's first
// bundle stays as it was. A large file is read in slices of SLICE_ROWS lines, each its own
// task, so that the page stays responsive while it is read.
import { MIN_KEYFRAMES, MIN_KEYFRAMES_CLOSED } from '../../math/limits.js';
import { fitToScene, keyframesFromTrajectory, keyframesOrOffer, MAX_TRAJECTORY_LENGTH, ordinal, trajectorySteps } from '../../state/trajectory.js'; // prettier-ignore
import { nextTask } from '../../tasks.js';
import { fmt } from '../dom.js';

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
 * Reads a trajectory, a new task after every slice of lines.
 * @param {string} text
 * @param {string} what
 */
async function readInSlices(text, what) {
  const steps = trajectorySteps(text, what);
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
    await nextTask();
  }
}

/**
 * What was done to the file's values on the way in, as sentences (none when nothing was):
 * quaternions renormalised by more than rounding to 7 digits, a small path scaled up.
 * @param {import('../../state/trajectory.js').Trajectory} trajectory
 * @param {{ scale: number, span: number }} fit
 */
function adjustments(trajectory, { scale, span }) {
  const notes = [];
  const off = trajectory.renormalised;
  if (off) {
    const digits = Number.isFinite(off.decimals) ? `, the file’s ${off.decimals} decimals` : '';
    notes.push(` Quaternions renormalised: off by up to ${fmt(off.most, 3)}${digits}.`);
  }
  if (scale !== 1) {
    notes.push(
      ` The path is ${fmt(span, 3)} units across, small beside the plane: its positions were ` +
        `scaled ×${scale} about its centre to fit the scene.`,
    );
  }
  return notes.join('');
}

/**
 * Replaces the keyframes with the rows of a TUM or CSV trajectory and resolves to what to say.
 * Rejects, changing nothing, with an InputError naming the line of a bad row, or an ImportOffer
 * for a file with more rows than the keyframe limit (an offer of at least the keyframes the
 * path takes now: 3 when it is closed).
 * @param {{ closed?: boolean,
 *   setKeyframes(keyframes: { position: number[], rotation: number[] }[]): unknown }} app
 * @param {string} text
 * @param {string} fileName
 * @returns {Promise<string>}
 */
export async function applyTrajectoryImport(app, text, fileName) {
  const what = `The file “${fileName}”`;
  const trajectory = await readInSlices(text, what);
  const least = app.closed ? MIN_KEYFRAMES_CLOSED : MIN_KEYFRAMES;
  const read = keyframesOrOffer(trajectory, what, least);
  const source = `${trajectory.format.toUpperCase()} file “${fileName}”`;
  /** @param {{ position: number[], rotation: number[] }[]} keyframes */
  const apply = (keyframes) => {
    const fit = fitToScene(keyframes);
    app.setKeyframes(fit.keyframes);
    return adjustments(trajectory, fit);
  };
  if ('keyframes' in read) {
    const notes = apply(read.keyframes);
    return `Loaded ${read.keyframes.length} keyframes from the ${source}.${notes}`;
  }
  const { stride, count, message } = read.tooMany;
  throw new ImportOffer(message, {
    stride,
    count,
    accept() {
      const notes = apply(keyframesFromTrajectory(trajectory, stride));
      return `Loaded ${count} keyframes, every ${ordinal(stride)} row of the ${source}.${notes}`;
    },
  });
}
