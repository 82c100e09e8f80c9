import { describe, expect, it } from 'vitest';
import { densify, INTERPOLATING } from '../../src/math/path.js';
import { angleBetween } from '../../src/math/rotation.js';
import { keyframeMisses } from '../../src/math/smoothness.js';
import { createTestApp, defaultKeyframes } from '../helpers/app.js';
import { expectClose } from '../helpers/close.js';

const keyframes = defaultKeyframes();

describe('keyframeMisses', () => {
  it('is zero at every keyframe for every interpolating scheme, open and closed', () => {
    for (const scheme of INTERPOLATING) {
      for (const closed of [false, true]) {
        for (const miss of keyframeMisses(
          keyframes,
          densify(keyframes, { scheme, levels: 3, closed }),
        )) {
          expect(miss.distance, scheme).toBe(0);
          expect(miss.nearest, scheme).toBe(0);
          expect(miss.angle, scheme).toBeLessThan(1e-7);
        }
      }
    }
  });

  it('measures the B-spline frame at each keyframe’s time, and the nearest point no farther', () => {
    const frames = densify(keyframes, { scheme: 'b-spline', levels: 4 });
    const misses = keyframeMisses(keyframes, frames);
    expect(misses.map((m) => m.frame)).toEqual([0, 16, 32, 48]);
    misses.forEach((m, k) => {
      const p = frames.positions[m.frame];
      expectClose(m.point, p, 0);
      expectClose(m.distance, Math.hypot(...keyframes[k].position.map((x, c) => x - p[c])), 1e-15);
      expectClose(m.angle, angleBetween(keyframes[k].rotation, frames.rotations[m.frame]), 1e-15);
      expect(m.nearest).toBeLessThanOrEqual(m.distance + 1e-15);
    });
    // The open ends stay; the inner keyframes are missed.
    expect([misses[0].distance, misses[3].distance]).toEqual([0, 0]);
    for (const m of misses.slice(1, 3)) {
      expect(m.distance).toBeGreaterThan(0.05);
      expect(m.angle).toBeGreaterThan(0.01);
      expect(m.nearest).toBeGreaterThan(0);
    }
  });

  it('misses every keyframe of a closed B-spline loop, which has no ends to keep', () => {
    const frames = densify(keyframes, { scheme: 'b-spline', levels: 4, closed: true });
    const misses = keyframeMisses(keyframes, frames);
    expect(misses.map((m) => m.frame)).toEqual([0, 16, 32, 48]);
    for (const m of misses) {
      expect(m.distance).toBeGreaterThan(0.05);
      expect(m.nearest).toBeLessThanOrEqual(m.distance + 1e-15);
    }
  });

  it('finds the nearest point inside a segment, not only at frames', () => {
    const line = [
      { position: [0, 0, 0], rotation: keyframes[0].rotation },
      { position: [2, 0, 0], rotation: keyframes[0].rotation },
    ];
    const frames = densify(line, { scheme: 'linear', levels: 0 });
    const [miss] = keyframeMisses(
      [{ position: [1, 0.5, 0], rotation: keyframes[0].rotation }],
      frames,
    );
    expectClose(miss.nearest, 0.5, 1e-15);
    expectClose(miss.distance, Math.hypot(1, 0.5), 1e-15);
  });
});

describe('app.keyframeDistances', () => {
  it('is null while neither the shown nor the compared scheme is the B-spline', () => {
    const app = createTestApp({ scheme: 'six-point', compare: 'log-exp' });
    expect(app.keyframeDistances).toBeNull();
  });

  it('measures the shown B-spline at the current level and follows the level and keyframes', () => {
    const app = createTestApp({ scheme: 'b-spline', levels: 3 });
    const d = app.keyframeDistances;
    expect(d).toMatchObject({ scheme: 'b-spline', levels: 3 });
    expect(d.misses).toEqual(keyframeMisses(app.keyframes, app.framesOf('b-spline')));
    expect(d.largestDistance).toBe(Math.max(...d.misses.map((m) => m.distance)));
    expect(d.largestAngle).toBe(Math.max(...d.misses.map((m) => m.angle)));
    expect(d.largestNearest).toBe(Math.max(...d.misses.map((m) => m.nearest)));
    expect(app.keyframeDistances).toBe(d);
    app.setLevels(5);
    expect(app.keyframeDistances.levels).toBe(5);
    expect(app.keyframeDistances.misses[1].frame).toBe(32);
    app.updateKeyframe(1, { position: [-1, 2, 0.5] });
    expect(app.keyframeDistances.misses[1].distance).not.toBe(d.misses[1].distance);
  });

  it('measures the compared B-spline when the shown scheme interpolates', () => {
    const app = createTestApp({ scheme: 'four-point', compare: 'b-spline' });
    expect(app.keyframeDistances.scheme).toBe('b-spline');
    app.setCompare(null);
    expect(app.keyframeDistances).toBeNull();
  });
});
