import { describe, expect, it } from 'vitest';
import { MAX_TEXT_LENGTH } from '../../src/state/limits.js';
import {
  FORMAT_VERSION,
  KEYFRAMES_FORMAT,
  STATE_FORMAT,
  parseImport,
  parseState,
  serializeKeyframes,
  serializeState,
} from '../../src/state/formats.js';
import { keyframes, rotX, snapshot } from './fixtures.js';
import { refusalOf } from './refusal.js';

describe('serializeState and parseState', () => {
  it('round-trip a snapshot exactly, every digit kept', () => {
    const back = parseState(serializeState(snapshot()));
    expect(back).toEqual({ version: 1, ...snapshot() });
  });

  it('write typed arrays as plain number lists', () => {
    const s = snapshot();
    s.keyframes[1].rotation = Float64Array.from(s.keyframes[1].rotation);
    const data = JSON.parse(serializeState(s));
    expect(data.state.keyframes[1].rotation).toEqual(rotX(2.9));
    expect(data.format).toBe(STATE_FORMAT);
    expect(data.version).toBe(FORMAT_VERSION);
  });

  it('refuse text that is not JSON, naming the problem', () => {
    expect(refusalOf(() => parseState('{"format": '))).toMatch(/^The file is not valid JSON \(/);
    expect(refusalOf(() => parseState(''))).toBe('The file is empty.');
  });

  it('refuse a file of another format', () => {
    const text = JSON.stringify({ format: 'something-else', version: 1, state: snapshot() });
    expect(refusalOf(() => parseState(text))).toBe(
      'The file is not of the format pose-interpolation/state (its format is “something-else”).',
    );
  });

  it('refuse an old format version and a newer one, saying which', () => {
    const old = JSON.stringify({ format: STATE_FORMAT, version: 0, state: snapshot() });
    expect(refusalOf(() => parseState(old))).toMatch(/version 0, an old format/);
    const future = JSON.stringify({ format: STATE_FORMAT, version: 7, state: snapshot() });
    expect(refusalOf(() => parseState(future))).toMatch(/version 7, newer than this page/);
    const none = JSON.stringify({ format: STATE_FORMAT, state: snapshot() });
    expect(refusalOf(() => parseState(none))).toBe('The file has no format version.');
  });

  it('says a version that is not a whole number, or not a number, is one, instead of calling it missing', () => {
    const half = JSON.stringify({ format: STATE_FORMAT, version: 1.5, state: snapshot() });
    expect(refusalOf(() => parseState(half))).toBe(
      'The file has the format version 1.5, which is not a whole number: this page reads version 1.',
    );
    const text = JSON.stringify({ format: STATE_FORMAT, version: '1', state: snapshot() });
    expect(refusalOf(() => parseState(text, 'The link'))).toBe(
      'The link has the format version “1”, which is not a number: this page reads version 1.',
    );
  });

  it('refuse text longer than the limit, and read text just at it', () => {
    const text = serializeState(snapshot());
    const padded = text + ' '.repeat(MAX_TEXT_LENGTH - text.length);
    expect(parseState(padded).levels).toBe(4);
    expect(refusalOf(() => parseState(padded + ' '))).toBe(
      `The file is too large (${MAX_TEXT_LENGTH + 1} characters; at most ${MAX_TEXT_LENGTH}).`,
    );
  });

  it('check the setup inside with the state’s own rules', () => {
    const state = { ...snapshot(), speed: 20 };
    const text = JSON.stringify({ format: STATE_FORMAT, version: 1, state });
    expect(refusalOf(() => parseState(text))).toBe(
      'The speed must be a number from 0.05 to 8 keyframe intervals a second.',
    );
  });
});

describe('serializeKeyframes and parseImport', () => {
  it('read back an exported keyframes file', () => {
    const out = parseImport(serializeKeyframes(keyframes()));
    expect(out).toEqual({ keyframes: keyframes() });
  });

  it('read a state file as a state', () => {
    expect(parseImport(serializeState(snapshot()))).toEqual({
      state: { version: 1, ...snapshot() },
    });
  });

  it('refuse a keyframes file whose keyframes are bad, keeping the keyframe number', () => {
    const data = JSON.parse(serializeKeyframes(keyframes()));
    data.keyframes[2].rotation[4] = 5;
    expect(refusalOf(() => parseImport(JSON.stringify(data)))).toMatch(/^Keyframe 3: the matrix/);
  });

  it('refuse a file in another rotation layout and a bare list', () => {
    const data = JSON.parse(serializeKeyframes(keyframes()));
    data.rotationLayout = 'row-major';
    expect(refusalOf(() => parseImport(JSON.stringify(data)))).toBe(
      'The file has rotationLayout “row-major”; expected column-major.',
    );
    expect(refusalOf(() => parseImport(JSON.stringify(keyframes())))).toBe(
      'The file is not a pose-interpolation/keyframes object.',
    );
  });

  it('name the format of a keyframes file', () => {
    expect(JSON.parse(serializeKeyframes(keyframes())).format).toBe(KEYFRAMES_FORMAT);
  });

  it('name the file given in every message', () => {
    expect(refusalOf(() => parseImport('[', 'The file “a.json”'))).toMatch(
      /^The file “a\.json” is not valid JSON/,
    );
  });
});
