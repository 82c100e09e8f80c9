// A bounded undo/redo history of whole values (here: the keyframe list and the closed flag,
// and for a loaded snapshot its settings too). Each entry is the value *before* an edit; undo
// swaps it with the current value.
import { UNDO_LIMIT } from './limits.js';

/**
 * Creates an empty history. `record(before)` is called before every edit with the value the
 * edit replaces; `undo(current)` / `redo(current)` return the value to restore, or null.
 * `current` is the value now, or a function giving it for the entry about to be restored
 * (so that an entry holding more than usual is swapped with as much).
 * @template T
 * @param {number} [limit]
 */
export function createUndoStack(limit = UNDO_LIMIT) {
  /** @type {T[]} */
  const past = [];
  /** @type {T[]} */
  const future = [];
  return {
    /**
     * Remembers the value an edit is about to replace and forgets the redo branch.
     * @param {T} before
     */
    record(before) {
      past.push(before);
      if (past.length > limit) past.shift();
      future.length = 0;
    },
    /**
     * Returns the value before the last edit (and keeps `current` for redo), or null.
     * @param {T | ((entry: T) => T)} current the value now, or a function of the entry giving it
     * @returns {T | null}
     */
    undo(current) {
      if (past.length === 0) return null;
      const entry = /** @type {T} */ (past.pop());
      future.push(typeof current === 'function' ? /** @type {(entry: T) => T} */ (current)(entry) : current); // prettier-ignore
      return entry;
    },
    /**
     * Returns the value the last undo replaced (and keeps `current` for undo), or null.
     * @param {T | ((entry: T) => T)} current the value now, or a function of the entry giving it
     * @returns {T | null}
     */
    redo(current) {
      if (future.length === 0) return null;
      const entry = /** @type {T} */ (future.pop());
      past.push(typeof current === 'function' ? /** @type {(entry: T) => T} */ (current)(entry) : current); // prettier-ignore
      return entry;
    },
    get canUndo() {
      return past.length > 0;
    },
    get canRedo() {
      return future.length > 0;
    },
    clear() {
      past.length = 0;
      future.length = 0;
    },
  };
}
