import { readFileSync } from 'node:fs';
import { unzipSync, strFromU8 } from 'fflate';
import { describe, expect, it } from 'vitest';
import { buildProjectZip, siteSources } from '../../src/project/index.js';
import {
  escapeHtml,
  keyframesScript,
  projectFiles,
  resultsHtml,
} from '../../src/project/project.js';
import { defaultKeyframes } from '../helpers/app.js';
import { STUDENT_PROJECT_FILES } from './files.js';

const DATE = new Date('2026-04-09T12:00:00Z');
const PNG = new Uint8Array([137, 80, 78, 71, 13, 10, 26, 10, 1, 2, 3]);

const student = (extra = {}) => ({
  kind: /** @type {'student'} */ ('student'),
  code: 'function phiToR(phi) {\n  // é ü — as typed\n  return [[1,0,0],[0,1,0],[0,0,1]];\n}\n',
  discussion: 'Direct R <b>shrinks</b> the plane & shears it.',
  report: {
    date: DATE.toISOString(),
    summary: 'All 8 checks pass.',
    rows: [{ group: 'phiToR and RTophi', title: 'Known values', status: 'pass', error: '2.2e-16' }],
  },
  captures: [
    { scheme: 'linear', label: 'Linear, 4 levels', png: PNG },
    { scheme: 'four-point', label: '4-point, 4 levels', png: PNG },
  ],
  keyframes: defaultKeyframes(),
  levels: 4,
  closed: false,
  speed: 0.5,
  date: DATE,
  ...extra,
});

const unzip = (bytes) => unzipSync(bytes);

describe('buildProjectZip', () => {
  it('holds the site in the p5 web editor layout, in one folder', () => {
    const { name, bytes, files } = buildProjectZip(student());
    expect(name).toBe('interpolation.zip');
    expect(Object.keys(unzip(bytes)).sort()).toEqual(files.sort());
    expect(files.sort()).toEqual(STUDENT_PROJECT_FILES.map((f) => `interpolation/${f}`));
  });
  it('ships sketch.js and style.css as they are in src/project/site/', () => {
    const out = unzip(buildProjectZip(student()).bytes);
    for (const name of ['sketch.js', 'style.css']) {
      const disk = readFileSync(new URL(`../../src/project/site/${name}`, import.meta.url), 'utf8');
      expect(disk.length).toBeGreaterThan(500);
      expect(strFromU8(out[`interpolation/${name}`])).toBe(disk);
    }
  });
  it('keeps the student’s code byte for byte, non-ASCII included', () => {
    const input = student();
    const out = unzip(buildProjectZip(input).bytes);
    expect(strFromU8(out['interpolation/student.js'])).toBe(input.code);
    expect(out['interpolation/images/linear.png']).toEqual(PNG);
  });
  it('ships p5.min.js without its translation fetch and p5’s licence text', () => {
    const out = unzip(buildProjectZip(student()).bytes);
    const p5 = strFromU8(out['interpolation/p5.min.js']);
    expect(p5).not.toContain('cdn.jsdelivr.net');
    expect(p5).toContain('p5.js v2.4.0');
    expect(strFromU8(out['interpolation/p5.license.txt'])).toMatch(
      /GNU LESSER GENERAL PUBLIC LICENSE/,
    );
  });
  it('names the starter zip apart and leaves out every student part, with notes', () => {
    const { name, bytes } = buildProjectZip(student({ kind: 'starter', code: '// template' }));
    expect(name).toBe('interpolation-starter.zip');
    const out = unzip(bytes);
    expect(Object.keys(out).some((f) => f.includes('images/'))).toBe(false);
    const html = strFromU8(out['interpolation-starter/index.html']);
    expect(html).not.toContain('shrinks');
    expect(html).toContain('Say here what went wrong');
    expect(html).toContain('Run the checks on the class page');
  });
});

describe('projectFiles', () => {
  it('escapes the discussion: the student’s text is shown, never run', () => {
    const html = projectFiles(student(), siteSources())['index.html'];
    expect(html).toContain('Direct R &lt;b&gt;shrinks&lt;/b&gt; the plane &amp; shears it.');
    expect(html).not.toMatch(/\{\{[A-Z_]+\}\}/);
  });
  it('says what is missing when there is no discussion, capture or check run', () => {
    const html = projectFiles(student({ discussion: '  \n', captures: [], report: null }), siteSources())['index.html']; // prettier-ignore
    expect(html).toContain('No discussion yet');
    expect(html).toContain('No captures');
    expect(html).toContain('No check results');
  });
  it('dates the results', () => {
    expect(resultsHtml(student().report, 'student')).toContain(
      'datetime="2026-04-09T12:00:00.000Z"',
    );
  });
  it('names the code the results belong to by its SHA-256, and shows a run without results as its message', () => {
    const sha256 = 'ab'.repeat(32);
    const report = { ...student().report, sha256 };
    expect(resultsHtml(report, 'student')).toContain(
      `on the student.js of this project (SHA-256 <code>${sha256}</code>): All 8 checks pass.</p>\n<table>`,
    );
    const stopped = { ...report, summary: 'Your code was stopped: <phiToR> had not returned', rows: [] }; // prettier-ignore
    const html = resultsHtml(stopped, 'student');
    expect(html).toMatch(/: Your code was stopped: &lt;phiToR&gt; had not returned<\/p>$/);
    expect(html).not.toContain('<table>');
  });
});

describe('keyframesScript', () => {
  it('writes R as rows from the column-major matrix, every digit kept', () => {
    const keyframes = [{ position: [0.1, -2, 3], rotation: [1, 2, 3, 4, 5, 6, 7, 8, 0.30000000000000004] }]; // prettier-ignore
    const text = keyframesScript({ ...student(), keyframes });
    const run = new Function(`${text}; return { KEYFRAMES, LEVELS, CLOSED, SPEED };`);
    expect(run()).toEqual({
      KEYFRAMES: [
        {
          x: [0.1, -2, 3],
          R: [
            [1, 4, 7],
            [2, 5, 8],
            [3, 6, 0.30000000000000004],
          ],
        },
      ],
      LEVELS: 4,
      CLOSED: false,
      SPEED: 0.5,
    });
  });
});

describe('escapeHtml', () => {
  it('writes the five characters that matter as entities', () => {
    expect(escapeHtml(`<a href="x">'&'</a>`)).toBe(
      '&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;',
    );
  });
});
