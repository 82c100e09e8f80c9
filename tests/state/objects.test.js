import { describe, expect, it } from 'vitest';
import { isKnown, isPlainObject } from '../../src/state/objects.js';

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

describe('isKnown', () => {
  const known = new Set(['pass', 'fail']);

  it('accepts the known values, and only as they are (no conversion)', () => {
    expect(isKnown(known, 'pass')).toBe(true);
    expect(isKnown(known, 'fail')).toBe(true);
    expect(isKnown(new Set([1]), '1')).toBe(false);
    expect(isKnown(new Set(['1']), 1)).toBe(false);
  });

  it('refuses anything else: another string, a different case, an object, undefined', () => {
    for (const value of ['missing', 'PASS', ['pass'], { pass: true }, undefined, null]) {
      expect(isKnown(known, value)).toBe(false);
    }
  });
});
