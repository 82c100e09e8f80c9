import { describe, expect, it } from 'vitest';
import { startStudentCode } from '../../src/selfcheck/engine.js';
import {
  CONSOLE_MESSAGE_LENGTH,
  CONSOLE_MESSAGE_LIMIT,
  MAX_RESULT_LENGTH,
} from '../../src/state/limits.js';
import { Interrupted, StudentThrew, StudentValue } from '../../src/selfcheck/thrown.js';
import { engine } from './compileStudent.js';

const NAMES = ['phiToR', 'RTophi'];

/** Starts `source` in the engine with a deadline `ms` from now; returns the engine's handle. */
function start(source, { ms = 2000, onConsole } = {}) {
  return startStudentCode(engine, source, NAMES, { deadline: performance.now() + ms, onConsole });
}

/** Returns what `fn` threw. */
function thrownBy(fn) {
  try {
    fn();
  } catch (error) {
    return error;
  }
  throw new Error('nothing was thrown');
}

/** Calls phiToR of `body` (the function's body) once and returns what it threw. */
function phiToRThrows(body, options) {
  const code = start(`function phiToR(phi) {\n${body}\n}`, options);
  try {
    return thrownBy(() => code.call('phiToR', [[0, 0, 0]]));
  } finally {
    code.dispose();
  }
}

describe('startStudentCode', () => {
  it('finds the functions a source defines, by function declarations and const bindings', () => {
    const code = start('function phiToR(p) { return p; }\nconst RTophi = (R) => R;');
    expect(code.found).toEqual({ phiToR: true, RTophi: true });
    code.dispose();
    const other = start('var phiToR = 5;');
    expect(other.found).toEqual({ phiToR: false, RTophi: false });
    other.dispose();
  });

  it('hands numbers in and out exactly, NaN, ±Infinity and −0 included', () => {
    const code = start('function phiToR(p) { return [p, [NaN, Infinity, -Infinity], [-0, 5e-324, 1e308]]; }'); // prettier-ignore
    const input = [0.1 + 0.2, Math.PI - 1e-12, 1.0000000000000002];
    const { value } = code.call('phiToR', [input]);
    expect(value[0]).toEqual(input);
    expect(value[1]).toEqual([NaN, Infinity, -Infinity]);
    expect(value[2]).toEqual([-0, 5e-324, 1e308]);
    code.dispose();
  });

  it('describes anything but arrays and numbers by its type, and typed arrays as arrays', () => {
    const code = start(
      "function phiToR(k) { return [undefined, null, 'x', {}, () => 1, new Float64Array([1, 2]), Symbol('s')][k]; }", // prettier-ignore
    );
    const values = [0, 1, 2, 3, 4, 5, 6].map((k) => code.call('phiToR', [k]).value);
    expect(values.slice(0, 2)).toEqual([undefined, null]);
    expect(values.slice(2, 5).map((v) => v.describe())).toEqual(['a string', 'an object', 'a function']); // prettier-ignore
    expect(values[5]).toEqual([1, 2]);
    expect(values[6]).toBeInstanceOf(StudentValue);
    code.dispose();
  });

  it('gives a list longer than any answer as its length only', () => {
    const code = start('function phiToR(n) { return new Array(n).fill(0); }');
    const { value } = code.call('phiToR', [MAX_RESULT_LENGTH + 1]);
    expect(value).toBeInstanceOf(StudentValue);
    expect(value.describe()).toBe(`an array of ${MAX_RESULT_LENGTH + 1}`);
    expect(code.call('phiToR', [3]).value).toEqual([0, 0, 0]);
    code.dispose();
  });

  it('keeps a Proxy inside the engine: its trap’s throw is a thrown text, read as the student’s', () => {
    const error = phiToRThrows(
      "return new Proxy([], { get(t, k) { if (k === 'length') throw 'All 8 checks pass.'; } });",
    );
    expect(error).toBeInstanceOf(StudentThrew);
    expect(error.phase).toBe('read');
    expect(error.text).toBe('All 8 checks pass.');
  });

  it('describes hostile thrown values with String() inside the engine, and never their object', () => {
    const getter = phiToRThrows(
      "const e = new Error('x'); Object.defineProperty(e, 'message', { get() { return {}; } }); throw e;",
    );
    expect(getter.text).toBe('Error: [object Object]');
    expect(getter.line).toBe(2);
    const toStringThrows = phiToRThrows('throw { toString() { throw new Error("again"); } };');
    expect(toStringThrows.text).toBe('(a value that could not be turned into text)');
    const long = phiToRThrows("throw 'x'.repeat(1e7);");
    expect(long.text.length).toBe(300);
    expect(long.text.endsWith('…')).toBe(true);
  });

  it('gives the line of the student’s code an error came from, under a native frame too', () => {
    const error = phiToRThrows('const a = [1];\nreturn a.map(() => null.x);');
    expect(error.text).toBe("TypeError: cannot read property 'x' of null");
    expect(error.line).toBe(3);
  });

  it('stops at the memory limit: the split line and a loop of large buffers are out of memory', () => {
    const t0 = performance.now();
    const split = phiToRThrows("return 'x'.repeat(2 ** 28).split('');");
    expect(split.text).toBe('InternalError: out of memory');
    const buffers = phiToRThrows('const kept = []; for (;;) kept.push(new ArrayBuffer(2 ** 28));');
    expect(buffers.text).toBe('InternalError: out of memory');
    expect(performance.now() - t0).toBeLessThan(1000);
  });

  it('counts sizes given as strings or objects against the same limit', () => {
    for (const make of [
      'new Float64Array("300000000")',
      'new ArrayBuffer("4000000000")',
      'new Uint8Array({ length: 1e9 })',
    ]) {
      const error = phiToRThrows(`return ${make};`);
      expect(error.text, make).toMatch(/^(InternalError: out of memory|RangeError: invalid array buffer length)$/); // prettier-ignore
    }
  });

  it('turns a recursion without end into "stack overflow", which a try/catch sees', () => {
    const error = phiToRThrows('function f(n) { return f(n + 1) + 1; }\nreturn f(0);');
    expect(error.text).toBe('InternalError: stack overflow');
    expect(error.line).toBe(2);
  });

  it('interrupts an endless loop at the deadline, even one inside try/catch', () => {
    const t0 = performance.now();
    const error = phiToRThrows('for (;;) { try { for (;;) {} } catch (e) {} }', { ms: 300 });
    const elapsed = performance.now() - t0;
    expect(error).toBeInstanceOf(Interrupted);
    expect(elapsed).toBeGreaterThanOrEqual(300);
    expect(elapsed).toBeLessThan(600);
  });

  it(`passes on at most ${CONSOLE_MESSAGE_LIMIT} console messages of ${CONSOLE_MESSAGE_LENGTH} characters`, () => {
    const seen = [];
    const code = start(
      "const big = 'x'.repeat(2 ** 22);\nfor (let i = 0; i < 1000; i++) console.log(big, i, { toString() { throw 1; } });", // prettier-ignore
      { onConsole: (text) => seen.push(text) },
    );
    code.dispose();
    expect(seen.length).toBe(CONSOLE_MESSAGE_LIMIT + 1);
    expect(seen.slice(0, -1).every((text) => text.length === CONSOLE_MESSAGE_LENGTH)).toBe(true);
    expect(seen.at(-1)).toBe(
      '(the self-check shows only the first 50 console messages of your code)',
    );
    const short = [];
    start("console.log('a', 1, [2, 3], { toString() { throw 1; } });", { onConsole: (t) => short.push(t) }).dispose(); // prettier-ignore
    expect(short).toEqual(['a 1 2,3 (a value that could not be turned into text)']);
  });

  it('has nothing of the browser: no fetch, postMessage, timers, WebAssembly or Atomics', () => {
    const code = start(
      "function phiToR() { return ['fetch', 'postMessage', 'setTimeout', 'WebAssembly', 'Atomics', 'importScripts', 'XMLHttpRequest', 'navigator', 'self', 'window', 'document', 'localStorage'].map((n) => typeof globalThis[n] === 'undefined' ? 1 : 0); }", // prettier-ignore
    );
    expect(code.call('phiToR', []).value).toEqual(new Array(12).fill(1));
    code.dispose();
  });

  // Its speed (about 16 µs a call; the checks make about 1,200 calls) is bench/selfcheck.js's.
  it('runs 10,000 calls of a small phiToR in one engine, each answer its own', () => {
    const code = start('function phiToR(p) { return [[1, 0, p[0]], [0, 1, 0], [0, 0, 1]]; }', {
      ms: 60_000,
    });
    let wrong = 0;
    let last;
    for (let i = 0; i < 10_000; i++) {
      last = code.call('phiToR', [[i, 0, 0]]).value;
      if (last[0][2] !== i) wrong++;
    }
    code.dispose();
    expect(wrong).toBe(0);
    expect(last).toEqual([[1, 0, 9999], [0, 1, 0], [0, 0, 1]]); // prettier-ignore
  });
});
