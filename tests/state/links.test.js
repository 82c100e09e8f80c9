import { describe, expect, it } from 'vitest';
import { MAX_TEXT_LENGTH } from '../../src/math/limits.js';
import { serializeState } from '../../src/state/formats.js';
import {
  fromBase64Url,
  linkFor,
  readLink,
  toBase64Url,
  withoutLink,
} from '../../src/state/links.js';
import { PAGE, snapshot } from './fixtures.js';
import { refusalOf } from './refusal.js';

describe('toBase64Url and fromBase64Url', () => {
  it('round-trip any text, including non-ASCII', () => {
    for (const text of ['', 'a', 'ab', 'abc', '‖RᵀR − I‖ θ≈π', 'x'.repeat(100_000)]) {
      expect(fromBase64Url(toBase64Url(text))).toBe(text);
    }
  });

  it('use only characters that need no escaping in a URL', () => {
    expect(toBase64Url('??>>~~ÿÿ')).toMatch(/^[A-Za-z0-9_-]+$/);
  });

  it('refuse characters and lengths base64 cannot have', () => {
    const damaged =
      'The link is damaged: its state part has characters or a length base64 cannot have.';
    expect(refusalOf(() => fromBase64Url('abc$'))).toBe(damaged);
    expect(refusalOf(() => fromBase64Url('abcde'))).toBe(damaged);
  });

  it('refuse bytes that are not UTF-8 text', () => {
    expect(refusalOf(() => fromBase64Url('_w'))).toBe('The link is damaged: its state part is not text.'); // prettier-ignore
  });
});

describe('linkFor and readLink', () => {
  it('carry a snapshot through a page address exactly, to the last digit', () => {
    const s = snapshot();
    s.keyframes[1].position = [0.1 + 0.2, 1 / 3, -Math.PI * 1e-7];
    const link = linkFor(s, PAGE + '#rodrigues');
    expect(link.startsWith(PAGE + '?state=')).toBe(true);
    expect(readLink(link)).toEqual({ version: 1, ...s });
  });

  it('keep the other parameters of the address', () => {
    const link = linkFor(snapshot(), PAGE + '?lang=en');
    expect(new URL(link).searchParams.get('lang')).toBe('en');
    expect(withoutLink(link)).toBe(PAGE + '?lang=en');
  });

  it('return null for an address with no setup', () => {
    expect(readLink(PAGE)).toBe(null);
  });

  it('refuse a link cut short, with a message about the link', () => {
    const link = linkFor(snapshot(), PAGE);
    expect(refusalOf(() => readLink(link.slice(0, -40)))).toMatch(/^The link /);
  });

  it('refuse a tampered link whose matrix was changed', () => {
    const s = snapshot();
    s.keyframes[0].rotation[0] = 2;
    const code = toBase64Url(serializeState(s));
    expect(refusalOf(() => readLink(`${PAGE}?state=${code}`))).toMatch(
      /^Keyframe 1: the matrix is not a rotation/,
    );
  });

  it('refuse a link with NaN written into it', () => {
    const text = serializeState(snapshot()).replace('"levels":4', '"levels":NaN');
    expect(refusalOf(() => readLink(`${PAGE}?state=${toBase64Url(text)}`))).toMatch(
      /^The link is not valid JSON/,
    );
  });

  it('refuse an empty setup parameter', () => {
    expect(refusalOf(() => readLink(`${PAGE}?state=`))).toBe('The link is empty.');
  });

  it('refuse a link longer than any setup before decoding it', () => {
    const code = 'A'.repeat(Math.ceil((MAX_TEXT_LENGTH * 4) / 3) + 4);
    expect(refusalOf(() => readLink(`${PAGE}?state=${code}`))).toBe(
      'The link is too long to be a setup of this page.',
    );
  });

  it('refuse script put in a setting, as text in a sentence', () => {
    const s = { ...snapshot(), scheme: '<img src=x onerror=alert(1)>' };
    const code = toBase64Url(serializeState(s));
    expect(refusalOf(() => readLink(`${PAGE}?state=${code}`))).toBe(
      'Unknown scheme “<img src=x onerror=alert(1)>”; known schemes: linear, four-point, ' +
        'direct-r, slerp, log-exp, six-point, log-exp-6 and b-spline.',
    );
  });
});
