// The grader on a class folder made by the page's own "Download my project" (buildProjectZip),
// graded by `npm run grade`'s module in worker threads, in the page's engine.
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { strToU8, unzipSync, zipSync } from 'fflate';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { buildProjectZip } from '../../src/project/index.js';
import { COLUMNS } from '../../src/grade/csv.js';
import { gradeFolder } from '../../scripts/grade/folder.js';
import { ENDLESS, NAIVE, NAIVE_UNGUARDED } from '../selfcheck/students.js';
import { ALL_CORRECT } from '../selfcheck/subdivideStudents.js';
import { parseCsv, projectInput } from './projects.js';

const zipOf = (code, discussion = '') => buildProjectZip(projectInput(code, discussion)).bytes;

/** A project zip with more files in it. */
function withFiles(code, files) {
  return zipSync({ ...unzipSync(zipOf(code)), ...files });
}

const COPY = `// My own work, honest.\n${ALL_CORRECT.replace(/\n {2}/g, '\n\t').replace(/;\n/g, '; /* step */\n')}`; // prettier-ignore
const MEMORY_AT_START = 'const kept = [];\nfor (;;) kept.push(new ArrayBuffer(64 * 2 ** 20));\nfunction phiToR(phi) {}\nfunction RTophi(R) {}'; // prettier-ignore
const MEMORY = 'const kept = [];\nfunction phiToR(phi) { for (;;) kept.push(new ArrayBuffer(64 * 2 ** 20)); }\nfunction RTophi(R) { return [0, 0, 0]; }'; // prettier-ignore

let folder;
let result;
let csv;
let html;

beforeAll(async () => {
  folder = mkdtempSync(join(tmpdir(), 'grade-'));
  const put = (name, bytes) => writeFileSync(join(folder, name), bytes);
  put(
    'naive.zip',
    zipOf(NAIVE_UNGUARDED, 'Direct R <script>alert("x")</script> shrinks the plane.'),
  );
  put('naive-guarded.zip', zipOf(NAIVE));
  put('correct.zip', zipOf(ALL_CORRECT, 'Averaging R is not a rotation.'));
  put('copy of correct.zip', zipOf(COPY));
  put('broken.zip', zipOf(ALL_CORRECT).subarray(0, 5000));
  put(
    'bomb.zip',
    withFiles(ALL_CORRECT, { 'interpolation/zeros.bin': new Uint8Array(40 * 2 ** 20) }),
  );
  put('escape.zip', withFiles(ALL_CORRECT, { '../../evil.js': strToU8('alert(1)') }));
  put('endless.zip', zipOf(ENDLESS));
  put('memory.zip', zipOf(MEMORY));
  put('memory-at-start.zip', zipOf(MEMORY_AT_START));
  put('=formula.zip', zipOf(ALL_CORRECT));
  put('notes.txt', strToU8('not a zip, not graded'));
  result = await gradeFolder(folder, { workers: 2 });
  csv = parseCsv(readFileSync(join(folder, 'grades.csv'), 'utf8'));
  html = readFileSync(join(folder, 'grades.html'), 'utf8');
}, 120_000);

afterAll(() => rmSync(folder, { recursive: true, force: true }));

describe('gradeFolder', () => {
  it('writes one row a zip, with the columns in order', () => {
    expect(csv.header).toEqual([...COLUMNS]);
    expect(Object.keys(csv.rows).sort()).toEqual(["'=formula.zip", 'bomb.zip', 'broken.zip', 'copy of correct.zip', 'correct.zip', 'endless.zip', 'escape.zip', 'memory-at-start.zip', 'memory.zip', 'naive-guarded.zip', 'naive.zip']); // prettier-ignore
  });

  it('finds 4/8 for the naive code, whatever the zip’s own report says', () => {
    expect(csv.rows['naive.zip']).toMatchObject({ checks_passed: '4', checks_total: '8', subdivide: 'missing', subdivideLinear: 'missing', subdivideDirect: 'missing', captures: '2', problem: '' }); // prettier-ignore
    // The zip's own report claimed "All 8 checks pass"; the guarded naive code passes 5.
    expect(csv.rows['naive-guarded.zip'].checks_passed).toBe('5');
  });

  it('finds 8/8 with every subdivide passing for the correct code', () => {
    expect(csv.rows['correct.zip']).toMatchObject({ checks_passed: '8', checks_total: '8', subdivide: '7/7', subdivideLinear: '6/6', subdivideDirect: '7/7', discussion_words: '6', captures: '2', problem: '' }); // prettier-ignore
  });

  it('names the copy, with other whitespace and comments, in same_code_as both ways', () => {
    const copy = csv.rows['copy of correct.zip'];
    expect(copy).toMatchObject({ checks_passed: '8', subdivide: '7/7' });
    expect(copy.code_sha256).not.toBe(csv.rows['correct.zip'].code_sha256);
    // A cell starting with = is written after a quote (csv.js).
    expect(copy.same_code_as).toBe("'=formula.zip; correct.zip");
    expect(csv.rows['correct.zip'].same_code_as).toBe("'=formula.zip; copy of correct.zip");
    expect(csv.rows['naive.zip'].same_code_as).toBe('');
  });

  it('gives the broken zip and the zip bomb a problem, and grades nothing of them', () => {
    expect(csv.rows['broken.zip'].problem).toMatch(/^It is not a zip file/);
    expect(csv.rows['bomb.zip'].problem).toBe('interpolation/zeros.bin inflates to more than the 16 MB a file may have: a zip bomb or a file no submission needs. Nothing of the zip was kept.'); // prettier-ignore
    for (const file of ['broken.zip', 'bomb.zip']) expect(csv.rows[file].checks_passed).toBe('');
    expect(existsSync(join(folder, 'submissions', 'bomb'))).toBe(false);
  });

  it('refuses a zip with a path out of its folder, writing nothing of it', () => {
    expect(csv.rows['escape.zip'].problem).toMatch(/leaves its folder \(\.\.\/\.\.\/evil\.js\)/);
    expect(existsSync(join(folder, '..', 'evil.js'))).toBe(false);
    expect(existsSync(join(folder, 'submissions', 'escape'))).toBe(false);
  });

  it('stops code that loops or fills memory, with a sentence, and grades the rest', () => {
    expect(csv.rows['endless.zip'].problem).toMatch(/^student\.js could not be checked: Your code was stopped: phiToR had not returned from its first call, with phi = \[.*\], after 112 times the work of the largest call of a correct solution/); // prettier-ignore
    expect(csv.rows['memory-at-start.zip'].problem).toMatch(/^student\.js could not be checked: Your code ran out of memory while it was being defined: .* \(line 2\)/); // prettier-ignore
    // A call that runs out of memory fails its checks, each with the sentence the page shows.
    expect(csv.rows['memory.zip']).toMatchObject({ problem: '', checks_passed: '0' });
    expect(html).toContain('phiToR ran out of memory');
  });

  it('defuses a file name a spreadsheet would run as a formula', () => {
    expect(csv.rows["'=formula.zip"].checks_passed).toBe('8');
  });

  it('unzips each graded submission, and links its site and captures from grades.html', () => {
    expect(readFileSync(join(folder, 'submissions', 'correct', 'interpolation', 'student.js'), 'utf8')).toBe(ALL_CORRECT); // prettier-ignore
    expect(html).toContain('href="submissions/correct/interpolation/index.html"');
    expect(html).toContain('src="submissions/copy_of_correct/interpolation/images/linear.png"');
    expect(existsSync(join(folder, 'submissions', 'copy_of_correct', 'interpolation', 'images', 'linear.png'))).toBe(true); // prettier-ignore
  });

  it('shows the discussion escaped and the failed checks with the page’s hints', () => {
    expect(html).toContain(
      'Direct R &lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; shrinks the plane.',
    );
    expect(html).not.toContain('<script>alert');
    expect(html.match(/<script>/g)).toHaveLength(1);
    expect(html).toContain('phiToR and RTophi: Small angles');
    expect(html).toContain('acos of the trace loses small angles');
  });

  it('returns the grades in the folder’s order', () => {
    expect(result.grades.map((g) => g.file)).toEqual(['=formula.zip', 'bomb.zip', 'broken.zip', 'copy of correct.zip', 'correct.zip', 'endless.zip', 'escape.zip', 'memory-at-start.zip', 'memory.zip', 'naive-guarded.zip', 'naive.zip']); // prettier-ignore
  });
});
