import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { p5Offline, removeTranslationFetch } from '../../build/p5-offline.js';

const dist = 'node_modules/p5/dist';
const fesFile = readdirSync(dist).find((f) => /^fes-.*\.js$/.test(f));

describe('removeTranslationFetch', () => {
  it("removes both fetches of p5's translation file, keeping the rest of the module", () => {
    const code = readFileSync(`${dist}/${fesFile}`, 'utf8');
    expect(code).toContain('cdn.jsdelivr.net');
    const patched = removeTranslationFetch(code);
    expect(patched).not.toContain('fetch(');
    expect(patched).toContain('let translationPromise = Promise.resolve();');
    expect(patched).toContain('static translationPromise = translationPromise;');
  });

  it("removes p5's load-time use of localStorage (a probe write and an unguarded read)", () => {
    const code = readFileSync(`${dist}/${fesFile}`, 'utf8');
    expect(code).toContain('window.localStorage.getItem(');
    const patched = removeTranslationFetch(code);
    expect(patched).not.toMatch(/localStorage/);
    expect(patched).not.toContain('storageAvailable("localStorage")');
  });

  it('fails loudly when a p5 upgrade moves the code it patches', () => {
    expect(() => removeTranslationFetch('export const x = 1;')).toThrow(/check the p5 version/);
  });
});

describe('p5Offline', () => {
  const { transform } = p5Offline();
  const code = readFileSync(`${dist}/${fesFile}`, 'utf8');

  it('patches the fes module in a build and on the dev server (with ?v=…)', () => {
    const id = `/work/node_modules/p5/dist/${fesFile}`;
    expect(transform(code, id).code).not.toContain('fetch(');
    expect(transform(code, `${id}?v=1234abcd`).code).not.toContain('fetch(');
  });

  it('leaves every other module alone', () => {
    expect(transform(code, '/work/src/main.js')).toBeNull();
  });
});
