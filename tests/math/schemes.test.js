import { describe, expect, it } from 'vitest';
import {
  EXERCISES,
  INTERPOLATING,
  PHI_SCHEMES,
  RELATIVE_SCHEMES,
  ruleOf,
  RULES,
  SCHEME_IDS,
  schemeLabel,
  schemeOf,
  SCHEMES,
} from '../../src/math/schemes.js';
import { densify } from '../../src/math/path.js';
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

  it('gives every scheme a known rule and the rule its reach and end rule', () => {
    for (const s of SCHEMES) {
      const rule = ruleOf(s.id);
      expect(RULES).toContain(rule);
      expect(rule.reach).toBeGreaterThanOrEqual(0);
      expect(['clamp', 'reflect']).toContain(rule.ends);
    }
  });
});

describe('PHI_SCHEMES', () => {
  it('holds every scheme that averages φ, the 6-point one included', () => {
    expect(PHI_SCHEMES).toEqual(['linear', 'four-point', 'six-point']);
  });

  it('shares no scheme with RELATIVE_SCHEMES', () => {
    expect(PHI_SCHEMES.filter((id) => RELATIVE_SCHEMES.includes(id))).toEqual([]);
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
