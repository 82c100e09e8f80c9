import { describe, expect, it } from 'vitest';
import { angleBetween, det } from '../../../../src/math/rotation.js';
import { isRotation } from '../../../helpers/rotations.js';
import {
  invarianceGap,
  rotationG,
  turnFrames,
  turnKeyframes,
} from '../../../../src/ui/page/figures/invariance.js';
import { expectClose } from '../../../helpers/close.js';
import { createTestApp, defaultKeyframes } from '../../../helpers/app.js';

const keyframes = defaultKeyframes();

/** invarianceGap with S(R) from the store's frames of `list`. */
function gapOf(list, G, { scheme, levels }) {
  const app = createTestApp({ keyframes: list, levels });
  return invarianceGap(list, G, { scheme, levels }, app.framesOf(scheme));
}

describe('rotationG', () => {
  it('turns by the given degrees about the named axis', () => {
    const G = rotationG('z', 90);
    expectClose(G, [0, 1, 0, -1, 0, 0, 0, 0, 1], 1e-15);
    expect(isRotation(rotationG('oblique', 37))).toBe(true);
    expectClose(
      angleBetween(rotationG('oblique', 120), rotationG('x', 0)),
      (2 * Math.PI) / 3,
      1e-14,
    );
  });
});

describe('turnKeyframes and turnFrames', () => {
  it('turn positions and rotations by G on the left', () => {
    const G = rotationG('x', 90);
    const [k] = turnKeyframes([{ position: [0, 1, 0], rotation: rotationG('y', 0) }], G);
    expectClose(k.position, [0, 0, 1], 1e-15);
    expectClose(k.rotation, G, 1e-15);
    const f = turnFrames({ positions: [[0, 1, 0]], rotations: [G], step: 1 }, G);
    expectClose(det(f.rotations[0]), 1, 1e-15);
    expectClose(f.positions[0], [0, 0, 1], 1e-15);
  });
});

describe('invarianceGap', () => {
  const G = rotationG('oblique', 90);
  it('is rounding only for log-exp, SLERP and direct-R', () => {
    for (const scheme of ['log-exp', 'slerp', 'direct-r']) {
      const gap = gapOf(keyframes, G, { scheme, levels: 3 });
      expect(gap.entries, scheme).toBeLessThan(1e-12);
      expect(gap.position, scheme).toBeLessThan(1e-12);
    }
  });

  it('is large for the φ-schemes on the default keyframes (the path depends on the frame)', () => {
    for (const scheme of ['linear', 'four-point']) {
      const gap = gapOf(keyframes, G, { scheme, levels: 3 });
      expect(gap.angle, scheme).toBeGreaterThan(0.1);
      expect(gap.position, scheme).toBeLessThan(1e-12);
    }
  });

  it('leaves the angle undefined for direct-R, whose frames are not rotations', () => {
    expect(gapOf(keyframes, G, { scheme: 'direct-r', levels: 1 }).angle).toBe(undefined);
  });

  it('is zero for the φ-schemes when G turns about the common axis of the keyframes', () => {
    const sameAxis = [0.2, 0.9, 1.5].map((a, i) => ({
      position: [i, 0, 0],
      rotation: rotationG('z', (a * 180) / Math.PI),
    }));
    const gap = gapOf(sameAxis, rotationG('z', 40), { scheme: 'four-point', levels: 3 });
    expect(gap.angle).toBeLessThan(1e-12);
  });
});
