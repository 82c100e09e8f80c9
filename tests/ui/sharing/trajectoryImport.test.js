import { describe, expect, it } from 'vitest';
import { createStore } from '../../../src/state/store.js';
import { framesToTrajectoryCsv, framesToTum } from '../../../src/state/trajectory.js';
import { applyTrajectoryImport, ImportOffer } from '../../../src/ui/sharing/trajectoryImport.js';
import { expectClose } from '../../helpers/close.js';
import { tumGroundTruth } from '../../helpers/tumGroundTruth.js';

/** The offer a long file gets (the import rejects with it), or null. */
async function offerOf(app, text, name) {
  try {
    await applyTrajectoryImport(app, text, name);
  } catch (err) {
    if (err instanceof ImportOffer) return err;
    throw err;
  }
  return null;
}

describe('applyTrajectoryImport', () => {
  /** The keyframes of a store exported as TUM at `levels` 0: one row a keyframe. */
  function tumOf(app) {
    app.setLevels(0);
    return framesToTum(app.frames, { speed: app.speed, levels: 0 });
  }

  it('replaces the keyframes from a TUM file, one a row, to 1e-12', async () => {
    const source = createStore({ preset: 'closed-loop' });
    const text = tumOf(source);
    const app = createStore();
    expect(await applyTrajectoryImport(app, text, 'run.txt')).toBe(
      `Loaded ${source.keyframes.length} keyframes from the TUM file “run.txt”.`,
    );
    app.keyframes.forEach((kf, i) => {
      expectClose(kf.position, source.keyframes[i].position, 1e-12);
      expectClose(kf.rotation, source.keyframes[i].rotation, 1e-12);
    });
  });

  it('reads a CSV trajectory by its header, whatever the file is called', async () => {
    const source = createStore();
    source.setLevels(0);
    const app = createStore({ preset: 'closed-loop' });
    const text = framesToTrajectoryCsv(source.frames, { speed: 1 });
    expect(await applyTrajectoryImport(app, text, 'poses')).toMatch(/from the CSV file “poses”/);
    expect(app.keyframes.length).toBe(source.keyframes.length);
  });

  it('offers every 2^levels-th row of a long export, changing nothing until accepted', async () => {
    const source = createStore();
    source.setLevels(4);
    const text = framesToTum(source.frames, { speed: source.speed, levels: 4 });
    const app = createStore({ preset: 'closed-loop' });
    const before = app.getSnapshot();
    let offer = null;
    try {
      await applyTrajectoryImport(app, text, 'long.txt');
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

  it('throws, naming the line, and changes nothing on a bad row', async () => {
    const app = createStore();
    const before = app.getSnapshot();
    const text = '# t tx ty tz qx qy qz qw\n0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0.5 0.5\n';
    await expect(applyTrajectoryImport(app, text, 'bad.txt')).rejects.toThrow(
      /^The file “bad\.txt”, line 3: the quaternion \(qx, qy, qz, qw\) has length 0\.70710678, not 1/,
    );
    expect(app.getSnapshot()).toEqual(before);
  });

  it('imports TUM RGB-D ground truth with 4 decimals, saying how far off its quaternions were', async () => {
    const app = createStore();
    const asked = await offerOf(app, tumGroundTruth(), 'groundtruth.txt');
    expect(asked.message).toBe(
      'The file “groundtruth.txt” has 3000 poses, more than the 32 keyframes the page takes. ' +
        'Every 94th row gives 32 keyframes. Nothing was changed.',
    );
    const said = asked.offer.accept();
    expect(said).toMatch(
      /^Loaded 32 keyframes, every 94th row of the TUM file “groundtruth\.txt”\. Quaternions renormalised: off by up to 9\.1 × 10⁻⁵, the file’s 4 decimals\. The path is 0\.947 units across, small beside the plane: its positions were scaled ×10 about its centre to fit the scene\.$/,
    );
    expect(app.keyframeCount).toBe(32);
  });

  it('scales a path under 4 units across to the scene, about its centre, and says by how much', async () => {
    const app = createStore();
    const text = tumGroundTruth({ rows: 20 });
    const said = await applyTrajectoryImport(app, text, 'small.txt');
    expect(said).toMatch(/The path is 0\.\d+ units across, small beside the plane: its positions were scaled ×\d+ about its centre to fit the scene\./); // prettier-ignore
    const scale = Number(/×(\d+(\.\d+)?)/.exec(said)[1]);
    const rows = text.trim().split('\n').slice(3).map((line) => line.split(' ').slice(1, 4).map(Number)); // prettier-ignore
    const xs = rows.map((p) => p[0]);
    const centre = (Math.min(...xs) + Math.max(...xs)) / 2;
    expectClose([app.keyframes[5].position[0]], [centre + scale * (rows[5][0] - centre)], 1e-12);
  });

  it('never offers fewer keyframes than the path takes (a file’s stride longer than it)', async () => {
    const source = createStore();
    source.setLevels(0);
    const rows = framesToTum(source.frames, { speed: 1, levels: 0 }).split('\n').filter((l) => /^\d/.test(l)); // prettier-ignore
    const text = `# keyframe every 256 rows\n${Array.from({ length: 100 }, (_, i) => rows[i % rows.length]).join('\n')}`; // prettier-ignore
    const open = await offerOf(createStore(), text, 'long.txt');
    expect([open.offer.stride, open.offer.count]).toEqual([4, 25]);
    const closed = createStore({ preset: 'closed-loop' });
    const asked = await offerOf(closed, text, 'long.txt');
    expect(asked.offer.count).toBeGreaterThanOrEqual(3);
    expect(asked.offer.accept()).toMatch(/^Loaded 25 keyframes/);
  });
});
