import { describe, expect, it } from 'vitest';
import { InputError } from '../../src/math/errors.js';
import { densify } from '../../src/math/path.js';
import { phiToR } from '../../src/math/rotation.js';
import { createStore } from '../../src/state/store.js';

describe('InputError', () => {
  it('is what bad input from people throws, in the math core and in the store', () => {
    const store = createStore();
    const attempts = [
      () => phiToR([0, NaN, 0]),
      () => densify(store.keyframes, { scheme: 'cubic', levels: 2 }),
      () => store.setLevels(9),
      () => store.setKeyframes([store.keyframes[0]]),
      () => store.loadSnapshot({ keyframes: store.keyframes, loop: 'yes' }),
      () => store.setOverlay('x', { positions: [[0, 0, NaN]], rotations: [phiToR([0, 0, 0])] }),
    ];
    for (const attempt of attempts) {
      expect(attempt).toThrow(InputError);
    }
  });

  it('stays a RangeError whose message is a sentence for people', () => {
    const error = new InputError('levels must be a whole number from 0 to 8');
    expect(error).toBeInstanceOf(RangeError);
    expect(error.message).toBe('Levels must be a whole number from 0 to 8.');
  });

  it('leaves mistakes of the calling code as TypeError', () => {
    expect(() => createStore().subscribe('not a function')).toThrow(TypeError);
    expect(() => createStore().subscribe('not a function')).not.toThrow(InputError);
  });
});
