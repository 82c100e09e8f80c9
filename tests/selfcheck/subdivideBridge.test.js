import { describe, expect, it } from 'vitest';
import { StudentCodeError } from '../../src/selfcheck/bridge.js';
import { compileStudent } from './compileStudent.js';
import { frameCount } from '../../src/math/path.js';
import { packFrames } from '../../src/selfcheck/frames.js';
import { validateAnimationPaths, validateSubdivideRows } from '../../src/selfcheck/subdivideAnswer.js'; // prettier-ignore
import {
  wrapStudentSubdivide,
  wrapStudentSubdivides,
} from '../../src/selfcheck/subdivideBridge.js';
import { addStudentSubdividePaths } from '../../src/selfcheck/subdividePaths.js';
import { readAnswer } from '../../src/selfcheck/protocol.js';
import { densify } from '../../src/math/path.js';
import { runSubdivideChecks } from '../../src/selfcheck/subdivideChecks.js';
import { assignmentFrames } from '../../src/selfcheck/subdivideReference.js';
import { PRESETS } from '../../src/state/presets.js';
import { studentFrom } from './compileStudent.js';
import { CORRECT } from './students.js';
import { ALL_CORRECT, SUBDIVIDE_FIXED_N, SUBDIVIDE_TYPO } from './subdivideStudents.js';

const frames = assignmentFrames();

describe('wrapStudentSubdivide', () => {
  it('hands the student plain arrays in the assignment’s shapes: [x, y, z] and 3 rows of R', () => {
    let seen;
    const wrapped = wrapStudentSubdivide((positions, rotations) => {
      seen = { positions, rotations };
      return { positions, rotations };
    }, 'subdivide');
    wrapped(frames);
    expect(seen.positions[1]).toEqual(Array.from(frames.positions[1]));
    const R = frames.rotations[1];
    expect(seen.rotations[1]).toEqual([
      [R[0], R[3], R[6]],
      [R[1], R[4], R[7]],
      [R[2], R[5], R[8]],
    ]);
  });

  it('says what a call changed in its arguments, and leaves the page’s frames untouched', () => {
    const before = frames.positions.map((p) => Array.from(p));
    const wrapped = wrapStudentSubdivide((positions, rotations) => {
      positions[2][1] = 99;
      return { positions, rotations };
    }, 'subdivide');
    expect(wrapped(frames).inputChange).toBe(
      `positions[2][1] was ${before[2][1]} and is 99 after the call`,
    );
    expect(frames.positions.map((p) => Array.from(p))).toEqual(before);
  });

  it.each([
    ['no return', () => undefined, /subdivide must return \{ positions, rotations \}, but its positions is undefined/], // prettier-ignore
    ['a flat R', (p, r) => ({ positions: p, rotations: r.map((R) => R.flat()) }), /^rotations\[0\]: subdivide must return 3 rows/], // prettier-ignore
    ['a NaN', (p, r) => ({ positions: p.map(() => [NaN, 0, 0]), rotations: r }), /^subdivide returned positions\[0\]\[0\] = NaN$/], // prettier-ignore
    ['a 2-vector', (p, r) => ({ positions: p.map(() => [0, 0]), rotations: r }), /positions\[0\] = an array of 2, not \[x, y, z\]/], // prettier-ignore
    ['a runaway list', (p, r) => ({ positions: new Array(1000).fill([0, 0, 0]), rotations: r }), /returned 1000 positions, far more than the 2n \+ 1 expected/], // prettier-ignore
  ])('turns %s into a StudentCodeError with a clear message', (_, fn, message) => {
    const wrapped = wrapStudentSubdivide(fn, 'subdivide');
    expect(() => wrapped(frames)).toThrow(StudentCodeError);
    expect(() => wrapped(frames)).toThrow(message);
  });

  it('reads the result inside the engine: a throwing getter is the student’s error, with its line', () => {
    const source = `${CORRECT}\nfunction subdivide(p, r) {\n  return { positions: p, get rotations() { throw new Error('no'); } };\n}`; // prettier-ignore
    const line = source.split('\n').length - 1;
    const wrapped = wrapStudentSubdivides(compileStudent(source)).subdivide;
    expect(() => wrapped(frames)).toThrow(StudentCodeError);
    expect(() => wrapped(frames)).toThrow(
      `subdivide returned a value that threw Error: no at line ${line} when the self-check read it`,
    );
  });

  it('sees a write into the arguments made inside the engine', () => {
    const source = `${CORRECT}\nfunction subdivide(p, r) { r[1][0][2] = 5; return { positions: p, rotations: r }; }`; // prettier-ignore
    const wrapped = wrapStudentSubdivides(compileStudent(source)).subdivide;
    const R = frames.rotations[1];
    expect(wrapped(frames).inputChange).toBe(
      `rotations[1][0][2] was ${R[6]} and is 5 after the call`,
    );
  });

  it('wraps only the functions the source defines', () => {
    const wrapped = wrapStudentSubdivides(compileStudent(CORRECT + SUBDIVIDE_TYPO));
    expect(typeof wrapped.subdivide).toBe('function');
    expect(wrapped.subdivideLinear).toBeUndefined();
    expect(wrapped.subdivideDirect).toBeUndefined();
  });
});

/**
 * The answer the page reads for an 'animate' request: the worker's paths with the page's rule,
 * then the student's subdivides (as worker.js makes them), read by protocol.js's readAnswer.
 */
function animateRequest(source, { levels = 3, closed = false, preset = 'default' } = {}) {
  const keyframes = PRESETS.find((p) => p.id === preset).keyframes();
  const schemes = ['linear', 'four-point'];
  const request = { type: 'animate', source, keyframes, levels, closed, schemes };
  const compiled = compileStudent(source);
  const paths = {};
  for (const scheme of schemes)
    paths[scheme] = packFrames(densify(keyframes, { scheme, levels, closed }));
  const [sent] = addStudentSubdividePaths(
    [{ type: 'paths', paths }, []],
    request,
    wrapStudentSubdivides(compiled),
  );
  const message = readAnswer(request, sent, { capMs: 60_000 });
  expect(message.type).toBe('paths');
  return { message, request };
}

describe('addStudentSubdividePaths', () => {
  it('draws each written variant with the student’s subdivide applied L times, matching the page', () => {
    const { message, request } = animateRequest(CORRECT + ALL_CORRECT.slice(CORRECT.length));
    const { paths, notes } = validateAnimationPaths(message, request);
    expect(Object.keys(paths).sort()).toEqual(['direct-r', 'four-point', 'linear']);
    for (const [scheme, p] of Object.entries(paths)) {
      expect(p.source, scheme).toBe('subdivide');
      expect(p.deviation, scheme).toBeLessThan(1e-12);
      expect(p.frames.count).toBe(frameCount(4, 3));
    }
    expect(paths['direct-r'].fn).toBe('subdivideDirect');
    expect(notes).toEqual([]);
  });

  it('shows the largest deviation and its frame for a wrong end rule', () => {
    const { message, request } = animateRequest(CORRECT + SUBDIVIDE_TYPO, { levels: 2 });
    const { paths } = validateAnimationPaths(message, request);
    expect(paths['four-point'].deviation).toBeGreaterThan(0.05);
    // The last inserted frame of the first pass is frame 5 of 7, frame 10 or next to it of 13.
    expect(paths['four-point'].frame).toBeGreaterThanOrEqual(9);
    expect(paths.linear.source).toBeUndefined();
  });

  it('keeps the page’s rule and says why when a subdivide fails as the list grows', () => {
    const { message, request } = animateRequest(CORRECT + SUBDIVIDE_FIXED_N, { levels: 2 });
    const { paths, notes } = validateAnimationPaths(message, request);
    expect(paths['four-point'].source).toBeUndefined();
    expect(notes).toEqual([
      'Your subdivide could not make the path: subdivide returned 7 positions and 7 rotations for 7 frames at level 2 (2n + 1 = 13 expected). It is drawn with the page’s rule instead.',
    ]);
  });

  it('keeps the page’s rule for a closed loop, which the assignment’s subdivide does not make', () => {
    const { message, request } = animateRequest(ALL_CORRECT, { closed: true, preset: 'default' });
    const { paths, notes } = validateAnimationPaths(message, request);
    expect(paths['direct-r']).toBeUndefined();
    expect(notes[0]).toMatch(/for open paths/);
  });
});

describe('validateSubdivideRows', () => {
  const rows = runSubdivideChecks(studentFrom(CORRECT), {});
  const good = runSubdivideChecks(
    studentFrom(CORRECT + SUBDIVIDE_TYPO),
    wrapStudentSubdivides(compileStudent(CORRECT + SUBDIVIDE_TYPO)),
  );
  const failed = good.find((row) => row.status === 'fail');

  it('accepts the rows the checks make, returning a copy', () => {
    expect(validateSubdivideRows(rows)).toEqual(rows);
    expect(validateSubdivideRows(rows)[0]).not.toBe(rows[0]);
  });

  it.each([
    ['a link to another site', { ...failed, hint: { ...failed.hint, anchor: 'https://example.com/' } }], // prettier-ignore
    ['a script link', { ...failed, hint: { ...failed.hint, anchor: 'javascript:alert(1)' } }],
    ['an anchor the write-up does not have', { ...failed, hint: { ...failed.hint, anchor: '#x' } }],
    ['an unknown status', { ...failed, status: 'great' }],
    ['a pass with failures', { ...failed, status: 'pass' }],
    ['an unknown function', { ...failed, fn: 'eval', id: 'eval:ends' }],
    ['a huge text', { ...failed, title: 'x'.repeat(10_000) }],
    ['a non-finite value shown', { ...failed, worst: { ...failed.worst, yours: [Infinity, 0, 0] } }], // prettier-ignore
    ['a negative count', { ...failed, count: -1 }],
  ])('refuses %s', (_, row) => {
    expect(() => validateSubdivideRows([row])).toThrow(/malformed answer/);
  });

  it('refuses more rows than the checks can make, and anything but a list', () => {
    expect(() => validateSubdivideRows(new Array(100).fill(rows[0]))).toThrow(/malformed/);
    expect(() => validateSubdivideRows({ length: 1, 0: rows[0] })).toThrow(/malformed/);
  });
});

describe('validateAnimationPaths', () => {
  const { message, request } = animateRequest(ALL_CORRECT, { levels: 1 });

  it.each([
    ['an unknown scheme', (m) => ({ ...m, paths: { ...m.paths, slerp: m.paths.linear } })],
    ['a wrong frame count', (m) => ({ ...m, paths: { linear: { ...m.paths.linear, frames: { ...m.paths.linear.frames, count: 99 } } } })], // prettier-ignore
    ['a deviation frame out of range', (m) => ({ ...m, paths: { linear: { ...m.paths.linear, frame: 7 } } })], // prettier-ignore
    ['a direct-R path not made by subdivideDirect', (m) => ({ ...m, paths: { 'direct-r': { ...m.paths['direct-r'], fn: 'subdivide' } } })], // prettier-ignore
    ['too many notes', (m) => ({ ...m, subdivideNotes: ['a', 'b', 'c', 'd', 'e'] })],
  ])('refuses %s', (_, change) => {
    expect(() => validateAnimationPaths(change(message), request)).toThrow(/malformed answer/);
  });
});
