import { describe, expect, it } from 'vitest';
import { apply, multiply, phiToR } from '../../../../src/math/rotation.js';
import {
  columnsOf,
  matrixEntries,
  QUARTER_TURN_Z,
  relativeTurn,
  rotationsKey,
  turnedBy,
} from '../../../../src/ui/page/figures/columnsFigure.js';
import { fillTemplate, MATRIX } from '../../../../src/ui/page/texTemplates.js';
import { expectClose } from '../../../helpers/close.js';

const R = phiToR([0.7, -0.4, 1.3]);

describe('columnsOf', () => {
  it('gives the body axes in world coordinates: column k is R·e_k', () => {
    const cols = columnsOf(R);
    [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ].forEach((e, k) => expectClose(cols[k], apply(R, e), 1e-15));
  });
});

describe('turnedBy', () => {
  it('G·R turns every column about the world z axis: the heights stay', () => {
    const turned = columnsOf(turnedBy(R, QUARTER_TURN_Z, 'world'));
    columnsOf(R).forEach((c, k) => {
      expectClose(turned[k], apply(QUARTER_TURN_Z, c), 1e-15);
      expectClose(turned[k][2], c[2], 1e-15);
    });
  });

  it('R·G turns the object about its own z axis: that column stays', () => {
    const turned = columnsOf(turnedBy(R, QUARTER_TURN_Z, 'body'));
    const cols = columnsOf(R);
    expectClose(turned[2], cols[2], 1e-15);
    // A quarter turn about its own z: the new x axis is the old y axis.
    expectClose(turned[0], cols[1], 1e-15);
  });
});

describe('relativeTurn', () => {
  it('is the turn in Ri’s own frame: Rj = Ri·exp(phi)', () => {
    const Rj = phiToR([-0.2, 0.9, 0.4]);
    const t = relativeTurn(R, Rj);
    expectClose(multiply(R, phiToR(t.phi)), Rj, 1e-14);
    expectClose(Math.hypot(...t.axis), 1, 1e-15);
  });

  it('has no axis for no turn', () => {
    const t = relativeTurn(R, R);
    expect(t.angle).toBe(0);
    expect(t.axis).toEqual([0, 0, 0]);
  });
});

describe('matrixEntries', () => {
  it('writes the rows of the column-major matrix into the template', () => {
    const tex = fillTemplate(MATRIX, matrixEntries([1, 2, 3, 4, 5, 6, 7, 8, 9]));
    expect(tex).toBe('\\begin{pmatrix}1 & 4 & 7 \\\\ 2 & 5 & 8 \\\\ 3 & 6 & 9\\end{pmatrix}');
  });

  it('writes entries below half the last digit as 0 (rounding level)', () => {
    expect(matrixEntries([1, 3.9e-17, 0, -2e-4, 1, 0, 0, 0, 1])).toEqual([
      '1',
      '0',
      '0',
      '0',
      '1',
      '0',
      '0',
      '0',
      '1',
    ]);
    expect(matrixEntries([-0.5, 6e-4, 0, 0, 1, 0, 0, 0, 1]).slice(0, 2)).toEqual([
      '-0.5',
      '6.0 × 10⁻⁴',
    ]);
  });
});

describe('rotationsKey', () => {
  it('changes when a rotation changes and not otherwise', () => {
    const a = [{ rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] }];
    const b = [{ rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] }];
    const c = [{ rotation: [1, 0, 0, 0, 0, 1, 0, -1, 0] }];
    expect(rotationsKey(a)).toBe(rotationsKey(b));
    expect(rotationsKey(a)).not.toBe(rotationsKey(c));
  });
});
