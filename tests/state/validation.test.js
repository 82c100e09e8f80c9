// Each mistake that both the state and densify can meet has one check and one sentence: the
// state calls the math's validator, so a user sees the same words whichever refuses it.
import { describe, expect, it } from 'vitest';
import { densify } from '../../src/math/path.js';
import { validateKeyframes } from '../../src/state/keyframes.js';
import { validateSnapshot } from '../../src/state/snapshot.js';
import { createStore } from '../../src/state/store.js';
import { keyframes } from './fixtures.js';
import { refusalOf } from './refusal.js';

const ok = { scheme: 'linear', levels: 1 };

describe('one sentence a mistake', () => {
  it('refuses too few keyframes in the same words in the state and in densify', () => {
    const one = keyframes().slice(0, 1);
    const message = 'At least 2 keyframes are needed, not 1.';
    expect(refusalOf(() => validateKeyframes(one))).toBe(message);
    expect(refusalOf(() => densify(one, ok))).toBe(message);
    const two = keyframes().slice(0, 2);
    const closed = 'A closed path needs at least 3 keyframes, not 2.';
    expect(refusalOf(() => validateKeyframes(two, { closed: true }))).toBe(closed);
    expect(refusalOf(() => densify(two, { ...ok, closed: true }))).toBe(closed);
    const store = createStore();
    store.setKeyframes(two);
    expect(refusalOf(() => store.setClosed(true))).toBe(closed);
  });

  it('refuses a list that is not one in the same words', () => {
    expect(refusalOf(() => validateKeyframes('abc'))).toBe('The keyframes must be a list.');
    expect(refusalOf(() => densify('abc', ok))).toBe('The keyframes must be a list.');
  });

  it('refuses an unknown scheme and a bad level in the same words', () => {
    const store = createStore();
    const scheme = refusalOf(() => densify(keyframes(), { scheme: 'cubic', levels: 1 }));
    expect(scheme).toMatch(/^Unknown scheme “cubic”; known schemes: linear, /);
    expect(refusalOf(() => store.setScheme('cubic'))).toBe(scheme);
    expect(refusalOf(() => validateSnapshot({ ...store.getSnapshot(), scheme: 'cubic' }))).toBe(scheme); // prettier-ignore
    const levels = 'The subdivision levels must be a whole number from 0 to 8.';
    expect(refusalOf(() => densify(keyframes(), { scheme: 'linear', levels: 9 }))).toBe(levels);
    expect(refusalOf(() => store.setLevels(9))).toBe(levels);
    expect(refusalOf(() => store.setLevels(1.5))).toBe(levels);
  });
});
