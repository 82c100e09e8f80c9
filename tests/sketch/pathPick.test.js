import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { intervalOfFrame, nearestFrameOnScreen } from '../../src/sketch/pathPick.js';
import { projectToScreen } from '../../src/sketch/picking.js';

const W = 600;
const H = 400;
const view = mat4.lookAt(new Float64Array(16), [0, -8, 3], [0, 0, 0], [0, 0, 1]);
const proj = mat4.perspective(new Float64Array(16), 0.8, W / H, 0.1, 100);
const viewProj = mat4.multiply(new Float64Array(16), proj, view);
const positions = Array.from({ length: 33 }, (_, k) => [-2 + k / 8, 0, 0]);

describe('nearestFrameOnScreen', () => {
  it('finds the frame drawn under the pointer', () => {
    const [x, y] = projectToScreen(viewProj, positions[20], W, H);
    expect(nearestFrameOnScreen(positions, viewProj, W, H, x + 1, y - 1, 10)).toBe(20);
  });

  it('returns -1 away from the path', () => {
    expect(nearestFrameOnScreen(positions, viewProj, W, H, 5, 5, 10)).toBe(-1);
  });
});

describe('intervalOfFrame', () => {
  it('names the keyframe before the frame', () => {
    expect(intervalOfFrame(0, 3)).toBe(0);
    expect(intervalOfFrame(7, 3)).toBe(0);
    expect(intervalOfFrame(8, 3)).toBe(1);
    expect(intervalOfFrame(23, 3)).toBe(2);
  });
});
