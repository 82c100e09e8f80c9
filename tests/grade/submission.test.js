import { strToU8, zipSync } from 'fflate';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { buildProjectZip } from '../../src/project/index.js';
import {
  countWords,
  discussionOf,
  htmlToText,
  readSubmission,
} from '../../src/grade/submission.js';
import { readZip, ZipRefused } from '../../src/grade/zip.js';
import { PNG, projectInput } from './projects.js';

const entriesOf = (files) => readZip(zipSync(files));

describe('readSubmission', () => {
  it('reads back the code, the discussion and the captures that "Download my project" wrote', () => {
    const discussion =
      'Direct R <b>shrinks</b> the plane & shears it: "det < 1".\n<script>alert(1)</script>';
    const code = 'function phiToR(phi) {\n  // é ü — as typed\n}\n';
    const s = readSubmission(readZip(buildProjectZip(projectInput(code, discussion)).bytes));
    expect(s.code).toBe(code);
    expect(s.root).toBe('interpolation/');
    expect(s.discussion).toBe(discussion);
    expect(s.words).toBe(10);
    expect(s.captures.map((c) => c.path)).toEqual(['interpolation/images/four-point.png', 'interpolation/images/linear.png']); // prettier-ignore
    // The first zip made loads p5.min.js (1.1 MB) into the project's files.
  }, 60_000);

  it('finds no discussion in a project without one (the page writes a note instead)', () => {
    const s = readSubmission(readZip(buildProjectZip(projectInput('x', '')).bytes));
    expect(s.discussion).toBe('');
    expect(s.words).toBe(0);
  });

  it('takes the shallowest student.js, and its folder’s index.html and images', () => {
    const s = readSubmission(
      entriesOf({
        'a/b/student.js': strToU8('deep'),
        'a/student.js': strToU8('top'),
        'a/index.html': strToU8('<div class="discussion">one two</div>'),
        'a/images/x.png': PNG,
        'a/images/fake.png': strToU8('not a png'),
        'a/b/images/y.png': PNG,
      }),
    );
    expect([s.code, s.discussion, s.captures.map((c) => c.path)]).toEqual(['top', 'one two', ['a/images/x.png']]); // prettier-ignore
  });

  it('says so when there is no student.js, or it is not UTF-8', () => {
    expect(() => readSubmission(entriesOf({ 'a/index.html': strToU8('') }))).toThrow(/holds no student\.js/); // prettier-ignore
    expect(() => readSubmission(entriesOf({ 'student.js': new Uint8Array([0xff, 0xfe, 0x41]) }))).toThrow(ZipRefused); // prettier-ignore
  });
});

describe('htmlToText', () => {
  it('drops tags of a hand-edited page and decodes numeric and named references', () => {
    expect(htmlToText('a<img src=x onerror=alert(1)>b &#x3C;i&#62; &amp;amp; &nbsp;&bogus; &#0;')).toBe('ab <i> &amp; \u00a0&bogus; \ufffd'); // prettier-ignore
  });
});

describe('discussionOf', () => {
  it('reads the first discussion block only', () => {
    expect(discussionOf('<div class="discussion">\n a &lt;b&gt; \n</div><div class="discussion">x</div>')).toBe('a <b>'); // prettier-ignore
  });
  it('reads as the regular expressions /<div…>([\\s\\S]*?)<\\/div>/i and /<[^>]*>/g do, on any text of tags', () => {
    const lazy = (html) => {
      const m = /<div\s+class="discussion"\s*>([\s\S]*?)<\/div>/i.exec(html);
      // The tags gone (nothing of them is left for htmlToText), then its references decoded.
      return m ? htmlToText(m[1].replace(/<br\s*\/?>/gi, '\n').replace(/<[^>]*>/g, '')).trim() : ''; // prettier-ignore
    };
    const piece = fc.constantFrom('<', '>', '<div class="discussion">', '<DIV class="discussion" >', '</div>', '</DIV>', '<b>', 'a', ' ', '<br>', '&lt;'); // prettier-ignore
    fc.assert(fc.property(fc.array(piece, { maxLength: 30 }), (parts) => discussionOf(parts.join('')) === lazy(parts.join(''))), { numRuns: 500 }); // prettier-ignore
  });
  it('reads 4 MB of “<” without “>”, and 2 MB of opening tags without an end, at once', () => {
    // Each took time growing as the square of its length: 80 000 “<” took 6 s.
    const open = '<div class="discussion">';
    expect(discussionOf(`${open}a${'<'.repeat(4 * 2 ** 20)}</div>`)).toBe(`a${'<'.repeat(4 * 2 ** 20)}`); // prettier-ignore
    expect(discussionOf(open.repeat(2 ** 21 / open.length))).toBe('');
  });
});

describe('countWords', () => {
  it('counts runs with a letter or a digit, in any script, not lone punctuation', () => {
    expect(countWords('  R — is  not a rotation (det ≈ 0.8); 3 éléments 行列 ')).toBe(10);
    expect(countWords('')).toBe(0);
  });
});
