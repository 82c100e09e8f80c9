import { describe, expect, it } from 'vitest';
import { parseColor } from '../../src/state/overlays.js';
import { cssProperty, DARK, LIGHT, paletteCss, SKETCH, STAGE } from '../../src/styles/palette.js';

/** WCAG 2 relative luminance of '#rrggbb'. */
function luminance(hex) {
  const [r, g, b] = parseColor(hex).map((c) =>
    c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4,
  );
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

/** WCAG 2 contrast ratio of two '#rrggbb' colours (1 to 21). */
function contrast(a, b) {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

const SCHEMES = { light: LIGHT, dark: { ...LIGHT, ...DARK } };
/** Roles drawn as text (4.5:1) and as lines or marks (3:1) on the page background. */
const TEXT = ['fg', 'muted', 'link', 'warn', 'errorFg', 'ok'];
const MARKS = ['current', 'compare', 'axisX', 'axisY', 'axisZ', 'hint'];

describe('the palette', () => {
  for (const [scheme, colors] of Object.entries(SCHEMES)) {
    it(`gives text 4.5:1 against the ${scheme} page`, () => {
      for (const role of TEXT) expect(contrast(colors[role], colors.bg), role).toBeGreaterThan(4.5);
    });

    it(`gives the plots' lines and the axes 3:1 against the ${scheme} page`, () => {
      for (const role of MARKS) expect(contrast(colors[role], colors.bg), role).toBeGreaterThan(3);
    });
  }

  it('has one compare colour in both schemes, which the sketch draws on its stage', () => {
    expect(DARK).not.toHaveProperty('compare');
    expect(contrast(LIGHT.compare, SKETCH.canvas)).toBeGreaterThan(3);
  });

  it('gives the marks of the sketch 3:1 against its canvas', () => {
    for (const role of [
      'path',
      'misses',
      'selected',
      'student',
      'overlay',
      'turnedFirst',
      'turnedAfter',
    ]) {
      expect(contrast(SKETCH[role], SKETCH.canvas), role).toBeGreaterThan(3);
    }
  });

  it("gives the stage's text 4.5:1 and its selected row 3:1 against the stage", () => {
    for (const role of ['fg', 'muted', 'error']) {
      expect(contrast(STAGE[role], STAGE.bg), role).toBeGreaterThan(4.5);
    }
    expect(contrast(STAGE.selected, STAGE.bg)).toBeGreaterThan(3);
  });

  it('gives every dark role a light one', () => {
    for (const role of Object.keys(DARK)) expect(LIGHT).toHaveProperty(role);
  });
});

describe('cssProperty', () => {
  it('names a role as a CSS custom property in kebab case', () => {
    expect(cssProperty('compare')).toBe('--compare');
    expect(cssProperty('errorBg')).toBe('--error-bg');
    expect(cssProperty('axisX')).toBe('--axis-x');
  });
});

describe('paletteCss', () => {
  const css = paletteCss();
  const [light, dark] = css.split('@media (prefers-color-scheme: dark)');

  it('declares every light role on :root and every dark role under the dark scheme', () => {
    for (const [role, color] of Object.entries(LIGHT)) {
      expect(light).toContain(`${cssProperty(role)}: ${color};`);
    }
    for (const [role, color] of Object.entries(DARK)) {
      expect(dark).toContain(`${cssProperty(role)}: ${color};`);
    }
  });

  it("declares the stage's roles once, as --stage-…, light in both schemes", () => {
    for (const [role, color] of Object.entries(STAGE)) {
      expect(light).toContain(`${cssProperty(`stage-${role}`)}: ${color};`);
    }
    expect(light).toContain(`--stage-bg: ${LIGHT.bg};`);
    expect(dark).not.toContain('--stage-');
  });
});

/** A colour written in CSS: hex, rgb() or hsl(). */
const COLOUR = /#[0-9a-f]{3,8}\b|(rgba?|hsla?)\([^)]*\)/gi;

describe('the stylesheets', () => {
  it('hold no colour of a role: only white or black, for overlays and shadows', async () => {
    const { readFileSync, readdirSync } = await import('node:fs');
    const folder = new URL('../../src/styles/', import.meta.url);
    const neutral = /^(#fff|#000|rgba?\((255[ ,]+255[ ,]+255|0[ ,]+0[ ,]+0)\b.*)$/i;
    for (const name of readdirSync(folder).filter((f) => f.endsWith('.css'))) {
      const css = readFileSync(new URL(name, folder), 'utf8');
      const colours = css.match(COLOUR) ?? [];
      expect(
        colours.filter((c) => !neutral.test(c)),
        name,
      ).toEqual([]);
    }
  });

  it('finds a colour where one is written (the check above can fail)', () => {
    const css = 'a { color: #c92a2a; background: rgb(0 0 0 / 35%); }';
    const colours = css.match(COLOUR);
    expect(colours).toEqual(['#c92a2a', 'rgb(0 0 0 / 35%)']);
  });
});
