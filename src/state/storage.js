// The user's own setup in this browser's localStorage, and what is kept aside: a saved setup
// that cannot be read is copied to a backup key of its own (never overwritten; a second,
// different one gets the next key) until the user discards it. Storage may be blocked (reading window.localStorage throws), full or refused: every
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
 * window.localStorage (or `name`, 'sessionStorage'), or null when the browser blocks site
 * data (reading the property then throws a SecurityError) or offers no storage.
 * @param {{ localStorage?: Storage | null, sessionStorage?: Storage | null }} [win] a window
 * @param {'localStorage' | 'sessionStorage'} [name]
 */
export function browserStorage(win = globalThis, name = 'localStorage') {
  try {
    const storage = win[name];
    return storage ?? null;
  } catch {
    return null;
  }
}

/**
 * Reads `key`: its text, null when there is none, or throws an InputError.
 * @param {Storage} storage
 * @param {string} key
 */
function readText(storage, key) {
  try {
    return storage.getItem(key);
  } catch (err) {
    throw new InputError(
      `${SAVED_NAME} cannot be read (${/** @type {Error | undefined} */ (err)?.name || 'storage error'}: storage is blocked).`,
    );
  }
}

/**
 * Writes `key`; returns null, or the reason it could not be written.
 * @param {Storage} storage
 * @param {string} key
 * @param {string} text
 */
function writeText(storage, key, text) {
  try {
    storage.setItem(key, text);
    return null;
  } catch (err) {
    return `The setup could not be saved in this browser (${/** @type {Error | undefined} */ (err)?.name || 'storage error'}).`;
  }
}

/**
 * Saves a snapshot as the user's own setup; returns null, or the reason it was not saved.
 * @param {Storage} storage
 * @param {import('./snapshot.js').Snapshot} snapshot
 */
export function saveToStorage(storage, snapshot) {
  return writeText(storage, STORAGE_KEY, serializeState(snapshot));
}

/**
 * Reads a stored text as a setup: the clean snapshot, or throws an InputError.
 * @param {string} text
 */
export function parseSaved(text) {
  return parseState(text, SAVED_NAME);
}

/**
 * The key of the n-th unreadable save kept aside (n from 1: the first is BACKUP_KEY).
 * @param {number} n
 */
export function backupKey(n) {
  return n === 1 ? BACKUP_KEY : `${BACKUP_KEY}-${n}`;
}

/**
 * Whether `key` is one of the backup keys.
 * @param {string} key
 */
export function isBackupKey(key) {
  return key === BACKUP_KEY || Boolean(key?.startsWith(`${BACKUP_KEY}-`));
}

/** Most unreadable saves kept aside at once; one more pauses saving until one is discarded. */
export const MAX_BACKUPS = 8;

/**
 * The unreadable saves kept aside, oldest first, as `{ key, text }` (none when unreadable).
 * @param {Storage} storage
 */
export function readBackups(storage) {
  const backups = [];
  try {
    for (let n = 1; n <= MAX_BACKUPS; n++) {
      const text = storage.getItem(backupKey(n));
      if (text !== null) backups.push({ key: backupKey(n), text });
    }
  } catch {
    return [];
  }
  return backups;
}

/**
 * The first unreadable save kept aside, `{ key, text }`, or null when there is none.
 * @param {Storage} storage
 */
export function readBackup(storage) {
  return readBackups(storage)[0] ?? null;
}

/**
 * Opens this browser's saved setup. Returns one of
 *   { kind: 'none' }                     nothing saved
 *   { kind: 'saved', snapshot }          a readable setup
 *   { kind: 'unreadable', reason, text, key }
 *                                        a save that cannot be read; `key` is the backup key
 *                                        its text is now safe under (so that saving over
 *                                        STORAGE_KEY loses nothing), or null
 *   { kind: 'blocked', reason }          storage cannot be read at all
 * @param {Storage} storage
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
    return { kind: 'unreadable', reason: messageOf(err), text, key: keepAside(storage, text) };
  }
}

/**
 * Puts an unreadable text aside under a backup key of its own: the key already holding the
 * same text, or the first free one (a text kept there is never overwritten). Returns the key
 * `text` is safe under, or null when it could not be kept (storage full, MAX_BACKUPS kept).
 * @param {Storage} storage
 * @param {string} text
 */
export function keepAside(storage, text) {
  const backups = readBackups(storage);
  const same = backups.find((b) => b.text === text);
  if (same) return same.key;
  for (let n = 1; n <= MAX_BACKUPS; n++) {
    const key = backupKey(n);
    if (backups.some((b) => b.key === key)) continue;
    if (writeText(storage, key, text) !== null) return null;
    return readBackups(storage).some((b) => b.key === key && b.text === text) ? key : null;
  }
  return null;
}

/**
 * Forgets one unreadable save, `{ key, text }` as the banner shows it: its backup key, when
 * that still holds this text, and the user's own key when it holds this same text. Nothing
 * else is removed (another unreadable save stays until it is discarded too). Returns null,
 * or the reason it could not be removed.
 * @param {Storage} storage
 * @param {{ key: string | null, text: string }} unreadable
 */
export function discardUnreadable(storage, { key, text }) {
  try {
    if (key !== null && storage.getItem(key) === text) storage.removeItem(key);
    if (storage.getItem(STORAGE_KEY) === text) storage.removeItem(STORAGE_KEY);
    return null;
  } catch (err) {
    return `The unreadable save could not be removed (${/** @type {Error | undefined} */ (err)?.name || 'storage error'}).`;
  }
}
