import { describe, expect, it } from 'vitest';
import { listWords } from '../../src/math/errors.js';
import { SCHEME_IDS } from '../../src/math/schemes.js';
import { MAX_TEXT_LENGTH } from '../../src/state/limits.js';
import { serializeState } from '../../src/state/formats.js';
import {
  MAX_LINK_LENGTH,
  fromBase64Url,
  isLinkHash,
  isOldLink,
  linkFor,
  readLink,
  toBase64Url,
  withoutLink,
} from '../../src/state/links.js';
import { phiToR } from '../../src/math/rotation.js';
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
    expect(link).toMatch(new RegExp(`^${PAGE}#state=[A-Za-z0-9_-]+$`));
    expect(readLink(link)).toEqual({ version: 1, ...s });
  });

  it('carry the setup in the fragment, so the server is asked for the page alone', () => {
    const s = snapshot();
    // 24 keyframes turned about oblique axes, every digit kept: over 8 KiB of link.
    s.keyframes = Array.from({ length: 24 }, (_, i) => ({
      position: [Math.sin(i) * 3, Math.cos(i) / 3, (i + 1) / 9],
      rotation: Array.from(phiToR([Math.sin(i), Math.cos(i), i / 10])),
    }));
    const link = linkFor(s, PAGE + '?lang=en');
    const url = new URL(link);
    // What a server sees (and logs): the path and the query, never the fragment.
    expect(url.pathname + url.search).toBe(new URL(PAGE).pathname + '?lang=en');
    expect(link.length).toBeGreaterThan(MAX_LINK_LENGTH);
    expect(readLink(link)).toEqual({ version: 1, ...s });
  });

  it('still read links made with the setup in the query, and say they are old', () => {
    const s = snapshot();
    const old = `${PAGE}?state=${toBase64Url(serializeState(s))}#near-pi`;
    expect(isOldLink(old)).toBe(true);
    expect(readLink(old)).toEqual({ version: 1, ...s });
    expect(withoutLink(old)).toBe(`${PAGE}#near-pi`);
    expect(isOldLink(linkFor(s, PAGE))).toBe(false);
  });

  it('tell a fragment that carries a setup from a section of the page', () => {
    expect(isLinkHash('#state=abc')).toBe(true);
    expect(isLinkHash('#near-pi')).toBe(false);
    expect(isLinkHash('#statement')).toBe(false);
    expect(isLinkHash('')).toBe(false);
    expect(withoutLink(`${PAGE}#near-pi`)).toBe(`${PAGE}#near-pi`);
    expect(withoutLink(linkFor(snapshot(), PAGE))).toBe(PAGE);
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
      `Unknown scheme “<img src=x onerror=alert(1)>”; known schemes: ${listWords(SCHEME_IDS)}.`,
    );
  });
});
