import { runInNewContext } from 'node:vm';
import { describe, expect, it } from 'vitest';
import { boundedConsole, CONSOLE_LIMIT, freezeAll } from '../../src/selfcheck/lockdown.js';

describe('boundedConsole', () => {
  it('passes on the first messages, says once that it stops, then drops the rest', () => {
    const seen = [];
    const real = { log: (...args) => seen.push(args.join(' ')) };
    const bounded = boundedConsole(real, 3);
    for (let i = 0; i < 1000; i++) bounded.log('line', i);
    bounded.warn('never shown');
    expect(seen).toEqual([
      'line 0',
      'line 1',
      'line 2',
      '(the self-check shows only the first 3 console messages of your code)',
    ]);
  });

  it('keeps 50 messages by default and has every usual method, even without a real one', () => {
    expect(CONSOLE_LIMIT).toBe(50);
    const bounded = boundedConsole({});
    for (const method of ['log', 'info', 'warn', 'error', 'debug', 'table', 'dir', 'trace']) {
      expect(() => bounded[method]('x')).not.toThrow();
    }
  });
});

describe('freezeAll', () => {
  // In a realm of its own: freezing reaches Object.prototype and Function.prototype.
  it('freezes everything reachable through properties, accessors and prototypes', () => {
    const realm = runInNewContext(`
      const proto = { inherited: { deep: [] } };
      const getter = () => 1;
      const root = Object.create(proto);
      root.nested = { list: [{ x: 1 }] };
      Object.defineProperty(root, 'computed', { get: getter, configurable: true });
      root[Symbol.for('key')] = { viaSymbol: true };
      const iteratorPrototype = Object.getPrototypeOf([][Symbol.iterator]());
      ({ root, proto, getter, iteratorPrototype, ArrayPrototype: Array.prototype, push: (list) => list.push(2) });
    `);
    freezeAll([realm.root]);
    const { root, proto } = realm;
    for (const value of [
      root,
      proto,
      proto.inherited,
      proto.inherited.deep,
      root.nested,
      root.nested.list,
      root.nested.list[0],
      realm.getter,
      root[Symbol.for('key')],
      realm.ArrayPrototype,
    ]) {
      expect(Object.isFrozen(value)).toBe(true);
    }
    expect(() => realm.push(root.nested.list)).toThrow(/not extensible/);
    // Not reachable from the root's properties: the lockdown adds such intrinsics itself.
    expect(Object.isFrozen(realm.iteratorPrototype)).toBe(false);
  });
});
