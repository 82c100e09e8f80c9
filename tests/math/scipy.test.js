// Cross-check with scipy.spatial.transform.Rotation on the edge-case angles and 200 random
// rotation vectors (fixture written by scripts/scipy-fixture.py).
import { describe, expect, it } from 'vitest';
import { phiToR, RToPhi } from '../../src/math/rotation.js';
import { maxAbsDiff } from '../helpers/close.js';
import fixture from './fixtures/scipy-rotations.json';

const nearPi = (phi) => Math.PI - Math.hypot(...phi) < 1e-6;

describe('agreement with scipy', () => {
  it('phiToR matches Rotation.from_rotvec(phi).as_matrix() to 1e-15', () => {
    const worst = Math.max(...fixture.cases.map((c) => maxAbsDiff(phiToR(c.phi), c.R)));
    expect(worst).toBeLessThanOrEqual(1e-15);
  });

  it('RToPhi matches Rotation.from_matrix(R).as_rotvec() to 1e-15 away from pi', () => {
    const cases = fixture.cases.filter((c) => !nearPi(c.phi));
    expect(cases.length).toBeGreaterThan(150);
    const worst = Math.max(...cases.map((c) => maxAbsDiff(RToPhi(c.R), c.phiOfR)));
    expect(worst).toBeLessThanOrEqual(1e-15);
  });

  it('RToPhi agrees with scipy near and at pi up to the sign both may choose', () => {
    const cases = fixture.cases.filter((c) => nearPi(c.phi));
    expect(cases.length).toBeGreaterThanOrEqual(18);
    for (const c of cases) {
      const phi = RToPhi(c.R);
      const minus = c.phiOfR.map((x) => -x);
      expect(Math.min(maxAbsDiff(phi, c.phiOfR), maxAbsDiff(phi, minus))).toBeLessThan(4e-15);
    }
  });
});
