/**
 * Keeping the student's code, and their discussion ("What went wrong, in your words"), in
 * localStorage, so a reload loses nothing. Storage can be
 * unavailable (private windows, a full quota, a blocked origin): every function here then
 * reports the problem instead of throwing, and the text on screen is never touched.
 */

/** The localStorage key of the student's code. */
export const CODE_KEY = 'pose-interpolation:self-check-code';

/** The localStorage key of the student's discussion, kept beside the code. */
export const DISCUSSION_KEY = 'pose-interpolation:self-check-discussion';

/**
 * Returns the saved code (or the text under `key`), or null when there is none or storage
 * cannot be read.
 * @param {Storage | null | undefined} [storage]
 * @param {string} [key]
 * @returns {string | null}
 */
export function loadCode(storage = globalThis.localStorage, key = CODE_KEY) {
  try {
    const value = storage?.getItem(key);
    return typeof value === 'string' ? value : null;
  } catch {
    return null;
  }
}

/**
 * Saves the code (or the text under `key`); returns null on success or a message saying why
 * it could not be saved.
 * @param {string} code
 * @param {Storage | null | undefined} [storage]
 * @param {string} [key]
 * @returns {string | null}
 */
export function saveCode(code, storage = globalThis.localStorage, key = CODE_KEY) {
  try {
    if (!storage) return 'this browser offers no local storage';
    storage.setItem(key, code);
    return null;
  } catch (error) {
    return error instanceof Error ? error.message : String(error);
  }
}

/**
 * Keeps one tab's code box and the saved code in step with the other tabs of the page. It
 * remembers `known`, the code this tab last read from or wrote to storage (the box shows
 * `fallback`, the template, while nothing is saved):
 * - `edited(text)` saves the box's text unless the saved code is no longer `known` (another
 *   tab saved newer code since): an older tab never writes over newer code; when that other
 *   tab saved at the same moment (this tab has not heard of it yet), its text wins: the
 *   coming `storage` event makes this box follow it, so both tabs end with one text. Returns
 *   { kind: 'saved' }, { kind: 'behind' } (not saved, so the newer code stays) or
 *   { kind: 'problem', problem } (storage refused).
 * - `changedElsewhere(event, shown)` takes a `storage` event: the code stored now, to show
 *   when the box holds nothing unsaved ({ kind: 'follow', text }), { kind: 'behind' } when
 *   it does (its text is not replaced), or null for an event about something else or when
 *   what is stored is what this tab last saved.
 * - `reset(text)` saves text the user chose to put back (the template), whatever is saved.
 * `key` keeps another text the same way (DISCUSSION_KEY: the discussion box).
 * @param {Storage | null} storage
 * @param {string} fallback
 * @param {string} [key]
 */
export function createCodeKeeper(storage, fallback, key = CODE_KEY) {
  let known = storage ? loadCode(storage, key) : null;
  /** The stored text as this tab last heard of it (read, written, or told by an event). */
  let heard = known;
  let behind = false;
  /** An edit was refused because another tab had saved at that moment, not yet heard of. */
  let racing = false;
  return {
    /** What the box shows with nothing unsaved: the code last read or written, or fallback. */
    get text() {
      return known ?? fallback;
    },
    /** Whether another tab saved code this box does not show (nothing is saved until reload). */
    get behind() {
      return behind;
    },
    /** @param {string} text */
    edited(text) {
      const stored = loadCode(storage, key);
      if (behind || (stored !== null && stored !== known)) {
        // Saved by another tab at the same moment (its event is still on its way): this edit
        // is not saved, and the event makes the box show that tab's text. A change this tab
        // was told of and did not show, or that is still unheard at the next edit (a frozen
        // tab's, an event never delivered), leaves it behind.
        if (!behind && !racing && stored !== heard) racing = true;
        else behind = true;
        return { kind: 'behind' };
      }
      const problem = saveCode(text, storage, key);
      if (problem) return { kind: 'problem', problem };
      known = text;
      heard = text;
      return { kind: 'saved' };
    },
    /**
     * @param {StorageEvent} event
     * @param {string} shown
     */
    changedElsewhere(event, shown) {
      if (!storage || event.storageArea !== storage || event.key !== key) return null;
      // What is stored now, not the event's value: when two tabs save at the same moment,
      // each hears of the other's text, but only the one saved last is still stored, and
      // both tabs must show that one.
      const stored = loadCode(storage, key);
      heard = stored;
      if (stored === null || stored === known) return null;
      if (behind || (shown !== (known ?? fallback) && !racing)) {
        behind = true;
        return { kind: 'behind' };
      }
      racing = false;
      known = stored;
      return { kind: 'follow', text: known };
    },
    /** @param {string} text */
    reset(text) {
      const problem = saveCode(text, storage, key);
      if (!problem) {
        known = text;
        heard = text;
        behind = false;
        racing = false;
      }
      return problem;
    },
  };
}
