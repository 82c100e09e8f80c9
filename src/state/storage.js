// The user's own setup in this browser's localStorage, and what is kept aside: a saved setup
// that cannot be read is moved to a backup key (never overwritten) until the user discards
// it. Storage may be blocked (reading window.localStorage throws), full or refused: every
// function here then reports the problem and the page goes on without saving.
import { parseState, serializeState } from './formats.js';
import { InputError, messageOf } from './messages.js';

/** The key of the user's own setup. */
export const STORAGE_KEY = 'pose-interpolation:state';
/** The key of a saved setup that could not be read, kept until the user discards it. */
export const BACKUP_KEY = 'pose-interpolation:state-unreadable';
/** What the storage is called in messages. */
export const SAVED_NAME = 'The setup saved in this browser';

/**
 * window.localStorage, or null when the browser blocks site data (reading the property then
 * throws a SecurityError) or offers no storage.
 */
export function browserStorage(win = globalThis) {
  try {
    const storage = win.localStorage;
    return storage ?? null;
  } catch {
    return null;
  }
}

/** Reads `key`: its text, null when there is none, or throws an InputError. */
function readText(storage, key) {
  try {
    return storage.getItem(key);
  } catch (err) {
    throw new InputError(
      `${SAVED_NAME} cannot be read (${err?.name || 'storage error'}: storage is blocked).`,
    );
  }
}

/** Writes `key`; returns null, or the reason it could not be written. */
function writeText(storage, key, text) {
  try {
    storage.setItem(key, text);
    return null;
  } catch (err) {
    return `The setup could not be saved in this browser (${err?.name || 'storage error'}).`;
  }
}

/** Saves a snapshot as the user's own setup; returns null, or the reason it was not saved. */
export function saveToStorage(storage, snapshot) {
  return writeText(storage, STORAGE_KEY, serializeState(snapshot));
}

/** Reads a stored text as a setup: the clean snapshot, or throws an InputError. */
export function parseSaved(text) {
  return parseState(text, SAVED_NAME);
}

/**
 * The snapshot saved by an earlier visit: null when there is none, the clean snapshot, or a
 * thrown InputError when what is stored cannot be used.
 */
export function loadFromStorage(storage) {
  const text = readText(storage, STORAGE_KEY);
  if (text === null) return null;
  return parseSaved(text);
}

/** The unreadable save kept aside, `{ text }`, or null when there is none. */
export function readBackup(storage) {
  try {
    const text = storage.getItem(BACKUP_KEY);
    return text === null ? null : { text };
  } catch {
    return null;
  }
}

/**
 * Opens this browser's saved setup. Returns one of
 *   { kind: 'none' }                     nothing saved
 *   { kind: 'saved', snapshot }          a readable setup
 *   { kind: 'unreadable', reason, kept } a save that cannot be read; `kept` says whether its
 *                                        text is now safe under BACKUP_KEY, so that saving
 *                                        over STORAGE_KEY loses nothing
 *   { kind: 'blocked', reason }          storage cannot be read at all
 */
export function openSaved(storage) {
  let text;
  try {
    text = readText(storage, STORAGE_KEY);
  } catch (err) {
    return { kind: 'blocked', reason: messageOf(err) };
  }
  if (text === null) return { kind: 'none' };
  try {
    return { kind: 'saved', snapshot: parseSaved(text) };
  } catch (err) {
    return { kind: 'unreadable', reason: messageOf(err), kept: keepAside(storage, text) };
  }
}

/**
 * Puts an unreadable text under BACKUP_KEY unless another unreadable text is already there
 * (that one is never overwritten). Returns true when `text` is safe there.
 */
export function keepAside(storage, text) {
  const backup = readBackup(storage);
  if (backup) return backup.text === text;
  return writeText(storage, BACKUP_KEY, text) === null && readBackup(storage)?.text === text;
}

/**
 * Forgets the unreadable save: the backup and, when the user's own key still holds an
 * unreadable text, that too. Returns null, or the reason it could not be removed.
 */
export function discardUnreadable(storage) {
  try {
    storage.removeItem(BACKUP_KEY);
    const text = storage.getItem(STORAGE_KEY);
    if (text !== null) {
      try {
        parseSaved(text);
      } catch {
        storage.removeItem(STORAGE_KEY);
      }
    }
    return null;
  } catch (err) {
    return `The unreadable save could not be removed (${err?.name || 'storage error'}).`;
  }
}
