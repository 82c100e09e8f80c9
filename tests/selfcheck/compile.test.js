import { describe, expect, it } from 'vitest';
import { compileStudentCode, forbiddenSyntax, sourceLineOf } from '../../src/selfcheck/compile.js';
import { CORRECT } from './students.js';

describe('compileStudentCode', () => {
  it('returns the two functions a student defined', () => {
    const fns = compileStudentCode(CORRECT);
    expect(fns.phiToR([0, 0, 0])).toEqual([
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
    expect(fns.RTophi([[1, 0, 0], [0, 1, 0], [0, 0, 1]])).toEqual([0, 0, 0]); // prettier-ignore
  });

  it('accepts functions written as const arrow functions', () => {
    const fns = compileStudentCode('const phiToR = (p) => p; const RTophi = (R) => R;');
    expect(fns.RTophi(5)).toBe(5);
  });

  it('names the missing function', () => {
    expect(() => compileStudentCode('function phiToR(phi) { return phi; }')).toThrow(
      'Define function RTophi(…): the check calls them by these names.',
    );
  });

  it('reports a syntax error and points Processing code to JavaScript', () => {
    expect(() => compileStudentCode('float[][] phiToR(float phi[]) { }')).toThrow(
      /does not parse: .*This is JavaScript, not Processing/,
    );
  });

  it('runs in strict mode, so an undeclared variable is an error, not a global', () => {
    const fns = compileStudentCode(
      'function phiToR(phi) { theta = 1; return phi; } function RTophi(R) { return R; }',
    );
    expect(() => fns.phiToR([0, 0, 0])).toThrow(/theta is not defined/);
  });

  it('reports code that throws while it is defined', () => {
    expect(() => compileStudentCode('throw new Error("boom");')).toThrow(
      'Your code threw while it was being defined: Error: boom',
    );
  });

  it('refuses dynamic import before running anything', () => {
    let ran = false;
    const make = () => () => {
      ran = true;
      return {};
    };
    expect(() =>
      compileStudentCode('import("https://example.com/x.js"); function phiToR(){}', make),
    ).toThrow(/The word `import` cannot be used in the self-check/);
    expect(ran).toBe(false);
  });

  it('names the kind of a thrown RangeError: memory, or a call without end', () => {
    expect(() => compileStudentCode('"x".repeat(2 ** 40);')).toThrow(
      /^Your code ran out of memory while it was being defined: RangeError: Invalid string length/,
    );
    expect(() => compileStudentCode('function f() { return f() + 1; }\nf();')).toThrow(
      /^Your code called a function without end while it was being defined: RangeError: Maximum call stack size exceeded/,
    );
  });

  it('reports a syntax error as such, with the parser’s words', () => {
    expect(() => compileStudentCode('function phiToR(phi) { return [1, 2; }')).toThrow(
      /^Your code does not parse: SyntaxError: /,
    );
  });
});

describe('forbiddenSyntax', () => {
  it('finds import( and import.meta but not words that contain "import"', () => {
    expect(forbiddenSyntax('x = import ("a")')).not.toBeNull();
    expect(forbiddenSyntax('import.meta.url')).not.toBeNull();
    expect(forbiddenSyntax('// an important note on imports')).toBeNull();
  });

  it.each([
    ['a comment between the keyword and the parenthesis', 'import/**/("http://127.0.0.1:8081/")'],
    ['a line comment and a new line', 'import //\n("http://127.0.0.1:8081/")'],
    ['a data: module with a static import', 'import("data:text/javascript,import \'http://x/\'")'],
    ['the word in a string', 'const s = "import";'],
    ['the word in a comment', '// import nothing'],
    ['the word after a $', '$import'],
  ])('refuses %s', (_, source) => {
    expect(forbiddenSyntax(source)).toMatch(/The word `import` cannot be used/);
  });

  it('needs no other spelling: an escaped keyword does not parse', () => {
    expect(() => new Function('\\u0069mport("x")')).toThrow(SyntaxError);
    expect(() => new Function('imp\\u006frt("x")')).toThrow(SyntaxError);
  });
});

describe('sourceLineOf', () => {
  it('finds the line of the student’s code an error was thrown from', () => {
    const fns = compileStudentCode(
      'function phiToR(phi) {\n  const R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];\n  return R[3][0];\n}\nfunction RTophi(R) { return R; }',
    );
    let caught;
    try {
      fns.phiToR([0, 0, 0]);
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(TypeError);
    expect(sourceLineOf(caught)).toBe(3);
  });

  it('adds the line to an error thrown while the code is defined', () => {
    expect(() => compileStudentCode('const a = 1;\n\nnull.x;')).toThrow(/\(line 3\)$/);
  });

  it('returns null for an error that did not come from the student’s code', () => {
    expect(sourceLineOf(new Error('elsewhere'))).toBeNull();
    expect(sourceLineOf(undefined)).toBeNull();
  });
});
