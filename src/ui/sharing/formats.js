// Text formats of the dense frames for download: CSV for spreadsheets, JSON for programs.
// Matrix entries are named r<row><col> (row-major names, whatever the storage order), and
// every number is written with all its digits.
import { det } from '../../math/rotation.js';

const ENTRY_NAMES = [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => `r${r}${c}`));

/**
 * @typedef {{ positions: ArrayLike<number>[], rotations: import('../../math/types.js').Mat3[],
 *   step: number }} FileFrames what the formats read of densify's frames
 * @typedef {{ scheme: string, levels: number, closed?: boolean }} FileSettings
 */

/**
 * CSV of dense frames ({ positions, rotations, step }): one row a frame, with t and det R.
 * @param {FileFrames} frames
 * @returns {string}
 */
export function framesToCsv(frames) {
  const head = ['index', 't', 'x', 'y', 'z', ...ENTRY_NAMES, 'detR'].join(',');
  const rows = frames.positions.map((p, i) => {
    const R = frames.rotations[i];
    const entries = [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => R[c * 3 + r]));
    return [i, i * frames.step, p[0], p[1], p[2], ...entries, det(R)].join(',');
  });
  return `${head}\n${rows.join('\n')}\n`;
}

/**
 * JSON of dense frames with the settings that made them; rotations as rows.
 * @param {FileFrames} frames
 * @param {FileSettings} settings
 * @returns {string}
 */
export function framesToJson(frames, settings) {
  return JSON.stringify(
    {
      format: 'pose-interpolation/frames',
      version: 1,
      scheme: settings.scheme,
      levels: settings.levels,
      closed: Boolean(settings.closed),
      step: frames.step,
      frames: frames.positions.map((p, i) => {
        const R = frames.rotations[i];
        return {
          t: i * frames.step,
          position: Array.from(p),
          rotationRows: [0, 1, 2].map((r) => [R[r], R[3 + r], R[6 + r]]),
        };
      }),
    },
    null,
    1,
  );
}

/**
 * A file name for a download: `pose-<what>-<scheme>-<levels>levels.<ext>`.
 * @param {FileSettings} settings
 * @param {string} what what the file holds ('setup', 'frames', …)
 * @param {string} ext
 * @returns {string}
 */
export function downloadName(settings, what, ext) {
  return `pose-${what}-${settings.scheme}-${settings.levels}levels.${ext}`;
}
