// What the sketch draws for the presets and set-ups with large turns: the store's frames.
import { describe, expect, it } from 'vitest';
import {
  angleBetween,
  multiplyTransposeA,
  phiToR,
  scaledQuaternionOfR,
  RToPhi,
} from '../../src/math/rotation.js';
import { createStore } from '../../src/state/store.js';
import { logExpReference } from '../helpers/logExpReference.js';

const deg = Math.PI / 180;

/**
 * The parameter s (radians) of the point of the great circle A exp(s u) nearest to R,
 * taken in [θ/2 − π, θ/2 + π): the short arc from A to B = A exp(θu) is s ∈ [0, θ], the
 * rest of the circle is the long way round.
 */
function alongCircle(A, u, theta, R) {
  const q = scaledQuaternionOfR(multiplyTransposeA(A, R), new Float64Array(4)); // atan2 needs only ratios
  let s = 2 * Math.atan2(q[1] * u[0] + q[2] * u[1] + q[3] * u[2], q[0]);
  while (s < theta / 2 - Math.PI) s += 2 * Math.PI;
  while (s >= theta / 2 + Math.PI) s -= 2 * Math.PI;
  return s;
}

/** A store showing `scheme` at `levels` levels for keyframes set by `setUp(store)`. */
function storeWith(setUp, scheme, levels) {
  const store = createStore();
  setUp(store);
  store.setScheme(scheme);
  store.setLevels(levels);
  return store;
}

describe('the "Large turns" preset', () => {
  it('is drawn by log-exp on the branch that continues its arcs (turns of 160°, 178.3°, 90.4°)', () => {
    const store = storeWith((s) => s.loadPreset('large-turns'), 'log-exp', 4);
    const reference = logExpReference(
      store.keyframes.map((k) => k.rotation),
      4,
    );
    const worst = Math.max(...reference.map((R, k) => angleBetween(R, store.frames.rotations[k])));
    expect(worst).toBeLessThan(1e-12);
  });

  it.each(['slerp', 'log-exp'])(
    'is drawn by %s along the short arc of every interval, in order, never round the long way',
    (scheme) => {
      const store = storeWith((s) => s.loadPreset('large-turns'), scheme, 4);
      const rotations = store.keyframes.map((k) => k.rotation);
      const frames = store.frames.rotations;
      for (let i = 0; i + 1 < rotations.length; i++) {
        const L = RToPhi(multiplyTransposeA(rotations[i], rotations[i + 1]));
        const theta = Math.hypot(...L);
        const u = L.map((c) => c / theta);
        let previous = -Infinity;
        for (let k = i * 16; k <= (i + 1) * 16; k++) {
          const s = alongCircle(rotations[i], u, theta, frames[k]);
          expect(s).toBeGreaterThanOrEqual(-1e-12);
          expect(s).toBeLessThanOrEqual(theta + 1e-12);
          expect(s).toBeGreaterThan(previous);
          previous = s;
        }
      }
    },
  );
});

describe('a uniform turn of 150° an interval', () => {
  const u = [0.6, 0, 0.8];
  const keyframes = (n) =>
    Array.from({ length: n }, (_, k) => ({
      position: [k, 0, 0],
      rotation: Array.from(phiToR(u.map((c) => c * 150 * deg * k))),
    }));
  const deviation = (store, from, to) => {
    let worst = 0;
    store.frames.rotations.forEach((R, k) => {
      const t = k / 2 ** store.levels;
      if (t < from || t > to) return;
      worst = Math.max(worst, angleBetween(R, phiToR(u.map((c) => c * 150 * deg * t))) / deg);
    });
    return worst;
  };

  it('is drawn by log-exp exactly along the geodesic away from the open ends (was 22.5° off)', () => {
    const store = storeWith((s) => s.setKeyframes(keyframes(8)), 'log-exp', 5);
    expect(deviation(store, 2, 5)).toBeLessThanOrEqual(1e-9);
  });

  it('is drawn by log-exp exactly along the geodesic all round a closed loop of 12 (5 turns)', () => {
    const store = storeWith(
      (s) => {
        s.setKeyframes(keyframes(12));
        s.setClosed(true);
      },
      'log-exp',
      4,
    );
    expect(store.frames.count).toBe(12 * 16);
    expect(deviation(store, 0, 12)).toBeLessThanOrEqual(1e-9);
  });

  it('is drawn by slerp exactly along the geodesic, ends included', () => {
    const store = storeWith((s) => s.setKeyframes(keyframes(8)), 'slerp', 5);
    expect(deviation(store, 0, 7)).toBeLessThanOrEqual(1e-9);
  });
});
