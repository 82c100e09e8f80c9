// What a function threw, for tests that read the error itself.

/** Returns what `fn` threw; fails when it throws nothing. */
export function thrownBy(fn) {
  try {
    fn();
  } catch (error) {
    return error;
  }
  throw new Error('nothing was thrown');
}
