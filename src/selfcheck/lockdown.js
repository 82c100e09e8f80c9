/**
 * Locking the self-check worker down before it runs a student's code.
 *
 * Measured in Chromium 156 on the built page served without headers (docs/ARCHITECTURE.md,
 * "Content Security Policy needs"): a worker loaded from the page's own file gets no Content
 * Security Policy from the page's `<meta>`, so nothing but this module stands between a
 * student's code and the worker's network, storage and thread APIs. (A blob: worker would
 * inherit the page's policy, but that policy forbids the code generation the student's code
 * is compiled with, and still lets requests reach the page's own server.)
 *
 * So the worker turns itself into a room with only the language in it:
 * - every property of the global scope and of its prototypes that is not one of the
 *   language's own globals (LANGUAGE_GLOBALS) becomes a getter that throws a clear message:
 *   fetch, XMLHttpRequest, WebSocket, importScripts, Worker, indexedDB, caches, navigator,
 *   postMessage, timers… and whatever a later browser adds, since this is an allow-list;
 * - code generation goes (eval, Function and its async and generator kin), once the student's
 *   code has been compiled with the constructor kept aside; dynamic `import` is refused
 *   before compiling (compile.js), as it is syntax and not a global;
 * - Atomics and WebAssembly go: shared WebAssembly memory gives a SharedArrayBuffer even
 *   without cross-origin isolation, and Atomics.wait on it would block the worker;
 * - `new Array(n)`, `new ArrayBuffer(n)` and the typed arrays refuse sizes far beyond any
 *   need (MAX_ARRAY_LENGTH, MAX_BUFFER_BYTES) with a message about memory;
 * - `console` becomes a bounded one, since every message a worker logs is a task on the
 *   page's main thread (measured: 100,000 console.log calls kept the page from answering for
 *   45 s);
 * - then every intrinsic reachable from what is left, the hidden ones included
 *   (%ArrayIteratorPrototype%, %TypedArray%, the generator prototypes…), and the global
 *   object itself are frozen, so the student's code cannot change how the checks measure or
 *   how the answer is built.
 */
import { StudentCodeError } from './bridge.js';

/** The language's own globals, which stay (frozen). Everything else on the global scope goes. */
export const LANGUAGE_GLOBALS = Object.freeze([
  'globalThis',
  'Infinity',
  'NaN',
  'undefined',
  'isFinite',
  'isNaN',
  'parseFloat',
  'parseInt',
  'Array',
  'ArrayBuffer',
  'BigInt',
  'Boolean',
  'DataView',
  'Date',
  'Error',
  'EvalError',
  'AggregateError',
  'Float32Array',
  'Float64Array',
  'Int8Array',
  'Int16Array',
  'Int32Array',
  'Iterator',
  'Map',
  'Number',
  'Object',
  'Promise',
  'Proxy',
  'RangeError',
  'ReferenceError',
  'Reflect',
  'RegExp',
  'Set',
  'String',
  'Symbol',
  'SyntaxError',
  'TypeError',
  'Uint8Array',
  'Uint8ClampedArray',
  'Uint16Array',
  'Uint32Array',
  'URIError',
  'WeakMap',
  'WeakSet',
  'JSON',
  'Math',
  'console',
]);

const NOT_IN_WORKER =
  'is not available here: the self-check runs your functions in a worker, away from the ' +
  'page. phiToR and RTophi should only compute with numbers.';

const NO_NETWORK =
  'is switched off in the self-check: your functions may not load or send anything.';

const NOT_NEEDED =
  'is not available in the self-check: phiToR and RTophi need only Math, arrays and numbers.';

const NO_WAITING =
  'is not available in the self-check: Atomics.wait would block your function forever.';

/** Page-only globals a student might reach for, with the message they get. */
export const PAGE_GLOBALS = Object.freeze([
  'document',
  'window',
  'localStorage',
  'sessionStorage',
  'alert',
  'prompt',
  'confirm',
  'parent',
  'top',
]);

/** Globals that reach the network, storage, other threads or the page: named in messages. */
export const BLOCKED_GLOBALS = Object.freeze([
  'fetch',
  'XMLHttpRequest',
  'WebSocket',
  'WebSocketStream',
  'WebTransport',
  'EventSource',
  'importScripts',
  'Worker',
  'SharedWorker',
  'BroadcastChannel',
  'indexedDB',
  'caches',
  'cookieStore',
  'postMessage',
  'navigator',
  'FontFace',
  'fonts',
  'Notification',
  'setTimeout',
  'setInterval',
  'eval',
  'Function',
]);

/** How many console calls of the student's code reach the real console. */
export const CONSOLE_LIMIT = 50;

/**
 * The largest array (entries) and typed array or buffer (bytes) the student's code may ask
 * for with `new Array(n)`, `new Float64Array(n)`… Far beyond phiToR and RTophi's needs; a
 * larger request is reported as a memory problem instead of running into the time limit
 * (`new Array(2 ** 28).fill(0)` took more than 2 s) or the browser's own limits.
 */
export const MAX_ARRAY_LENGTH = 10_000_000;
export const MAX_BUFFER_BYTES = 256 * 1024 * 1024;

const TYPED_ARRAYS = Object.freeze([
  'Float32Array',
  'Float64Array',
  'Int8Array',
  'Int16Array',
  'Int32Array',
  'Uint8Array',
  'Uint8ClampedArray',
  'Uint16Array',
  'Uint32Array',
]);

function formatBytes(bytes) {
  return bytes >= 2 ** 30 ? `${(bytes / 2 ** 30).toFixed(1)} GB` : `${Math.round(bytes / 2 ** 20)} MB`; // prettier-ignore
}

function tooBig(call, bytes) {
  return new StudentCodeError(
    `\`${call}\` asks for about ${formatBytes(bytes)} of memory, more than the self-check gives ` +
      `your code (arrays of up to ${MAX_ARRAY_LENGTH / 1e6} million entries, ` +
      `${formatBytes(MAX_BUFFER_BYTES)} per buffer); phiToR and RTophi need only a few small arrays.`,
    { kind: 'memory' },
  );
}

/**
 * Returns `constructor` behind a proxy that refuses a numeric size above the budget:
 * `bytesOf(size)` is the memory it would take, `limit` the largest allowed.
 */
function budgeted(name, constructor, bytesOf, limit) {
  const check = (args) => {
    const size = args[0];
    // new Array(a, b) lists entries; only a single number is a size.
    const isSize = typeof size === 'number' && (name !== 'Array' || args.length === 1);
    if (isSize && bytesOf(size) > limit) {
      throw tooBig(`new ${name}(${size})`, bytesOf(size));
    }
  };
  return new Proxy(constructor, {
    apply(target, self, args) {
      check(args);
      return Reflect.apply(target, self, args);
    },
    construct(target, args, newTarget) {
      check(args);
      return Reflect.construct(target, args, newTarget);
    },
  });
}

/** Puts the size budgets on Array, ArrayBuffer and the typed arrays of `scope`. */
function budgetAllocations(scope) {
  scope.Array = budgeted('Array', scope.Array, (n) => 8 * n, 8 * MAX_ARRAY_LENGTH);
  scope.ArrayBuffer = budgeted('ArrayBuffer', scope.ArrayBuffer, (n) => n, MAX_BUFFER_BYTES);
  for (const name of TYPED_ARRAYS) {
    const constructor = scope[name];
    const bytes = constructor.BYTES_PER_ELEMENT;
    scope[name] = budgeted(name, constructor, (n) => bytes * n, MAX_BUFFER_BYTES);
  }
}

function messageFor(name) {
  if (PAGE_GLOBALS.includes(name)) return NOT_IN_WORKER;
  if (name === 'Atomics' || name === 'SharedArrayBuffer') return NO_WAITING;
  if (BLOCKED_GLOBALS.includes(name)) return NO_NETWORK;
  return NOT_NEEDED;
}

function throwingGetter(name, message = messageFor(name)) {
  return {
    configurable: false,
    enumerable: false,
    get() {
      throw new StudentCodeError(`\`${name}\` ${message}`, { kind: 'forbidden' });
    },
  };
}

/**
 * Returns a console whose methods pass the first `limit` calls to `real` and drop the rest,
 * saying once that they did.
 */
export function boundedConsole(real, limit = CONSOLE_LIMIT) {
  let calls = 0;
  const bounded = {};
  for (const method of ['log', 'info', 'warn', 'error', 'debug', 'table', 'dir', 'trace']) {
    const forward = typeof real?.[method] === 'function' ? real[method].bind(real) : () => {};
    bounded[method] = (...args) => {
      calls++;
      if (calls <= limit) forward(...args);
      else if (calls === limit + 1) {
        forward(`(the self-check shows only the first ${limit} console messages of your code)`);
      }
    };
  }
  return bounded;
}

/** Objects the language creates but no global names: found from instances, to be frozen too. */
function hiddenIntrinsics() {
  const proto = Object.getPrototypeOf;
  const found = [
    proto(function* () {}),
    proto(async function () {}),
    proto(async function* () {}),
    proto(async () => {}),
    proto([][Symbol.iterator]()),
    proto(''[Symbol.iterator]()),
    proto(new Map()[Symbol.iterator]()),
    proto(new Set()[Symbol.iterator]()),
    proto('a'.matchAll(/a/g)),
    proto(proto(Int8Array)),
  ];
  const Iterator = globalThis.Iterator;
  if (typeof Iterator === 'function' && typeof Iterator.from === 'function') {
    found.push(proto(Iterator.from({ next: () => ({ done: true }) })));
    found.push(proto([].values().map((x) => x)));
  }
  return found;
}

/** Freezes every object reachable from `roots` through prototypes and properties (accessors too). */
export function freezeAll(roots) {
  const seen = new Set();
  const queue = [...roots];
  while (queue.length > 0) {
    const value = queue.pop();
    if ((typeof value !== 'object' && typeof value !== 'function') || value === null) continue;
    if (seen.has(value)) continue;
    seen.add(value);
    Object.freeze(value);
    queue.push(Object.getPrototypeOf(value));
    for (const key of Reflect.ownKeys(value)) {
      const descriptor = Reflect.getOwnPropertyDescriptor(value, key);
      if (!descriptor) continue;
      queue.push(descriptor.value, descriptor.get, descriptor.set);
    }
  }
  return seen.size;
}

/** Replaces every configurable property of `owner` not in `keep` by a throwing getter. */
function removeAllBut(owner, keep) {
  for (const key of Reflect.ownKeys(owner)) {
    if (typeof key !== 'string' || keep.has(key)) continue;
    const descriptor = Reflect.getOwnPropertyDescriptor(owner, key);
    if (!descriptor.configurable) {
      // Non-configurable leftovers are constants such as TEMPORARY = 0: harmless numbers.
      if (typeof descriptor.value === 'object' || typeof descriptor.value === 'function') {
        throw new Error(`the self-check cannot remove ${key} from the worker`);
      }
      continue;
    }
    Object.defineProperty(owner, key, throwingGetter(key));
  }
}

/**
 * Leaves `scope` (the worker's global object) with only the language: removes every other
 * global (page, network, storage, threads, timers), code generation, Atomics and WebAssembly,
 * bounds the console, and freezes every intrinsic and the global object. Returns the Function
 * constructor, kept aside to compile the student's code. Call once, after everything the
 * worker needs has been imported and captured, and before any of the student's code runs.
 */
export function lockDown(scope = globalThis) {
  const makeFunction = scope.Function;
  const keep = new Set(LANGUAGE_GLOBALS);
  const language = scope.Object.prototype;
  for (let owner = Object.getPrototypeOf(scope); owner && owner !== language;) {
    const next = Object.getPrototypeOf(owner);
    // WorkerGlobalScope.prototype, EventTarget.prototype…: fetch, importScripts, indexedDB,
    // caches and addEventListener live there, where Object.getPrototypeOf(globalThis).fetch
    // would still find them.
    removeAllBut(owner, new Set());
    owner = next;
  }
  const realConsole = scope.console;
  removeAllBut(scope, keep);
  // Names a student is likely to try get their own message even when this browser lacks them.
  for (const name of [...PAGE_GLOBALS, ...BLOCKED_GLOBALS, 'Atomics', 'SharedArrayBuffer']) {
    const descriptor = Reflect.getOwnPropertyDescriptor(scope, name);
    if (!descriptor || descriptor.configurable) {
      Object.defineProperty(scope, name, throwingGetter(name));
    }
  }
  Object.defineProperty(scope, 'console', {
    value: boundedConsole(realConsole),
    writable: false,
    enumerable: false,
    configurable: false,
  });
  // `(function () {}).constructor` and its async and generator kin would make code from text.
  const kinds = [function () {}, async function () {}, function* () {}, async function* () {}].map(
    (f) => Object.getPrototypeOf(f),
  );
  for (const proto of kinds) {
    Object.defineProperty(proto, 'constructor', throwingGetter('Function', NO_NETWORK));
  }
  budgetAllocations(scope);
  // StudentCodeError too: the student's code can catch one (from a getter above) and reach
  // its class through `constructor`.
  freezeAll([scope, StudentCodeError, ...hiddenIntrinsics()]);
  return makeFunction;
}
