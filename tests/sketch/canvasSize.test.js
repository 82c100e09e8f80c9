import { describe, expect, it } from 'vitest';
import { canvasSizeFor, MAX_HEIGHT, MIN_HEIGHT, MIN_WIDTH } from '../../src/sketch/canvasSize.js';

describe('canvasSizeFor', () => {
  it('keeps 540 px on a 1280 × 900 desktop', () => {
    expect(canvasSizeFor(1200, 900)).toEqual({ width: 1200, height: 540 });
  });

  it('is about as tall as wide on a portrait phone, and leaves room below', () => {
    const { width, height } = canvasSizeFor(374, 844);
    expect(width).toBe(374);
    expect(height).toBeLessThanOrEqual(Math.round(374 * 1.1));
    expect(height).toBeLessThan(844 * 0.6 + 1);
  });

  it('stays within its smallest and largest sizes', () => {
    expect(canvasSizeFor(100, 200)).toEqual({ width: MIN_WIDTH, height: MIN_HEIGHT });
    expect(canvasSizeFor(3800, 2160).height).toBe(MAX_HEIGHT);
  });

  it('never gets wider than its container above the smallest width', () => {
    for (const w of [MIN_WIDTH, 304.6, 375, 768, 1700]) {
      expect(canvasSizeFor(w, 900).width).toBe(Math.floor(w));
    }
  });
});
