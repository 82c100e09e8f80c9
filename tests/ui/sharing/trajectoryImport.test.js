import { describe, expect, it } from 'vitest';
import { createStore } from '../../../src/state/store.js';
import { framesToTrajectoryCsv, framesToTum } from '../../../src/state/trajectory.js';
import { applyTrajectoryImport, ImportOffer } from '../../../src/ui/sharing/trajectoryImport.js';
import { expectClose } from '../../helpers/close.js';

describe('applyTrajectoryImport', () => {
  /** The keyframes of a store exported as TUM at `levels` 0: one row a keyframe. */
  function tumOf(app) {
    app.setLevels(0);
    return framesToTum(app.frames, { speed: app.speed, levels: 0 });
  }

  it('replaces the keyframes from a TUM file, one a row, to 1e-12', () => {
    const source = createStore({ preset: 'closed-loop' });
    const text = tumOf(source);
    const app = createStore();
    expect(applyTrajectoryImport(app, text, 'run.txt')).toBe(
      `Loaded ${source.keyframes.length} keyframes from the TUM file “run.txt”.`,
    );
    app.keyframes.forEach((kf, i) => {
      expectClose(kf.position, source.keyframes[i].position, 1e-12);
      expectClose(kf.rotation, source.keyframes[i].rotation, 1e-12);
    });
  });

  it('reads a CSV trajectory by its header, whatever the file is called', () => {
    const source = createStore();
    source.setLevels(0);
    const app = createStore({ preset: 'closed-loop' });
    const text = framesToTrajectoryCsv(source.frames, { speed: 1 });
    expect(applyTrajectoryImport(app, text, 'poses')).toMatch(/from the CSV file “poses”/);
    expect(app.keyframes.length).toBe(source.keyframes.length);
  });

  it('offers every 2^levels-th row of a long export, changing nothing until accepted', () => {
    const source = createStore();
    source.setLevels(4);
    const text = framesToTum(source.frames, { speed: source.speed, levels: 4 });
    const app = createStore({ preset: 'closed-loop' });
    const before = app.getSnapshot();
    let offer = null;
    try {
      applyTrajectoryImport(app, text, 'long.txt');
    } catch (err) {
      expect(err).toBeInstanceOf(ImportOffer);
      expect(err.message).toMatch(/has \d+ poses, more than the 32 keyframes the page takes/);
      offer = err.offer;
    }
    expect(offer?.stride).toBe(16);
    expect(app.getSnapshot()).toEqual(before);
    expect(offer.accept()).toMatch(
      /^Loaded \d+ keyframes, every 16th row of the TUM file “long\.txt”\.$/,
    );
    app.keyframes.forEach((kf, i) => expectClose(kf.rotation, source.keyframes[i].rotation, 1e-12));
  });

  it('throws, naming the line, and changes nothing on a bad row', () => {
    const app = createStore();
    const before = app.getSnapshot();
    const text = '# t tx ty tz qx qy qz qw\n0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0.5 0.5\n';
    expect(() => applyTrajectoryImport(app, text, 'bad.txt')).toThrow(
      /^The file “bad\.txt”, line 3: the quaternion \(qx, qy, qz, qw\) has length 0\.70710678, not 1/,
    );
    expect(app.getSnapshot()).toEqual(before);
  });
});
