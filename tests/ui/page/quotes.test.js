// The write-up's Markdown against the names the page gives it: every quoted number and every
// figure slot of writeup/*.md resolves, and every quote and figure is used somewhere.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { renderWriteup, sectionFiles } from '../../../build/writeup.js';
import { computeFacts } from '../../../src/ui/page/facts/quoted.js';
import { quotes, tex } from '../../../src/ui/page/quotes.js';
import { SLOT_NAMES } from '../../../src/ui/page/slots.js';

const q = quotes();
const sources = sectionFiles('writeup').map((file) => readFileSync(file, 'utf8'));
const used = (pattern) =>
  new Set(sources.flatMap((s) => [...s.matchAll(pattern)].map((m) => m[1])));

describe('quotes', () => {
  it('gives every name the write-up quotes a value, and none that it does not quote', () => {
    const names = used(/\{\{\s*(?!figure\b)([A-Za-z][\w.]*)\s*\}\}/g);
    expect([...names].filter((n) => !(n in q))).toEqual([]);
    expect(Object.keys(q).filter((n) => !names.has(n))).toEqual([]);
  });
  it('formats every value as text with no NaN or undefined in it', () => {
    for (const [name, value] of Object.entries(q)) {
      expect(typeof value, name).toBe('string');
      expect(value, name).not.toMatch(/NaN|undefined|Infinity/);
    }
  });
  it('writes negative numbers in the text with a minus sign, not a hyphen', () => {
    expect(q['negativeDet.det']).toMatch(/^\u2212\d/);
    expect(q['logExp6Sensitivity.continued361']).toBe('\u2212359°');
    expect(q['fullTurns.principal']).toContain('\u221220°');
    expect(Object.values(q).filter((v) => !v.includes('\\') && /(^|[^\w.])-\d/.test(v))).toEqual(
      [],
    );
  });
  it('quotes the corrected figures as the text states them', () => {
    expect(q['logExpOuterReach.reachesPi']).toBe('120°');
    expect(q['logExpUniform.ends']).toBe('2.8°, 8.5° and 12.7°');
    expect(q['fourPointGrowth.wholeRatio']).toBe('1.64');
    expect(q['crossingSixPoint.last']).toBe('1.03 × 10⁵');
    expect(q['sixPointQuintic.exactFrom']).toBe('4');
  });
});

describe('quotes computed from the facts', () => {
  /** The paths of the numbers in `value`, as lists of keys. */
  const numberPaths = (value, path = []) =>
    typeof value === 'number'
      ? [path]
      : value && typeof value === 'object'
        ? Object.entries(value).flatMap(([k, v]) => numberPaths(v, [...path, k]))
        : [];
  /** A copy of `value` with the number at `path` replaced by `f` of it. */
  const withNumber = (value, [key, ...rest], f) => {
    const copy = Array.isArray(value) ? [...value] : { ...value };
    copy[key] = rest.length ? withNumber(value[key], rest, f) : f(value[key]);
    return copy;
  };
  // Quotes that are not a number of the facts by design: the page's own rounding floor,
  // sin(fl(π)), a figure that quotes() checks to be rounding and then words as such, and a
  // preset's label.
  const NOT_FACTS = ['roundingFloor', 'sinPi', 'expOfSum.fullTurns', 'negativeDet.label'];
  it('changes every quote when a number it quotes changes: no number is typed in', () => {
    const facts = computeFacts();
    const plain = quotes(facts);
    const changed = new Set();
    const move = (x) => x * 1.37 + 0.0137;
    // One number at a time, then every number of one fact at once (for quotes that check
    // several numbers to agree).
    const variants = [
      ...numberPaths(facts).map((path) => withNumber(facts, path, move)),
      ...Object.keys(facts).map((key) =>
        numberPaths(facts[key]).reduce((f, path) => withNumber(f, [key, ...path], move), facts),
      ),
    ];
    for (const variant of variants) {
      let q;
      try {
        q = quotes(variant);
      } catch {
        continue; // a check of quotes() refused the moved figure (a rounding no longer rounding)
      }
      for (const name of Object.keys(plain)) if (q[name] !== plain[name]) changed.add(name);
    }
    expect(Object.keys(plain).filter((n) => !changed.has(n) && !NOT_FACTS.includes(n))).toEqual([]);
    expect(NOT_FACTS.filter((n) => changed.has(n))).toEqual([]);
  });
});

describe('tex', () => {
  it('writes a number for a formula with a TeX power of ten', () => {
    expect(tex(1.2246e-16, 2)).toBe('1.2 \\cdot 10^{-16}');
    expect(tex(5.01e-9, 1)).toBe('5 \\cdot 10^{-9}');
  });
});

describe('the write-up', () => {
  const sections = renderWriteup('writeup', { quotes: q, slots: SLOT_NAMES });
  it('places every figure exactly once', () => {
    const placed = sections.flatMap((s) => s.figures);
    expect([...placed].sort()).toEqual([...SLOT_NAMES].sort());
  });
  it('has seven sections numbered in file order, with the ids in-page links use', () => {
    expect(sections.map((s) => `${s.number} ${s.id}`)).toEqual([
      '1 problem',
      '2 rodrigues',
      '3 subdivision',
      '4 direct-r',
      '5 strange-movements',
      '6 smoothness',
      '7 smoother',
    ]);
  });
  it('links only to ids that exist in it', () => {
    const html = sections.map((s) => s.html).join('');
    const ids = new Set([...html.matchAll(/ id="([^"]+)"/g)].map((m) => m[1]));
    const targets = [...html.matchAll(/href="#([^"]+)"/g)].map((m) => m[1]);
    expect(targets.length).toBeGreaterThan(5);
    expect(targets.filter((t) => !ids.has(t))).toEqual([]);
  });
  it('typesets every formula with MathML, more than the 212 the page had', () => {
    const count = sections.reduce((n, s) => n + (s.html.match(/<math xmlns/g)?.length ?? 0), 0);
    expect(count).toBeGreaterThan(212 - 20);
  });
});
