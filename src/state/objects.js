// The one test of "a plain object" for every value read from outside: a parsed file or link,
// a saved setup, an answer of the self-check's worker.

/**
 * Whether `value` is a plain object ({…} as JSON.parse or structuredClone make it, or one
 * with no prototype): not null, not an array, not a class instance.
 * @param {unknown} value
 * @returns {value is Record<string, unknown>}
 */
export function isPlainObject(value) {
  if (value === null || typeof value !== 'object') return false;
  const proto = Object.getPrototypeOf(value);
  return proto === Object.prototype || proto === null;
}

/**
 * Whether `value` is one of the known values in `known` (names, kinds): the check of a value
 * read from outside against the page's own list.
 * @template T
 * @param {ReadonlySet<T>} known
 * @param {unknown} value
 * @returns {value is T}
 */
export function isKnown(known, value) {
  return /** @type {ReadonlySet<unknown>} */ (known).has(value);
}
