import { describe, expect, it } from 'vitest';
import { isPlainObject } from '../../src/state/objects.js';

describe('isPlainObject', () => {
  it('accepts what JSON.parse and structuredClone make, and objects with no prototype', () => {
    expect(isPlainObject(JSON.parse('{"a": 1}'))).toBe(true);
    expect(isPlainObject(structuredClone({ a: [1] }))).toBe(true);
    expect(isPlainObject(Object.create(null))).toBe(true);
  });

  it('refuses null, arrays, primitives and class instances', () => {
    for (const value of [
      null,
      undefined,
      [],
      [1],
      'x',
      3,
      new Date(0),
      new Map(),
      new Float64Array(3),
    ]) {
      expect(isPlainObject(value)).toBe(false);
    }
  });
});
