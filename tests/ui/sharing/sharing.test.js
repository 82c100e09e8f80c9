import { describe, expect, it } from 'vitest';
import { serializeKeyframes, serializeState } from '../../../src/state/formats.js';
import { createStore } from '../../../src/state/store.js';
import { phiToR } from '../../../src/math/rotation.js';
import { MAX_LINK_LENGTH, readLink } from '../../../src/state/links.js';
import { framesToTrajectoryCsv, framesToTum } from '../../../src/state/trajectory.js';
import { applyImport, ImportOffer, linkToShare } from '../../../src/ui/sharing/sharing.js';
import { expectClose } from '../../helpers/close.js';

/** A saved setup unlike the store's default. */
function otherSetup() {
  const other = createStore({ preset: 'closed-loop' });
  other.setScheme('slerp');
  return other.getSnapshot();
}

describe('applyImport', () => {
  it('replaces the keyframes from a keyframes file and says how many', () => {
    const app = createStore();
    const k = app.keyframes.slice(0, 3);
    expect(applyImport(app, serializeKeyframes(k), 'k.json')).toBe(
      'Loaded 3 keyframes from “k.json”.',
    );
    expect(app.keyframes).toEqual(k);
  });

  it('loads a whole setup from a state file, to the last digit', () => {
    const app = createStore();
    applyImport(app, serializeState(otherSetup()), 's.json');
    expect(app.getSnapshot()).toEqual(otherSetup());
  });

  it('is taken back by one undo, everything the file set included', () => {
    const app = createStore();
    app.updateKeyframe(0, { position: [0.5, 0.5, 0.5] });
    const before = app.getSnapshot();
    applyImport(app, serializeState(otherSetup()), 's.json');
    app.undo();
    expect(app.getSnapshot()).toEqual(before);
    app.redo();
    expect(app.getSnapshot()).toEqual(otherSetup());
  });

  it('throws, changing nothing, on a bad file', () => {
    const app = createStore();
    const before = app.getSnapshot();
    expect(() => applyImport(app, '[1, 2]', 'x.json')).toThrow(
      'The file “x.json” is not a pose-interpolation/keyframes object.',
    );
    expect(app.getSnapshot()).toEqual(before);
  });
});

describe('applyImport of a trajectory', () => {
  /** The keyframes of a store exported as TUM at `levels` 0: one row a keyframe. */
  function tumOf(app) {
    app.setLevels(0);
    return framesToTum(app.frames, { speed: app.speed, levels: 0 });
  }

  it('replaces the keyframes from a TUM file, one a row, to 1e-12', () => {
    const source = createStore({ preset: 'closed-loop' });
    const text = tumOf(source);
    const app = createStore();
    expect(applyImport(app, text, 'run.txt')).toBe(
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
    expect(applyImport(app, text, 'poses')).toMatch(/from the CSV file “poses”/);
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
      applyImport(app, text, 'long.txt');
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
    expect(() => applyImport(app, text, 'bad.txt')).toThrow(
      /^The file “bad\.txt”, line 3: the quaternion \(qx, qy, qz, qw\) has length 0\.70710678, not 1/,
    );
    expect(app.getSnapshot()).toEqual(before);
  });
});

describe('linkToShare', () => {
  const PAGE = 'https://example.org/pose/';

  it('gives the link of an ordinary setup', () => {
    const snapshot = otherSetup();
    const { link, tooLong } = linkToShare(snapshot, PAGE);
    expect(tooLong).toBe(undefined);
    expect(readLink(link)).toEqual(snapshot);
  });

  it('offers the file instead of a link longer than MAX_LINK_LENGTH, saying how long', () => {
    const app = createStore();
    app.setKeyframes(
      Array.from({ length: 24 }, (_, i) => ({
        position: [Math.sin(i) * 3, Math.cos(i) / 3, (i + 1) / 9],
        rotation: Array.from(phiToR([Math.sin(i), Math.cos(i), i / 10])),
      })),
    );
    const { link, tooLong } = linkToShare(app.getSnapshot(), PAGE);
    expect(link).toBe(undefined);
    expect(tooLong).toMatch(
      new RegExp(
        `^This setup makes a link of [\\d,]+ characters, more than the ${MAX_LINK_LENGTH.toLocaleString('en-US')} .*Use “Export setup” to share it as a file instead\\.$`,
      ),
    );
  });
});
