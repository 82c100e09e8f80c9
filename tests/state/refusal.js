// Catching the message of a refusal.
import { expect } from 'vitest';
import { InputError } from '../../src/state/messages.js';

/** Runs `fn` and returns the InputError message it throws (fails if it does not throw). */
export function refusalOf(fn) {
  try {
    fn();
  } catch (err) {
    expect(err).toBeInstanceOf(InputError);
    return err.message;
  }
  throw new Error('expected an InputError');
}
