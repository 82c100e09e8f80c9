import { describe, expect, it } from 'vitest';
import { serializeState } from '../../src/state/formats.js';
import {
  BACKUP_KEY,
  MAX_BACKUPS,
  STORAGE_KEY,
  backupKey,
  browserStorage,
  discardUnreadable,
  keepAside,
  openSaved,
  readBackup,
  readBackups,
  saveToStorage,
} from '../../src/state/storage.js';
import { memoryStorage } from '../helpers/memoryStorage.js';
import { snapshot } from './fixtures.js';

const DAMAGED = '{"format":"pose-interpolation/state","version":1,"state":{';

describe('browserStorage', () => {
  it('returns localStorage when the browser offers it', () => {
    const storage = memoryStorage();
    expect(browserStorage({ localStorage: storage })).toBe(storage);
  });

  it('returns null, without throwing, when reading localStorage throws (site data blocked)', () => {
    const win = {
      get localStorage() {
        throw new DOMException('The operation is insecure.', 'SecurityError');
      },
    };
    expect(browserStorage(win)).toBe(null);
    expect(browserStorage({})).toBe(null);
  });
});

describe('saveToStorage and openSaved', () => {
  it('restore exactly what was saved, to the last digit', () => {
    const storage = memoryStorage();
    const s = snapshot();
    s.keyframes[0].position = [1 / 3, 0.1 + 0.2, 1e-300];
    expect(saveToStorage(storage, s)).toBe(null);
    expect(storage.items.has(STORAGE_KEY)).toBe(true);
    expect(openSaved(storage)).toEqual({ kind: 'saved', snapshot: { version: 1, ...s } });
  });

  it('report, and do not throw, when the browser refuses to store', () => {
    const full = memoryStorage({}, { failOn: ['setItem'] });
    expect(saveToStorage(full, snapshot())).toBe(
      'The setup could not be saved in this browser (QuotaExceededError).',
    );
  });

  it('say why storage that cannot be read at all is blocked', () => {
    const blocked = memoryStorage({}, { failOn: ['getItem'] });
    expect(openSaved(blocked)).toEqual({
      kind: 'blocked',
      reason: 'The setup saved in this browser cannot be read (SecurityError: storage is blocked).',
    });
  });
});

describe('openSaved', () => {
  it('tells a missing, a readable, an unreadable and a blocked save apart', () => {
    expect(openSaved(memoryStorage())).toEqual({ kind: 'none' });
    const good = memoryStorage({ [STORAGE_KEY]: serializeState(snapshot()) });
    expect(openSaved(good)).toEqual({ kind: 'saved', snapshot: { version: 1, ...snapshot() } });
    const bad = openSaved(memoryStorage({ [STORAGE_KEY]: DAMAGED }));
    expect(bad).toMatchObject({ kind: 'unreadable', text: DAMAGED, key: BACKUP_KEY });
    expect(bad.reason).toMatch(/^The setup saved in this browser is not valid JSON/);
    expect(openSaved(memoryStorage({}, { failOn: ['getItem'] })).kind).toBe('blocked');
  });

  it('copies an unreadable save under the backup key, leaving the original in place', () => {
    const storage = memoryStorage({ [STORAGE_KEY]: DAMAGED });
    openSaved(storage);
    expect(storage.items.get(BACKUP_KEY)).toBe(DAMAGED);
    expect(storage.items.get(STORAGE_KEY)).toBe(DAMAGED);
  });
});

describe('keepAside', () => {
  it('never overwrites another unreadable text already kept: a second one gets the next key', () => {
    const storage = memoryStorage({ [BACKUP_KEY]: 'first' });
    expect(keepAside(storage, 'second')).toBe(backupKey(2));
    expect(storage.items.get(BACKUP_KEY)).toBe('first');
    expect(storage.items.get(backupKey(2))).toBe('second');
    expect(keepAside(storage, 'first')).toBe(BACKUP_KEY);
    expect(keepAside(storage, 'second')).toBe(backupKey(2));
    expect(readBackups(storage)).toEqual([
      { key: BACKUP_KEY, text: 'first' },
      { key: backupKey(2), text: 'second' },
    ]);
  });

  it('says the text is not safe when the backup cannot be written', () => {
    expect(keepAside(memoryStorage({}, { failOn: ['setItem'] }), 'text')).toBe(null);
  });

  it('says the text is not safe once MAX_BACKUPS are kept, and overwrites none of them', () => {
    const storage = memoryStorage();
    for (let n = 1; n <= MAX_BACKUPS; n++) keepAside(storage, `text ${n}`);
    expect(keepAside(storage, 'one more')).toBe(null);
    expect(readBackups(storage).map((b) => b.text)).toEqual(
      Array.from({ length: MAX_BACKUPS }, (_, i) => `text ${i + 1}`),
    );
  });
});

describe('discardUnreadable', () => {
  it('removes the text it is given, under its key and the user’s own, and nothing else', () => {
    const storage = memoryStorage({
      [STORAGE_KEY]: DAMAGED,
      [BACKUP_KEY]: 'an older one',
      [backupKey(2)]: DAMAGED,
    });
    expect(discardUnreadable(storage, { key: backupKey(2), text: DAMAGED })).toBe(null);
    expect([...storage.items]).toEqual([[BACKUP_KEY, 'an older one']]);
  });

  it('never removes a readable save, nor a key that now holds another text', () => {
    const good = serializeState(snapshot());
    const mixed = memoryStorage({ [STORAGE_KEY]: good, [BACKUP_KEY]: DAMAGED });
    discardUnreadable(mixed, { key: BACKUP_KEY, text: DAMAGED });
    expect(mixed.items.get(STORAGE_KEY)).toBe(good);
    expect(readBackup(mixed)).toBe(null);
    const changed = memoryStorage({ [BACKUP_KEY]: 'another' });
    discardUnreadable(changed, { key: BACKUP_KEY, text: DAMAGED });
    expect(changed.items.get(BACKUP_KEY)).toBe('another');
  });
});
