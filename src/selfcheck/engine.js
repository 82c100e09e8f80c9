/**
 * The engine a student's code runs in: QuickJS compiled to WebAssembly (quickjs-emscripten),
 * inside the self-check worker. Nothing of the browser exists in it by construction (no fetch,
 * storage, postMessage, timers, module loader), its memory has a limit of its own
 * (STUDENT_MEMORY_LIMIT) inside a WebAssembly memory of bounded size (STUDENT_ENGINE_MEMORY),
 * its stack too (STUDENT_STACK_SIZE), and an
 * interrupt handler stops a call that does not return. A builtin asked for an impossible size fails
 * there with "out of memory", where in the worker's own V8 it could abort the whole renderer.
 *
 * Every value of the student's code is read only inside the engine: a small wrapper (PRELUDE,
 * evaluated before their code) calls their function and writes its result as a shape (a short
 * text: arrays, lengths, types) and its numbers (a Float64Array, copied out: printing tens of
 * thousands of numbers as text is slow in the engine), and describes a thrown value with
 * String() under
 * its own try/catch. The page's side receives only that text, bounded in length, and those
 * numbers, and rebuilds plain arrays and numbers, NaN and ±Infinity kept, anything else a
 * StudentValue naming its type. A Proxy, a
 * getter or a thrown object with a hostile toString runs inside the engine, under its limits.
 * A trip into the engine that does too much work without returning (an endless loop) is
 * stopped by a count of the engine's interrupt polls, not by the clock (STUDENT_CALL_BUDGET).
 */
/**
 * @typedef {import('quickjs-emscripten-core').QuickJSHandle} QuickJSHandle
 * @typedef {{ text: string, stack: string }} Described what their code threw (PRELUDE's describe)
 * @typedef {{ at?: number, threw?: Described, unreadable?: Described, value: string,
 *   count: number }} ListAnswer the wrapper's answer to a list of calls (PRELUDE's each)
 */
import { newQuickJSWASMModuleFromVariant, newVariant } from 'quickjs-emscripten-core';
import releaseSync from '@jitl/quickjs-wasmfile-release-sync';
import {
  CONSOLE_MESSAGE_LENGTH,
  CONSOLE_MESSAGE_LIMIT,
  MAX_RESULT_LENGTH,
  MAX_RESULT_VALUES,
  STUDENT_CALL_BUDGET,
  STUDENT_ENGINE_MEMORY,
  STUDENT_MEMORY_LIMIT,
  STUDENT_STACK_SIZE,
} from '../state/limits.js';
import { Interrupted, sourceLineOf, STUDENT_FILE, StudentThrew, StudentValue } from './thrown.js';

/** Longest text of a thrown value kept, in characters. */
export const MAX_THROWN_TEXT = 300;

/** Longest stack of a thrown value kept (its first frames name the line), in characters. */
const MAX_STACK_TEXT = 2000;

/** Longest text taken from the engine: a shape of up to MAX_RESULT_VALUES entries, twice. */
const MAX_ANSWER_TEXT = 16 * MAX_RESULT_VALUES;

/**
 * Runs in the engine before the student's code, taking the console's host function `send`
 * and `next`, which starts a new work budget (a pass of times).
 * It captures every builtin it uses first, so that what the student's code changes later
 * (JSON, Array.prototype, String.prototype…) cannot change how it reads their values. Returns
 * [call, adopt, describe, takeNumbers, each, where]: call(i, argsJson, watch) calls the
 * student's function i and returns '{"value": …}' (with '"args": …' when `watch` and the call
 * changed its arguments), '{"threw": …}' or '{"unreadable": …}'; each(i, argsJson) makes one
 * call for every argument list; adopt(list) keeps the student's functions; describe(e) is
 * '{"text", "stack"}' of a thrown value; where() the place in its list of each's last call.
 */
const PRELUDE = `(function (send, next) {
  'use strict';
  var parse = JSON.parse, stringify = JSON.stringify, toText = String, apply = Reflect.apply;
  var isArray = Array.isArray, isView = ArrayBuffer.isView, slice = String.prototype.slice;
  var repeat = String.prototype.repeat, join = Array.prototype.join;
  var setPrototypeOf = Object.setPrototypeOf, F64 = Float64Array, Buffer = ArrayBuffer;
  var ArrayProto = Array.prototype;
  // The lists this wrapper writes into have no prototype: a setter their code puts on
  // Array.prototype (at [2], say) would otherwise see, or change, every write of an index.
  function list(a) { setPrototypeOf(a, null); return a; }
  var MAX_LENGTH = ${MAX_RESULT_LENGTH}, MAX_VALUES = ${MAX_RESULT_VALUES}, MAX_DEPTH = 4;
  var functions = list([]), values = 0, logged = 0, nums = new F64(4096), room = 4096, count = 0;
  var at = 0;
  var numbers = new Buffer(0);
  function clip(s, n) { return s.length > n ? apply(slice, s, [0, n - 1]) + '\u2026' : s; }
  var SHORT = ['#0;', '#1;', '#2;', '#3;', '#4;', '#5;', '#6;', '#7;', '#8;', '#9;'];
  var MATRIX = '[#3;#3;#3;]';
  function put(x) {
    if (++count > MAX_VALUES) return;
    if (count > room) {
      var bigger = new F64(room * 2);
      for (var i = 0; i < room; i++) bigger[i] = nums[i];
      nums = bigger;
      room *= 2;
    }
    nums[count - 1] = x;
  }
  function encode(v, depth, fields) {
    if (typeof v === 'number') { put(v); return 'n'; }
    if (v === null) return 'z';
    if (v === undefined) return 'u';
    if (++values > MAX_VALUES) return 'z';
    if (isArray(v) || (isView(v) && typeof v.length === 'number')) {
      var n = v.length;
      if (typeof n !== 'number' || n > MAX_LENGTH || depth >= MAX_DEPTH) {
        return 'L' + (typeof n === 'number' && n >= 0 && n <= 9007199254740991 ? '' + n : '') + ';';
      }
      // Parts joined once: the engine copies a string at every +=, quadratic in a long list.
      // A short list of numbers inside (a position, a row of R) is written here, without a
      // call of encode: the engine's calls cost more than the numbers.
      var parts = null, piece;
      for (var i = 0; i < n; i++) {
        var x = v[i];
        if (typeof x === 'number') {
          put(x);
          if (parts) parts[parts.length] = 'n';
          continue;
        }
        piece = null;
        if (isArray(x) && depth + 1 < MAX_DEPTH) {
          var m = x.length, j = 0, from = count;
          if (typeof m === 'number' && m < SHORT.length) {
            for (; j < m; j++) {
              var y = x[j];
              if (typeof y !== 'number') break;
              put(y);
            }
            if (j === m) {
              ++values;
              piece = SHORT[m];
            } else count = from;
          }
          // A 3 × 3 matrix of rows (a rotation of a subdivide's answer), in one call.
          if (piece === null && j === 0 && m === 3 && depth + 2 < MAX_DEPTH && matrix(x)) {
            piece = MATRIX;
          }
        }
        if (!parts) parts = list(['[', apply(repeat, 'n', [i])]);
        parts[parts.length] = piece === null ? encode(x, depth + 1, false) : piece;
      }
      if (!parts) return '#' + n + ';';
      parts[parts.length] = ']';
      return apply(join, parts, ['']);
    }
    if (fields && typeof v === 'object') {
      return '<' + encode(v.positions, depth + 1, false) + encode(v.rotations, depth + 1, false) + '>';
    }
    var t = typeof v;
    return t === 'string' ? 'S' : t === 'boolean' ? 'B' : t === 'function' ? 'F' : t === 'symbol' ? 'Y' : t === 'bigint' ? 'I' : 'O';
  }
  /** Writes x when it is 3 rows of 3 numbers (a rotation) and returns true; else writes nothing. */
  function matrix(x) {
    var from = count, rows = 0;
    for (; rows < 3; rows++) {
      var row = x[rows];
      if (!isArray(row) || row.length !== 3) break;
      var a = row[0], b = row[1], c = row[2];
      if (typeof a !== 'number' || typeof b !== 'number' || typeof c !== 'number') break;
      put(a); put(b); put(c);
    }
    if (rows === 3) {
      values += 4;
      return true;
    }
    count = from;
    return false;
  }
  function encodeAll(v, fields) {
    values = 0;
    var s = encode(v, 0, fields);
    return values > MAX_VALUES || count > MAX_VALUES ? 'H' : s;
  }
  /** True when the student's arguments a still hold the values given, b (arrays of numbers). */
  function same(a, b) {
    if (!isArray(a) || a.length !== b.length) return false;
    for (var i = 0; i < b.length; i++) {
      var x = b[i];
      if (typeof x === 'number' ? a[i] !== x : !same(a[i], x)) return false;
    }
    return true;
  }
  /** Moves the numbers written so far into an ArrayBuffer of their own, for takeNumbers. */
  function keepNumbers() {
    var n = count > MAX_VALUES ? 0 : count;
    numbers = new Buffer(8 * n);
    var view = new F64(numbers);
    for (var i = 0; i < n; i++) view[i] = nums[i];
    return n;
  }
  function describe(e) {
    var text = '(a value that could not be turned into text)', stack = '';
    try { text = clip(toText(e), ${MAX_THROWN_TEXT}); } catch (x) {}
    try {
      if ((typeof e === 'object' && e !== null) || typeof e === 'function') {
        var s = e.stack;
        if (typeof s === 'string') stack = clip(s, ${MAX_STACK_TEXT});
      }
    } catch (x) {}
    return '{"text":' + stringify(text) + ',"stack":' + stringify(stack) + '}';
  }
  function call(i, argsJson, watch, frames) {
    var args = parse(argsJson), given = watch ? parse(argsJson) : null, result, out, after = '';
    try { result = apply(functions[i], undefined, args); }
    catch (e) { return '{"threw":' + describe(e) + '}'; }
    count = 0;
    try {
      out = encodeAll(result, frames);
      if (watch && !same(args, given)) after = encodeAll(args, false);
    } catch (e) { return '{"unreadable":' + describe(e) + '}'; }
    var n = keepNumbers();
    return '{"value":"' + out + '","count":' + n + (after ? ',"args":"' + after + '"' : '') + '}';
  }
  function takeNumbers() { return numbers; }
  function each(i, argsJson) {
    var calls = parse(argsJson);
    return eachOf(i, calls.length, function (k) { return calls[k]; });
  }
  /**
   * each() of numbers packed in an ArrayBuffer, \`width\` a call: 3 (phiToR's φ) or 9 (RTophi's
   * R, rows one after the other), with no JSON to parse.
   */
  function eachPacked(i, buffer, width) {
    var input = new F64(buffer);
    return eachOf(i, (input.length / width) | 0, function (k) {
      var q = k * width;
      if (width === 3) return [[input[q], input[q + 1], input[q + 2]]];
      return [[[input[q], input[q + 1], input[q + 2]], [input[q + 3], input[q + 4], input[q + 5]], [input[q + 6], input[q + 7], input[q + 8]]]];
    });
  }
  function eachOf(i, calls, argsAt) {
    var shapes = list([]), result;
    count = 0;
    for (var k = 0; k < calls; k++) {
      at = k;
      try { result = apply(functions[i], undefined, argsAt(k)); }
      catch (e) { return '{"threw":' + describe(e) + ',"at":' + k + '}'; }
      // phiToR's answers, rotations, are written without the encoder's calls.
      values = 0;
      try { shapes[k] = isArray(result) && result.length === 3 && matrix(result) ? MATRIX : encodeAll(result, false); }
      catch (e) { return '{"unreadable":' + describe(e) + ',"at":' + k + '}'; }
    }
    var n = keepNumbers();
    return '{"value":"' + (count > MAX_VALUES ? 'H' : apply(join, shapes, [''])) + '","count":' + n + '}';
  }
  function adopt(found) {
    var flags = '[';
    for (var i = 0; i < found.length; i++) {
      functions[i] = found[i];
      flags += (i ? ',' : '') + (typeof found[i] === 'function');
    }
    return flags + ']';
  }
  /** The shape of m frames of a subdivide's answer, as encode writes it. */
  function frameShape(m) {
    return '<[' + apply(repeat, '#3;', [m]) + '][' + apply(repeat, MATRIX, [m]) + ']>';
  }
  /** True when the first 12 m numbers written (m frames) are all finite. */
  function finite(m) {
    for (var q = 0; q < 12 * m; q++) {
      var x = nums[q];
      if (x !== x || x === 1 / 0 || x === -1 / 0) return false;
    }
    return true;
  }
  /** Fresh arrays of the m frames just written, as the page would hand them: [positions, rotations]. */
  function rebuild(m) {
    var P = list([]), Q = list([]), q = 0, k;
    for (k = 0; k < m; k++, q += 3) P[k] = [nums[q], nums[q + 1], nums[q + 2]];
    for (k = 0; k < m; k++, q += 9) {
      Q[k] = [[nums[q], nums[q + 1], nums[q + 2]], [nums[q + 3], nums[q + 4], nums[q + 5]], [nums[q + 6], nums[q + 7], nums[q + 8]]];
    }
    setPrototypeOf(P, ArrayProto);
    setPrototypeOf(Q, ArrayProto);
    return [P, Q];
  }
  /**
   * Applies the student's subdivide function i, levels times, to the frames of argsJson, each
   * pass given fresh arrays of the last one's answer, and returns the answer of the last pass,
   * or of the first whose answer is not 2m - 1 frames of finite numbers (the page reads that
   * one as it reads any call), with "at", the pass (from 0).
   */
  function times(i, argsJson, levels) {
    var args = parse(argsJson), m = args[0].length, out = '', level = 0;
    for (;; level++) {
      at = level;
      // Each pass has the work budget of a call of its own.
      if (level > 0) next();
      var result;
      try { result = apply(functions[i], undefined, args); }
      catch (e) { return '{"threw":' + describe(e) + ',"at":' + level + '}'; }
      count = 0;
      try { out = encodeAll(result, true); }
      catch (e) { return '{"unreadable":' + describe(e) + ',"at":' + level + '}'; }
      m = 2 * m - 1;
      if (level + 1 >= levels || out !== frameShape(m) || !finite(m)) break;
      args = rebuild(m);
    }
    var n = keepNumbers();
    return '{"value":"' + out + '","count":' + n + ',"at":' + level + '}';
  }
  /** The place in its list of the call each() was making (read after an interrupt). */
  function where() { return at; }
  function log() {
    if (logged > ${CONSOLE_MESSAGE_LIMIT}) return;
    if (++logged > ${CONSOLE_MESSAGE_LIMIT}) {
      send('(the self-check shows only the first ${CONSOLE_MESSAGE_LIMIT} console messages of your code)');
      return;
    }
    var line = '';
    for (var k = 0; k < arguments.length && line.length < ${CONSOLE_MESSAGE_LENGTH}; k++) {
      var part;
      try { part = toText(arguments[k]); } catch (x) { part = '(a value that could not be turned into text)'; }
      line += (k ? ' ' : '') + clip(part, ${CONSOLE_MESSAGE_LENGTH} - line.length);
    }
    send(clip(line, ${CONSOLE_MESSAGE_LENGTH}));
  }
  globalThis.console = { log: log, info: log, warn: log, error: log, debug: log, table: log, dir: log, trace: log };
  return [call, adopt, describe, takeNumbers, each, where, times, eachPacked];
})`;

/** The file name of the page's own code in the engine (the prelude and the lookup). */
const OWN_FILE = 'self-check.js';

/** WebAssembly pages of 64 KiB. */
const PAGE = 65536;

/**
 * Loads the engine's WebAssembly module, in a memory of at most STUDENT_ENGINE_MEMORY:
 * `wasmModule`, a compiled WebAssembly.Module (the worker's, compileEngine), or else the file
 * at `wasmLocation` (the URL Vite gives the worker); Node finds it beside the package.
 * Resolves to the QuickJS module, with `wasmMemory`, its WebAssembly memory.
 * @param {{ wasmLocation?: string, wasmModule?: WebAssembly.Module }} [where]
 */
export function loadEngine({ wasmLocation, wasmModule } = {}) {
  const wasmMemory = new WebAssembly.Memory({
    initial: (16 * 2 ** 20) / PAGE, // the module's own initial size, 16 MB
    maximum: STUDENT_ENGINE_MEMORY / PAGE,
  });
  /** @type {{ wasmMemory: WebAssembly.Memory, wasmModule?: WebAssembly.Module, wasmBinary?: () => Promise<ArrayBuffer> }} */
  const options = { wasmMemory };
  // Its bytes, fetched here: the module's own streaming loader logs two warnings on every run
  // when a course site serves the file with another type than application/wasm.
  if (wasmModule) options.wasmModule = wasmModule;
  else if (wasmLocation) options.wasmBinary = () => fetch(wasmLocation).then((r) => r.arrayBuffer()); // prettier-ignore
  return newQuickJSWASMModuleFromVariant(newVariant(releaseSync, options)).then((engine) =>
    // Its memory, whose size a worker reads before keeping the engine for another run.
    Object.assign(engine, { wasmMemory }),
  );
}

/**
 * Compiles the engine's .wasm file at `wasmLocation` into a WebAssembly.Module. Fetched as
 * bytes: the streaming compiler refuses (and the module's own loader then logs warnings) when
 * a course site serves the file with another type than application/wasm.
 * @param {string | URL} wasmLocation
 */
export async function compileEngine(wasmLocation) {
  const response = await fetch(wasmLocation);
  if (!response.ok) throw new Error(`${wasmLocation} answered ${response.status}`);
  return WebAssembly.compile(await response.arrayBuffer());
}

/** The types the engine's shapes name by one letter. */
const TYPES = { S: 'string', B: 'boolean', F: 'function', Y: 'symbol', I: 'bigint', O: 'object' };

/**
 * Returns a reader of the engine's shapes (PRELUDE's encode) over `numbers`, the values they
 * take in order: 'n' a number, '#k;' k numbers, '[…]' an array, '<positions rotations>' a
 * subdivide's result, 'z' null, 'u' undefined, 'Lk;' a list too long to copy, 'H' more values
 * than an answer has, a capital letter another type. Each call of the reader reads one value.
 * @param {string} shape
 * @param {Float64Array} numbers
 */
function shapeReader(shape, numbers) {
  let i = 0;
  let k = 0;
  /**
   * @param {string} end
   */
  const upTo = (end) => {
    const stop = shape.indexOf(end, i);
    if (stop < 0) throw new Error('the engine gave a broken shape');
    const text = shape.slice(i, stop);
    i = stop + 1;
    return text;
  };
  /** @type {() => unknown} */
  const read = () => {
    if (i >= shape.length) throw new Error('the engine gave a broken shape');
    const c = shape[i++];
    if (c === 'n') return numbers[k++];
    if (c === '#') {
      const n = Number(upTo(';'));
      const list = n === 3 ? [numbers[k], numbers[k + 1], numbers[k + 2]] : Array.from(numbers.subarray(k, k + n)); // prettier-ignore
      k += n;
      return list;
    }
    if (c === '[') {
      /** @type {unknown[]} */
      const list = [];
      while (shape[i] !== ']') list.push(read());
      i++;
      return list;
    }
    if (c === '<') {
      const frames = { positions: read(), rotations: read() };
      i++;
      return frames;
    }
    if (c === 'z') return null;
    if (c === 'u') return undefined;
    if (c === 'L') {
      const length = upTo(';');
      return new StudentValue('array', length === '' ? undefined : Number(length));
    }
    if (c === 'H') return new StudentValue('huge');
    return new StudentValue(/** @type {Record<string, string>} */ (TYPES)[c] ?? 'object');
  };
  return read;
}

/**
 * Returns the StudentThrew of a '{"text", "stack"}' description. A SyntaxError while the code
 * is defined with no frame of running code ("at <eval>") in its stack is the parser's.
 * @param {Described} description
 * @param {'define' | 'call' | 'read'} phase
 */
function thrown({ text, stack }, phase) {
  const parsing = phase === 'define' && /^SyntaxError/.test(text) && !/<eval>/.test(stack);
  return new StudentThrew(String(text), {
    line: sourceLineOf(stack),
    phase: parsing ? 'parse' : phase,
  });
}

/**
 * Evaluates a student's `source` in a fresh engine with the limits, and returns
 * `{ found: { [name]: boolean }, call(name, args, { watch, frames }), each(name, argsList),
 * dispose() }` for the functions `names` it may define: call runs one with `args` (plain data)
 * and returns `{ value, args? }` (`args`, with `watch`, the arguments after the call when it
 * changed them; with `frames`, an object result is read as `{ positions, rotations }`); each
 * runs it once for every entry of `argsList` in one trip into the engine and returns the
 * values (the first throw ends it). Throws a StudentThrew for code that does not parse or
 * throws while it is defined, or that a call threw; an Interrupted naming the function, its
 * call and arguments when one trip into the engine (the definition, a call, a list of calls)
 * used up `budget` interrupt polls (STUDENT_CALL_BUDGET) without returning, or once `deadline`
 * (performance.now() time, the run's outer cap) has passed. `onConsole(text)` receives each
 * console message of their code that is passed on; `onPoll(polls)` is called at every
 * interrupt poll (about every 10,000 steps of their code) with the polls of the current trip
 * so far, so a caller can report that it still runs.
 * @param {import('quickjs-emscripten-core').QuickJSWASMModule} engine a QuickJS WebAssembly
 *   module (loadEngine)
 * @param {string} source
 * @param {readonly string[]} names
 * @param {{ budget?: number, deadline?: number, onConsole?: (text: string) => void,
 *   onPoll?: (polls: number) => void }} [options]
 */
export function startStudentCode(
  engine,
  source,
  names,
  {
    budget = STUDENT_CALL_BUDGET,
    deadline: until = Infinity,
    onConsole = () => {},
    onPoll = () => {},
  } = {},
) {
  // The cap holds from the student's code on: the page's own prelude runs without it.
  let deadline = Infinity;
  /** Interrupt polls of the current trip into the engine. */
  let polls = 0;
  /** @type {'stalled' | 'cap' | null} why the engine stopped their code, once it did */
  let stopped = null;
  const runtime = engine.newRuntime();
  runtime.setMemoryLimit(STUDENT_MEMORY_LIMIT);
  runtime.setMaxStackSize(STUDENT_STACK_SIZE);
  runtime.setInterruptHandler(() => {
    if (stopped) return true;
    onPoll(++polls);
    if (polls > budget) stopped = 'stalled';
    else if (performance.now() > deadline) stopped = 'cap';
    return stopped !== null;
  });
  const vm = runtime.newContext();
  /** @type {QuickJSHandle[]} */
  const handles = [];
  /**
   * Frees the engine. Promise jobs their code queued are never run: freeing the runtime
   * frees them (running a flood of them, each stopped at once, took tens of seconds in Node).
   */
  const dispose = () => {
    stopped = 'cap';
    deadline = -Infinity;
    for (const handle of handles) if (handle.alive) handle.dispose();
    vm.dispose();
    runtime.dispose();
  };
  let consoleMessages = 0;
  /**
   * @param {QuickJSHandle} handle
   */
  const keep = (handle) => (handles.push(handle), handle);
  const send = keep(
    vm.newFunction('send', (/** @type {QuickJSHandle} */ text) => {
      if (consoleMessages++ > CONSOLE_MESSAGE_LIMIT || vm.typeof(text) !== 'string') return;
      const line = vm.getString(text);
      onConsole(
        line.length > CONSOLE_MESSAGE_LENGTH ? line.slice(0, CONSOLE_MESSAGE_LENGTH) : line,
      );
    }),
  );
  // A pass of a subdivide made inside the engine (times) starts: its budget starts again.
  const nextPass = keep(
    vm.newFunction('next', () => {
      polls = 0;
    }),
  );
  /** @type {QuickJSHandle} */
  let callFn;
  /** @type {QuickJSHandle} */
  let describeFn;
  /** @type {QuickJSHandle} */
  let takeNumbersFn;
  /** @type {QuickJSHandle} */
  let eachFn;
  /** @type {QuickJSHandle} */
  let whereFn;
  /** @type {QuickJSHandle} */
  let timesFn;
  /** @type {QuickJSHandle} */
  let eachPackedFn;
  /** @type {Record<string, number>} calls made of each function, by name */
  const calls = Object.fromEntries(names.map((name) => [name, 0]));
  /**
   * @type {{ fn: string, args: unknown[], list?: { length: number, at: (k: number) => unknown[] | undefined },
   *   passes?: boolean } | null} the
   *   trip under way: a call, a list of calls, or the passes of a subdivide (times)
   */
  let running = null;

  /**
   * Starts a trip into the engine calling `fn` with `args` (or each of `list`; `passes` for
   * times).
   * @param {string} fn
   * @param {unknown[]} args
   * @param {{ length: number, at: (k: number) => unknown[] | undefined }} [list] the argument lists, by place
   * @param {boolean} [passes]
   */
  function trip(fn, args, list, passes = false) {
    polls = 0;
    running = { fn, args, list, passes };
    // The cap is read at each poll, about every 10,000 steps of their code, which a call that
    // spends its time in builtins (a string of 100 MB made at each call) makes only every
    // thousand calls: read here too, so a run ends within one trip of its cap.
    if (performance.now() > deadline) {
      stopped = 'cap';
      // Its first call had not started: no place in the list to read from the engine.
      running = { fn, args: list ? (list.at(0) ?? []) : args };
      throw interrupted();
    }
  }

  /** The Interrupted of the trip the engine stopped: which call, of which function, was running. */
  function interrupted() {
    const reason = stopped === 'cap' ? 'cap' : 'stalled';
    if (!running) return new Interrupted(reason);
    const { fn, args, list, passes } = running;
    let at = 0;
    if (list || passes) {
      // Read from the engine's wrapper, now that the handler lets it run again.
      stopped = null;
      polls = 0;
      const cap = deadline;
      deadline = Infinity;
      const place = vm.callFunction(whereFn, vm.undefined);
      deadline = cap;
      if (place.error) place.error.dispose();
      else {
        at = vm.getNumber(place.value);
        place.value.dispose();
      }
      stopped = reason;
    }
    if (passes) {
      // Pass `at` was given the frames of the one before: (m - 1) 2^at + 1 of them.
      const k = Number.isInteger(at) && at >= 0 && at < 64 ? at : 0;
      const m = /** @type {unknown[]} */ (args[0]).length;
      return new Interrupted(reason, { fn, call: calls[fn] + k + 1, frames: (m - 1) * 2 ** k + 1 }); // prettier-ignore
    }
    const k = list && Number.isInteger(at) && at >= 0 && at < list.length ? at : 0;
    return new Interrupted(reason, { fn, call: calls[fn] + k + 1, args: list ? list.at(k) : args }); // prettier-ignore
  }

  /**
   * Returns the `count` numbers of the last call's answer, copied out of the engine.
   * @param {number} count
   */
  function numbersOf(count) {
    if (count === 0) return new Float64Array(0);
    const buffer = vm.unwrapResult(vm.callFunction(takeNumbersFn, vm.undefined));
    const bytes = vm.getArrayBuffer(buffer);
    const numbers = new Float64Array(bytes.value.slice().buffer);
    bytes.dispose();
    buffer.dispose();
    if (numbers.length !== count) throw new Error('the engine gave a wrong count of numbers');
    return numbers;
  }

  /** True when the engine's WebAssembly memory has grown to within a tenth of its maximum. */
  function memoryFull() {
    const memory = /** @type {{ wasmMemory?: WebAssembly.Memory }} */ (engine).wasmMemory;
    const bytes = memory?.buffer.byteLength ?? 0;
    return bytes > 0.9 * STUDENT_ENGINE_MEMORY;
  }

  /**
   * Returns a string result of the engine, or throws what its error was.
   * @param {ReturnType<import('quickjs-emscripten-core').QuickJSContext['evalCode']>} result
   * @param {'define' | 'call' | 'read'} phase
   */
  function textOf(result, phase) {
    if (result.error) {
      const error = result.error;
      if (stopped) {
        error.dispose();
        throw interrupted();
      }
      // Only what escaped the wrapper's own try/catch comes here: their code's top level, or
      // the engine's memory running out while the wrapper handled something else.
      let description = { text: 'InternalError: out of memory', stack: '' };
      if (describeFn) {
        polls = 0;
        const described = vm.callFunction(describeFn, vm.undefined, error);
        if (described.error) described.error.dispose();
        else {
          const text = vm.getString(described.value);
          described.value.dispose();
          // Not a text only when the engine's memory ran out while it was written.
          const parsed = /^\{"text":"/.test(text) ? JSON.parse(text) : null;
          if (parsed) description = parsed;
        }
      }
      error.dispose();
      if (stopped) throw interrupted();
      // The engine throws null when it cannot even make its out-of-memory error: its
      // WebAssembly memory full (a flood of a million promise jobs fills it before the limit
      // of STUDENT_MEMORY_LIMIT is reached, as the engine counts it).
      if (description.text === 'null' && description.stack === '' && memoryFull()) {
        description = { text: 'InternalError: out of memory', stack: '' };
      }
      throw thrown(description, phase);
    }
    const text = vm.typeof(result.value) === 'string' ? vm.getString(result.value) : '';
    result.value.dispose();
    if (text.length > MAX_ANSWER_TEXT) {
      throw new StudentThrew('the value returned is too large to read', { phase: 'read' });
    }
    return text;
  }

  /**
   * The values of a list of `n` calls of `name` from the wrapper's answer (each, eachPacked).
   * @param {string} name
   * @param {ListAnswer} answer
   * @param {number} n
   */
  function listAnswer(name, answer, n) {
    calls[name] += answer.at === undefined ? n : answer.at + 1;
    if (answer.threw) throw thrown(answer.threw, 'call');
    if (answer.unreadable) throw thrown(answer.unreadable, 'read');
    if (answer.value === 'H') return Array.from({ length: n }, () => new StudentValue('huge'));
    const read = shapeReader(answer.value, numbersOf(answer.count));
    return Array.from({ length: n }, () => read());
  }

  try {
    const prelude = keep(vm.unwrapResult(vm.evalCode(PRELUDE, OWN_FILE)));
    const parts = keep(vm.unwrapResult(vm.callFunction(prelude, vm.undefined, send, nextPass)));
    callFn = keep(vm.getProp(parts, 0));
    const adoptFn = keep(vm.getProp(parts, 1));
    describeFn = keep(vm.getProp(parts, 2));
    takeNumbersFn = keep(vm.getProp(parts, 3));
    eachFn = keep(vm.getProp(parts, 4));
    whereFn = keep(vm.getProp(parts, 5));
    timesFn = keep(vm.getProp(parts, 6));
    eachPackedFn = keep(vm.getProp(parts, 7));
    polls = 0;
    deadline = until;
    // Strict mode on the first line, so that the lines of their code keep their numbers.
    const ran = vm.evalCode(`'use strict';${source}`, STUDENT_FILE);
    if (ran.error) textOf(ran, 'define');
    else ran.value.dispose();
    polls = 0;
    const list = keep(
      vm.unwrapResult(
        vm.evalCode(
          `[${names.map((/** @type {string} */ name) => `typeof ${name} === 'function' ? ${name} : undefined`).join(', ')}]`,
          OWN_FILE,
        ),
      ),
    );
    const adopted = vm.callFunction(adoptFn, vm.undefined, list);
    const flags = JSON.parse(textOf(adopted, 'define'));
    const found = Object.fromEntries(names.map((name, i) => [name, flags[i] === true]));
    return {
      found,
      /**
       * @param {string} name
       * @param {unknown[][]} argsList
       */
      each(name, argsList) {
        const index = vm.newNumber(names.indexOf(name));
        const json = vm.newString(JSON.stringify(argsList));
        trip(name, argsList[0] ?? [], argsList);
        const result = vm.callFunction(eachFn, vm.undefined, index, json);
        index.dispose();
        json.dispose();
        return listAnswer(name, JSON.parse(textOf(result, 'call')), argsList.length);
      },
      /**
       * each() of calls whose one argument each is `width` numbers of `numbers` in turn: φ
       * (width 3) or R as rows (width 9, row after row), handed in as an ArrayBuffer.
       * @param {string} name
       * @param {Float64Array} numbers
       * @param {3 | 9} width
       */
      eachPacked(name, numbers, width) {
        const calls = Math.floor(numbers.length / width);
        /** @param {number} k */
        const argsAt = (k) => {
          const n = Array.from(numbers.subarray(k * width, k * width + width));
          return width === 3 ? [n] : [[n.slice(0, 3), n.slice(3, 6), n.slice(6, 9)]];
        };
        const index = vm.newNumber(names.indexOf(name));
        const buffer = vm.newArrayBuffer(numbers.slice().buffer);
        const size = vm.newNumber(width);
        trip(name, argsAt(0), { length: calls, at: argsAt });
        const result = vm.callFunction(eachPackedFn, vm.undefined, index, buffer, size);
        index.dispose();
        buffer.dispose();
        size.dispose();
        return listAnswer(name, JSON.parse(textOf(result, 'call')), calls);
      },
      /**
       * Applies subdivide function `name` `levels` times (levels ≥ 1) to `args` ([positions,
       * rotations]) in one trip, each pass given fresh arrays of the last one's answer, and
       * returns `{ value, level }`: the answer of the last pass, or of the first pass whose
       * answer is not 2m − 1 frames of finite numbers, and that pass's number (from 1).
       * @param {string} name
       * @param {unknown[]} args
       * @param {number} levels
       */
      times(name, args, levels) {
        const index = vm.newNumber(names.indexOf(name));
        const json = vm.newString(JSON.stringify(args));
        const count = vm.newNumber(levels);
        trip(name, args, undefined, true);
        const result = vm.callFunction(timesFn, vm.undefined, index, json, count);
        index.dispose();
        json.dispose();
        count.dispose();
        const answer = JSON.parse(textOf(result, 'call'));
        calls[name] += answer.at + 1;
        if (answer.threw) throw thrown(answer.threw, 'call');
        if (answer.unreadable) throw thrown(answer.unreadable, 'read');
        const value = shapeReader(answer.value, numbersOf(answer.count))();
        return { value, level: answer.at + 1 };
      },
      /**
       * @param {string} name
       * @param {unknown[]} args
       * @param {{ watch?: boolean, frames?: boolean }} [options]
       */
      call(name, args, { watch = false, frames = false } = {}) {
        const index = vm.newNumber(names.indexOf(name));
        const json = vm.newString(JSON.stringify(args));
        const flags = [watch ? vm.true : vm.false, frames ? vm.true : vm.false];
        trip(name, args);
        const result = vm.callFunction(callFn, vm.undefined, index, json, ...flags);
        index.dispose();
        json.dispose();
        const answer = JSON.parse(textOf(result, 'call'));
        calls[name]++;
        if (answer.threw) throw thrown(answer.threw, 'call');
        if (answer.unreadable) throw thrown(answer.unreadable, 'read');
        const read = shapeReader(answer.value + (answer.args ?? ''), numbersOf(answer.count));
        const value = read();
        // The arguments after the call: a list ('[…]', PRELUDE's encode of the argument list).
        return answer.args === undefined ? { value } : { value, args: /** @type {unknown[]} */ (read()) }; // prettier-ignore
      },
      dispose,
    };
  } catch (error) {
    try {
      dispose();
    } catch {
      // Freeing can fail after a stack overflow in their code (measured in Chromium: QuickJS
      // finds objects left); what their code did is the answer, and the worker ends anyway.
    }
    throw error;
  }
}
