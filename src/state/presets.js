// Keyframe sets chosen to show what each scheme does. The world is z-up; the object's nose is
// its x axis (red), its left wing y (green), its top z (blue).
import { DEG2RAD } from '../math/angles.js';
import { multiply } from '../math/rotation.js';
import { fromAxisAngleDegrees } from './keyframes.js';

const X = [1, 0, 0];
const Y = [0, 1, 0];
const Z = [0, 0, 1];

/**
 * @param {number[]} position
 * @param {...[number[], number]} turns
 */
function pose(position, ...turns) {
  // turns are [axis, degrees] pairs, applied in the body frame from left to right.
  let R = fromAxisAngleDegrees(Z, 0);
  for (const [axis, degrees] of turns)
    R = Array.from(multiply(R, fromAxisAngleDegrees(axis, degrees)));
  return { position, rotation: R };
}

/**
 * The presets offered in the list: id, label, what it shows, closed flag and keyframes.
 * @type {{ id: string, label: string, note: string, closed: boolean, keyframes: () => import('../math/types.js').Keyframe[] }[]}
 */
export const PRESETS = [
  {
    id: 'default',
    label: 'Default',
    note: 'Four keyframes with large, different turns: every scheme looks different.',
    closed: false,
    keyframes: () => [
      pose([-3.5, -1.5, 0.6]),
      pose([-1.2, 1.6, 1.8], [Z, 100], [X, 40]),
      pose([1.4, -1.2, 1.2], [[1, 1, 0], 150]),
      pose([3.6, 1.2, 0.4], [[0.3, -1, 0.5], 120]),
    ],
  },
  {
    id: 'same-axis',
    label: 'Same axis',
    note: 'Every turn is about the vertical axis: the schemes (almost) agree.',
    closed: false,
    keyframes: () => [
      pose([-3, -1, 0.5], [Z, 0]),
      pose([-1, 0.5, 1], [Z, 40]),
      pose([1, -0.5, 1], [Z, 80]),
      pose([3, 1, 0.5], [Z, 120]),
    ],
  },
  {
    id: 'crossing-pi',
    label: 'Crossing θ = π',
    note: 'Turning through 170° then 190°: φ jumps to the other side and the φ-schemes flip.',
    closed: false,
    keyframes: () => [
      pose([-4.4, 0, 1], [Z, 110]),
      pose([-2.2, 1.2, 1.2], [Z, 150]),
      pose([0, 0, 1.4], [Z, 170]),
      pose([2.2, -1.2, 1.2], [Z, 190]),
      pose([4.4, 0, 1], [Z, 230]),
    ],
  },
  {
    id: 'large-turns',
    label: 'Large turns',
    note: 'Consecutive keyframes differ by 160°, 178° and 90°: direct R shrinks and shears.',
    closed: false,
    keyframes: () => [
      pose([-3, 0, 1]),
      pose([-1, 1.5, 1.5], [X, 160]),
      pose([1, -1.5, 1.5], [Y, 170]),
      pose([3, 0, 1], [Z, 160], [X, 90]),
    ],
  },
  {
    id: 'non-commuting',
    label: 'Non-commuting',
    note: 'Quarter turns about x, then y, then x: the order of turns matters.',
    closed: false,
    keyframes: () => [
      pose([-3, 0, 1]),
      pose([-1, 0, 1], [X, 90]),
      pose([1, 0, 1], [X, 90], [Y, 90]),
      pose([3, 0, 1], [X, 90], [Y, 90], [X, 90]),
    ],
  },
  {
    id: 'closed-loop',
    label: 'Closed loop',
    note: 'Six keyframes around a banked circle, joined end to start.',
    closed: true,
    keyframes: () =>
      Array.from({ length: 6 }, (_, k) => {
        const a = k * 60 * DEG2RAD;
        return pose(
          [3 * Math.cos(a), 3 * Math.sin(a), 1 + 0.5 * Math.sin(2 * a)],
          [Z, k * 60 + 90],
          [X, -30],
        );
      }),
  },
];

/**
 * The preset with this id, or undefined.
 * @param {string} id
 * @returns {(typeof PRESETS)[number] | undefined}
 */
export function findPreset(id) {
  return PRESETS.find((preset) => preset.id === id);
}
