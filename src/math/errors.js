// The one error class for bad input from people (typed, pasted, loaded or linked values).

/** `text` with a capital first letter and a full stop (kept if it ends in . ! or ?). */
export function asSentence(text) {
  const t = String(text).trim();
  if (t === '') return t;
  const first = t[0].toUpperCase() + t.slice(1);
  return /[.!?]\)?$/.test(first) ? first : `${first}.`;
}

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
