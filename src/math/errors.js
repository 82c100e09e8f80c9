// The one error class for bad input from people (typed, pasted, loaded or linked values).

/**
 * A value a person gave that the page cannot take; its message says what is wrong in words
 * for people, and nothing was changed. A RangeError, so `instanceof RangeError` (and the
 * name "RangeError" in messages) stay as they were; mistakes of the calling code (a wrong
 * type from a programmer) stay TypeError.
 */
export class InputError extends RangeError {}
