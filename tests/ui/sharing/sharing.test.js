import { describe, expect, it } from 'vitest';
import { serializeKeyframes, serializeState } from '../../../src/state/formats.js';
import { createStore } from '../../../src/state/store.js';
import { phiToR } from '../../../src/math/rotation.js';
import { MAX_LINK_LENGTH, readLink } from '../../../src/state/links.js';
import { applyImport, linkToShare } from '../../../src/ui/sharing/sharing.js';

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
