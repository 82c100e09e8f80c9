import { describe, expect, it } from 'vitest';
import { phiToR, RToPhi } from '../../src/math/rotation.js';
import { subdivide } from '../../src/math/subdivision.js';
import {
  assignmentFrames,
  cubicCases,
  END_READINGS,
  endValueWith,
  lineCases,
  nearHalfTurnFrames,
  polynomialAt,
  randomFrameSets,
  referencePass,
} from '../../src/selfcheck/subdivideReference.js';
import { expectClose } from '../helpers/close.js';

const page = { phiToR: (phi) => phiToR(phi), RToPhi: (R) => RToPhi(R) };

describe('referencePass', () => {
  it('keeps the n + 1 frames at the even indices of 2n + 1', () => {
    const frames = assignmentFrames();
    for (const scheme of ['four-point', 'linear', 'direct-r']) {
      const pass = referencePass(frames, scheme, page);
      expect(pass.positions).toHaveLength(7);
      expect(pass.rotations).toHaveLength(7);
      frames.positions.forEach((p, i) => expectClose(pass.positions[2 * i], p, 0));
      frames.rotations.forEach((R, i) => expectClose(pass.rotations[2 * i], R, 0));
    }
  });

  it('inserts (−1, 9, 9, −1)/16 in the middle, midpoints for linear, the end value repeated', () => {
    const { positions } = assignmentFrames();
    const p = positions.map((x) => Array.from(x));
    const four = referencePass(assignmentFrames(), 'four-point', page).positions;
    expectClose(four[3], p[0].map((_, d) => (-p[0][d] + 9 * p[1][d] + 9 * p[2][d] - p[3][d]) / 16), 1e-15); // prettier-ignore
    expectClose(four[5], p[0].map((_, d) => (-p[1][d] + 9 * p[2][d] + 9 * p[3][d] - p[3][d]) / 16), 1e-15); // prettier-ignore
    const linear = referencePass(assignmentFrames(), 'linear', page).positions;
    expectClose(
      linear[1],
      p[0].map((_, d) => (p[0][d] + p[1][d]) / 2),
      1e-15,
    );
  });

  it('gives direct-R frames that are not rotations, and φ-rule frames that are', () => {
    const frames = assignmentFrames();
    const det = (R) =>
      R[0] * (R[4] * R[8] - R[7] * R[5]) - R[3] * (R[1] * R[8] - R[7] * R[2]) + R[6] * (R[1] * R[5] - R[4] * R[2]); // prettier-ignore
    const direct = referencePass(frames, 'direct-r', page).rotations;
    expect(Math.max(...direct.map((R) => Math.abs(det(R) - 1)))).toBeGreaterThan(0.01);
    const phi = referencePass(frames, 'four-point', page).rotations;
    expect(Math.max(...phi.map((R) => Math.abs(det(R) - 1)))).toBeLessThan(1e-14);
  });
});

describe('endValueWith', () => {
  it('with the end value itself as the outside neighbour is the rule’s end frame', () => {
    const frames = assignmentFrames();
    const p = frames.positions.map((x) => Array.from(x));
    const pass = referencePass(frames, 'four-point', page);
    expectClose(endValueWith(p, 3, p[3]), pass.positions[5], 1e-15);
    expectClose(endValueWith(p, 0, p[0]), pass.positions[1], 1e-15);
  });

  it('gives a different frame for every reading of x(n+1) on the assignment’s keyframes', () => {
    const p = assignmentFrames().positions.map((x) => Array.from(x));
    const right = endValueWith(p, 3, p[3]);
    for (const reading of END_READINGS) {
      const read = endValueWith(p, 3, reading.value(p, 3));
      expect(Math.max(...read.map((v, d) => Math.abs(v - right[d]))), reading.id).toBeGreaterThan(0.01); // prettier-ignore
    }
  });
});

describe('the keyframes of the checks', () => {
  it('near π: the 4-point rule overshoots |φ| > π, so the next pass re-derives a shorter φ', () => {
    const frames = nearHalfTurnFrames();
    const pass = referencePass(frames, 'four-point', page);
    const phis = subdivide(
      frames.rotations.map((R) => RToPhi(R)),
      'four-point',
    );
    const longest = Math.max(...phis.map((phi) => Math.hypot(...phi)));
    expect(longest).toBeGreaterThan(Math.PI);
    const k = phis.findIndex((phi) => Math.hypot(...phi) === longest);
    expect(Math.hypot(...RToPhi(pass.rotations[k]))).toBeLessThan(Math.PI);
  });

  it('lines and cubics keep |φ| < π over t in [0, 3], so RTophi gives their φ back', () => {
    for (const { phi } of [...lineCases(), ...cubicCases()]) {
      for (let t = 0; t <= 3; t += 0.125) {
        const value = polynomialAt(phi, t);
        expect(Math.hypot(...value)).toBeLessThan(Math.PI - 0.3);
        expectClose(RToPhi(phiToR(value)), value, 1e-14);
      }
    }
  });

  it('draws the same random keyframes on every run', () => {
    expect(randomFrameSets(3)).toEqual(randomFrameSets(3));
    expect(randomFrameSets(1)[0].frames.positions).toHaveLength(4);
  });
});
