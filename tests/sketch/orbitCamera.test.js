import { describe, expect, it } from 'vitest';
import {
  createOrbit,
  DISTANCE_RANGE,
  eyeOf,
  limitOrbit,
  orbitBy,
  zoomBy,
} from '../../src/sketch/orbitCamera.js';
import { expectClose } from '../helpers/close.js';

describe('eyeOf', () => {
  it('places the eye at the orbit distance from the target', () => {
    const orbit = createOrbit({ yaw: 0.3, pitch: 0.4, distance: 7, target: [1, 2, 3] });
    const eye = eyeOf(orbit);
    expectClose(Math.hypot(eye[0] - 1, eye[1] - 2, eye[2] - 3), 7, 1e-12);
  });

  it('looks from +x at yaw 0 and pitch 0', () => {
    expectClose(
      eyeOf(createOrbit({ yaw: 0, pitch: 0, distance: 5, target: [0, 0, 0] })),
      [5, 0, 0],
      1e-15,
    );
  });
});

describe('orbitBy', () => {
  it('never tips the camera over the pole', () => {
    const orbit = createOrbit();
    orbitBy(orbit, 0, 1e6);
    expect(orbit.pitch).toBeLessThan(Math.PI / 2);
    orbitBy(orbit, 0, -1e7);
    expect(orbit.pitch).toBeGreaterThan(-Math.PI / 2);
  });
});

describe('zoomBy', () => {
  it('stays within the distance range', () => {
    const orbit = createOrbit();
    zoomBy(orbit, 1e-6);
    expect(orbit.distance).toBe(DISTANCE_RANGE[0]);
    zoomBy(orbit, 1e9);
    expect(orbit.distance).toBe(DISTANCE_RANGE[1]);
  });
});

describe('limitOrbit', () => {
  it('keeps the pitch short of straight up and down, and the distance within its range', () => {
    const [near, far] = DISTANCE_RANGE;
    const up = limitOrbit(createOrbit({ pitch: 10, distance: 1e9 }));
    expect(up.pitch).toBeLessThan(Math.PI / 2);
    expect(up.pitch).toBeGreaterThan(Math.PI / 2 - 0.05);
    expect(up.distance).toBe(far);
    const down = limitOrbit(createOrbit({ pitch: -10, distance: 0 }));
    expect(down.pitch).toBe(-up.pitch);
    expect(down.distance).toBe(near);
    // Inside its ranges an orbit is left exactly as it was.
    expect(limitOrbit(createOrbit({ pitch: 0.3, distance: 7 }))).toEqual(
      createOrbit({ pitch: 0.3, distance: 7 }),
    );
  });
});
