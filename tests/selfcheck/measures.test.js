import { describe, expect, it } from 'vitest';
import { phiToR } from '../../src/math/rotation.js';
import {
  matrixDistance,
  phiDistanceModHalfTurn,
  rotationDefect,
  smallRotationError,
  vectorDistance,
} from '../../src/selfcheck/measures.js';
import { expectClose } from '../helpers/close.js';

describe('matrixDistance and vectorDistance', () => {
  it('are the largest entrywise difference, NaN when any entry is NaN', () => {
    expect(vectorDistance([1, 2, 3], [1, 2.5, 2])).toBe(1);
    expect(matrixDistance([1, 0, 0, 0, 1, 0, 0, 0, 1], [1, 0, 0, 0, 1, 0, 0, 0, 0.25])).toBe(0.75);
    expect(vectorDistance([NaN, 0, 0], [0, 0, 0])).toBeNaN();
    expect(matrixDistance([0, 0, 0, 0, 0, 0, 0, 0, NaN], Array(9).fill(5))).toBeNaN();
  });
});

describe('smallRotationError', () => {
  it('is 1 for the identity in place of a rotation by a tiny angle', () => {
    const theta = 1e-10;
    const R = phiToR([0, 0, theta]);
    expectClose(smallRotationError(phiToR([0, 0, 0]), R, theta), 1, 1e-6);
  });

  it('ignores differences of the diagonal below rounding of 1', () => {
    const theta = 1e-8;
    const R = phiToR([theta, 0, 0]);
    const rounded = Float64Array.from(R);
    rounded[4] = 1;
    rounded[8] = 1;
    expect(smallRotationError(rounded, R, theta)).toBeLessThan(1e-15);
  });
});

describe('phiDistanceModHalfTurn', () => {
  it('accepts −φ for φ at exactly π and the antipode just below π', () => {
    const phi = [Math.PI, 0, 0];
    expect(phiDistanceModHalfTurn([-Math.PI, 0, 0], phi)).toBe(0);
    const near = [0, 0, Math.PI - 1e-9];
    expectClose(phiDistanceModHalfTurn([0, 0, -(Math.PI + 1e-9)], near), 0, 1e-15);
  });

  it('does not accept −φ away from π', () => {
    expect(phiDistanceModHalfTurn([-1, 0, 0], [1, 0, 0])).toBe(2);
  });
});

describe('rotationDefect', () => {
  it('is 0 for a rotation to rounding and sees a scaled matrix', () => {
    const R = phiToR([0.4, 0.1, -2]);
    expect(rotationDefect(R)).toBeLessThan(1e-15);
    expectClose(rotationDefect(R.map((x) => 1.01 * x)), 1.01 ** 3 - 1, 1e-12);
  });
});
