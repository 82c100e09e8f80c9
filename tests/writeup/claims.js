// The claims tests' frame: each test quotes a sentence of one section of the write-up, as its
// source reads (placeholders included), and computes it with src/math. The quote must still be
// in the section, the quotes must come in the order of the text, and every placeholder of the
// section must stand in some quote: a number added to the text without a test fails here.
import { readFileSync } from 'node:fs';
import { expect, it } from 'vitest';

/** Whitespace as one space, so that a quote may span the source's line breaks. */
const squeeze = (/** @type {string} */ text) => text.replace(/\s+/g, ' ');

/**
 * The claims of the section `file`: `claim(quote, check)` is one test, `everyNumberQuoted()`
 * the test that the quotes cover the section.
 * @param {string} file e.g. 'writeup/02-rodrigues.md'
 */
export function claimsOf(file) {
  const source = squeeze(readFileSync(file, 'utf8'));
  /** @type {string[]} */
  const quotes = [];
  return {
    /**
     * A test named by `quote`, which must be in the section, running `check`.
     * @param {string} quote
     * @param {() => void} check
     */
    claim(quote, check) {
      quotes.push(quote);
      it(quote, () => {
        expect(source, `no longer in ${file}`).toContain(squeeze(quote));
        check();
      });
    },
    /** The test that every placeholder of the section is quoted, and the quotes in order. */
    everyNumberQuoted() {
      it(`quotes every {{placeholder}} of ${file}, in the order of the text`, () => {
        const names = [...source.matchAll(/\{\{\s*(?!figure\b)([\w.]+)\s*\}\}/g)].map((m) => m[1]);
        const quoted = quotes.join(' ');
        expect(names.filter((name) => !quoted.includes(`{{${name}}}`))).toEqual([]);
        const at = quotes.map((q) => source.indexOf(squeeze(q)));
        expect(at, 'quotes out of the order of the text').toEqual([...at].sort((a, b) => a - b));
      });
    },
  };
}
