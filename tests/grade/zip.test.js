import { strToU8, unzipSync, zipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { buildProjectZip } from '../../src/project/index.js';
import { MAX_ENTRIES, MAX_ENTRY_BYTES, MAX_TOTAL_BYTES } from '../../src/grade/limits.js';
import { crc32, readZip, safeEntryPath, ZipRefused } from '../../src/grade/zip.js';
import { projectInput } from './projects.js';

/** The offset of the first central directory header of `zip`. */
const directoryAt = (zip) => new DataView(zip.buffer).getUint32(zip.length - 22 + 16, true);

/** `zip` with the central directory's uncompressed size of its first entry set to `size`. */
function claimSize(zip, size) {
  const out = zip.slice();
  new DataView(out.buffer).setUint32(directoryAt(out) + 24, size, true);
  return out;
}

const refusal = (bytes) => {
  try {
    readZip(bytes);
  } catch (error) {
    if (error instanceof ZipRefused) return error.message;
    throw error;
  }
  return null;
};

// Several tests inflate 16–80 MB: on a loaded machine that takes seconds.
describe('readZip', { timeout: 60_000 }, () => {
  it('refuses names that differ only in case, and a name both a file and a folder, in either order', () => {
    // Each could be graded in the page but not unzipped by `npm run grade` (EEXIST), on a
    // case-blind disk the first too: the two tools would disagree.
    expect(refusal(zipSync({ 'student.js': strToU8('x'), 'Student.js': strToU8('y') }))).toBe('It holds two entries named Student.js and student.js.'); // prettier-ignore
    expect(refusal(zipSync({ 'student.js': strToU8('x'), a: strToU8('x'), 'a/b': strToU8('y') }))).toBe('It holds a both as a file and as the folder of a/b.'); // prettier-ignore
    expect(refusal(zipSync({ 'student.js': strToU8('x'), 'A/b': strToU8('y'), a: strToU8('x') }))).toBe('It holds a both as a file and as a folder of other entries.'); // prettier-ignore
    expect([...readZip(zipSync({ 'a/b': strToU8('x'), 'a/c/d': strToU8('y'), 'ab': strToU8('z') })).keys()]).toEqual(['a/b', 'a/c/d', 'ab']); // prettier-ignore
  });
  it('reads a zip of "Download my project" as fflate does, entry for entry', () => {
    const { bytes } = buildProjectZip(projectInput('function phiToR() {}'));
    const entries = readZip(bytes);
    const reference = unzipSync(bytes);
    expect([...entries.keys()].sort()).toEqual(Object.keys(reference).sort());
    for (const [path, content] of entries) expect(content).toEqual(reference[path]);
    // The first zip made loads p5.min.js (1.1 MB) into the project's files.
  }, 60_000);

  it('stops a zip bomb while inflating, whatever size its directory claims', () => {
    const bomb = zipSync({ 'a/student.js': strToU8('x'), 'a/zeros.bin': new Uint8Array(MAX_ENTRY_BYTES + 1) }); // prettier-ignore
    expect(bomb.length).toBeLessThan(MAX_ENTRY_BYTES / 500);
    // The directory says 10 bytes; the inflater counts what comes out.
    const lying = new Uint8Array(bomb);
    const view = new DataView(lying.buffer);
    let at = directoryAt(lying);
    at += 46 + view.getUint16(at + 28, true) + view.getUint16(at + 30, true) + view.getUint16(at + 32, true); // prettier-ignore
    view.setUint32(at + 24, 10, true);
    expect(refusal(lying)).toMatch(/^a\/zeros\.bin inflates to more than the 16 MB a file may have: a zip bomb/); // prettier-ignore
  });

  it('takes an entry of exactly the per-entry limit and refuses one byte more', () => {
    expect(readZip(zipSync({ big: new Uint8Array(MAX_ENTRY_BYTES) })).get('big')).toHaveLength(MAX_ENTRY_BYTES); // prettier-ignore
    expect(refusal(zipSync({ big: new Uint8Array(MAX_ENTRY_BYTES + 1) }))).toMatch(/^big inflates to more than/); // prettier-ignore
    expect(refusal(zipSync({ big: [new Uint8Array(MAX_ENTRY_BYTES + 1), { level: 0 }] }))).toMatch(/^big is larger than the 16 MB a file may have/); // prettier-ignore
  });

  it('refuses a zip whose entries add up to more than the total limit, each within its own', () => {
    const files = {};
    const count = Math.ceil(MAX_TOTAL_BYTES / MAX_ENTRY_BYTES) + 1;
    for (let k = 0; k < count; k++) files[`f${k}`] = new Uint8Array(MAX_ENTRY_BYTES - 1);
    expect(refusal(zipSync(files))).toMatch(/more than the 64 MB a whole submission may have/);
  });

  it('takes MAX_ENTRIES entries and refuses one more', () => {
    const files = (n) => Object.fromEntries(Array.from({ length: n }, (_, k) => [`f${k}`, strToU8('.')])); // prettier-ignore
    expect(readZip(zipSync(files(MAX_ENTRIES))).size).toBe(MAX_ENTRIES);
    expect(refusal(zipSync(files(MAX_ENTRIES + 1)))).toBe(`It holds ${MAX_ENTRIES + 1} entries, more than the ${MAX_ENTRIES} a submission may have.`); // prettier-ignore
  });

  it('refuses the whole zip for one entry whose path leaves its folder or is absolute', () => {
    for (const name of [
      '../evil.js',
      'a/../../evil.js',
      'a\\..\\..\\evil.js',
      '/etc/passwd',
      'C:/Windows/x',
      'c:evil',
    ]) {
      // prettier-ignore
      const message = refusal(zipSync({ 'a/student.js': strToU8('x'), [name]: strToU8('x') }));
      expect(message, name).toMatch(
        /(leaves its folder|absolute path).*nothing of it was unzipped/,
      );
    }
  });

  it('refuses a damaged entry by its checksum, and a file that is not a zip', () => {
    const zip = zipSync({ 'a/student.js': [strToU8('function phiToR() {}'), { level: 0 }] });
    const damaged = zip.slice();
    damaged[30 + 'a/student.js'.length + 3] ^= 1;
    expect(refusal(damaged)).toBe('It is damaged: the entry a/student.js does not match its checksum.'); // prettier-ignore
    expect(refusal(strToU8('not a zip at all'))).toMatch(/^It is not a zip file/);
    expect(refusal(zip.subarray(0, zip.length - 30))).toMatch(/^It is not a zip file/);
    expect(refusal(new Uint8Array(0))).toMatch(/^It is not a zip file/);
  });

  it('refuses encrypted entries and unknown methods', () => {
    const zip = zipSync({ s: strToU8('x') });
    const encrypted = zip.slice();
    new DataView(encrypted.buffer).setUint16(directoryAt(encrypted) + 8, 1, true);
    expect(refusal(encrypted)).toBe('s is encrypted: the grader reads only plain zips.');
    const method = zip.slice();
    new DataView(method.buffer).setUint16(directoryAt(method) + 10, 12, true);
    expect(refusal(method)).toMatch(/^s is compressed with method 12/);
  });

  it('does not trust a claimed size that is too small for a stored entry', () => {
    const zip = zipSync({ s: [strToU8('hello'), { level: 0 }] });
    expect(new TextDecoder().decode(readZip(claimSize(zip, 1)).get('s'))).toBe('hello');
  });
});

describe('safeEntryPath', () => {
  it('keeps relative paths, drops "." and empty parts, and gives null for folders', () => {
    expect(safeEntryPath('interpolation/./images//linear.png')).toBe('interpolation/images/linear.png'); // prettier-ignore
    expect(safeEntryPath('interpolation/')).toBeNull();
    expect(safeEntryPath('a\\b.js')).toBe('a/b.js');
    expect(() => safeEntryPath('a/\u0000b')).toThrow(ZipRefused);
  });
});

describe('crc32', () => {
  it('gives the standard check value of "123456789"', () => {
    expect(crc32(strToU8('123456789'))).toBe(0xcbf43926);
  });
});
