import { describe, expect, it } from 'vitest';
import { COLUMNS, csvCell, gradesCsv } from '../../src/grade/csv.js';

const grade = (extra) => ({ file: 'a.zip', problem: '', checksPassed: 8, checksTotal: 8, subdivides: { subdivide: '7/7', subdivideLinear: 'missing' }, words: 12, captures: [{}, {}], codeSha256: 'ab', key: 'k', sameCodeAs: [], failed: [], discussion: '', root: '', ...extra }); // prettier-ignore

describe('gradesCsv', () => {
  it('has exactly the columns of the issue, in order, with a BOM and CRLF', () => {
    const text = gradesCsv([grade()]);
    expect(COLUMNS).toEqual(['file', 'checks_passed', 'checks_total', 'subdivide', 'subdivideLinear', 'subdivideDirect', 'discussion_words', 'captures', 'code_sha256', 'same_code_as', 'problem']); // prettier-ignore
    expect(text).toBe('\ufefffile,checks_passed,checks_total,subdivide,subdivideLinear,subdivideDirect,discussion_words,captures,code_sha256,same_code_as,problem\r\na.zip,8,8,7/7,missing,missing,12,2,ab,,\r\n'); // prettier-ignore
  });

  it('leaves the check cells empty for a zip that could not be graded', () => {
    const text = gradesCsv([grade({ checksPassed: null, checksTotal: null, key: '', codeSha256: '', problem: 'It holds no student.js.' })]); // prettier-ignore
    expect(text.split('\r\n')[1]).toBe('a.zip,,,,,,,,,,It holds no student.js.');
  });
});

describe('csvCell', () => {
  it('quotes commas, quotes and line breaks', () => {
    expect(csvCell('a, "b"\nc')).toBe('"a, ""b""\nc"');
  });
  it('defuses cells a spreadsheet would run as formulas', () => {
    for (const text of ['=HYPERLINK("x")', '+1', '-2+3', '@SUM(A1)', '\tx', '\rx']) {
      expect(csvCell(text).replace(/^"/, '').startsWith("'")).toBe(true);
    }
    expect(csvCell('=1,2')).toBe(`"'=1,2"`);
    expect(csvCell(-1)).toBe('-1');
    expect(csvCell(null)).toBe('');
  });
});
