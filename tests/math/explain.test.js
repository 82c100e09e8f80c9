import { describe, expect, it } from 'vitest';
import { densify } from '../../src/math/path.js';
import { angleBetween, multiply, phiToR, RToPhi, transpose } from '../../src/math/rotation.js';
import { largestDifference } from '../../src/ui/page/figures/stepThrough.js';
import { B_SPLINE_EVEN, B_SPLINE_ODD, neighbour } from '../../src/math/rules.js';
import { expectClose } from '../helpers/close.js';
import { defaultKeyframes } from '../helpers/app.js';
import { explain } from '../helpers/explain.js';

const keyframes = defaultKeyframes();
const SIX = [3, -25, 150, 150, -25, 3].map((w) => w / 256);

/** The largest rotation and position difference of the explained frames from densify's. */
function worstAgainstDensify(list, scheme, levels, closed) {
  const frames = densify(list, { scheme, levels, closed });
  let rotation = 0;
  let position = 0;
  let explained = 0;
  for (let i = 0; i < frames.count; i++) {
    const info = explain(list, { scheme, levels, closed }, i);
    if (info.kind === 'keyframe') continue;
    explained++;
    rotation = Math.max(rotation, largestDifference(info.R, frames.rotations[i]));
    position = Math.max(
      position,
      ...info.position.map((x, c) => Math.abs(x - frames.positions[i][c])),
    );
  }
  return { rotation, position, explained };
}

describe('neighbour', () => {
  it('reflects through the near end, and again through the far end on tiny paths', () => {
    expect(neighbour(2, 4, false)).toEqual({ index: 2 });
    expect(neighbour(-2, 4, false)).toEqual({ index: -2, through: 0, of: 2 });
    expect(neighbour(5, 4, false)).toEqual({ index: 5, through: 3, of: 1 });
    expect(neighbour(3, 2, false)).toEqual({ index: 3, through: 1, of: -1 });
  });

  it('wraps on a closed path', () => {
    expect(neighbour(-2, 4, true)).toEqual({ index: 2 });
    expect(neighbour(5, 4, true)).toEqual({ index: 1 });
  });
});

describe('explainFrame for the 6-point rules', () => {
  it('names six parents p − 2 … p + 3 with the weights (3, −25, 150, 150, −25, 3)/256', () => {
    for (const scheme of ['six-point', 'log-exp-6']) {
      // Frame 12 of 3 levels: pass 1's frame 3, between keyframes 1 and 2 (0-based).
      const info = explain(keyframes, { scheme, levels: 3 }, 12);
      expect(info).toMatchObject({ kind: 'inserted', pass: 1, indexInPass: 3 });
      expect(info.parents.map((q) => q.index)).toEqual([-1, 0, 1, 2, 3, 4]);
      expect(info.parents.map((q) => q.weight)).toEqual(SIX);
      expect(info.parents[5]).toMatchObject({ through: 3, of: 2 });
    }
  });

  it('reads ghosts 2φ₀ − φₖ on φ past an open end (six-point)', () => {
    const info = explain(keyframes, { scheme: 'six-point', levels: 1 }, 1);
    expect(info.parents.map((q) => q.index)).toEqual([-2, -1, 0, 1, 2, 3]);
    const phi = (k) => RToPhi(keyframes[k].rotation);
    const [ghost2, ghost1] = info.parents;
    expect(ghost2).toMatchObject({ through: 0, of: 2 });
    expectClose(
      ghost2.phi,
      [0, 1, 2].map((c) => 2 * phi(0)[c] - phi(2)[c]),
      1e-15,
    );
    expectClose(
      ghost1.phi,
      [0, 1, 2].map((c) => 2 * phi(0)[c] - phi(1)[c]),
      1e-15,
    );
  });

  it('reflects ghost rotations along the geodesic for log-exp 6-point: R₀ᵀR₋₁ = (R₀ᵀR₁)⁻¹', () => {
    const info = explain(keyframes, { scheme: 'log-exp-6', levels: 1 }, 1);
    const [R0, R1] = [keyframes[0].rotation, keyframes[1].rotation];
    // R₋₁ = R₀ (R₀ᵀ R₁)ᵀ = R₀ R₁ᵀ R₀.
    const reflected = multiply(multiply(R0, transpose(R1)), R0);
    expectClose(info.parents[1].R, reflected, 1e-12);
    expect(info.base).toBe('M');
  });

  it('reproduces every inserted frame of densify to rounding, open and closed', () => {
    for (const scheme of ['six-point', 'log-exp-6']) {
      for (const closed of [false, true]) {
        const worst = worstAgainstDensify(keyframes, scheme, 3, closed);
        expect(worst.rotation, `${scheme} closed ${closed}`).toBeLessThan(1e-13);
        expect(worst.position, `${scheme} closed ${closed}`).toBeLessThan(1e-13);
      }
    }
  });

  it('reproduces densify on two keyframes, where the ghosts reflect through both ends', () => {
    const two = keyframes.slice(0, 2);
    for (const scheme of ['six-point', 'log-exp-6', 'b-spline']) {
      const worst = worstAgainstDensify(two, scheme, 3, false);
      expect(worst.rotation, scheme).toBeLessThan(1e-13);
      expect(worst.position, scheme).toBeLessThan(1e-13);
    }
  });

  it('reproduces log-exp 6-point at 150° an interval, past its 144° continued-branch limit', () => {
    const uniform = Array.from({ length: 6 }, (_, k) => ({
      position: [k, 0, 0],
      rotation: Array.from(phiToR([0, 0, (150 * k * Math.PI) / 180])),
    }));
    for (const closed of [false, true]) {
      const worst = worstAgainstDensify(uniform, 'log-exp-6', 2, closed);
      expect(worst.rotation).toBeLessThan(1e-13);
    }
  });
});

describe('explainFrame for the B-spline', () => {
  it('moves the old frame at each keyframe’s time by (1, 6, 1)/8, so the keyframe is missed', () => {
    const info = explain(keyframes, { scheme: 'b-spline', levels: 2 }, 4);
    expect(info).toMatchObject({ kind: 'moved', rule: 'even', keyframe: 1, end: false, pass: 2 });
    expect(info.parents.map((q) => q.index)).toEqual([1, 2, 3]);
    expect(info.parents.map((q) => q.weight)).toEqual([...B_SPLINE_EVEN]);
    expect(angleBetween(info.R, keyframes[1].rotation)).toBeGreaterThan(0.01);
    // The middle parent is the base: its relative rotation is 0.
    expect(info.parents[1].relative).toEqual([0, 0, 0]);
  });

  it('inserts odd frames at the midpoint (1, 1)/2 of two old frames', () => {
    const info = explain(keyframes, { scheme: 'b-spline', levels: 2 }, 5);
    expect(info).toMatchObject({ kind: 'inserted', rule: 'odd', pass: 2 });
    expect(info.parents.map((q) => [q.index, q.weight])).toEqual([
      [2, B_SPLINE_ODD[0]],
      [3, B_SPLINE_ODD[1]],
    ]);
  });

  it('keeps an open end exactly: its ghost is the reflection of the next frame', () => {
    const frames = densify(keyframes, { scheme: 'b-spline', levels: 3 });
    for (const [index, k, ghost] of [
      [0, 0, { index: -1, through: 0, of: 1 }],
      // Pass 2 has 13 frames (0 … 12): the ghost past the end is 13, the reflection of 11.
      [frames.count - 1, 3, { index: 13, through: 12, of: 11 }],
    ]) {
      const info = explain(keyframes, { scheme: 'b-spline', levels: 3 }, index);
      expect(info).toMatchObject({ kind: 'moved', end: true, keyframe: k });
      expect(info.parents.find((q) => q.through !== undefined)).toMatchObject(ghost);
      expect(info.R).toEqual(Array.from(keyframes[k].rotation));
      expect(info.position).toEqual(Array.from(keyframes[k].position));
    }
  });

  it('wraps on a closed loop and names no ghosts', () => {
    const info = explain(keyframes, { scheme: 'b-spline', levels: 1, closed: true }, 0);
    expect(info.parents.map((q) => q.index)).toEqual([3, 0, 1]);
    expect(info.end).toBe(false);
  });

  it('reproduces every frame of densify to rounding, open and closed', () => {
    for (const closed of [false, true]) {
      for (const levels of [1, 3]) {
        const worst = worstAgainstDensify(keyframes, 'b-spline', levels, closed);
        expect(worst.explained).toBe(frameTotal(levels, closed));
        expect(worst.rotation).toBeLessThan(1e-13);
        expect(worst.position).toBeLessThan(1e-13);
      }
    }
  });

  it('calls every frame a keyframe at 0 levels, where there is no pass', () => {
    expect(explain(keyframes, { scheme: 'b-spline', levels: 0 }, 2)).toEqual({
      kind: 'keyframe',
      keyframe: 2,
    });
  });
});

/** Frames of the 4 keyframes after `levels` passes. */
function frameTotal(levels, closed) {
  return closed ? 4 * 2 ** levels : 3 * 2 ** levels + 1;
}
