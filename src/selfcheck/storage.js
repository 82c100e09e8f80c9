/**
 * Keeping the student's code in localStorage, so a reload loses nothing. Storage can be
 * unavailable (private windows, a full quota, a blocked origin): every function here then
 * reports the problem instead of throwing, and the text on screen is never touched.
 */

/** The localStorage key of the student's code. */
export const CODE_KEY = 'pose-interpolation:self-check-code';

/** Returns the saved code, or null when there is none or storage cannot be read. */
export function loadCode(storage = globalThis.localStorage) {
  try {
    const value = storage?.getItem(CODE_KEY);
    return typeof value === 'string' ? value : null;
  } catch {
    return null;
  }
}

/** Saves the code; returns null on success or a message saying why it could not be saved. */
export function saveCode(code, storage = globalThis.localStorage) {
  try {
    if (!storage) return 'this browser offers no local storage';
    storage.setItem(CODE_KEY, code);
    return null;
  } catch (error) {
    return error instanceof Error ? error.message : String(error);
  }
}
