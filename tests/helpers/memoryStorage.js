// An in-memory Storage (getItem, setItem, removeItem, key, length, clear) for tests in Node.
// Several tabs of one browser share one storage: `tabs.storageEvent(from, key)` tells every
// other tab what changed, as the browser's `storage` event does.

/** A Storage held in a Map; `failOn` names methods that throw (as blocked or full storage). */
export function memoryStorage(entries = {}, { failOn = [] } = {}) {
  const items = new Map(Object.entries(entries));
  const guard = (name) => {
    if (failOn.includes(name)) {
      const err = new Error(`${name} refused`);
      err.name = name === 'setItem' ? 'QuotaExceededError' : 'SecurityError';
      throw err;
    }
  };
  return {
    items,
    get length() {
      return items.size;
    },
    key: (i) => [...items.keys()][i] ?? null,
    getItem(k) {
      guard('getItem');
      return items.has(k) ? items.get(k) : null;
    },
    setItem(k, v) {
      guard('setItem');
      items.set(k, String(v));
    },
    removeItem(k) {
      guard('removeItem');
      items.delete(k);
    },
    clear() {
      items.clear();
    },
  };
}

/**
 * A window stand-in per tab sharing `storage`: `tab.addEventListener('storage', fn)`, and
 * `wrap(storage)` whose setItem/removeItem from one tab send the event to the others.
 */
export function sharedTabs(storage) {
  const tabs = [];
  const send = (from, key, oldValue, newValue) => {
    for (const tab of tabs) {
      if (tab === from) continue;
      for (const fn of tab.listeners) fn({ key, oldValue, newValue, storageArea: tab.storage });
    }
  };
  return {
    open() {
      const tab = {
        listeners: [],
        addEventListener(type, fn) {
          if (type === 'storage') this.listeners.push(fn);
        },
      };
      // Each tab writes through its own view of the storage, so its events reach the others.
      tab.storage = new Proxy(storage, {
        get(target, prop) {
          if (prop === 'setItem' || prop === 'removeItem') {
            return (k, v) => {
              const oldValue = target.getItem(k);
              target[prop](k, v);
              const newValue = target.getItem(k);
              if (oldValue !== newValue) send(tab, k, oldValue, newValue);
            };
          }
          const value = Reflect.get(target, prop);
          return typeof value === 'function' ? value.bind(target) : value;
        },
      });
      tabs.push(tab);
      return tab;
    },
  };
}
