// Two ratchets on src, computed from the source files at every run: the `any` in its types,
// and the branches on scheme ids outside the scheme registry (src/math/schemes.js). Each count
// must stay at or under its limit; lower a limit when the code gets better, never raise it.
// The counts are printed, so a run shows where they stand.
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { Parser } from 'acorn';
import { describe, expect, it } from 'vitest';
import { SCHEMES } from '../../src/math/schemes.js';

/** Most `any` allowed in the types of src (the word inside JSDoc braces, and in .d.ts code). */
const ANY_LIMIT = 0;

/** Most branches on scheme ids allowed outside src/math/schemes.js. */
const SCHEME_BRANCH_LIMIT = 6;

/** The registry itself, and the student's own site (their code, not the page's). */
const NOT_BRANCHES = ['src/math/schemes.js', 'src/project/site/'];

/** Every .js and .d.ts file under src, as [path, text], in a stable order. */
function sourceFiles() {
  return readdirSync('src', { recursive: true })
    .map((name) => join('src', String(name)).replaceAll('\\', '/'))
    .filter((path) => path.endsWith('.js') || path.endsWith('.d.ts'))
    .sort()
    .map((path) => [path, readFileSync(path, 'utf8')]);
}

/**
 * The type expressions of a JSDoc comment: the braces after each tag (`@param {…}`,
 * `@type {…}`, `@returns {…}`, `@typedef {…}`), nested braces included.
 * @param {string} comment
 */
function jsdocTypes(comment) {
  const types = [];
  for (const tag of comment.matchAll(/@\w+\s*\{/g)) {
    const start = tag.index + tag[0].length - 1;
    let depth = 0;
    for (let k = start; k < comment.length; k++) {
      if (comment[k] === '{') depth++;
      else if (comment[k] === '}' && --depth === 0) {
        types.push(comment.slice(start, k + 1));
        break;
      }
    }
  }
  return types;
}

/**
 * How many times the word `any` is used as a type in `text` of the file `path`: inside the
 * JSDoc type braces of a .js file, in the code (comments left out) of a .d.ts file.
 * @param {string} path
 * @param {string} text
 */
function countAny(path, text) {
  const words = (/** @type {string} */ s) => (s.match(/\bany\b/g) ?? []).length;
  if (path.endsWith('.d.ts')) {
    return words(text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, ''));
  }
  let n = 0;
  for (const comment of text.match(/\/\*\*[\s\S]*?\*\//g) ?? []) {
    for (const type of jsdocTypes(comment)) n += words(type);
  }
  return n;
}

/**
 * The branches on scheme ids in the module `text`: a comparison with an id (`=== 'slerp'`,
 * `!==`, `==`, `!=`), a `case 'slerp':`, and a property named by an id in an object literal
 * (`linear: …`, `'four-point': …`: a table by scheme; shorthand `{ linear }` names a variable
 * and is not counted). Each is returned as "line: what".
 * @param {string} text
 * @param {ReadonlySet<string>} ids
 */
function schemeBranches(text, ids) {
  const ast = Parser.parse(text, {
    ecmaVersion: 'latest',
    sourceType: 'module',
    allowAwaitOutsideFunction: true,
    locations: true,
  });
  const isId = (node) => node?.type === 'Literal' && ids.has(node.value);
  const found = [];
  const visit = (node) => {
    if (node.type === 'BinaryExpression' && ['===', '!==', '==', '!='].includes(node.operator)) {
      const id = isId(node.left) ? node.left : isId(node.right) ? node.right : null;
      if (id) found.push(`${node.loc.start.line}: ${node.operator} '${id.value}'`);
    }
    if (node.type === 'SwitchCase' && isId(node.test)) {
      found.push(`${node.loc.start.line}: case '${node.test.value}'`);
    }
    if (node.type === 'Property' && !node.computed && !node.shorthand) {
      const key = node.key.type === 'Identifier' ? node.key.name : node.key.value;
      if (ids.has(key)) found.push(`${node.loc.start.line}: key ${key}`);
    }
    for (const value of Object.values(node)) {
      for (const child of Array.isArray(value) ? value : [value]) {
        if (child && typeof child.type === 'string') visit(child);
      }
    }
  };
  visit(ast);
  return found;
}

/**
 * The type names a module declares, each with the type it gives: a JSDoc typedef
 * (`@typedef {…} Name`) of a .js file, a type or interface of a .d.ts file (not one inside
 * `declare global`, which adds to a global type).
 * @param {string} path
 * @param {string} text
 * @returns {{ name: string, type: string }[]}
 */
function typeNames(path, text) {
  if (path.endsWith('.d.ts')) {
    const global = text.indexOf('declare global');
    const code = global < 0 ? text : text.slice(0, global);
    return [...code.matchAll(/^\s*(?:export\s+)?(?:declare\s+)?(?:interface|type)\s+(\w+)/gm)].map(
      (m) => ({ name: m[1], type: '' }),
    );
  }
  const names = [];
  for (const comment of text.match(/\/\*\*[\s\S]*?\*\//g) ?? []) {
    for (const tag of comment.matchAll(/@typedef\s*/g)) {
      const rest = comment.slice(tag.index + tag[0].length);
      const type = rest.startsWith('{') ? (jsdocTypes(`@t ${rest}`)[0] ?? '') : '';
      const name = rest.slice(type.length).match(/^\s*([A-Za-z_$][\w$]*)/)?.[1];
      if (name) names.push({ name, type: type.replace(/\s*\n\s*\*\s*/g, ' ') });
    }
  }
  return names;
}

/**
 * The module whose type `name` of `path` is: its own, or, for a typedef that only imports
 * the type of the same name (`@typedef {import('./x.js').Name} Name`), that module's, followed
 * through such imports.
 * @param {Map<string, Map<string, string>>} declared the type of each name, by module
 * @param {string} path
 * @param {string} name
 */
function originOf(declared, path, name) {
  const seen = new Set();
  let at = path;
  while (!seen.has(at)) {
    seen.add(at);
    const type = declared.get(at)?.get(name) ?? '';
    const alias = type.match(/^\{\s*import\(['"]([^'"]+)['"]\)\.([\w$]+)\s*\}$/);
    if (!alias || alias[2] !== name) return at;
    const target = join(dirname(at), alias[1]).replaceAll('\\', '/');
    const file = [target, target.replace(/\.js$/, '.d.ts')].find((f) => declared.get(f)?.has(name));
    if (!file) return target;
    at = file;
  }
  return at;
}

const SCHEME_IDS = new Set(SCHEMES.map((s) => s.id));

describe('the counting rules', () => {
  it('counts any in JSDoc type braces, nested ones included, and not in the prose', () => {
    const text = `/**
 * Takes any value.
 * @param {{ a: { b: string }, c: any }} x any value
 * @returns {Promise<any>}
 */
// @type {any} in a line comment
const company = "any";
const y = /** @type {any} */ (x);`;
    expect(countAny('src/a.js', text)).toBe(3);
  });

  it("counts any in a .d.ts file's code, not in its comments", () => {
    const text = '// any\n/** any value */\nexport type A = any;\nlet b: Record<string, any>;\n';
    expect(countAny('src/a.d.ts', text)).toBe(2);
  });

  it('counts comparisons, cases and table keys of scheme ids, not other strings or shorthand', () => {
    const text = `if (scheme === 'slerp') f();
if ('linear' != s) g();
switch (s) { case 'b-spline': break; case 'other': break; }
const TABLE = { linear: 1, 'four-point': 2, other: 3 };
const linear = 1; const data = { linear, scheme: 'linear' };
if (kind === 'move') h();`;
    expect(schemeBranches(text, SCHEME_IDS)).toEqual([
      "1: === 'slerp'",
      "2: != 'linear'",
      "3: case 'b-spline'",
      '4: key linear',
      '4: key four-point',
    ]);
  });

  it('finds each type name and follows a typedef that only imports one of the same name', () => {
    const declared = new Map([
      [
        'src/a/x.js',
        new Map([
          ['Pose', '{{ position: number[] }}'],
          ['Id', '{string}'],
        ]),
      ],
      ['src/b/y.js', new Map([['Pose', "{import('../a/x.js').Pose}"]])],
      ['src/b/z.js', new Map([['Pose', '{{ at: number }}']])],
    ]);
    expect(originOf(declared, 'src/b/y.js', 'Pose')).toBe('src/a/x.js');
    expect(originOf(declared, 'src/b/z.js', 'Pose')).toBe('src/b/z.js');
    const js = `/**
 * @typedef {{ a: { b: number } }} Deep a comment
 * @typedef {import('./x.js').Pose} Pose
 * @typedef {object} Plain
 * @property {number} n
 */`;
    expect(typeNames('src/b/y.js', js)).toEqual([
      { name: 'Deep', type: '{{ a: { b: number } }}' },
      { name: 'Pose', type: "{import('./x.js').Pose}" },
      { name: 'Plain', type: '{object}' },
    ]);
    const dts =
      'export interface App {}\ntype Local = 1;\ndeclare global {\n  interface Window {}\n}';
    expect(typeNames('src/app.d.ts', dts).map((t) => t.name)).toEqual(['App', 'Local']);
  });

  it('reads the scheme ids from the registry, so a new scheme is counted too', () => {
    expect([...SCHEME_IDS]).toContain('four-point');
    expect(SCHEME_IDS.size).toBe(SCHEMES.length);
    expect(schemeBranches("x === 'new-one';", new Set([...SCHEME_IDS, 'new-one']))).toEqual([
      "1: === 'new-one'",
    ]);
  });
});

describe('src', () => {
  const files = sourceFiles();

  it(`has at most ${ANY_LIMIT} any in its types`, () => {
    const counts = files
      .map(([path, text]) => [path, countAny(path, text)])
      .filter(([, n]) => n > 0);
    const total = counts.reduce((sum, [, n]) => sum + n, 0);
    console.log(
      `any in the types of src: ${total} (limit ${ANY_LIMIT})\n` +
        counts.map(([path, n]) => `  ${n} ${path}`).join('\n'),
    );
    expect(files.length).toBeGreaterThan(100);
    expect(total).toBeLessThanOrEqual(ANY_LIMIT);
  });

  it('gives each type name one meaning: a type several modules use is declared once', () => {
    /** @type {Map<string, Map<string, string>>} */
    const declared = new Map(
      files.map(([path, text]) => [
        path,
        new Map(typeNames(path, text).map(({ name, type }) => [name, type])),
      ]),
    );
    /** @type {Map<string, Set<string>>} */
    const origins = new Map();
    for (const [path, names] of declared) {
      for (const name of names.keys()) {
        if (!origins.has(name)) origins.set(name, new Set());
        origins.get(name)?.add(originOf(declared, path, name));
      }
    }
    const clashes = [...origins].filter(([, from]) => from.size > 1);
    console.log(
      `type names in src: ${origins.size}, with more than one meaning: ${clashes.length}\n` +
        clashes.map(([name, from]) => `  ${name}: ${[...from].join(', ')}`).join('\n'),
    );
    expect(origins.size).toBeGreaterThan(100);
    expect(clashes).toEqual([]);
  });

  it(`has at most ${SCHEME_BRANCH_LIMIT} branches on scheme ids outside src/math/schemes.js`, () => {
    const branches = files
      .filter(([path]) => path.endsWith('.js') && !NOT_BRANCHES.some((p) => path.startsWith(p)))
      .map(([path, text]) => [path, schemeBranches(text, SCHEME_IDS)])
      .filter(([, found]) => found.length > 0);
    const total = branches.reduce((sum, [, found]) => sum + found.length, 0);
    console.log(
      `branches on scheme ids outside src/math/schemes.js: ${total} (limit ${SCHEME_BRANCH_LIMIT})\n` +
        branches.map(([path, found]) => `  ${path}: ${found.join('; ')}`).join('\n'),
    );
    expect(total).toBeLessThanOrEqual(SCHEME_BRANCH_LIMIT);
  });
});
