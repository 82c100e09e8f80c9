import { describe, expect, it } from 'vitest';
import {
  STORAGE_KEY,
  linkFor,
  serializeKeyframes,
  serializeState,
  toBase64Url,
} from '../../../src/state/persist.js';
import { applyImport, restoreOnLoad, startAutosave } from '../../../src/ui/sharing/sharing.js';
import { createTestApp, defaultKeyframes } from '../../helpers/app.js';
import { memoryStorage } from '../../helpers/memoryStorage.js';

const PAGE = 'https://example.org/pose/';

/** A status line that remembers what it was told. */
const fakeStatus = () => ({
  messages: [],
  info(m) {
    this.messages.push(['info', m]);
  },
  error(m) {
    this.messages.push(['error', m]);
  },
});

const fakeHistory = () => ({
  state: null,
  urls: [],
  replaceState(_s, _t, url) {
    this.urls.push(url);
  },
});

/** A saved setup unlike the test app's default. */
function savedSetup() {
  const other = createTestApp({ keyframes: defaultKeyframes().slice(1) });
  other.setScheme('slerp');
  return other.getSnapshot();
}

describe('restoreOnLoad', () => {
  it('applies the setup of a link, reports it and removes it from the address', () => {
    const app = createTestApp();
    const status = fakeStatus();
    const history = fakeHistory();
    const link = linkFor(savedSetup(), PAGE);
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(createTestApp().getSnapshot()) });
    expect(restoreOnLoad(app, { storage, location: { href: link }, history, status })).toBe('link');
    expect(app.scheme).toBe('slerp');
    expect(app.keyframes).toHaveLength(3);
    expect(history.urls).toEqual([PAGE]);
    expect(status.messages).toEqual([['info', 'Opened the setup shared in the link.']]);
  });

  it('falls back to the saved setup when the link is bad, and says why', () => {
    const app = createTestApp();
    const status = fakeStatus();
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(savedSetup()) });
    const bad = `${PAGE}?state=${toBase64Url('{"format":"pose-interpolation/state","version":0}')}`;
    const history = fakeHistory();
    expect(restoreOnLoad(app, { storage, location: { href: bad }, history, status })).toBe(
      'bad-link',
    );
    expect(app.scheme).toBe('slerp');
    expect(status.messages).toHaveLength(1);
    expect(status.messages[0][0]).toBe('error');
    expect(status.messages[0][1]).toMatch(/^This link could not be opened: .*version 0/);
    expect(history.urls).toEqual([PAGE]);
  });

  it('restores the saved setup when there is no link, silently', () => {
    const app = createTestApp();
    const status = fakeStatus();
    const storage = memoryStorage({ [STORAGE_KEY]: serializeState(savedSetup()) });
    const history = fakeHistory();
    expect(restoreOnLoad(app, { storage, location: { href: PAGE }, history, status })).toBe(
      'storage',
    );
    expect(app.scheme).toBe('slerp');
    expect(status.messages).toEqual([]);
    expect(history.urls).toEqual([]);
  });

  it('keeps the default and reports damaged storage', () => {
    const app = createTestApp();
    const before = app.getSnapshot();
    const status = fakeStatus();
    const storage = memoryStorage({ [STORAGE_KEY]: '{"format":' });
    expect(
      restoreOnLoad(app, { storage, location: { href: PAGE }, history: fakeHistory(), status }),
    ).toBe('bad-storage');
    expect(app.getSnapshot()).toEqual(before);
    expect(status.messages[0][1]).toMatch(/saved in this browser is not valid JSON.*default/);
  });

  it('changes nothing when the app refuses a linked setup it cannot take', () => {
    const app = createTestApp();
    const before = app.getSnapshot();
    app.loadSnapshot = () => {
      throw new Error('a closed path needs 3 keyframes');
    };
    const status = fakeStatus();
    const link = linkFor(savedSetup(), PAGE);
    restoreOnLoad(app, { storage: null, location: { href: link }, history: fakeHistory(), status });
    expect(app.getSnapshot()).toEqual(before);
    expect(status.messages[0][1]).toMatch(/could not be opened: a closed path needs 3 keyframes/);
  });
});

describe('startAutosave', () => {
  it('saves after every change but playback, once per burst', async () => {
    const app = createTestApp();
    const storage = memoryStorage();
    let writes = 0;
    const setItem = storage.setItem;
    storage.setItem = (k, v) => {
      writes++;
      setItem(k, v);
    };
    startAutosave(app, storage, fakeStatus());
    app.setScheme('log-exp');
    app.setLevels(2);
    await Promise.resolve();
    expect(writes).toBe(1);
    expect(JSON.parse(storage.items.get(STORAGE_KEY)).state).toMatchObject({
      scheme: 'log-exp',
      levels: 2,
    });
  });

  it('warns once when the browser refuses to store', async () => {
    const app = createTestApp();
    const status = fakeStatus();
    const storage = {
      setItem() {
        throw Object.assign(new Error('full'), { name: 'QuotaExceededError' });
      },
    };
    startAutosave(app, storage, status);
    app.setScheme('slerp');
    await Promise.resolve();
    app.setScheme('linear');
    await Promise.resolve();
    expect(status.messages).toHaveLength(1);
    expect(status.messages[0][1]).toMatch(/QuotaExceededError.*Copy link/);
  });
});

describe('applyImport', () => {
  it('replaces the keyframes from a keyframes file and says how many', () => {
    const app = createTestApp();
    const k = defaultKeyframes().slice(0, 3);
    expect(applyImport(app, serializeKeyframes(k), 'k.json')).toBe(
      'Loaded 3 keyframes from “k.json”.',
    );
    expect(app.keyframes).toEqual(k);
  });

  it('loads a whole setup from a state file', () => {
    const app = createTestApp();
    applyImport(app, serializeState(savedSetup()), 's.json');
    expect(app.scheme).toBe('slerp');
  });

  it('throws, changing nothing, on a bad file', () => {
    const app = createTestApp();
    const before = app.getSnapshot();
    expect(() => applyImport(app, '[1, 2]', 'x.json')).toThrow(/The file “x.json” is not/);
    expect(app.getSnapshot()).toEqual(before);
  });
});
