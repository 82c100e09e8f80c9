import { describe, expect, it } from 'vitest';
import { fmt } from '../../src/ui/dom.js';

describe('fmt', () => {
  it('keeps the zeros of whole numbers and drops trailing decimal zeros', () => {
    expect(fmt(340, 0)).toBe('340');
    expect(fmt(180, 1)).toBe('180');
    expect(fmt(1.5, 3)).toBe('1.5');
    expect(fmt(0.25, 4)).toBe('0.25');
  });

  it('writes small and large numbers with a power of ten', () => {
    expect(fmt(1.1e-16, 2)).toBe('1.1 × 10⁻¹⁶');
    expect(fmt(2.6e6, 3)).toBe('2.6 × 10⁶');
  });

  it('never rounds a small number to 0: it switches to a power of ten', () => {
    expect(fmt(0.001, 2)).toBe('1.0 × 10⁻³');
    expect(fmt(0.004, 2)).toBe('4.0 × 10⁻³');
    expect(fmt(0.5, 0)).toBe('5.0 × 10⁻¹');
  });
});
