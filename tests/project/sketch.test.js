// The project's sketch.js run in Node with the p5 globals it reads at load stubbed out: its
// paths, made with a student's functions, are the page's to 1e-12 for every mode, open and
// closed, with the sketch's own rule and with the student's subdivide functions.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { densify } from '../../src/math/path.js';
import { PRESETS } from '../../src/state/presets.js';
import { validateKeyframes } from '../../src/state/keyframes.js';
import { CORRECT } from '../selfcheck/students.js';
import { ALL_CORRECT } from '../selfcheck/subdivideStudents.js';
import { TEMPLATE } from '../../src/selfcheck/template.js';

const SKETCH = readFileSync(new URL('../../src/project/site/sketch.js', import.meta.url), 'utf8');

/** Loads the student's code and sketch.js as the site's page does; returns its window. */
function loadSite(student, { keyframes, levels, closed }) {
  const window = {};
  const status = { textContent: '' };
  const document = { querySelectorAll: () => [], getElementById: () => status };
  const KEYFRAMES = keyframes.map(({ position, rotation: r }) => ({
    x: Array.from(position),
    R: [0, 1, 2].map((i) => [r[i], r[3 + i], r[6 + i]]),
  }));
  const run = new Function(
    'window', 'document', 'p5', 'KEYFRAMES', 'LEVELS', 'CLOSED', 'SPEED',
    `${student}\n${SKETCH}\nreturn showMode;`,
  ); // prettier-ignore
  const showMode = run(window, document, {}, KEYFRAMES, levels, closed, 1);
  return { window, status, showMode };
}

/** The largest entry difference between the site's path (R as rows) and the page's frames. */
function worst(site, frames) {
  expect(site.positions.length).toBe(frames.positions.length);
  let d = 0;
  frames.positions.forEach((p, i) => {
    for (let k = 0; k < 3; k++) {
      d = Math.max(d, Math.abs(site.positions[i][k] - p[k]));
      for (let j = 0; j < 3; j++) {
        d = Math.max(d, Math.abs(site.rotations[i][k][j] - frames.rotations[i][j * 3 + k]));
      }
    }
  });
  return d;
}

const presets = PRESETS.map((p) => ({ id: p.id, closed: p.closed, keyframes: validateKeyframes(p.keyframes()) })); // prettier-ignore

describe('the project’s sketch.js', () => {
  for (const preset of presets) {
    it(`draws the page’s linear, 4-point and direct-R paths to 1e-12 (${preset.id}${preset.closed ? ', closed' : ''})`, () => {
      const setup = { keyframes: preset.keyframes, levels: 4, closed: preset.closed };
      const site = loadSite(CORRECT, setup);
      for (const mode of ['linear', 'four-point', 'direct-r']) {
        site.showMode(mode);
        expect(site.window.pathMode).toBe(mode);
        expect(site.status.textContent).toBe(`${{ linear: 'Linear', 'four-point': '4-point', 'direct-r': 'Direct R' }[mode]}: the rule in sketch.js, 4 levels.`); // prettier-ignore
        const frames = densify(preset.keyframes, {
          scheme: mode,
          levels: 4,
          closed: preset.closed,
        });
        expect(worst(site.window.path, frames)).toBeLessThanOrEqual(1e-12);
      }
    });
  }

  it('uses the student’s own subdivide functions on an open path, and says so', () => {
    const { keyframes } = presets.find((p) => !p.closed);
    const site = loadSite(ALL_CORRECT, { keyframes, levels: 3, closed: false });
    for (const [mode, fn] of [
      ['linear', 'subdivideLinear'],
      ['four-point', 'subdivide'],
      ['direct-r', 'subdivideDirect'],
    ]) {
      // prettier-ignore
      site.showMode(mode);
      expect(site.status.textContent).toMatch(new RegExp(`: my ${fn}, 3 levels\\.$`));
      const frames = densify(keyframes, { scheme: mode, levels: 3 });
      expect(worst(site.window.path, frames)).toBeLessThanOrEqual(1e-12);
    }
  });

  it('falls back to its own rule when the student’s subdivide returns the wrong count', () => {
    const { keyframes } = presets.find((p) => !p.closed);
    const broken = `${CORRECT}\nfunction subdivide(positions, rotations) { return { positions, rotations }; }`;
    const site = loadSite(broken, { keyframes, levels: 2, closed: false });
    site.showMode('four-point');
    expect(site.status.textContent).toMatch(/the rule in sketch\.js, as my subdivide failed \(level 1 did not give one new frame between each two\)/); // prettier-ignore
    expect(worst(site.window.path, densify(keyframes, { scheme: 'four-point', levels: 2 }))).toBeLessThanOrEqual(1e-12); // prettier-ignore
  });

  it('runs the template before any function is written: the inserted frames do not turn', () => {
    const { keyframes } = presets[0];
    const site = loadSite(TEMPLATE, { keyframes, levels: 2, closed: false });
    site.showMode('four-point');
    const path = site.window.path;
    expect(path.positions.length).toBe((keyframes.length - 1) * 4 + 1);
    expect(path.rotations[1]).toEqual([[1, 0, 0], [0, 1, 0], [0, 0, 1]]); // prettier-ignore
    const positions = densify(keyframes, { scheme: 'four-point', levels: 2 }).positions;
    positions.forEach((p, i) => p.forEach((x, k) => expect(Math.abs(path.positions[i][k] - x)).toBeLessThanOrEqual(1e-12))); // prettier-ignore
  });

  it('says what is wrong when phiToR does not return 3 rows, and draws no path', () => {
    const { keyframes } = presets[0];
    const site = loadSite('function phiToR() { return [1, 2, 3]; }\nfunction RTophi() { return [0, 0, 0]; }', { keyframes, levels: 1, closed: false }); // prettier-ignore
    site.showMode('linear');
    expect(site.status.textContent).toBe('phiToR must return 3 rows of 3 numbers.');
    expect(site.window.path.positions).toEqual([]);
  });
});
