import { describe, expect, it } from 'vitest';
import { createUndoStack } from '../../src/state/undoStack.js';

describe('createUndoStack', () => {
  it('returns the value before the last edit, then the one after it on redo', () => {
    const history = createUndoStack();
    history.record('a');
    expect(history.undo('b')).toBe('a');
    expect(history.redo('a')).toBe('b');
  });

  it('asks a function for the current value of the entry it restores, so both hold as much', () => {
    const history = createUndoStack();
    history.record({ keyframes: 'k0', settings: 's0' });
    const asked = [];
    const current = (entry) => {
      asked.push(entry);
      return entry.settings ? { keyframes: 'k1', settings: 's1' } : { keyframes: 'k1' };
    };
    expect(history.undo(current)).toEqual({ keyframes: 'k0', settings: 's0' });
    expect(asked).toEqual([{ keyframes: 'k0', settings: 's0' }]);
    expect(history.redo(current)).toEqual({ keyframes: 'k1', settings: 's1' });
  });

  it('undoes several edits in reverse order', () => {
    const history = createUndoStack();
    history.record('a');
    history.record('b');
    expect(history.undo('c')).toBe('b');
    expect(history.undo('b')).toBe('a');
    expect(history.undo('a')).toBeNull();
  });

  it('forgets the redo branch when a new edit is recorded', () => {
    const history = createUndoStack();
    history.record('a');
    history.undo('b');
    expect(history.canRedo).toBe(true);
    history.record('a');
    expect(history.canRedo).toBe(false);
    expect(history.redo('x')).toBeNull();
  });

  it('keeps at most `limit` steps, dropping the oldest', () => {
    const history = createUndoStack(3);
    for (const v of ['a', 'b', 'c', 'd']) history.record(v);
    expect(history.undo('e')).toBe('d');
    expect(history.undo('d')).toBe('c');
    expect(history.undo('c')).toBe('b');
    expect(history.undo('b')).toBeNull();
  });

  it('reports nothing to undo or redo when empty', () => {
    const history = createUndoStack();
    expect(history.canUndo).toBe(false);
    expect(history.canRedo).toBe(false);
    expect(history.undo('now')).toBeNull();
  });
});
