import { describe, expect, it } from 'vitest';
import { densify } from '../../../../src/math/path.js';
import { phiToR } from '../../../../src/math/rotation.js';
import { readFileSync } from 'node:fs';
import { SCHEME_IDS } from '../../../../src/math/schemes.js';
import {
  endText,
  explainFrame,
  introText,
  largestDifference,
} from '../../../../src/ui/page/figures/stepThrough.js';
import { defaultKeyframes } from '../../../helpers/app.js';
import { explain } from '../../../helpers/explain.js';

const keyframes = defaultKeyframes();

describe('explainFrame', () => {
  it('names keyframes as keyframes, at every multiple of 2^levels', () => {
    for (const k of [0, 1, 2, 3]) {
      expect(explain(keyframes, { scheme: 'four-point', levels: 3 }, k * 8)).toEqual({
        kind: 'keyframe',
        keyframe: k,
      });
    }
  });

  it('finds the pass that inserted a frame and its index in that pass', () => {
    // Frame 12 of a 3-level path: 12 = 3·4, so pass 1 inserted it as its frame 3.
    const info = explain(keyframes, { scheme: 'four-point', levels: 3 }, 12);
    expect(info).toMatchObject({ kind: 'inserted', pass: 1, indexInPass: 3, t: 1.5 });
    expect(info.parents.map((p) => p.index)).toEqual([0, 1, 2, 3]);
    const odd = explain(keyframes, { scheme: 'four-point', levels: 3 }, 5);
    expect(odd).toMatchObject({ pass: 3, indexInPass: 5 });
    expect(odd.parents.map((p) => p.index)).toEqual([1, 2, 3, 4]);
  });

  it('clamps the parents at the ends as the seed does (x(0) twice)', () => {
    const info = explain(keyframes, { scheme: 'four-point', levels: 2 }, 2);
    expect(info.parents.map((p) => p.index)).toEqual([0, 0, 1, 2]);
    expect(info.parents.map((p) => p.weight)).toEqual([-1 / 16, 9 / 16, 9 / 16, -1 / 16]);
    const last = explain(keyframes, { scheme: 'four-point', levels: 1 }, 5);
    expect(last.parents.map((p) => p.index)).toEqual([1, 2, 3, 3]);
  });

  it('wraps the parents around on a closed path', () => {
    const info = explain(keyframes, { scheme: 'four-point', levels: 1, closed: true }, 7);
    expect(info.parents.map((p) => p.index)).toEqual([2, 3, 0, 1]);
  });

  it('uses two parents with weights 1/2 for linear and SLERP', () => {
    for (const scheme of ['linear', 'slerp']) {
      const info = explain(keyframes, { scheme, levels: 2 }, 6);
      expect(info.parents.map((p) => [p.index, p.weight])).toEqual([
        [1, 0.5],
        [2, 0.5],
      ]);
    }
  });

  it('reproduces every inserted frame of densify, for every scheme, to rounding', () => {
    for (const id of SCHEME_IDS) {
      for (const closed of [false, true]) {
        const levels = 3;
        const frames = densify(keyframes, { scheme: id, levels, closed });
        let worst = 0;
        let worstPosition = 0;
        for (let i = 1; i < frames.count; i++) {
          const info = explain(keyframes, { scheme: id, levels, closed }, i);
          if (info.kind === 'keyframe') continue;
          worst = Math.max(worst, largestDifference(info.R, frames.rotations[i]));
          const p = frames.positions[i];
          worstPosition = Math.max(
            worstPosition,
            ...info.position.map((x, c) => Math.abs(x - p[c])),
          );
        }
        expect(worst, `${id}, closed ${closed}`).toBeLessThan(1e-13);
        expect(worstPosition, `${id}, closed ${closed}`).toBeLessThan(1e-13);
      }
    }
  });

  it('reproduces log-exp at 150° an interval, where log(R_iᵀR_{i+2}) is past a half turn', () => {
    const uniform = Array.from({ length: 5 }, (_, k) => ({
      position: [k, 0, 0],
      rotation: Array.from(phiToR([0, 0, (150 * k * Math.PI) / 180])),
    }));
    for (const closed of [false, true]) {
      const frames = densify(uniform, { scheme: 'log-exp', levels: 2, closed });
      for (let i = 1; i < frames.count; i++) {
        const info = explain(uniform, { scheme: 'log-exp', levels: 2, closed }, i);
        if (info.kind === 'keyframe') continue;
        expect(largestDifference(info.R, frames.rotations[i])).toBeLessThan(1e-13);
      }
    }
  });

  it('combines φ with the 4-point weights for the seed scheme', () => {
    const info = explain(keyframes, { scheme: 'four-point', levels: 1 }, 3);
    const expected = [0, 1, 2].map(
      (c) =>
        (-info.parents[0].phi[c] +
          9 * info.parents[1].phi[c] +
          9 * info.parents[2].phi[c] -
          info.parents[3].phi[c]) /
        16,
    );
    info.combined.forEach((x, c) => expect(Math.abs(x - expected[c])).toBeLessThan(1e-15));
  });
});

// The explanations as the step-through gave them before the rules carried their own (every
// scheme, open and closed, four keyframes, five at 150° a turn, two), rounded to 13 digits.
const before = JSON.parse(
  readFileSync(new URL('./fixtures/explained.json', import.meta.url), 'utf8'),
);
const SETS = {
  default: keyframes,
  uniform150: Array.from({ length: 5 }, (_, k) => ({
    position: [k, 0, 0],
    rotation: Array.from(phiToR([0, 0, (150 * k * Math.PI) / 180])),
  })),
  two: keyframes.slice(0, 2),
};

/** The largest difference between two explanations' numbers; throws where their shapes differ. */
function gap(a, b, where) {
  if (typeof a === 'number' || typeof b === 'number') {
    if (typeof a !== 'number' || typeof b !== 'number') throw new Error(`${where}: ${a} vs ${b}`);
    return Math.abs(a - b);
  }
  if (a === null || typeof a !== 'object') {
    if (a !== b) throw new Error(`${where}: ${a} vs ${b}`);
    return 0;
  }
  const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
  let worst = 0;
  for (const k of keys) worst = Math.max(worst, gap(a[k], b[k], `${where}.${k}`));
  return worst;
}

describe('explainFrame against the explanations given before', () => {
  it('covers the eight schemes of the page it was made on, open and closed', () => {
    const covered = new Set(before.map((r) => r.scheme));
    expect(covered.size).toBe(8);
    for (const id of covered) expect(SCHEME_IDS).toContain(id);
    expect(before.filter((r) => r.closed).length).toBeGreaterThan(0);
  });

  it('gives the same parents, weights, values and results (1e-12) and the same sentences', () => {
    let worst = 0;
    for (const row of before) {
      const settings = { scheme: row.scheme, levels: row.levels, closed: row.closed };
      const info = explain(SETS[row.set], settings, row.index);
      // Only direct-R shows its parents' matrices, and only they were kept.
      if (info.parents && row.scheme !== 'direct-r') for (const q of info.parents) delete q.R;
      const where = `${row.set} ${row.scheme} closed ${row.closed} frame ${row.index}`;
      worst = Math.max(worst, gap(JSON.parse(JSON.stringify(info)), row.info, where));
      if (info.kind === 'keyframe') continue;
      const count = info.t === undefined ? 0 : before.filter((r) => r.set === row.set && r.scheme === row.scheme && r.closed === row.closed).length; // prettier-ignore
      expect(introText(info, settings, row.index, count, null), where).toBe(row.intro);
      expect(endText(info, settings), where).toBe(row.ends);
    }
    expect(worst).toBeLessThan(1e-12);
  });

  it('refuses an unknown scheme rather than explaining it as another', () => {
    expect(() => explainFrame({ scheme: 'cubic', levels: 2 }, 1, () => densify(keyframes, { scheme: 'linear', levels: 1 }))).toThrow(/no scheme "cubic"/); // prettier-ignore
  });
});

describe('largestDifference', () => {
  it('is the largest absolute entry difference', () => {
    expect(largestDifference([1, 2, 3, 4, 5, 6, 7, 8, 9], [1, 2, 3, 4, 5.5, 6, 7, 8, 8])).toBe(1);
  });
});
