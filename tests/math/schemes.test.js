import { describe, expect, it } from 'vitest';
import {
  ASSIGNMENT_SCHEMES,
  EXERCISES,
  INTERPOLATING,
  PHI_SCHEMES,
  RELATIVE_SCHEMES,
  ROTATION_SCHEMES,
  ruleById,
  RULES,
  SCHEME_IDS,
  schemeLabel,
  schemeName,
  schemeOf,
  SCHEMES,
  SUBDIVIDE_ONLY,
} from '../../src/math/schemes.js';
import { densify } from '../../src/math/path.js';
import { FOUR_POINT_TENSION, stencilValue } from '../../src/math/rules.js';
import { expectClose } from '../helpers/close.js';
import { validateScheme } from '../../src/math/schemes.js';
import { STUDENT_SCHEMES } from '../../src/selfcheck/studentPath.js';
import { keyframes } from '../state/fixtures.js';

describe('SCHEMES', () => {
  it('lists every scheme densify runs, each once', () => {
    expect(new Set(SCHEME_IDS).size).toBe(SCHEMES.length);
    const n = keyframes().length;
    for (const id of SCHEME_IDS) {
      expect(densify(keyframes(), { scheme: id, levels: 1 }).count).toBe(2 * n - 1);
    }
  });
});

/** n vectors of 2 numbers, flat, each a different value. */
const sample = (n) => Float64Array.from({ length: 2 * n }, (_, k) => Math.sin(3.7 * k + 1) * 10);

describe('RULES', () => {
  it('makes each frame of a vector step from its stencil, under its own end rule', () => {
    // The stencil (offsets, weights) and `ends` are what the step computes, open and closed,
    // at every frame: near the ends (clamped or reflected ghosts) and around a closed seam.
    for (const rule of RULES) {
      for (const closed of [false, true]) {
        for (const n of [3, 4, 9]) {
          const src = sample(n);
          const out = rule.vectorStep(src, n, 2, FOUR_POINT_TENSION, closed, new Float64Array(4 * n)); // prettier-ignore
          const count = closed ? 2 * n : 2 * n - 1;
          for (let k = 0; k < count; k++) {
            const i = Math.floor(k / 2);
            const stencil = k % 2 ? rule.stencil : rule.moved;
            if (!stencil) {
              expectClose(out.subarray(2 * k, 2 * k + 2), src.subarray(2 * i, 2 * i + 2), 0);
              continue;
            }
            const open = !closed && k % 2 === 0 && (i === 0 || i === n - 1);
            const expected = [0, 0];
            stencil.offsets.forEach((offset, m) => {
              const x = stencilValue(src, n, 2, i + offset, rule.ends, closed, [0, 0], 0);
              for (let d = 0; d < 2; d++) expected[d] += stencil.weights(FOUR_POINT_TENSION)[m] * x[d]; // prettier-ignore
            });
            const where = `${rule.id}, n ${n}, closed ${closed}, frame ${k}`;
            // An open end of an approximating rule stays (its ghosts average to it).
            const want = open ? Array.from(src.subarray(2 * i, 2 * i + 2)) : expected;
            expectClose(Array.from(out.subarray(2 * k, 2 * k + 2)), want, 1e-12, where);
          }
        }
      }
    }
  });

  it('reaches as far as its stencils read past frames i and i + 1', () => {
    expect(RULES.map((r) => [r.id, r.reach])).toEqual([
      ['linear', 0],
      ['four-point', 1],
      ['six-point', 2],
      ['b-spline', 1],
    ]);
  });

  it('has weights that sum to 1 and are symmetric about the new frame', () => {
    for (const rule of RULES) {
      for (const stencil of [rule.stencil, rule.moved].filter(Boolean)) {
        const w = stencil.weights(FOUR_POINT_TENSION);
        expect(Math.abs(w.reduce((a, b) => a + b, 0) - 1), rule.id).toBeLessThan(1e-15);
        expect([...w].reverse(), rule.id).toEqual([...w]);
        expect(stencil.offsets[0] + stencil.offsets[stencil.offsets.length - 1]).toBe(
          stencil === rule.moved ? 0 : 1,
        );
      }
    }
  });

  it('calls a rule convex exactly when none of its weights is negative', () => {
    expect(RULES.filter((r) => r.convex).map((r) => r.id)).toEqual(['linear', 'b-spline']);
  });

  it('refuses an unknown rule id with the known ones', () => {
    expect(() => ruleById('cubic')).toThrow(/unknown subdivision rule "cubic"; expected one of linear, four-point, six-point, b-spline/i); // prettier-ignore
  });
});

describe('PHI_SCHEMES', () => {
  it('holds every scheme that averages φ, the 6-point one included', () => {
    expect(PHI_SCHEMES).toEqual(['linear', 'four-point', 'six-point']);
  });

  it('leaves direct-R in neither list, and every other scheme in one', () => {
    const rest = SCHEME_IDS.filter((id) => !PHI_SCHEMES.includes(id));
    const neither = rest.filter((id) => !RELATIVE_SCHEMES.includes(id));
    expect(neither).toContain('direct-r');
    for (const id of neither) expect(schemeOf(id)?.averages).toBe('entries');
  });
});

describe('the derived sets', () => {
  it('name the schemes whose frames are rotations, the assignment’s and the subdivide-only ones', () => {
    const notRotations = SCHEME_IDS.filter((id) => !ROTATION_SCHEMES.includes(id));
    expect(notRotations).toContain('direct-r');
    expect(ROTATION_SCHEMES).toEqual(expect.arrayContaining(['linear', 'slerp', 'log-exp-6', 'b-spline'])); // prettier-ignore
    expect(ASSIGNMENT_SCHEMES).toEqual(['linear', 'four-point']);
    expect(SUBDIVIDE_ONLY).toEqual(['direct-r']);
    expect(schemeName('direct-r')).toBe('direct-R');
    expect(schemeName('log-exp')).toBe('log-exp 4-point');
  });
});

describe('INTERPOLATING', () => {
  it('leaves out only the approximating B-spline', () => {
    expect(SCHEME_IDS.filter((id) => !INTERPOLATING.includes(id))).toEqual(['b-spline']);
  });
});

describe('schemeLabel', () => {
  it('names a known scheme by its label and an unknown one by its id', () => {
    expect(schemeLabel('log-exp-6')).toBe('Log-exp 6-point');
    expect(schemeLabel('no-such-scheme')).toBe('no-such-scheme');
  });
});

describe('the lists derived from the registry', () => {
  it('accept in the settings exactly the registry’s schemes', () => {
    for (const id of SCHEME_IDS) expect(validateScheme(id)).toBe(id);
    expect(() => validateScheme('cubic')).toThrow(/known schemes: linear, four-point, direct-r/);
  });

  it('run on a student’s conversions exactly the exercises that say so', () => {
    expect(STUDENT_SCHEMES).toEqual({ 'four-point': 'four-point', linear: 'linear' });
    for (const e of EXERCISES) expect(schemeOf(e.scheme)?.exercise).toBe(e);
  });
});

describe('EXERCISES', () => {
  it('give each function the single-pass checks first: count, even, values', () => {
    for (const e of EXERCISES) {
      expect(e.checks.slice(0, 3), e.fn).toEqual(['count', 'even', 'values']);
    }
  });
});
