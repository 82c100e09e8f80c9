import { describe, expect, it } from 'vitest';
import { sha256Base64 } from '../../src/grade/codeKey.js';
import { gradesDocument, gradesTableHtml } from '../../src/grade/report.js';

const grade = (extra) => ({ file: 'a.zip', problem: '', checksPassed: 7, checksTotal: 8, subdivides: { subdivide: '6/7', subdivideLinear: 'missing', subdivideDirect: 'missing' }, words: 3, captures: [{ path: 'interpolation/images/linear.png', bytes: new Uint8Array() }], codeSha256: 'ab', key: 'k', sameCodeAs: [], failed: [{ group: 'subdivide', title: 'The end rule', what: 'ends', worst: 'frame 5 <differs>', hint: { text: 'Repeat the end value.', anchor: '#subdivision', linkText: 'Subdivision: the rules' } }], discussion: '</blockquote><script>alert(1)</script>', root: 'interpolation/', ...extra }); // prettier-ignore

describe('gradesTableHtml', () => {
  it('escapes every text of a submission and sorts "passed/total" by its fraction', () => {
    const html = gradesTableHtml([grade({ file: '<b>x</b>.zip' })], { pageUrl: 'https://class.example/', captureUrl: () => 'submissions/a/interpolation/images/linear.png' }); // prettier-ignore
    expect(html).not.toMatch(/<script>|<b>x/);
    expect(html).toContain('&lt;/blockquote&gt;&lt;script&gt;alert(1)&lt;/script&gt;');
    expect(html).toContain('frame 5 &lt;differs&gt;');
    expect(html).toContain(
      '<a href="https://class.example/#subdivision">Subdivision: the rules</a>',
    );
    expect(html).toContain(`data-sort="${6 / 7}">6/7</td><td data-sort="-1">missing</td>`);
    expect(html).toContain('<img src="submissions/a/interpolation/images/linear.png" alt="images/linear.png" />'); // prettier-ignore
  });

  it('names the hint’s section without a link when there is no class page to link to', () => {
    expect(gradesTableHtml([grade()])).toContain('Repeat the end value. (Subdivision: the rules)');
  });
});

describe('gradesDocument', () => {
  it('runs only its sorting script, allowed by its hash', async () => {
    const html = await gradesDocument([grade()], { date: new Date('2026-05-01T00:00:00Z') });
    const scripts = [...html.matchAll(/<script>([\s\S]*?)<\/script>/g)].map((m) => m[1]);
    expect(scripts).toHaveLength(1);
    const policy = /http-equiv="Content-Security-Policy" content="([^"]*)"/.exec(html)[1];
    expect(policy).toContain(`script-src 'sha256-${await sha256Base64(scripts[0])}'`);
    expect(policy).toMatch(/^default-src 'none';/);
    expect(html).toContain(
      '1 submission graded on Fri, 01 May 2026 00:00:00 GMT, 0 with a problem.',
    );
  });
});
