import { describe, expect, it } from 'vitest';
import {
  FORMAT_VERSION,
  KEYFRAMES_FORMAT,
  MAX_KEYFRAMES,
  PersistError,
  STATE_FORMAT,
  STORAGE_KEY,
  checkKeyframes,
  checkSnapshot,
  fromBase64Url,
  linkFor,
  loadFromStorage,
  parseImport,
  parseState,
  readLink,
  saveToStorage,
  serializeKeyframes,
  serializeState,
  toBase64Url,
  withoutLink,
} from '../../src/state/persist.js';

/** Column-major rotation about z by `a` radians. */
const rotZ = (a) => [Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a), 0, 0, 0, 1];
/** Column-major rotation about x by `a` radians. */
const rotX = (a) => [1, 0, 0, 0, Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a)];

const keyframes = () => [
  { position: [0, 0, 0], rotation: rotZ(0.1) },
  { position: [1, 2, 3], rotation: rotX(2.9) },
  { position: [-1, 0.5, 1e-9], rotation: rotZ(Math.PI) },
];

const snapshot = () => ({
  keyframes: keyframes(),
  scheme: 'four-point',
  levels: 4,
  compare: 'log-exp',
  closed: false,
  view: { ghosts: true, path: false },
});

const PAGE = 'https://example.org/class/pose/index.html';

/** Runs `fn` and returns the PersistError message it throws (fails if it does not throw). */
function messageOf(fn) {
  try {
    fn();
  } catch (err) {
    expect(err).toBeInstanceOf(PersistError);
    return err.message;
  }
  throw new Error('expected a PersistError');
}

/** A minimal Storage. */
function memoryStorage() {
  const items = new Map();
  return {
    getItem: (k) => (items.has(k) ? items.get(k) : null),
    setItem: (k, v) => items.set(k, String(v)),
    items,
  };
}

describe('serializeState and parseState', () => {
  it('round-trip a snapshot exactly, every digit kept', () => {
    const back = parseState(serializeState(snapshot()));
    expect(back).toEqual(snapshot());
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
    expect(messageOf(() => parseState('{"format": '))).toMatch(/not valid JSON/);
    expect(messageOf(() => parseState(''))).toMatch(/empty/);
  });

  it('refuse a file of another format', () => {
    const text = JSON.stringify({ format: 'something-else', version: 1, state: snapshot() });
    expect(messageOf(() => parseState(text))).toMatch(/not of the format pose-interpolation/);
  });

  it('refuse an old format version and a newer one, saying which', () => {
    const old = JSON.stringify({ format: STATE_FORMAT, version: 0, state: snapshot() });
    expect(messageOf(() => parseState(old))).toMatch(/version 0, an old format/);
    const future = JSON.stringify({ format: STATE_FORMAT, version: 7, state: snapshot() });
    expect(messageOf(() => parseState(future))).toMatch(/version 7, newer than this page/);
    const none = JSON.stringify({ format: STATE_FORMAT, state: snapshot() });
    expect(messageOf(() => parseState(none))).toMatch(/no format version/);
  });

  it('refuse text longer than any real setup', () => {
    expect(messageOf(() => parseState(' '.repeat(300_000) + '{}'))).toMatch(/too large/);
  });
});

describe('checkKeyframes', () => {
  it('returns copies that do not share arrays with the input', () => {
    const input = keyframes();
    const out = checkKeyframes(input);
    out[0].position[0] = 99;
    expect(input[0].position[0]).toBe(0);
  });

  it('accepts a rotation written as three rows and stores it column-major', () => {
    const R = rotZ(0.3);
    const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => R[c * 3 + r]));
    const out = checkKeyframes([
      { position: [0, 0, 0], rotation: rows },
      { position: [1, 0, 0], rotation: rotZ(0) },
    ]);
    expect(out[0].rotation).toEqual(R);
  });

  it('refuses fewer than two keyframes and more than the limit', () => {
    expect(messageOf(() => checkKeyframes([keyframes()[0]]))).toMatch(/At least 2/);
    const many = Array.from({ length: MAX_KEYFRAMES + 1 }, (_, i) => ({
      position: [i, 0, 0],
      rotation: rotZ(0),
    }));
    expect(messageOf(() => checkKeyframes(many))).toMatch(
      new RegExp(`Too many keyframes: ${MAX_KEYFRAMES + 1}`),
    );
    expect(checkKeyframes(many.slice(0, MAX_KEYFRAMES))).toHaveLength(MAX_KEYFRAMES);
  });

  it('refuses wrong shapes, naming the keyframe and the part', () => {
    const k = keyframes();
    k[1].position = [1, 2];
    expect(messageOf(() => checkKeyframes(k))).toBe(
      'Keyframe 2: the position must have 3 numbers, not 2.',
    );
    const r = keyframes();
    r[2].rotation = r[2].rotation.slice(0, 8);
    expect(messageOf(() => checkKeyframes(r))).toMatch(/Keyframe 3: the rotation must have 9/);
    expect(messageOf(() => checkKeyframes('abc'))).toMatch(/must be a list/);
    expect(messageOf(() => checkKeyframes([1, 2]))).toMatch(/Keyframe 1 must be an object/);
  });

  it('refuses NaN, infinities and strings among the numbers', () => {
    const k = keyframes();
    k[0].position = [0, NaN, 0];
    expect(messageOf(() => checkKeyframes(k))).toMatch(/entry 2, is not a finite number/);
    const inf = keyframes();
    inf[0].rotation = [...inf[0].rotation.slice(0, 8), Infinity];
    expect(messageOf(() => checkKeyframes(inf))).toMatch(/entry 9, is not a finite/);
    const str = keyframes();
    str[1].position = [0, '1', 0];
    expect(messageOf(() => checkKeyframes(str))).toMatch(/entry 2, is not a number/);
    const nul = keyframes();
    nul[1].position = [0, null, 0];
    expect(messageOf(() => checkKeyframes(nul))).toMatch(/entry 2, is not a number/);
  });

  it('refuses a matrix that is not a rotation: scaled, sheared, reflected', () => {
    const scaled = keyframes();
    scaled[0].rotation = rotZ(0.1).map((x) => 0.9 * x);
    expect(messageOf(() => checkKeyframes(scaled))).toMatch(
      /Keyframe 1: the matrix is not a rotation \(det R = 0\.729/,
    );
    const sheared = keyframes();
    sheared[1].rotation = [1, 0, 0, 0.2, 1, 0, 0, 0, 1];
    expect(messageOf(() => checkKeyframes(sheared))).toMatch(/Keyframe 2: the matrix is not a/);
    const mirror = keyframes();
    mirror[2].rotation = [-1, 0, 0, 0, 1, 0, 0, 0, 1];
    expect(messageOf(() => checkKeyframes(mirror))).toMatch(/det R = -1\.0/);
  });

  it('accepts rotations rounded to about seven digits', () => {
    const k = keyframes();
    k[1].rotation = k[1].rotation.map((x) => Math.round(x * 1e7) / 1e7);
    expect(() => checkKeyframes(k)).not.toThrow();
  });

  it('refuses positions absurdly far away', () => {
    const k = keyframes();
    k[0].position = [1e300, 0, 0];
    expect(messageOf(() => checkKeyframes(k))).toMatch(/too far away/);
  });
});

describe('checkSnapshot', () => {
  it('refuses an unknown scheme and an unknown comparison scheme', () => {
    expect(messageOf(() => checkSnapshot({ ...snapshot(), scheme: 'cubic' }))).toMatch(
      /Unknown scheme “cubic”; known: linear, four-point, direct-r, slerp, log-exp/,
    );
    expect(messageOf(() => checkSnapshot({ ...snapshot(), compare: 3 }))).toMatch(
      /Unknown comparison scheme “3”/,
    );
    expect(checkSnapshot({ ...snapshot(), compare: null }).compare).toBe(null);
    for (const id of ['six-point', 'log-exp-6', 'b-spline']) {
      expect(checkSnapshot({ ...snapshot(), scheme: id, compare: id })).toMatchObject({
        scheme: id,
        compare: id,
      });
    }
  });

  it('refuses levels that are not whole numbers from 0 to 8', () => {
    for (const levels of [-1, 9, 2.5, '3', null]) {
      expect(messageOf(() => checkSnapshot({ ...snapshot(), levels }))).toMatch(
        /whole number from 0 to 8/,
      );
    }
  });

  it('refuses a state without keyframes and a closed flag that is not boolean', () => {
    const { keyframes: _k, ...rest } = snapshot();
    expect(messageOf(() => checkSnapshot(rest))).toMatch(/no keyframes/);
    expect(messageOf(() => checkSnapshot({ ...snapshot(), closed: 'yes' }))).toMatch(/closed/);
    const two = { ...snapshot(), closed: true, keyframes: keyframes().slice(0, 2) };
    expect(messageOf(() => checkSnapshot(two))).toMatch(/closed path needs at least 3/);
  });

  it('passes other settings through when they are plain values, and refuses the rest', () => {
    const s = { ...snapshot(), speed: 1.5, view: { ghosts: false, present: true } };
    expect(checkSnapshot(s)).toMatchObject({ speed: 1.5, view: { ghosts: false } });
    expect(messageOf(() => checkSnapshot({ ...snapshot(), speed: NaN }))).toMatch(/“speed”/);
    expect(messageOf(() => checkSnapshot({ ...snapshot(), note: 'x'.repeat(500) }))).toMatch(
      /too long/,
    );
    const deep = { a: { b: { c: { d: { e: 1 } } } } };
    expect(messageOf(() => checkSnapshot({ ...snapshot(), deep }))).toMatch(/nested too deeply/);
  });
});

describe('parseImport', () => {
  it('reads back an exported keyframes file', () => {
    const out = parseImport(serializeKeyframes(keyframes()));
    expect(out).toEqual({ keyframes: keyframes() });
  });

  it('reads a state file as a state', () => {
    expect(parseImport(serializeState(snapshot()))).toEqual({ state: snapshot() });
  });

  it('refuses a keyframes file whose keyframes are bad, keeping the keyframe number', () => {
    const data = JSON.parse(serializeKeyframes(keyframes()));
    data.keyframes[2].rotation[4] = 5;
    expect(messageOf(() => parseImport(JSON.stringify(data)))).toMatch(/^Keyframe 3: the matrix/);
  });

  it('refuses a file in another rotation layout and a bare list', () => {
    const data = JSON.parse(serializeKeyframes(keyframes()));
    data.rotationLayout = 'row-major';
    expect(messageOf(() => parseImport(JSON.stringify(data)))).toMatch(/row-major/);
    expect(messageOf(() => parseImport(JSON.stringify(keyframes())))).toMatch(
      /is not a pose-interpolation\/keyframes object/,
    );
  });

  it('names the format of a keyframes file', () => {
    expect(JSON.parse(serializeKeyframes(keyframes())).format).toBe(KEYFRAMES_FORMAT);
  });
});

describe('toBase64Url and fromBase64Url', () => {
  it('round-trip any text, including non-ASCII', () => {
    for (const text of ['', 'a', 'ab', 'abc', '‖RᵀR − I‖ θ≈π', 'x'.repeat(100_000)]) {
      expect(fromBase64Url(toBase64Url(text))).toBe(text);
    }
  });

  it('uses only characters that need no escaping in a URL', () => {
    expect(toBase64Url('??>>~~ÿÿ')).toMatch(/^[A-Za-z0-9_-]+$/);
  });

  it('refuses characters and lengths base64 cannot have', () => {
    expect(messageOf(() => fromBase64Url('abc$'))).toMatch(/damaged/);
    expect(messageOf(() => fromBase64Url('abcde'))).toMatch(/damaged/);
  });

  it('refuses bytes that are not UTF-8 text', () => {
    expect(messageOf(() => fromBase64Url('_w'))).toMatch(/not text/);
  });
});

describe('linkFor and readLink', () => {
  it('carry a snapshot through a page address exactly', () => {
    const link = linkFor(snapshot(), PAGE + '#rodrigues');
    expect(link.startsWith(PAGE + '?state=')).toBe(true);
    expect(readLink(link)).toEqual(snapshot());
  });

  it('keep the other parameters of the address', () => {
    const link = linkFor(snapshot(), PAGE + '?lang=en');
    expect(new URL(link).searchParams.get('lang')).toBe('en');
    expect(withoutLink(link)).toBe(PAGE + '?lang=en');
  });

  it('return null for an address with no setup', () => {
    expect(readLink(PAGE)).toBe(null);
  });

  it('refuse a link cut short, with a message about the link', () => {
    const link = linkFor(snapshot(), PAGE);
    expect(messageOf(() => readLink(link.slice(0, -40)))).toMatch(/^The link /);
  });

  it('refuse a tampered link whose matrix was changed', () => {
    const s = snapshot();
    s.keyframes[0].rotation[0] = 2;
    const code = toBase64Url(serializeState(s));
    expect(messageOf(() => readLink(`${PAGE}?state=${code}`))).toMatch(
      /Keyframe 1: the matrix is not a rotation/,
    );
  });

  it('refuse a link with NaN written into it', () => {
    const text = serializeState(snapshot()).replace('"levels":4', '"levels":NaN');
    expect(messageOf(() => readLink(`${PAGE}?state=${toBase64Url(text)}`))).toMatch(
      /The link is not valid JSON/,
    );
  });

  it('refuse an empty setup parameter', () => {
    expect(messageOf(() => readLink(`${PAGE}?state=`))).toMatch(/The link is empty/);
  });
});

describe('saveToStorage and loadFromStorage', () => {
  it('restore exactly what was saved', () => {
    const storage = memoryStorage();
    expect(saveToStorage(storage, snapshot())).toBe(null);
    expect(storage.items.has(STORAGE_KEY)).toBe(true);
    expect(loadFromStorage(storage)).toEqual(snapshot());
  });

  it('return null when nothing was saved', () => {
    expect(loadFromStorage(memoryStorage())).toBe(null);
  });

  it('report, and do not throw, when the browser refuses to store', () => {
    const full = {
      setItem() {
        throw Object.assign(new Error('full'), { name: 'QuotaExceededError' });
      },
    };
    expect(saveToStorage(full, snapshot())).toMatch(/could not be saved.*QuotaExceededError/);
  });

  it('refuse stored text that was damaged, naming the storage', () => {
    const storage = memoryStorage();
    storage.setItem(STORAGE_KEY, '{"format":"pose-interpolation/state","version":1,"state":{');
    expect(messageOf(() => loadFromStorage(storage))).toMatch(
      /^The setup saved in this browser is not valid JSON/,
    );
  });

  it('refuse storage that cannot be read at all', () => {
    const blocked = {
      getItem() {
        throw new Error('SecurityError');
      },
    };
    expect(messageOf(() => loadFromStorage(blocked))).toMatch(/cannot be read/);
  });
});
