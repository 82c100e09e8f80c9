import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MAX_KEYFRAMES } from '../../src/math/limits.js';
import { densify, densifyUpdate, SCHEMES } from '../../src/math/path.js';
import { phiToR } from '../../src/math/rotation.js';
import { FOUR_POINT_TENSION } from '../../src/math/subdivision.js';

const IDS = SCHEMES.map((s) => s.id);

/** Whether two arrays hold the same numbers bit for bit (−0 is not 0). */
const sameBits = (a, b) => a.length === b.length && a.every((x, i) => Object.is(x, b[i]));

/** Asserts that `frames` are, bit for bit, the frames densify makes of `keyframes`. */
function expectDensify(frames, keyframes, options) {
  const full = densify(keyframes, options);
  expect(frames.count).toBe(full.count);
  expect(sameBits(frames.positionData, full.positionData), 'positions').toBe(true);
  expect(sameBits(frames.rotationData, full.rotationData), 'rotations').toBe(true);
}

/** Asserts that outside `changed` the frames are those of `before`, bit for bit. */
function expectOnlyChanged(frames, before) {
  const inside = (k) => frames.changed.some(([from, to]) => k >= from && k <= to);
  for (let k = 0; k < frames.count; k++) {
    if (inside(k)) continue;
    const p = frames.positionData.subarray(3 * k, 3 * k + 3);
    const R = frames.rotationData.subarray(9 * k, 9 * k + 9);
    expect(sameBits(p, before.positions[k]) && sameBits(R, before.rotations[k]), `frame ${k}`).toBe(true); // prettier-ignore
  }
}

/** A copy of `frames`' numbers, to check later that nothing wrote into them. */
const snapshotOf = (frames) => ({
  positions: Array.from(frames.positions, (p) => Array.from(p)),
  rotations: Array.from(frames.rotations, (R) => Array.from(R)),
});

const vector = (scale) => fc.tuple(...[0, 1, 2].map(() => fc.double({ min: -scale, max: scale, noNaN: true }))); // prettier-ignore
/** A rotation: anywhere in the ball, or within 1e-6 of a half turn (the branch edge of φ). */
const rotation = fc.oneof(
  vector(3.1).map((phi) => Array.from(phiToR(phi))),
  fc
    .tuple(vector(1), fc.double({ min: -1e-6, max: 1e-6, noNaN: true }))
    .filter(([u]) => Math.hypot(...u) > 1e-3)
    .map(([u, e]) => {
      const k = (Math.PI + e) / Math.hypot(...u);
      return Array.from(phiToR(u.map((x) => x * k)));
    }),
);
const keyframe = fc.record({ position: vector(5), rotation });

/** A setup, a sequence of one-keyframe edits of it (moves, turns, both) and the options. */
const setups = fc
  .record({
    scheme: fc.constantFrom(...IDS),
    closed: fc.boolean(),
    levels: fc.integer({ min: 0, max: 5 }),
    tension: fc.constantFrom(undefined, 0, FOUR_POINT_TENSION, 0.12),
    keyframes: fc.array(keyframe, { minLength: 2, maxLength: 9 }),
  })
  .filter(({ closed, keyframes }) => !closed || keyframes.length >= 3)
  .chain((setup) =>
    fc.record({
      setup: fc.constant(setup),
      edits: fc.array(
        fc.record({
          index: fc.integer({ min: 0, max: setup.keyframes.length - 1 }),
          what: fc.constantFrom('move', 'turn', 'both'),
          keyframe,
        }),
        { minLength: 1, maxLength: 4 },
      ),
    }),
  );

function edited(keyframes, { index, what, keyframe: k }) {
  const next = keyframes.slice();
  next[index] = {
    position: what === 'turn' ? keyframes[index].position : k.position,
    rotation: what === 'move' ? keyframes[index].rotation : k.rotation,
  };
  return next;
}

describe('densifyUpdate', () => {
  it('gives, bit for bit, the frames densify gives after each one-keyframe edit, and changes only the frames it names', () => {
    fc.assert(
      fc.property(setups, ({ setup, edits }) => {
        const { keyframes, ...options } = setup;
        let frames = densify(keyframes, { ...options, keep: true });
        let current = keyframes;
        for (const edit of edits) {
          const before = snapshotOf(frames);
          const previous = frames;
          current = edited(current, edit);
          frames = densifyUpdate(previous, current, options);
          expect(frames).not.toBeNull();
          expectDensify(frames, current, options);
          expectOnlyChanged(frames, before);
          // The frames made before keep their numbers.
          expect(snapshotOf(previous)).toEqual(before);
        }
      }),
      { numRuns: 300 },
    );
  }, 60_000); // 300 random edits: a few seconds, more on a loaded machine

  it.each(IDS)(
    'is exact for %s at MAX_KEYFRAMES keyframes × 6 levels, open and closed, on the first, a middle and the last keyframe',
    (scheme) => {
      const keyframes = Array.from({ length: MAX_KEYFRAMES }, (_, i) => ({
        position: [i, Math.sin(i), 0.3 * Math.cos(2 * i)],
        rotation: Array.from(
          phiToR([0.4 * Math.sin(i), 0.9 * Math.cos(i), 2.8 * Math.sin(0.7 * i)]),
        ),
      }));
      for (const closed of [false, true]) {
        const options = { scheme, levels: 6, closed };
        for (const index of [0, 1, 11, MAX_KEYFRAMES - 2, MAX_KEYFRAMES - 1]) {
          const frames = densify(keyframes, { ...options, keep: true });
          const next = keyframes.slice();
          next[index] = {
            position: [index + 0.5, -1, 2],
            rotation: Array.from(phiToR([3.1, -0.2, 0.1])),
          };
          const updated = densifyUpdate(frames, next, options);
          expectDensify(updated, next, options);
          const changed = updated.changed.reduce((sum, [from, to]) => sum + to - from + 1, 0);
          // A local rule changes a part of the path only (reach REACH, path.js).
          expect(changed).toBeLessThan(2 * frames.count);
          if (scheme === 'linear' && !closed && index === 11) {
            // Linear: the two intervals beside the keyframe, positions and rotations alike.
            expect(updated.changed).toEqual([[10 * 64 + 1, 12 * 64 - 1]]);
          }
        }
      }
    },
  );

  it('recomputes nothing when no keyframe changed', () => {
    const keyframes = [
      { position: [0, 0, 0], rotation: Array.from(phiToR([0, 0, 0])) },
      { position: [1, 0, 0], rotation: Array.from(phiToR([0, 0, 1])) },
    ];
    const options = { scheme: 'four-point', levels: 3 };
    const frames = densify(keyframes, { ...options, keep: true });
    const same = densifyUpdate(
      frames,
      keyframes.map((k) => ({ ...k })),
      options,
    );
    expect(same.changed).toEqual([]);
    expectDensify(same, keyframes, options);
  });

  it('treats −0 and 0 as different numbers (densify would keep the sign)', () => {
    const keyframes = [
      { position: [0, 0, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] },
      { position: [1, 0, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] },
    ];
    const options = { scheme: 'linear', levels: 2 };
    const frames = densify(keyframes, { ...options, keep: true });
    const next = [{ ...keyframes[0], position: [-0, 0, 0] }, keyframes[1]];
    const updated = densifyUpdate(frames, next, options);
    expect(Object.is(updated.positionData[0], -0)).toBe(true);
  });

  describe('falls back (returns null) where a local update does not apply', () => {
    const keyframes = Array.from({ length: 5 }, (_, i) => ({
      position: [i, 0, 0],
      rotation: Array.from(phiToR([0, 0, 0.5 * i])),
    }));
    const options = { scheme: 'log-exp', levels: 3 };
    const moved = (list, i) => list.map((k, j) => (j === i ? { ...k, position: [i, 1, 0] } : k));

    it('when two keyframes changed', () => {
      const frames = densify(keyframes, { ...options, keep: true });
      expect(densifyUpdate(frames, moved(moved(keyframes, 1), 3), options)).toBeNull();
    });

    it('when the count, the scheme, the levels, the tension or the closedness changed', () => {
      const frames = densify(keyframes, { ...options, keep: true });
      expect(densifyUpdate(frames, keyframes.slice(1), options)).toBeNull();
      expect(densifyUpdate(frames, keyframes, { ...options, scheme: 'slerp' })).toBeNull();
      expect(densifyUpdate(frames, keyframes, { ...options, levels: 4 })).toBeNull();
      expect(densifyUpdate(frames, keyframes, { ...options, tension: 0.1 })).toBeNull();
      expect(densifyUpdate(frames, keyframes, { ...options, closed: true })).toBeNull();
    });

    it('when the frames were made without keep, or were already updated', () => {
      expect(densifyUpdate(densify(keyframes, options), moved(keyframes, 1), options)).toBeNull();
      const frames = densify(keyframes, { ...options, keep: true });
      expect(densifyUpdate(frames, moved(keyframes, 1), options)).not.toBeNull();
      expect(densifyUpdate(frames, moved(keyframes, 2), options)).toBeNull();
    });
  });
});
