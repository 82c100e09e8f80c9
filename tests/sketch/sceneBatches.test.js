import { describe, expect, it } from 'vitest';
import { densify, densifyUpdate, SCHEMES } from '../../src/math/path.js';
import { phiToR } from '../../src/math/rotation.js';
import { SEGMENT_BYTES } from '../../src/sketch/lineBatch.js';
import { createSceneBatches, rebuildFrames, updateFrames } from '../../src/sketch/sceneBatches.js';

const keyframes = Array.from({ length: 7 }, (_, i) => ({
  position: [i, Math.sin(i), 0.2 * i],
  rotation: Array.from(phiToR([0.3 * i, -0.2, 0.5 * Math.cos(i)])),
}));

/** The bytes of a batch's segments. */
const bytesOf = (batch) => batch.u8.slice(0, batch.count * SEGMENT_BYTES);

describe('updateFrames', () => {
  it.each([
    ['four-point', false, 0],
    ['four-point', true, 0],
    ['log-exp-6', false, 6],
    ['b-spline', true, 3],
    ['slerp', true, 6],
  ])(
    'leaves the %s batches (closed: %s, keyframe %i dragged) byte for byte as a full rebuild, and marks every rewritten byte',
    (scheme, closed, index) => {
      // 6 levels: 385 frames open, more than MAX_GHOSTS, so the ghosts have a stride.
      const options = { scheme, levels: 6, closed };
      const before = densify(keyframes, { ...options, keep: true });
      const next = keyframes.slice();
      next[index] = { position: [index, 2, -1], rotation: Array.from(phiToR([1, 2, 0.5])) };
      const after = densifyUpdate(before, next, options);
      expect(after.changed.length).toBeGreaterThan(0);

      const updated = createSceneBatches();
      rebuildFrames(updated, before, closed);
      const old = { path: bytesOf(updated.path), ghosts: bytesOf(updated.ghosts) };
      updateFrames(updated, after, closed, after.changed);
      const rebuilt = createSceneBatches();
      rebuildFrames(rebuilt, after, closed);

      for (const name of ['path', 'ghosts']) {
        const bytes = bytesOf(updated[name]);
        expect(bytes).toEqual(bytesOf(rebuilt[name]));
        // Every segment that differs from before lies in the range marked for upload.
        const [from, to] = updated[name].dirty;
        for (let k = 0; k < updated[name].count; k++) {
          const a = bytes.subarray(k * SEGMENT_BYTES, (k + 1) * SEGMENT_BYTES);
          const b = old[name].subarray(k * SEGMENT_BYTES, (k + 1) * SEGMENT_BYTES);
          if (a.some((x, i) => x !== b[i])) expect(k >= from && k <= to, `${name} ${k}`).toBe(true); // prettier-ignore
        }
      }
      expect(updated.ghostStride).toBeGreaterThan(1);
    },
  );

  it('is exact for every scheme on the first and the last keyframe of an open path', () => {
    for (const { id } of SCHEMES) {
      for (const index of [0, keyframes.length - 1]) {
        const options = { scheme: id, levels: 4 };
        const before = densify(keyframes, { ...options, keep: true });
        const next = keyframes.slice();
        next[index] = { ...keyframes[index], position: [index, -3, 0] };
        const after = densifyUpdate(before, next, options);
        const updated = createSceneBatches();
        rebuildFrames(updated, before, false);
        updateFrames(updated, after, false, after.changed);
        const rebuilt = createSceneBatches();
        rebuildFrames(rebuilt, after, false);
        expect(bytesOf(updated.path), `${id} ${index}`).toEqual(bytesOf(rebuilt.path));
        expect(bytesOf(updated.ghosts), `${id} ${index}`).toEqual(bytesOf(rebuilt.ghosts));
      }
    }
  });
});
