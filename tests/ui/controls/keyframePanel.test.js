import { describe, expect, it } from 'vitest';
import { fromAxisAngleDegrees, toAxisAngleDegrees } from '../../../src/state/keyframes.js';
import { createStore } from '../../../src/state/store.js';
import { formatCell, readTypedNumber, textFor } from '../../../src/ui/controls/keyframePanel.js';

describe('readTypedNumber', () => {
  it('reads every digit typed, a comma as a decimal point, and exponents', () => {
    expect(readTypedNumber('1.234567')).toEqual({ value: 1.234567 });
    expect(readTypedNumber(' 0,004 ')).toEqual({ value: 0.004 });
    expect(readTypedNumber('1,2345')).toEqual({ value: 1.2345 });
    expect(readTypedNumber('-2e-3')).toEqual({ value: -0.002 });
    expect(readTypedNumber('33.33')).toEqual({ value: 33.33 });
    expect(readTypedNumber('5.')).toEqual({ value: 5 });
  });

  it('refuses what is not a number, saying so', () => {
    for (const text of ['', 'abc', '1.2.3', '--1', 'Infinity', '0x10', '1,5,5', '1.000,5']) {
      expect(readTypedNumber(text), text).toEqual({ problem: `“${text}” is not a number.` });
    }
  });

  it('refuses a number too large for a float64 (1e999)', () => {
    expect(readTypedNumber('1e999')).toEqual({ problem: '“1e999” is too large.' });
  });

  it('refuses a comma before three digits, which reads as a thousand or as one', () => {
    expect(readTypedNumber('1,000').problem).toBe(
      '“1,000” could mean 1000 or 1.000: type it without the comma, or with a decimal point.',
    );
    expect(readTypedNumber('-12,500').problem).toMatch(/could mean -12500 or -12\.500/);
    // A leading zero cannot be a thousands separator's: 0,004 is taken.
    expect(readTypedNumber('0,500')).toEqual({ value: 0.5 });
  });
});

describe('formatCell', () => {
  it('rounds to the column’s digits and never shows -0', () => {
    expect(formatCell(1.234567, 2)).toBe('1.23');
    expect(formatCell(-0.0001, 2)).toBe('0.00');
  });
});

describe('textFor', () => {
  it('shows what was typed while the value is the one typed', () => {
    expect(textFor({ text: '1.234567', value: 1.234567 }, 1.234567, 2)).toBe('1.234567');
    expect(textFor({ text: '0.004', value: 0.004 }, 0.004, 2)).toBe('0.004');
  });

  it('shows a typed angle as typed after the trip through R and back', () => {
    const R = fromAxisAngleDegrees([0.3, -0.5, 0.8], 33.33);
    const { angle } = toAxisAngleDegrees(R);
    expect(Math.abs(angle - 33.33)).toBeLessThan(1e-9);
    expect(textFor({ text: '33.33', value: 33.33 }, angle, 1)).toBe('33.33');
  });

  it('rounds again once the value has changed (a drag, an undo)', () => {
    expect(textFor({ text: '1.234567', value: 1.234567 }, 1.5, 2)).toBe('1.50');
    expect(textFor(undefined, 1.234567, 2)).toBe('1.23');
  });
});

describe('a typed value in the store', () => {
  it('is kept to the last digit, and committing it again adds no undo step', () => {
    const store = createStore();
    const position = store.keyframes[1].position.slice();
    position[0] = 1.234567;
    store.updateKeyframe(1, { position });
    store.updateKeyframe(1, { position });
    expect(store.keyframes[1].position[0]).toBe(1.234567);
    store.undo();
    expect(store.canUndo).toBe(false);
  });
});
