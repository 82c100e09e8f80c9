// Several tabs of one browser whose localStorage reaches each other late, as in Chromium: each
// tab reads and writes its own copy at once; its writes go to the browser's store in the order
// it made them, interleaved with the other tabs' writes in any order; each tab then hears of
// the store's changes in the store's order (its own as an acknowledgement, the others' as a
// `storage` event, with the other tab's value). While a tab's own write of a key is on its way,
// a change of that key made before it in the store is not applied to its copy (its own write
// comes later) but still fires its event, as Chromium's CachedStorageArea does; the event is a
// task of its own, after the copy has changed. `step(pick)` moves one message on, the one `pick(n)` (0 ≤ result < n) chooses.

/** The browser's store and its tabs. */
export function laggingTabs(entries = {}) {
  const store = new Map(Object.entries(entries));
  /** Per tab: writes not yet in the store, in order. */
  const outboxes = new Map();
  const tabs = [];

  function open() {
    const copy = new Map(store);
    const pending = new Map();
    const tab = {
      listeners: [],
      inbox: [],
      events: [],
      addEventListener(type, fn) {
        if (type === 'storage') this.listeners.push(fn);
      },
    };
    tab.storage = {
      get length() {
        return copy.size;
      },
      key: (i) => [...copy.keys()][i] ?? null,
      getItem: (k) => (copy.has(k) ? copy.get(k) : null),
      setItem(k, v) {
        copy.set(k, String(v));
        pending.set(k, (pending.get(k) ?? 0) + 1);
        outboxes.get(tab).push({ key: k, value: String(v) });
      },
      removeItem(k) {
        copy.delete(k);
        pending.set(k, (pending.get(k) ?? 0) + 1);
        outboxes.get(tab).push({ key: k, value: null });
      },
    };
    tab.receive = ({ own, key, oldValue, value }) => {
      if (own) {
        pending.set(key, pending.get(key) - 1);
        return;
      }
      if (!pending.get(key)) {
        if (value === null) copy.delete(key);
        else copy.set(key, value);
      }
      // The event is a task of its own: the tab may run another (an edit) before it.
      tab.events.push({ key, oldValue, newValue: value, storageArea: tab.storage });
    };
    outboxes.set(tab, []);
    tabs.push(tab);
    return tab;
  }

  /** The messages that can move now: a tab's first write into the store, a tab's first news. */
  function movable() {
    const moves = [];
    for (const tab of tabs) {
      if (outboxes.get(tab).length) moves.push({ kind: 'write', tab });
      if (tab.inbox.length) moves.push({ kind: 'news', tab });
      if (tab.events.length) moves.push({ kind: 'event', tab });
    }
    return moves;
  }

  /**
   * Moves one message; false when nothing is left to move.
   * @param {(n: number) => number} pick
   */
  function step(pick) {
    const moves = movable();
    if (!moves.length) return false;
    const move = moves[pick(moves.length)];
    if (move.kind === 'write') {
      const { key, value } = outboxes.get(move.tab).shift();
      const oldValue = store.has(key) ? store.get(key) : null;
      if (value === null) store.delete(key);
      else store.set(key, value);
      for (const tab of tabs) tab.inbox.push({ own: tab === move.tab, key, oldValue, value });
    } else if (move.kind === 'news') {
      move.tab.receive(move.tab.inbox.shift());
    } else {
      const event = move.tab.events.shift();
      for (const fn of move.tab.listeners) fn(event);
    }
    return true;
  }

  return { store, open, step };
}
