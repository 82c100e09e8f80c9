import { describe, expect, it } from 'vitest';
import { densify, SCHEMES } from '../../../../src/math/path.js';
import { phiToR } from '../../../../src/math/rotation.js';
import { largestDifference, STEPPED } from '../../../../src/ui/page/figures/stepThrough.js';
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

  it('reproduces every inserted frame of densify, for every scheme it steps, to rounding', () => {
    expect(STEPPED).toEqual(SCHEMES.map((s) => s.id));
    for (const id of STEPPED) {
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

describe('largestDifference', () => {
  it('is the largest absolute entry difference', () => {
    expect(largestDifference([1, 2, 3, 4, 5, 6, 7, 8, 9], [1, 2, 3, 4, 5.5, 6, 7, 8, 8])).toBe(1);
  });
});
