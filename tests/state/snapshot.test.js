import { describe, expect, it } from 'vitest';
import { listWords } from '../../src/math/errors.js';
import { SCHEME_IDS } from '../../src/math/schemes.js';
import { MAX_KEYFRAMES } from '../../src/math/limits.js';
import { POSITION_LIMIT } from '../../src/state/limits.js';
import { parseImport, parseState, serializeState } from '../../src/state/formats.js';
import { validateKeyframes } from '../../src/state/keyframes.js';
import { readLink, toBase64Url } from '../../src/state/links.js';
import { validateSnapshot } from '../../src/state/snapshot.js';
import { createStore } from '../../src/state/store.js';
import { keyframes, PAGE, rotZ, snapshot } from './fixtures.js';
import { refusalOf } from './refusal.js';

const envelope = (state) =>
  JSON.stringify({ format: 'pose-interpolation/state', version: 1, state });

describe('validateSnapshot', () => {
  it('refuses an unknown scheme and an unknown comparison scheme', () => {
    expect(refusalOf(() => validateSnapshot({ ...snapshot(), scheme: 'cubic' }))).toBe(
      `Unknown scheme “cubic”; known schemes: ${listWords(SCHEME_IDS)}.`,
    );
    expect(refusalOf(() => validateSnapshot({ ...snapshot(), compare: 3 }))).toMatch(
      /^Unknown comparison scheme “3”/,
    );
    expect(validateSnapshot({ ...snapshot(), compare: null }).compare).toBe(null);
  });

  it('refuses levels that are not whole numbers from 0 to 8', () => {
    for (const levels of [-1, 9, 2.5, '3', null]) {
      expect(refusalOf(() => validateSnapshot({ ...snapshot(), levels }))).toBe(
        'The subdivision levels must be a whole number from 0 to 8.',
      );
    }
  });

  it('refuses a setup without keyframes and settings that are not true or false', () => {
    const { keyframes: _k, ...rest } = snapshot();
    expect(refusalOf(() => validateSnapshot(rest))).toBe('The setup has no keyframes.');
    expect(refusalOf(() => validateSnapshot({ ...snapshot(), closed: 'yes' }))).toBe(
      'The setting “closed” must be true or false.',
    );
    expect(refusalOf(() => validateSnapshot({ ...snapshot(), loop: 1 }))).toBe(
      'The setting “loop” must be true or false.',
    );
    const two = { ...snapshot(), closed: true, keyframes: keyframes().slice(0, 2) };
    expect(refusalOf(() => validateSnapshot(two))).toBe(
      'A closed path needs at least 3 keyframes, not 2.',
    );
  });

  it('refuses a view layer it does not know or that is not on or off, in words', () => {
    expect(refusalOf(() => validateSnapshot({ ...snapshot(), view: { fog: true } }))).toBe(
      'Unknown layer “fog”; the layers are keyframes, ghosts, path and object.',
    );
    expect(refusalOf(() => validateSnapshot({ ...snapshot(), view: { path: 'no' } }))).toBe(
      'The layer “path” must be shown (true) or hidden (false).',
    );
    expect(refusalOf(() => validateSnapshot({ ...snapshot(), view: 3 }))).toBe(
      'The setting “view” must give each layer as true (shown) or false (hidden).',
    );
  });

  it('fills what is missing from the defaults, and leaves it out without them', () => {
    const partial = { keyframes: keyframes(), levels: 2 };
    expect(validateSnapshot(partial)).toEqual({ version: 1, keyframes: keyframes(), levels: 2 });
    const full = validateSnapshot(partial, { scheme: 'linear', speed: 1, view: { path: true } });
    expect(full).toMatchObject({ scheme: 'linear', speed: 1, view: { path: true }, levels: 2 });
  });

  it('leaves out settings it does not know', () => {
    expect(validateSnapshot({ ...snapshot(), note: '<script>' })).not.toHaveProperty('note');
  });

  it('refuses another snapshot version in words', () => {
    expect(refusalOf(() => validateSnapshot({ ...snapshot(), version: 2 }))).toBe(
      'The setup has version “2”, which this page does not read (it reads version 1).',
    );
  });
});

describe('one message for one mistake', () => {
  /** The message each layer gives for the same bad setup: state, file, link, store. */
  function everyLayer(state) {
    const store = createStore();
    return [
      refusalOf(() => validateSnapshot(state)),
      refusalOf(() => parseState(envelope(state))),
      refusalOf(() => readLink(`${PAGE}?state=${toBase64Url(serializeState(state))}`)),
      refusalOf(() => store.loadSnapshot(state)),
    ];
  }

  it('is the same from a file, a link, storage and the console', () => {
    const cases = [
      { ...snapshot(), view: { keyframes: 'yes' } },
      { ...snapshot(), speed: 100 },
      { ...snapshot(), levels: 12 },
      { ...snapshot(), scheme: 'bezier' },
      { ...snapshot(), keyframes: [{ position: [1, 2], rotation: rotZ(0) }, keyframes()[1]] },
    ];
    for (const state of cases) {
      const messages = everyLayer(state);
      expect(new Set(messages).size, messages[0]).toBe(1);
      expect(messages[0]).not.toMatch(/snapshot|\.view\.|Nothing was/);
    }
  });

  it('refuses one keyframe too many with the same sentence in the file and in the state', () => {
    const many = Array.from({ length: MAX_KEYFRAMES + 1 }, (_, i) => ({
      position: [i % POSITION_LIMIT, 0, 0],
      rotation: rotZ(0),
    }));
    const text = JSON.stringify({ format: 'pose-interpolation/keyframes', version: 1, keyframes: many }); // prettier-ignore
    const expected = `Too many keyframes: ${MAX_KEYFRAMES + 1}; the page takes at most ${MAX_KEYFRAMES}.`;
    expect(refusalOf(() => parseImport(text))).toBe(expected);
    expect(refusalOf(() => validateKeyframes(many))).toBe(expected);
    expect(refusalOf(() => createStore().setKeyframes(many))).toBe(expected);
    // At the limit, the file is read and the state takes it.
    const store = createStore();
    store.setKeyframes(parseImport(JSON.stringify({ format: 'pose-interpolation/keyframes', version: 1, keyframes: many.slice(0, -1) })).keyframes); // prettier-ignore
    expect(store.keyframeCount).toBe(MAX_KEYFRAMES);
  });

  it('refuses a position beyond the scene with the same sentence in a file and in the state', () => {
    const far = [{ position: [POSITION_LIMIT + 1, 0, 0], rotation: rotZ(0) }, keyframes()[1]];
    const text = JSON.stringify({ format: 'pose-interpolation/keyframes', version: 1, keyframes: far }); // prettier-ignore
    const expected = `Keyframe 1: the position is too far away (beyond ±${POSITION_LIMIT} on an axis, outside the scene).`; // prettier-ignore
    expect(refusalOf(() => parseImport(text))).toBe(expected);
    expect(refusalOf(() => createStore().updateKeyframe(0, { position: far[0].position }))).toBe(
      expected,
    );
    // Exactly at the limit is allowed.
    far[0].position = [POSITION_LIMIT, -POSITION_LIMIT, 0];
    expect(validateKeyframes(far)[0].position).toEqual([POSITION_LIMIT, -POSITION_LIMIT, 0]);
  });
});
