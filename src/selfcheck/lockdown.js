/**
 * Locking the self-check worker down before it runs a student's code.
 *
 * A dedicated worker has no DOM, but it can still reach the network (fetch, XMLHttpRequest,
 * WebSocket, EventSource, nested workers, dynamic import) and the origin's storage
 * (IndexedDB, caches). Measured in Chromium: a `<meta>` Content Security Policy of the page
 * does not apply to a module worker, which gets its policy only from its own response headers
 * (docs/ARCHITECTURE.md, "Content Security Policy needs"). So the worker removes these
 * capabilities itself: each becomes a getter that throws a clear message, and code
 * generation (eval, Function, string timers) is switched off once the student's code has
 * been compiled with the constructor kept aside. Intrinsics the checks rely on are frozen so
 * the student's code cannot change how the checks measure.
 */
import { StudentCodeError } from './bridge.js';

const NOT_IN_WORKER =
  'is not available here: the self-check runs your functions in a worker, away from the ' +
  'page. phiToR and RTophi should only compute with numbers.';

const NO_NETWORK =
  'is switched off in the self-check: your functions may not load or send anything.';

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

/** Worker globals that reach the network, storage, other threads or the page. */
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

function throwingGetter(name, message) {
  return {
    configurable: false,
    enumerable: false,
    get() {
      throw new StudentCodeError(`\`${name}\` ${message}`, { kind: 'forbidden' });
    },
  };
}

/**
 * Removes the page globals, network, storage and code generation from `scope` (the worker's
 * global object). Returns the Function constructor, kept aside to compile the student's code.
 * Call once, after everything the worker needs has been imported and captured.
 */
export function lockDown(scope = globalThis) {
  const makeFunction = scope.Function;
  for (const name of PAGE_GLOBALS) {
    Object.defineProperty(scope, name, throwingGetter(name, NOT_IN_WORKER));
  }
  for (const name of BLOCKED_GLOBALS) {
    // Chromium keeps some of these (fetch, importScripts, indexedDB, caches) on the global
    // scope's prototypes, where Object.getPrototypeOf(globalThis).fetch would still find them.
    for (let owner = Object.getPrototypeOf(scope); owner; owner = Object.getPrototypeOf(owner)) {
      if (Object.hasOwn(owner, name)) {
        Object.defineProperty(owner, name, throwingGetter(name, NO_NETWORK));
      }
    }
    Object.defineProperty(scope, name, throwingGetter(name, NO_NETWORK));
  }
  // `(function () {}).constructor` and its async and generator kin would make code from text.
  const kinds = [function () {}, async function () {}, function* () {}, async function* () {}].map(
    (f) => Object.getPrototypeOf(f),
  );
  for (const proto of kinds) {
    Object.defineProperty(proto, 'constructor', throwingGetter('Function', NO_NETWORK));
    Object.freeze(proto);
  }
  const typedArrayProto = Object.getPrototypeOf(Float64Array.prototype);
  for (const intrinsic of [
    scope.Math,
    scope.Number,
    scope.Object,
    scope.Object.prototype,
    scope.Array,
    scope.Array.prototype,
    scope.Float64Array,
    scope.Float64Array.prototype,
    typedArrayProto,
    scope.JSON,
  ]) {
    Object.freeze(intrinsic);
  }
  return makeFunction;
}
