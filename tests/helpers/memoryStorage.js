// An in-memory stand-in for window.localStorage, for tests of what the page saves.

/** Returns { getItem, setItem, removeItem, items } with `items` a Map of what is stored. */
export function memoryStorage(entries = {}) {
  const items = new Map(Object.entries(entries));
  return {
    getItem: (key) => (items.has(key) ? items.get(key) : null),
    setItem: (key, value) => void items.set(key, String(value)),
    removeItem: (key) => void items.delete(key),
    items,
  };
}
