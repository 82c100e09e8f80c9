/**
 * The engine a student's code runs in: QuickJS compiled to WebAssembly (quickjs-emscripten),
 * inside the self-check worker. Nothing of the browser exists in it by construction (no fetch,
 * storage, postMessage, timers, module loader), its memory is a limit of its own inside its
 * WebAssembly memory (STUDENT_MEMORY_LIMIT), its stack too (STUDENT_STACK_SIZE), and an
 * interrupt handler stops it at the deadline. A builtin asked for an impossible size fails
 * there with "out of memory", where in the worker's own V8 it could abort the whole renderer.
 *
 * Every value of the student's code is read only inside the engine: a small wrapper (PRELUDE,
 * evaluated before their code) calls their function and writes its result as JSON text of
 * numbers and shapes, and describes a thrown value with String() under its own try/catch. The
 * page's side receives only strings, bounded in length, and decodes them into plain arrays and
 * numbers, NaN and ±Infinity kept, anything else a StudentValue naming its type. A Proxy, a
 * getter or a thrown object with a hostile toString runs inside the engine, under its limits.
 */
import { newQuickJSWASMModuleFromVariant } from 'quickjs-emscripten-core';
import releaseSync from '@jitl/quickjs-wasmfile-release-sync';
import {
  CONSOLE_MESSAGE_LENGTH,
  CONSOLE_MESSAGE_LIMIT,
  MAX_RESULT_LENGTH,
  MAX_RESULT_VALUES,
  STUDENT_MEMORY_LIMIT,
  STUDENT_STACK_SIZE,
} from '../math/limits.js';
import { Interrupted, sourceLineOf, STUDENT_FILE, StudentThrew, StudentValue } from './thrown.js';

/** Longest text of a thrown value kept, in characters. */
export const MAX_THROWN_TEXT = 300;

/** Longest stack of a thrown value kept (its first frames name the line), in characters. */
const MAX_STACK_TEXT = 2000;

/** Longest JSON text taken from the engine: MAX_RESULT_VALUES numbers of up to 24 characters. */
const MAX_ANSWER_TEXT = 24 * MAX_RESULT_VALUES;

/**
 * Runs in the engine before the student's code, taking the console's host function `send`.
 * It captures every builtin it uses first, so that what the student's code changes later
 * (JSON, Array.prototype, String.prototype…) cannot change how it reads their values. Returns
 * [call, adopt, describe]: call(i, argsJson, watch) calls the student's function i and returns
 * '{"value": …}' (with '"args": …' when `watch` and the call changed its arguments),
 * '{"threw": …}' or '{"unreadable": …}'; adopt(list) keeps the student's functions; describe(e)
 * is '{"text", "stack"}' of a thrown value.
 */
const PRELUDE = `(function (send) {
  'use strict';
  var parse = JSON.parse, stringify = JSON.stringify, toText = String, apply = Reflect.apply;
  var isArray = Array.isArray, isView = ArrayBuffer.isView, slice = String.prototype.slice;
  var MAX_LENGTH = ${MAX_RESULT_LENGTH}, MAX_VALUES = ${MAX_RESULT_VALUES}, MAX_DEPTH = 4;
  var functions = [], values = 0, logged = 0;
  function clip(s, n) { return s.length > n ? apply(slice, s, [0, n - 1]) + '\\u2026' : s; }
  function encode(v, depth, fields) {
    if (typeof v === 'number') {
      if (v !== v) return '"NaN"';
      if (v === 1 / 0) return '"Infinity"';
      if (v === -1 / 0) return '"-Infinity"';
      return '' + v;
    }
    if (v === null) return 'null';
    if (++values > MAX_VALUES) return 'null';
    if (isArray(v) || (isView(v) && typeof v.length === 'number')) {
      var n = v.length;
      if (typeof n !== 'number' || n > MAX_LENGTH || depth >= MAX_DEPTH) {
        return '{"$":"array","length":' + (typeof n === 'number' ? encode(n) : 'null') + '}';
      }
      var s = '[';
      for (var i = 0; i < n; i++) s += (i ? ',' : '') + encode(v[i], depth + 1, false);
      return s + ']';
    }
    if (fields && typeof v === 'object') {
      return '{"$":"frames","positions":' + encode(v.positions, depth + 1, false) +
        ',"rotations":' + encode(v.rotations, depth + 1, false) + '}';
    }
    return '{"$":' + stringify(typeof v) + '}';
  }
  function encodeAll(v, fields) {
    values = 0;
    var s = encode(v, 0, fields);
    return values > MAX_VALUES ? '{"$":"huge"}' : s;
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
  function call(i, argsJson, watch) {
    var args = parse(argsJson), before = watch ? encodeAll(args, false) : '', result, out, after;
    try { result = apply(functions[i], undefined, args); }
    catch (e) { return '{"threw":' + describe(e) + '}'; }
    try {
      out = encodeAll(result, watch);
      after = watch ? encodeAll(args, false) : '';
    } catch (e) { return '{"unreadable":' + describe(e) + '}'; }
    return '{"value":' + out + (after !== before ? ',"args":' + after : '') + '}';
  }
  function adopt(list) {
    var found = '[';
    for (var i = 0; i < list.length; i++) {
      functions[i] = list[i];
      found += (i ? ',' : '') + (typeof list[i] === 'function');
    }
    return found + ']';
  }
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
  return [call, adopt, describe];
})`;

/** The file name of the page's own code in the engine (the prelude and the lookup). */
const OWN_FILE = 'self-check.js';

/**
 * Loads the engine's WebAssembly module. `variant` says where its .wasm file is (the worker
 * passes the URL Vite gives it); Node finds it beside the package.
 */
export function loadEngine(variant = releaseSync) {
  return newQuickJSWASMModuleFromVariant(variant);
}

const NON_FINITE = { NaN: NaN, Infinity: Infinity, '-Infinity': -Infinity };

/** Returns the host value of the engine's JSON of a student's value. */
function decode(v) {
  if (Array.isArray(v)) return v.map(decode);
  if (typeof v === 'string') return NON_FINITE[v];
  if (typeof v === 'object' && v !== null) {
    if (v.$ === 'frames') return { positions: decode(v.positions), rotations: decode(v.rotations) };
    if (v.$ === 'undefined') return undefined;
    return new StudentValue(String(v.$), typeof v.length === 'number' ? v.length : undefined);
  }
  return v;
}

/**
 * Returns the StudentThrew of a '{"text", "stack"}' description. A SyntaxError while the code
 * is defined with no frame of running code ("at <eval>") in its stack is the parser's.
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
 * `{ found: { [name]: boolean }, call(name, args, watch?), dispose() }` for the functions
 * `names` it may define: call runs one with `args` (plain data) and returns `{ value, args? }`
 * (`args`, with `watch`, the arguments after the call when it changed them). Throws a
 * StudentThrew for code that does not parse or throws while it is defined, or that a call
 * threw; Interrupted once `deadline` (performance.now() time) has passed. `onConsole(text)`
 * receives each console message of their code that is passed on.
 */
export function startStudentCode(
  engine,
  source,
  names,
  { deadline: until = Infinity, onConsole = () => {} } = {},
) {
  let deadline = until;
  const runtime = engine.newRuntime();
  runtime.setMemoryLimit(STUDENT_MEMORY_LIMIT);
  runtime.setMaxStackSize(STUDENT_STACK_SIZE);
  runtime.setInterruptHandler(() => performance.now() > deadline);
  const vm = runtime.newContext();
  const handles = [];
  /** Frees the engine: first every promise job their code left, each stopped at once. */
  const dispose = () => {
    deadline = -Infinity;
    for (const handle of handles) if (handle.alive) handle.dispose();
    while (runtime.hasPendingJob()) {
      const ran = runtime.executePendingJobs();
      if (ran.error) ran.error.dispose();
    }
    vm.dispose();
    runtime.dispose();
  };
  let consoleMessages = 0;
  const keep = (handle) => (handles.push(handle), handle);
  const send = keep(
    vm.newFunction('send', (text) => {
      if (consoleMessages++ > CONSOLE_MESSAGE_LIMIT || vm.typeof(text) !== 'string') return;
      const line = vm.getString(text);
      onConsole(
        line.length > CONSOLE_MESSAGE_LENGTH ? line.slice(0, CONSOLE_MESSAGE_LENGTH) : line,
      );
    }),
  );
  let callFn;
  let describeFn;

  /** Returns a string result of the engine, or throws what its error was. */
  function textOf(result, phase) {
    if (result.error) {
      const error = result.error;
      if (performance.now() > deadline) {
        error.dispose();
        throw new Interrupted();
      }
      // Only what escaped the wrapper's own try/catch comes here: their code's top level, or
      // the engine's memory running out while the wrapper handled something else.
      let description = { text: 'InternalError: out of memory', stack: '' };
      if (describeFn) {
        const described = vm.callFunction(describeFn, vm.undefined, error);
        if (described.value) {
          description = JSON.parse(vm.getString(described.value));
          described.value.dispose();
        } else described.error.dispose();
      }
      error.dispose();
      throw thrown(description, phase);
    }
    const text = vm.typeof(result.value) === 'string' ? vm.getString(result.value) : '';
    result.value.dispose();
    if (text.length > MAX_ANSWER_TEXT) {
      throw new StudentThrew('the value returned is too large to read', { phase: 'read' });
    }
    return text;
  }

  try {
    const prelude = keep(vm.unwrapResult(vm.evalCode(PRELUDE, OWN_FILE)));
    const parts = keep(vm.unwrapResult(vm.callFunction(prelude, vm.undefined, send)));
    callFn = keep(vm.getProp(parts, 0));
    const adoptFn = keep(vm.getProp(parts, 1));
    describeFn = keep(vm.getProp(parts, 2));
    // Strict mode on the first line, so that the lines of their code keep their numbers.
    const ran = vm.evalCode(`'use strict';${source}`, STUDENT_FILE);
    if (ran.error) textOf(ran, 'define');
    ran.value.dispose();
    const list = keep(
      vm.unwrapResult(
        vm.evalCode(
          `[${names.map((name) => `typeof ${name} === 'function' ? ${name} : undefined`).join(', ')}]`,
          OWN_FILE,
        ),
      ),
    );
    const adopted = vm.callFunction(adoptFn, vm.undefined, list);
    const flags = JSON.parse(textOf(adopted, 'define'));
    const found = Object.fromEntries(names.map((name, i) => [name, flags[i] === true]));
    return {
      found,
      call(name, args, watch = false) {
        const index = vm.newNumber(names.indexOf(name));
        const json = vm.newString(JSON.stringify(args));
        const result = vm.callFunction(callFn, vm.undefined, index, json, watch ? vm.true : vm.false); // prettier-ignore
        index.dispose();
        json.dispose();
        const answer = JSON.parse(textOf(result, 'call'));
        if (answer.threw) throw thrown(answer.threw, 'call');
        if (answer.unreadable) throw thrown(answer.unreadable, 'read');
        return answer.args === undefined
          ? { value: decode(answer.value) }
          : { value: decode(answer.value), args: decode(answer.args) };
      },
      dispose,
    };
  } catch (error) {
    dispose();
    throw error;
  }
}
