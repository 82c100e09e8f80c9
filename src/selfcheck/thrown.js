/**
 * What the engine (engine.js) reports of a student's code as host values: a value thrown by
 * their code, described inside the engine as text, and the end of the time limit. Both are
 * plain data made by the page's code; nothing of the student's code comes with them.
 */

/** The file name the student's code is evaluated under, as it appears in the engine's stacks. */
export const STUDENT_FILE = 'student.js';

/**
 * Something the student's code threw: `text` is `String(value)` computed inside the engine
 * (cut to a few hundred characters), `line` the line of their code it came from (or null), and
 * `phase` when: 'parse' (the code does not parse), 'define' (running it, before any call),
 * 'call' (a call of one of their functions) or 'read' (reading the value a call returned).
 */
export class StudentThrew extends Error {
  /**
   * @param {string} text
   * @param {{ line?: number | null, phase?: string }} [where]
   */
  constructor(text, { line = null, phase = 'call' } = {}) {
    super(text);
    this.text = text;
    this.line = line;
    this.phase = phase;
  }
}
Object.defineProperty(StudentThrew.prototype, 'name', { value: 'StudentThrew' });

/** A student's value that is not plain data, as the engine described it: its type (and length). */
export class StudentValue {
  /**
   * @param {string} type
   * @param {number} [length]
   */
  constructor(type, length) {
    this.type = type;
    this.length = length;
  }

  /** Returns "a string", "a function", "an array of 100000", "more values than an answer has". */
  describe() {
    if (this.type === 'array') return `an array of ${this.length ?? 'unknown length'}`;
    if (this.type === 'huge') return 'more values than any answer has';
    return /^[aeiou]/.test(this.type) ? `an ${this.type}` : `a ${this.type}`;
  }
}

/**
 * The engine stopped the student's code: `reason` 'stalled' when one trip into it (a call, or
 * the code's definition) used up its work budget without returning (STUDENT_CALL_BUDGET),
 * 'cap' at the run's outer time cap. `fn` names the student's function that was running
 * (undefined while the code was being defined), `call` its 1-based count among that
 * function's calls, `args` its arguments, as the page gave them (or `frames`, the count of
 * frames given to a subdivide's pass made inside the engine, engine.js's times).
 */
export class Interrupted extends Error {
  /**
   * @param {'stalled' | 'cap'} [reason]
   * @param {{ fn?: string, call?: number, args?: unknown[], frames?: number }} [running]
   */
  constructor(reason = 'stalled', { fn, call, args, frames } = {}) {
    super(reason === 'cap' ? 'stopped at the time cap' : 'stopped: no call returned');
    this.reason = reason;
    this.fn = fn;
    this.call = call;
    this.args = args;
    this.frames = frames;
  }
}
Object.defineProperty(Interrupted.prototype, 'name', { value: 'Interrupted' });

/**
 * Returns the line of the student's source an engine stack points to (1-based): the first
 * frame in their file, "at phiToR (student.js:3:20)", or null.
 * @param {unknown} stack
 */
export function sourceLineOf(stack) {
  const match = new RegExp(`${STUDENT_FILE.replace('.', '\\.')}:(\\d+)`).exec(String(stack ?? ''));
  return match ? Number(match[1]) : null;
}

/**
 * Returns the kind of a thrown value's text: 'memory' (the engine's memory limit, or a size no
 * buffer, array or string may have), 'recursion' (its stack limit) or 'threw'.
 * @param {string} text
 */
export function kindOfThrown(text) {
  if (
    /^(InternalError: out of memory|RangeError: invalid (array buffer|array|string) length)/i.test(
      text,
    )
  ) {
    return 'memory';
  }
  if (/^(InternalError: stack overflow|RangeError: Maximum call stack size exceeded)/.test(text)) {
    return 'recursion';
  }
  return 'threw';
}

/**
 * Names of the browser that a student may reach for, which the engine does not have: a
 * ReferenceError for one of them gets a sentence saying why.
 */
const BROWSER_NAMES = new Set(['document', 'window', 'self', 'localStorage', 'sessionStorage', 'alert', 'fetch', 'XMLHttpRequest', 'WebSocket', 'EventSource', 'importScripts', 'Worker', 'SharedWorker', 'BroadcastChannel', 'indexedDB', 'caches', 'navigator', 'FontFace', 'postMessage', 'setTimeout', 'setInterval', 'Atomics', 'WebAssembly', 'performance']); // prettier-ignore

/**
 * Returns a sentence to add to a thrown text that names a browser global the engine lacks
 * ("ReferenceError: 'fetch' is not defined"), or ''.
 * @param {string} text
 */
export function browserNote(text) {
  const name = /^ReferenceError: '?([\w$]+)'? is not defined/.exec(text)?.[1];
  if (!name || !BROWSER_NAMES.has(name)) return '';
  return (
    ` Your code runs in a JavaScript engine of its own, apart from the page: it has the ` +
    `language (Math, arrays, JSON, console.log) but no ${name}, no page, no network, no storage and no timers.`
  );
}
