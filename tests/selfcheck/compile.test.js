import { describe, expect, it } from 'vitest';
import { StudentCodeError } from '../../src/selfcheck/bridge.js';
import { compileStudent } from './compileStudent.js';
import { CORRECT } from './students.js';

describe('compileStudentCode', () => {
  it('returns the two functions a student defined, as functions of plain data', () => {
    const fns = compileStudent(CORRECT);
    expect(fns.phiToR([0, 0, 0])).toEqual([
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
    expect(fns.RTophi([[1, 0, 0], [0, 1, 0], [0, 0, 1]])).toEqual([0, 0, 0]); // prettier-ignore
    expect(fns.subdivide).toBeUndefined();
  });

  it('accepts functions written as const arrow functions', () => {
    const fns = compileStudent('const phiToR = (p) => p; const RTophi = (R) => R;');
    expect(fns.RTophi(5)).toBe(5);
  });

  it('names the missing function', () => {
    expect(() => compileStudent('function phiToR(phi) { return phi; }')).toThrow(
      'Define function RTophi(…): the check calls them by these names.',
    );
  });

  it('reports a syntax error with its line and points Processing code to JavaScript', () => {
    expect(() => compileStudent('\nfloat[][] phiToR(float phi[]) { }')).toThrow(
      /^Your code does not parse: SyntaxError: .* \(line 2\)\. This is JavaScript, not Processing/,
    );
  });

  it('runs in strict mode, so an undeclared variable is an error, not a global', () => {
    const fns = compileStudent(
      'function phiToR(phi) { theta = 1; return phi; } function RTophi(R) { return R; }',
    );
    expect(() => fns.phiToR([0, 0, 0])).toThrow("ReferenceError: 'theta' is not defined");
  });

  it('reports code that throws while it is defined, with the line', () => {
    expect(() => compileStudent('const a = 1;\n\nthrow new Error("boom");')).toThrow(
      /^Your code threw while it was being defined: Error: boom \(line 3\)$/,
    );
  });

  it('names the kind of what stopped the code: memory, or a call without end', () => {
    expect(() => compileStudent('"x".repeat(2 ** 28).split("");')).toThrow(
      /^Your code ran out of memory while it was being defined: InternalError: out of memory \(line 1\)$/,
    );
    expect(() => compileStudent('function f() { return f() + 1; }\nf();')).toThrow(
      /^Your code called a function without end while it was being defined: InternalError: stack overflow \(line 1\)$/,
    );
  });

  it('says why a browser name is missing, instead of refusing the word `import`', () => {
    let error;
    try {
      compileStudent(`fetch('https://example.com/');\n${CORRECT}`);
    } catch (caught) {
      error = caught;
    }
    expect(error).toBeInstanceOf(StudentCodeError);
    expect(error.message).toMatch(
      /^Your code threw while it was being defined: ReferenceError: 'fetch' is not defined \(line 1\) Your code runs in a JavaScript engine of its own/,
    );
    // import() has no loader in the engine, and promise jobs never run: it loads nothing.
    const fns = compileStudent(`import('https://example.com/x.js');\n${CORRECT}`);
    expect(fns.RTophi([[1, 0, 0], [0, 1, 0], [0, 0, 1]])).toEqual([0, 0, 0]); // prettier-ignore
    expect(() => compileStudent(`import x from 'y';\n${CORRECT}`)).toThrow(/^Your code does not parse: SyntaxError/); // prettier-ignore
  });

  it('refuses what is not text, or too long, before starting the engine', () => {
    expect(() => compileStudent(42)).toThrow('The code must be text.');
    expect(() => compileStudent(' '.repeat(100_001))).toThrow(/longer than 100000 characters/);
  });
});
