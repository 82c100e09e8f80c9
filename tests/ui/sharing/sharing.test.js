import { describe, expect, it } from 'vitest';
import { serializeKeyframes, serializeState } from '../../../src/state/formats.js';
import { createStore } from '../../../src/state/store.js';
import { applyImport } from '../../../src/ui/sharing/sharing.js';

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

  it('throws, changing nothing, on a bad file', () => {
    const app = createStore();
    const before = app.getSnapshot();
    expect(() => applyImport(app, '[1, 2]', 'x.json')).toThrow(
      'The file “x.json” is not a pose-interpolation/keyframes object.',
    );
    expect(app.getSnapshot()).toEqual(before);
  });
});
