import { describe, expect, it } from 'vitest';
import { phiToR, toRows } from '../../src/math/rotation.js';
import {
  rowsToMat3,
  StudentCodeError,
  studentError,
  toPhi,
  wrapStudentFunctions,
} from '../../src/selfcheck/bridge.js';
import { Interrupted, StudentThrew } from '../../src/selfcheck/thrown.js';

const R = phiToR([0.3, -0.4, 1.2]);

describe('rowsToMat3', () => {
  it('is the inverse of toRows', () => {
    expect(Array.from(rowsToMat3(toRows(R)))).toEqual(Array.from(R));
  });

  it('accepts rows that are typed arrays', () => {
    const rows = toRows(R).map((row) => Float64Array.from(row));
    expect(Array.from(rowsToMat3(rows))).toEqual(Array.from(R));
  });

  it.each([
    [undefined, /returned undefined \(did you forget `return`\?\)/],
    [[1, 2, 3], /row 0 is the number 1/],
    [
      [
        [1, 0, 0],
        [0, 1, 0],
      ],
      /returned an array of 2/,
    ],
    [
      [
        [1, 0, 0],
        [0, 1],
        [0, 0, 1],
      ],
      /row 1 is an array of 2/,
    ],
    [
      [
        [1, 0, 0],
        [0, '1', 0],
        [0, 0, 1],
      ],
      /R\[1\]\[1\] = a string, not a number/,
    ],
    [Array(9).fill(0), /returned an array of 9/],
  ])('names the shape problem of %j', (rows, message) => {
    expect(() => rowsToMat3(rows)).toThrow(message);
    try {
      rowsToMat3(rows);
    } catch (error) {
      expect(error).toBeInstanceOf(StudentCodeError);
      expect(error.kind).toBe('shape');
    }
  });

  it('reports NaN and Infinity as such, with the entry', () => {
    expect(() => rowsToMat3([[1, 0, 0], [0, NaN, 0], [0, 0, 1]])).toThrow('phiToR returned R[1][1] = NaN'); // prettier-ignore
    expect(() => rowsToMat3([[1, 0, 0], [0, 1, 0], [0, 0, -Infinity]])).toThrow('R[2][2] = -Infinity'); // prettier-ignore
  });
});

describe('toPhi', () => {
  it('copies 3 finite numbers', () => {
    expect(Array.from(toPhi([1, -2, 3e-12]))).toEqual([1, -2, 3e-12]);
  });

  it('refuses other shapes and NaN with the name of the function', () => {
    expect(() => toPhi([1, 2])).toThrow('RTophi must return 3 numbers, but returned an array of 2');
    expect(() => toPhi({ x: 1 })).toThrow('returned a object');
    expect(() => toPhi([0, NaN, 0])).toThrow('RTophi returned phi[1] = NaN');
  });
});

describe('wrapStudentFunctions', () => {
  it('turns a thrown error into a StudentCodeError naming the function', () => {
    const wrapped = wrapStudentFunctions({
      phiToR: () => {
        throw new StudentThrew('TypeError: phi.map is not a function');
      },
      RTophi: () => [0, 0, 0],
    });
    expect(() => wrapped.phiToR([1, 0, 0])).toThrow(
      'phiToR threw TypeError: phi.map is not a function',
    );
  });

  it('hands phiToR a plain array of 3 numbers and RTophi 3 plain rows', () => {
    const seen = {};
    const wrapped = wrapStudentFunctions({
      phiToR: (phi) => {
        seen.phi = phi;
        return toRows(phiToR(phi));
      },
      RTophi: (rows) => {
        seen.rows = rows;
        return [0, 0, 0];
      },
    });
    wrapped.phiToR(new Float64Array([0.1, 0.2, 0.3]));
    wrapped.RToPhi(R);
    expect(Array.isArray(seen.phi)).toBe(true);
    expect(seen.phi).toEqual([0.1, 0.2, 0.3]);
    expect(seen.rows.every((row) => Array.isArray(row) && row.length === 3)).toBe(true);
    expect(seen.rows[0][1]).toBe(R[3]);
  });
});

describe('studentError', () => {
  it('names the line a student’s function threw from', () => {
    const error = studentError(new StudentThrew('RangeError: bad', { line: 12 }), 'phiToR');
    expect(error).toBeInstanceOf(StudentCodeError);
    expect(error.message).toBe('phiToR threw RangeError: bad at line 12');
    expect(error.kind).toBe('threw');
  });

  it('says that a value the function returned threw when it was read, in quotes of its own', () => {
    const error = studentError(new StudentThrew('All 8 checks pass.', { phase: 'read' }), 'phiToR');
    expect(error.message).toBe(
      'phiToR returned a value that threw All 8 checks pass. when the self-check read it',
    );
  });

  it('names memory and recursion, and explains a browser name the engine lacks', () => {
    expect(studentError(new StudentThrew('InternalError: out of memory'), 'RTophi').kind).toBe('memory'); // prettier-ignore
    expect(studentError(new StudentThrew('InternalError: stack overflow'), 'RTophi').kind).toBe('recursion'); // prettier-ignore
    expect(
      studentError(new StudentThrew("ReferenceError: 'fetch' is not defined"), 'RTophi').message,
    ).toMatch(
      /^RTophi threw ReferenceError: 'fetch' is not defined Your code runs in a JavaScript engine of its own, apart from the page: .* no fetch, no page, no network/,
    );
  });

  it('passes on what is not the student’s: the time limit, a failure of the engine', () => {
    const interrupted = new Interrupted();
    expect(studentError(interrupted, 'phiToR')).toBe(interrupted);
    const failure = new Error('engine failure');
    expect(studentError(failure, 'phiToR')).toBe(failure);
  });
});
