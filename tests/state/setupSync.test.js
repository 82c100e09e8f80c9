import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { mergeSynced, readSynced, recordChanges, sameSetup, synced, writeSynced } from '../../src/state/setupSync.js'; // prettier-ignore
import { createStore } from '../../src/state/store.js';

/** An edit a tab may make: move a keyframe, change a setting, insert or delete a keyframe. */
const anEdit = fc.oneof(
  fc.record({ kind: fc.constant('move'), i: fc.nat(5), z: fc.integer({ min: -9, max: 9 }) }),
  fc.record({ kind: fc.constant('scheme'), id: fc.constantFrom('linear', 'slerp', 'four-point') }),
  fc.record({ kind: fc.constant('levels'), levels: fc.integer({ min: 0, max: 5 }) }),
  fc.record({ kind: fc.constant('insert') }),
  fc.record({ kind: fc.constant('delete') }),
);

/** The version of the setup a tab makes from `base` with `edits`, stamped as tab `tab`. */
function tabVersion(base, edits, tab) {
  const app = createStore();
  app.restoreSnapshot(base.snapshot);
  let doc = base;
  for (const edit of edits) {
    const n = app.keyframeCount;
    if (edit.kind === 'move') app.updateKeyframe(edit.i % n, { position: [0, 0, edit.z] });
    if (edit.kind === 'scheme') app.setScheme(edit.id);
    if (edit.kind === 'levels') app.setLevels(edit.levels);
    if (edit.kind === 'insert' && n < 8) app.insertKeyframe();
    if (edit.kind === 'delete' && n > 3) app.deleteKeyframe(n - 1);
    doc = recordChanges(doc, app.getSnapshot(), tab);
  }
  return doc;
}

const same = (a, b) =>
  sameSetup(a.snapshot, b.snapshot) && JSON.stringify(a.stamps) === JSON.stringify(b.stamps);

const versions = fc
  .tuple(
    fc.array(anEdit, { maxLength: 4 }),
    fc.array(anEdit, { maxLength: 4 }),
    fc.array(anEdit, { maxLength: 4 }),
  ) // prettier-ignore
  .map((lists) => {
    const base = synced(createStore().getSnapshot());
    return lists.map((edits, k) => tabVersion(base, edits, 'abc'[k]));
  });

describe('mergeSynced', () => {
  it('is commutative, associative and idempotent, so tabs end equal whatever the order', () => {
    fc.assert(
      fc.property(versions, ([a, b, c]) => {
        expect(same(mergeSynced(a, b), mergeSynced(b, a))).toBe(true);
        expect(same(mergeSynced(a, mergeSynced(b, c)), mergeSynced(mergeSynced(a, b), c))).toBe(true); // prettier-ignore
        expect(same(mergeSynced(a, a), a)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  it('keeps both of two edits of different keyframes, and the later of two of the same', () => {
    const base = synced(createStore().getSnapshot());
    const a = tabVersion(base, [{ kind: 'move', i: 0, z: 7 }], 'a');
    const b = tabVersion(base, [{ kind: 'move', i: 2, z: -7 }], 'b');
    const both = mergeSynced(a, b).snapshot.keyframes.map((kf) => kf.position[2]);
    expect([both[0], both[2]]).toEqual([7, -7]);
    const again = tabVersion(base, [{ kind: 'move', i: 0, z: -7 }], 'b');
    expect(mergeSynced(a, again).snapshot.keyframes[0].position[2]).toBe(-7);
  });
});

describe('readSynced', () => {
  it('reads back what writeSynced wrote, and takes a save without stamps as a change made now', () => {
    const base = synced(createStore().getSnapshot());
    const a = tabVersion(base, [{ kind: 'scheme', id: 'slerp' }], 'a');
    expect(same(readSynced(writeSynced(a)), a)).toBe(true);
    const old = JSON.stringify({ format: 'pose-interpolation/state', version: 1, state: { ...a.snapshot, levels: 1 } }); // prettier-ignore
    const read = readSynced(old, a, 'b');
    expect(read.snapshot.levels).toBe(1);
    expect(read.stamps.fields.levels[1]).toBe('b');
    expect(read.stamps.fields.scheme).toEqual(a.stamps.fields.scheme);
  });
});
