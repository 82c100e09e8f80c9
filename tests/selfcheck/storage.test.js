import { describe, expect, it } from 'vitest';
import { CODE_KEY, loadCode, saveCode } from '../../src/selfcheck/storage.js';
import { memoryStorage } from '../helpers/memoryStorage.js';

describe('saveCode and loadCode', () => {
  it('keep the code under the documented key', () => {
    const storage = memoryStorage();
    expect(saveCode('function phiToR() {}', storage)).toBeNull();
    expect(storage.items.get(CODE_KEY)).toBe('function phiToR() {}');
    expect(loadCode(storage)).toBe('function phiToR() {}');
  });

  it('return null from an empty storage', () => {
    expect(loadCode(memoryStorage())).toBeNull();
  });

  it('report a full or blocked storage instead of throwing', () => {
    const full = {
      getItem() {
        throw new Error('SecurityError');
      },
      setItem() {
        throw new Error('QuotaExceededError');
      },
    };
    expect(saveCode('x', full)).toBe('QuotaExceededError');
    expect(loadCode(full)).toBeNull();
    expect(saveCode('x', undefined)).toBe('this browser offers no local storage');
  });
});
