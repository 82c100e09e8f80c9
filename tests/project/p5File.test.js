import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { P5_NOTICE, p5WithoutTranslationFetch } from '../../src/project/p5File.js';

const source = readFileSync(
  new URL('../../node_modules/p5/lib/p5.min.js', import.meta.url),
  'utf8',
);

describe('p5WithoutTranslationFetch', () => {
  const shipped = p5WithoutTranslationFetch(source);
  it('removes both translation fetches and the CDN address', () => {
    expect(source).toContain('fetch(`./${');
    expect(shipped).not.toContain('fetch(`./${');
    expect(shipped).not.toContain('cdn.jsdelivr.net');
  });
  it('changes nothing else: the rest is p5.min.js byte for byte', () => {
    const body = shipped.slice(P5_NOTICE.length);
    const at = body.indexOf('Promise.resolve()');
    expect(source.startsWith(body.slice(0, at))).toBe(true);
    const tail = body.slice(at + 'Promise.resolve()'.length);
    expect(source.endsWith(tail)).toBe(true);
    expect(source.length - (body.length - 'Promise.resolve()'.length)).toBeLessThan(1200);
  });
  it('still defines p5 and its translation promise', () => {
    expect(shipped).toMatch(/static translationPromise=\w+/);
    expect(shipped.startsWith('/*! Changed by pose-interpolation')).toBe(true);
  });
  it('refuses a p5 whose translation fetch moved', () => {
    expect(() => p5WithoutTranslationFetch('console.log(1)')).toThrow(/found 0 times, not once/);
  });
});
