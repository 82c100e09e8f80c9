import { describe, expect, it } from 'vitest';
import { codeKey, sha256, sha256Base64, strippedCode } from '../../src/grade/codeKey.js';
import { ALL_CORRECT } from '../selfcheck/subdivideStudents.js';

describe('codeKey', () => {
  it('is the same for code that differs only in whitespace and comments', async () => {
    const copy = `/* my own work */\n${ALL_CORRECT.replace(/\n\s*/g, '\n\t\t').replace(/;\n/g, ' ; // done\n')}`; // prettier-ignore
    expect(copy).not.toBe(ALL_CORRECT);
    expect(await codeKey(copy)).toBe(await codeKey(ALL_CORRECT));
  });

  it('keeps // and /* inside strings, templates and regular expressions', async () => {
    const a = 'const s = "a // b"; const r = /\\/\\*x/g; const t = `/* ${1} */`;';
    expect(JSON.parse(strippedCode(a))).toEqual(['const', 's', '=', '"a // b"', ';', 'const', 'r', '=', '/\\/\\*x/g', ';', 'const', 't', '=', '`', '/* ', '${', '1', '}', ' */', '`', ';']); // prettier-ignore
    expect(await codeKey(a)).not.toBe(await codeKey(a.replace('a // b', 'a')));
    expect(await codeKey('x = a / b / c;')).not.toBe(await codeKey('x = a / b / d;'));
  });

  it('tells apart code whose tokens differ, even by one name', async () => {
    expect(await codeKey(ALL_CORRECT)).not.toBe(
      await codeKey(ALL_CORRECT.replace('const n =', 'let n =')),
    );
  });

  it('falls back to the exact text for code that does not tokenize', async () => {
    expect(strippedCode('const s = "unclosed')).toBeNull();
    expect(await codeKey('const s = "unclosed')).toBe(`raw:${await sha256('const s = "unclosed')}`);
  });
});

describe('sha256', () => {
  it('gives the standard digests', async () => {
    expect(await sha256('abc')).toBe(
      'ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad',
    );
    expect(await sha256Base64('abc')).toBe('ungWv48Bz+pBQUDeXa4iI7ADYaOWF3qctBD/YfIAFa0=');
  });
});
