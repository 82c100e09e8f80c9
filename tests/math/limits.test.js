import { describe, expect, it } from 'vitest';
import * as limits from '../../src/math/limits.js';
import * as pageLimits from '../../src/state/limits.js';
import { densify, frameCount } from '../../src/math/path.js';
import { phiToR } from '../../src/math/rotation.js';
import { subdivide } from '../../src/math/subdivision.js';
import { createStore } from '../../src/state/store.js';
import { expectClose } from '../helpers/close.js';

const { MAX_KEYFRAMES, MAX_LEVELS, TENSION_RANGE } = limits;
const helix = (n) =>
  Array.from({ length: n }, (_, k) => ({
    position: [Math.cos(k), Math.sin(k), k / n],
    rotation: Array.from(phiToR([0.3 * Math.sin(k), 0.2, 1 + k / n])),
  }));

describe('the limits module', () => {
  it('gives a setup at the limits a link of a size the link limit takes with room', () => {
    // The longest JSON numbers (17 digits and an exponent) at every coordinate.
    const text = JSON.stringify(helix(MAX_KEYFRAMES).map(() => ({ position: Array(3).fill(-1.234567890123456e-7), rotation: Array(9).fill(-1.234567890123456e-7) }))); // prettier-ignore
    expect(text.length * 2).toBeLessThan(pageLimits.MAX_TEXT_LENGTH);
  });
});

describe('densify at the limits', () => {
  it('takes MAX_KEYFRAMES at MAX_LEVELS and refuses one keyframe or one level more', () => {
    const frames = densify(helix(MAX_KEYFRAMES), { scheme: 'four-point', levels: MAX_LEVELS });
    expect(frames.positions.length).toBe(frameCount(MAX_KEYFRAMES, MAX_LEVELS));
    expect(() => densify(helix(MAX_KEYFRAMES + 1), { scheme: 'linear', levels: 0 })).toThrow(
      /at most/i,
    );
    expect(() => densify(helix(3), { scheme: 'linear', levels: MAX_LEVELS + 1 })).toThrow(
      /from 0 to/,
    );
  });

  it('takes a tension from 0 up to just below (√5 − 1)/8 and refuses the edges beyond', () => {
    const values = [[0], [1], [3], [2], [5]];
    const [low, high] = TENSION_RANGE;
    expectClose(high, 0.1545084971874737, 1e-16);
    expect(() => subdivide(values, 'four-point', { tension: low })).not.toThrow();
    expect(() => subdivide(values, 'four-point', { tension: high - 1e-12 })).not.toThrow();
    expect(() => subdivide(values, 'four-point', { tension: high })).toThrow(/tension/i);
    expect(() => subdivide(values, 'four-point', { tension: -1e-12 })).toThrow(/tension/i);
    expect(() => densify(helix(4), { scheme: 'four-point', levels: 1, tension: 0.2 })).toThrow(
      /tension/i,
    );
  });
});

describe('the store at the limits', () => {
  it('adds keyframes up to MAX_KEYFRAMES and refuses the next in a sentence', () => {
    const store = createStore();
    while (store.keyframeCount < MAX_KEYFRAMES) store.insertKeyframe();
    expect(() => store.insertKeyframe()).toThrow(
      `The page takes at most ${MAX_KEYFRAMES} keyframes, so none was added.`,
    );
    store.setLevels(MAX_LEVELS);
    expect(store.frames.positions.length).toBe(frameCount(MAX_KEYFRAMES, MAX_LEVELS));
  });
});
