import { describe, expect, it } from 'vitest';
import {
  InputError,
  MESSAGES,
  asSentence,
  listWords,
  messageOf,
  quote,
} from '../../src/state/messages.js';

describe('asSentence', () => {
  it('starts with a capital and ends with a full stop', () => {
    expect(asSentence('closed must be true or false')).toBe('Closed must be true or false.');
    expect(asSentence('Done.')).toBe('Done.');
    expect(asSentence('Really?')).toBe('Really?');
    expect(asSentence('(as typed.)')).toBe('(as typed.)');
    expect(asSentence('det R = 2 (not 1)')).toBe('Det R = 2 (not 1).');
  });
});

describe('InputError and messageOf', () => {
  it('carry a sentence, so a following sentence never runs into it', () => {
    const err = new InputError('the speed is too high');
    expect(err.message).toBe('The speed is too high.');
    expect(`${messageOf(err)} Nothing was changed.`).toBe(
      'The speed is too high. Nothing was changed.',
    );
    expect(messageOf(new TypeError('x is not a function'))).toBe('X is not a function.');
  });
});

describe('listWords and quote', () => {
  it('list with commas and a final “and”', () => {
    expect(listWords(['a'])).toBe('a');
    expect(listWords(['a', 'b', 'c'])).toBe('a, b and c');
  });

  it('quote outside values cut short, strings as they are', () => {
    expect(quote('x'.repeat(50), 10)).toBe(`“${'x'.repeat(10)}…”`);
    expect(quote(3)).toBe('“3”');
    // Numbers JSON cannot write: named as they are, not as null or 0.
    expect(quote(NaN)).toBe('“NaN”');
    expect(quote(-Infinity)).toBe('“-Infinity”');
    expect(quote(-0)).toBe('“-0”');
    expect(quote({ a: 1 })).toBe('“{"a":1}”');
  });
});

describe('MESSAGES', () => {
  it('are all whole sentences that name no internal field', () => {
    const samples = [
      MESSAGES.notAList('Keyframe 1: the position', 3),
      MESSAGES.wrongLength('Keyframe 1: the position', 3, 2),
      MESSAGES.notANumber('Keyframe 1: the position', 2),
      MESSAGES.notFinite('Keyframe 1: the position', 2, NaN),
      MESSAGES.keyframeNotObject('Keyframe 1'),
      MESSAGES.keyframeNoRotation('Keyframe 1'),
      MESSAGES.tooFar('Keyframe 1', 50),
      MESSAGES.notRotation('Keyframe 1', 2, 0.5),
      MESSAGES.keyframesNotList(),
      MESSAGES.tooFewKeyframes(2, 1, false),
      MESSAGES.tooFewKeyframes(3, 2, true),
      MESSAGES.tooManyKeyframes(25, 24),
      MESSAGES.cannotDelete(3, true),
      MESSAGES.cannotInsert(24),
      MESSAGES.noKeyframes(),
      MESSAGES.setupNotObject(),
      MESSAGES.setupVersion(2, 1),
      MESSAGES.unknownScheme('scheme', 'cubic', ['linear', 'slerp']),
      MESSAGES.levels(8),
      MESSAGES.trueOrFalse('closed'),
      MESSAGES.viewNotObject(),
      MESSAGES.unknownLayer('fog', ['path', 'object']),
      MESSAGES.layerOnOff('path'),
      MESSAGES.speed([0.05, 8]),
      MESSAGES.axisNotNumbers(),
      MESSAGES.axisZero(),
      MESSAGES.angleNotNumber(),
      MESSAGES.typedNotNumber('abc'),
      MESSAGES.textEmpty('The link'),
      MESSAGES.textTooLong('The link', 10, 5),
      MESSAGES.fileTooLarge('a.json', 10),
      MESSAGES.notJson('The link', 'Unexpected end'),
    ];
    for (const text of samples) {
      expect(text, text).toMatch(/^[A-Z“]/);
      expect(text, text).toMatch(/[.)]$/);
      expect(asSentence(text), text).toBe(text);
      expect(text, text).not.toMatch(/snapshot\.|\bview\.\w|got |\bkf\b|undefined/);
    }
  });
});
