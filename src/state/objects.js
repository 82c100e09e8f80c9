// The one test of "a plain object" for every value read from outside: a parsed file or link,
// a saved setup, an answer of the self-check's worker.

/**
 * Whether `value` is a plain object ({…} as JSON.parse or structuredClone make it, or one
 * with no prototype): not null, not an array, not a class instance.
 * @param {unknown} value
 * @returns {value is Record<string, any>}
 */
export function isPlainObject(value) {
  if (value === null || typeof value !== 'object') return false;
  const proto = Object.getPrototypeOf(value);
  return proto === Object.prototype || proto === null;
}
