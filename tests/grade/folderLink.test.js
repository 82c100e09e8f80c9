// `npm run grade` never empties a folder outside FOLDER: a `submissions` that is a link is refused.
import { existsSync, mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { strToU8, zipSync } from 'fflate';
import { afterEach, describe, expect, it } from 'vitest';
import { gradeFolder } from '../../scripts/grade/folder.js';

const made = [];
afterEach(() => {
  for (const dir of made.splice(0)) rmSync(dir, { recursive: true, force: true });
});

describe('gradeFolder', () => {
  it('refuses a submissions folder that is a link, and leaves the linked folder as it was', async () => {
    const folder = mkdtempSync(join(tmpdir(), 'grade-link-'));
    const elsewhere = mkdtempSync(join(tmpdir(), 'grade-elsewhere-'));
    made.push(folder, elsewhere);
    mkdirSync(join(elsewhere, 'Documents'));
    writeFileSync(join(elsewhere, 'Documents', 'keep.txt'), 'mine');
    symlinkSync(elsewhere, join(folder, 'submissions'));
    writeFileSync(join(folder, 'Documents.zip'), zipSync({ 'student.js': strToU8('x') }));
    await expect(gradeFolder(folder, { workers: 1 })).rejects.toThrow(/submissions is a link: the grader unzips each submission into a folder of its own there, emptied first\. Move it away, or grade with --no-unzip\.$/); // prettier-ignore
    expect(existsSync(join(elsewhere, 'Documents', 'keep.txt'))).toBe(true);
    expect(existsSync(join(folder, 'grades.csv'))).toBe(false);
  });
});
