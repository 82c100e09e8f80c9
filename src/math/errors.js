// The one error class for bad input from people (typed, pasted, loaded or linked values), and
// the sentences of the mistakes the math itself refuses (densify's count, scheme and levels):
// src/state/messages.js adds them to the page's MESSAGES, so the state calls the math's
// validators for these mistakes and each has one check and one sentence.

/**
 * `text` with a capital first letter and a full stop (kept if it ends in . ! or ?).
 * @param {string} text
 */
export function asSentence(text) {
  const t = String(text).trim();
  if (t === '') return t;
  const first = t[0].toUpperCase() + t.slice(1);
  return /[.!?]\)?$/.test(first) ? first : `${first}.`;
}

/**
 * `a, b, c and d`.
 * @param {readonly unknown[]} words
 * @returns {string}
 */
export function listWords(words) {
  const w = words.map(String);
  return w.length < 2 ? w.join('') : `${w.slice(0, -1).join(', ')} and ${w.at(-1)}`;
}

/**
 * A value from outside, quoted and cut short, safe to put in a message (shown as text).
 * @param {unknown} value
 * @param {number} [max]
 * @returns {string}
 */
export function quote(value, max = 40) {
  let s;
  try {
    // A number as written (JSON would write NaN and ±Infinity as null, −0 as 0).
    if (typeof value === 'number') s = Object.is(value, -0) ? '-0' : String(value);
    else s = typeof value === 'string' ? value : (JSON.stringify(value) ?? String(value));
  } catch {
    // A BigInt, or an object that refuses to be written as JSON.
    s = typeof value === 'bigint' ? `${value}n` : Object.prototype.toString.call(value);
  }
  const cut = s.length > max ? `${s.slice(0, max)}…` : s;
  // Control characters (a binary file's bytes) are shown as escapes, never raw.
  const shown = cut.replace(/\p{Cc}/gu, (c) => `\\x${c.charCodeAt(0).toString(16).padStart(2, '0')}`); // prettier-ignore
  return `“${shown}”`;
}

/** The sentences of the mistakes the math refuses, one a kind of mistake. */
export const MATH_MESSAGES = Object.freeze({
  keyframesNotList: () => 'The keyframes must be a list.',
  /** @type {(least: number, got: number, closed: boolean) => string} */
  tooFewKeyframes: (least, got, closed) =>
    closed
      ? `A closed path needs at least ${least} keyframes, not ${got}.`
      : `At least ${least} keyframes are needed, not ${got}.`,
  /** @type {(got: number, most: number) => string} */
  tooManyKeyframes: (got, most) => `Too many keyframes: ${got}; the page takes at most ${most}.`,
  /** @type {(what: string, value: unknown, ids: readonly string[]) => string} */
  unknownScheme: (what, value, ids) =>
    `Unknown ${what} ${quote(value)}; known schemes: ${listWords(ids)}.`,
  /** @type {(most: number) => string} */
  levels: (most) => `The subdivision levels must be a whole number from 0 to ${most}.`,
});

/**
 * A value a person gave that the page cannot take; its message is a sentence saying what is
 * wrong in words for people, and nothing was changed. A RangeError, so `instanceof
 * RangeError` stays true; mistakes of the calling code (a wrong type from a programmer) stay
 * TypeError. src/state/messages.js builds the messages the state and the page share.
 */
export class InputError extends RangeError {
  /** @param {string} message */
  constructor(message) {
    super(asSentence(message));
    this.name = 'InputError';
  }
}
