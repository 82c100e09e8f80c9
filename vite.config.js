import { defineConfig } from 'vite';
import { p5Offline } from './build/p5-offline.js';

export default defineConfig({
  // A relative base lets the built page run from any sub-folder of a class web site.
  base: './',
  plugins: [p5Offline()],
  // The dev server would pre-bundle p5 without plugins; serve its modules through them.
  optimizeDeps: { exclude: ['p5'] },
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 2500,
  },
  test: {
    include: ['tests/**/*.test.js'],
    exclude: ['tests/e2e/**', 'node_modules/**'],
  },
});
