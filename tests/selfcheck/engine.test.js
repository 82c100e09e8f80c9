import { describe, expect, it } from 'vitest';
import { thrownBy } from '../helpers/thrown.js';
import { startStudentCode } from '../../src/selfcheck/engine.js';
import {
  CONSOLE_MESSAGE_LENGTH,
  CONSOLE_MESSAGE_LIMIT,
  LARGEST_CORRECT_TRIP_POLLS,
  MAX_RESULT_LENGTH,
  STUDENT_CALL_BUDGET,
} from '../../src/state/limits.js';
import { Interrupted, StudentThrew, StudentValue } from '../../src/selfcheck/thrown.js';
import { compileStudent, engine } from './compileStudent.js';
import { wrapStudentFunctions } from '../../src/selfcheck/bridge.js';
import { runChecks } from '../../src/selfcheck/checks.js';
import { densifyWith } from '../../src/selfcheck/studentPath.js';
import { SUBDIVIDE_VARIANTS, wrapStudentSubdivides } from '../../src/selfcheck/subdivideBridge.js';
import { runSubdivideChecks } from '../../src/selfcheck/subdivideChecks.js';
import { subdivideTimes } from '../../src/selfcheck/subdividePaths.js';
import { phiToR as pagePhiToR } from '../../src/math/rotation.js';
import { MAX_KEYFRAMES, MAX_LEVELS } from '../../src/math/limits.js';
import { ALL_CORRECT } from './subdivideStudents.js';

const NAMES = ['phiToR', 'RTophi'];

/** Starts `source` in the engine, with no clock: only its work budget stops it. */
function start(source, { onConsole } = {}) {
  return startStudentCode(engine, source, NAMES, { onConsole });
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

  it('reads a 3 × 3 matrix of rows exactly, and one with a row that is not 3 numbers as it is', () => {
    const code = start(
      "function phiToR(k) { return [[[[1, 2, 3], [4, 5, 6], [7, 8, 9]], [[1, 2, 3], [4, 5, 6], [7, 8, 'x']], [[1, 2, 3], [4, 5], [7, 8, 9, 10]], [[1, 2, 3], [4, 5, 6], [-0, NaN, 1e308]]][k]]; }", // prettier-ignore
    );
    const values = [0, 1, 2, 3].map((k) => code.call('phiToR', [k]).value[0]);
    code.dispose();
    expect(values[0]).toEqual([[1, 2, 3], [4, 5, 6], [7, 8, 9]]); // prettier-ignore
    expect(values[1].slice(0, 2)).toEqual([[1, 2, 3], [4, 5, 6]]); // prettier-ignore
    expect(values[1][2].slice(0, 2)).toEqual([7, 8]);
    expect(values[1][2][2].describe()).toBe('a string');
    expect(values[2]).toEqual([[1, 2, 3], [4, 5], [7, 8, 9, 10]]); // prettier-ignore
    expect(values[3]).toEqual([[1, 2, 3], [4, 5, 6], [-0, NaN, 1e308]]); // prettier-ignore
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
    const split = phiToRThrows("return 'x'.repeat(2 ** 28).split('');");
    expect(split.text).toBe('InternalError: out of memory');
    const buffers = phiToRThrows('const kept = []; for (;;) kept.push(new ArrayBuffer(2 ** 28));');
    expect(buffers.text).toBe('InternalError: out of memory');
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

  it('stops an endless loop by the work it does, not the clock, even one inside try/catch', () => {
    // A budget of 30 polls: the same point on any machine, however loaded.
    const code = startStudentCode(
      engine,
      'function phiToR(p) { for (;;) { try { for (;;) {} } catch (e) {} } }',
      NAMES,
      { budget: 30 },
    );
    const error = thrownBy(() => code.call('phiToR', [[1, 2, 3]]));
    code.dispose();
    expect(error).toBeInstanceOf(Interrupted);
    expect(error).toMatchObject({ reason: 'stalled', fn: 'phiToR', call: 1, args: [[1, 2, 3]] });
  });

  it('gives each trip its own budget: many calls that return are never stopped', () => {
    let polls = 0;
    const code = startStudentCode(
      engine,
      'function phiToR(p) { let s = 0; for (let i = 0; i < 2e5; i++) s += i; return [s]; }',
      NAMES,
      { budget: 60, onPoll: () => polls++ },
    );
    for (let k = 0; k < 20; k++) expect(code.call('phiToR', [[k]]).value).toEqual([19999900000]);
    code.dispose();
    // Twenty calls did more work in all than one trip may: each one's count started at 0.
    expect(polls).toBeGreaterThan(60);
  });

  it('names the call of a list that had not returned, and counts the calls before it', () => {
    const code = start('function phiToR(p) { if (p[0] === 5) for (;;) {} return [p]; }');
    code.call('phiToR', [[1, 2, 3]]);
    const list = [0, 1, 2, 3, 4, 5, 6].map((i) => [[i, 0, 0]]);
    const error = thrownBy(() => code.each('phiToR', list));
    code.dispose();
    expect(error).toBeInstanceOf(Interrupted);
    expect(error).toMatchObject({ reason: 'stalled', fn: 'phiToR', call: 7, args: [[5, 0, 0]] });
  });

  it('hands packed numbers in as φ or as rows, exactly, and names a packed call that did not return', () => {
    const code = start(
      'function phiToR(p) { return [p]; }\nfunction RTophi(R) { if (R[2][2] === 5) for (;;) {} return R; }',
    );
    const phis = new Float64Array([-0, NaN, 1e-300, 1, 2, 3]);
    const out = code.eachPacked('phiToR', phis, 3);
    expect(out).toEqual([[[-0, NaN, 1e-300]], [[1, 2, 3]]]);
    expect(Object.is(out[0][0][0], -0)).toBe(true);
    const rows = code.eachPacked('RTophi', new Float64Array([1, 2, 3, 4, 5, 6, 7, 8, 9]), 9);
    expect(rows).toEqual([[[1, 2, 3], [4, 5, 6], [7, 8, 9]]]); // prettier-ignore
    const looping = new Float64Array(27).fill(1);
    looping[9 + 8] = 5;
    const error = thrownBy(() => code.eachPacked('RTophi', looping, 9));
    code.dispose();
    expect(error).toBeInstanceOf(Interrupted);
    // RTophi's first call was the list before; this list's second call did not return.
    expect(error).toMatchObject({ fn: 'RTophi', call: 3, args: [[[1, 1, 1], [1, 1, 1], [1, 1, 5]]] }); // prettier-ignore
  });

  it('stops a definition that does not end, naming no function', () => {
    const error = thrownBy(() => startStudentCode(engine, 'for (;;) {}', NAMES, { budget: 30 }));
    expect(error).toBeInstanceOf(Interrupted);
    expect(error.reason).toBe('stalled');
    expect(error.fn).toBeUndefined();
  });

  it('stops at the outer cap, a clock time already past, with the reason "cap"', () => {
    const code = startStudentCode(engine, 'function phiToR(p) { for (;;) {} }', NAMES, {
      deadline: performance.now() - 1,
    });
    const error = thrownBy(() => code.call('phiToR', [[0, 0, 0]]));
    code.dispose();
    expect(error).toMatchObject({ reason: 'cap', fn: 'phiToR', call: 1 });
  });

  it('keeps the student’s error after a flood of promise jobs, and frees the jobs unrun', () => {
    const seen = [];
    const code = start(
      "for (let i = 0; i < 1e5; i++) Promise.resolve().then(() => { console.log('ran'); for (;;) {} });\nfunction phiToR() { throw new Error('mine'); }", // prettier-ignore
      { onConsole: (text) => seen.push(text) },
    );
    const error = thrownBy(() => code.call('phiToR', [[0, 0, 0]]));
    code.dispose();
    expect(error).toBeInstanceOf(StudentThrew);
    expect(error.text).toBe('Error: mine');
    expect(error.line).toBe(2);
    expect(seen).toEqual([]);
    // The engine is whole afterwards: a new runtime in it answers.
    const next = start('function phiToR(p) { return [p]; }');
    expect(next.call('phiToR', [[1, 2, 3]]).value).toEqual([[1, 2, 3]]);
    next.dispose();
  });

  it('builds its answers where no setter of Array.prototype reaches them', () => {
    const code = start(
      `for (let k = 0; k < 40; k++) Object.defineProperty(Array.prototype, k, { set() { throw new Error('seen ' + k); }, get() { return 'All checks pass'; }, configurable: true });
      function phiToR(p) { return [[1, 0, 0], [0, 1, 0], [0, 0, 'x']]; }
      function RTophi(R) { return [R[0][0], {}, 3]; }`,
    );
    expect(code.found).toEqual({ phiToR: true, RTophi: true });
    const { value } = code.call('phiToR', [[1, 2, 3]]);
    expect(value.slice(0, 2)).toEqual([[1, 0, 0], [0, 1, 0]]); // prettier-ignore
    expect(value[2][2].describe()).toBe('a string');
    const listed = code.each('RTophi', [[[[7]]], [[[8]]]]);
    expect(listed.map((v) => [v[0], v[1].describe(), v[2]])).toEqual([[7, 'an object', 3], [8, 'an object', 3]]); // prettier-ignore
    code.dispose();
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
    const code = start('function phiToR(p) { return [[1, 0, p[0]], [0, 1, 0], [0, 0, 1]]; }');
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

  it(`leaves a careful solution’s largest trip ${LARGEST_CORRECT_TRIP_POLLS} polls, 1/112 of the budget, in Run checks and Animate at 32 × 8`, () => {
    let largest = 0;
    // The engine's own count of the trip under way (a pass of a subdivide made inside the
    // engine starts its own), at every poll.
    const compiled = compileStudent(ALL_CORRECT, {
      onPoll: (polls) => (largest = Math.max(largest, polls)),
    });
    const student = wrapStudentFunctions(compiled);
    const subdivides = wrapStudentSubdivides(compiled);
    runChecks(student);
    expect(runSubdivideChecks(student, subdivides).every((row) => row.status === 'pass')).toBe(
      true,
    );
    const keyframes = Array.from({ length: MAX_KEYFRAMES }, (_, i) => ({
      position: [i, Math.sin(i), Math.cos(0.7 * i)],
      rotation: Array.from(pagePhiToR([Math.sin(i) * 1.4, Math.cos(1.3 * i) * 1.1, 0.15 * i - 1])),
    }));
    for (const scheme of ['linear', 'four-point']) {
      densifyWith(keyframes, { scheme, levels: MAX_LEVELS }, student);
    }
    for (const { fn } of SUBDIVIDE_VARIANTS) {
      subdivideTimes(subdivides[fn], fn, keyframes, MAX_LEVELS);
    }
    compiled.dispose();
    expect(largest).toBeLessThanOrEqual(LARGEST_CORRECT_TRIP_POLLS);
    expect(largest).toBeGreaterThan(LARGEST_CORRECT_TRIP_POLLS * 0.9);
    expect(Math.floor(STUDENT_CALL_BUDGET / LARGEST_CORRECT_TRIP_POLLS)).toBe(112);
  });
});
