import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { nudge, NUDGE_DEGREES, NUDGE_STEP } from '../../src/sketch/keyNudge.js';
import { angleBetween } from '../../src/math/rotation.js';
import { expectClose } from '../helpers/close.js';

const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
// Looking along +y from (0, -6, 0) with z up: the view's right is world x, its up world z.
const view = mat4.lookAt(new Float64Array(16), [0, -6, 0], [0, 0, 0], [0, 0, 1]);
const kf = { position: [1, 2, 3], rotation: I };

describe('nudge', () => {
  it('moves right and up in the view plane', () => {
    expectClose(nudge(kf, 'ArrowRight', false, view).position, [1 + NUDGE_STEP, 2, 3], 1e-15);
    expectClose(nudge(kf, 'ArrowUp', false, view).position, [1, 2, 3 + NUDGE_STEP], 1e-15);
  });

  it('turns by the nudge angle with Shift, leaving the position alone', () => {
    const change = nudge(kf, 'ArrowLeft', true, view);
    expect(change.position).toBeUndefined();
    expectClose(angleBetween(change.rotation, I), (NUDGE_DEGREES * Math.PI) / 180, 1e-12);
  });

  it('ignores keys that are not arrows', () => {
    expect(nudge(kf, 'a', false, view)).toBeNull();
  });
});
