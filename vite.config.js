import { defineConfig } from 'vite';
import { p5Offline } from './build/p5-offline.js';

export default defineConfig({
  // A relative base lets the built page run from any sub-folder of a class web site.
  base: './',
  plugins: [p5Offline()],
  // The dev server would pre-bundle p5 without plugins, so p5 is served module by module
  // through them; its CommonJS dependencies still need pre-bundling to be importable.
  optimizeDeps: {
    exclude: ['p5'],
    include: [
      'p5 > @japont/unicode-range',
      'p5 > escodegen',
      'p5 > libtess',
      'p5 > omggif',
      'p5 > pako',
      'p5 > acorn',
      'p5 > acorn-walk',
    ],
  },
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 2500,
  },
  test: {
    include: ['tests/**/*.test.js'],
    exclude: ['tests/e2e/**', 'node_modules/**'],
  },
});
