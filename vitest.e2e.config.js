import { defineConfig } from 'vitest/config';

// Browser tests against the built page served from dist/ by tests/e2e/setup.js: one file at a
// time. Two at a time took 107–112 s here against 156 s for one, but the self-check's time
// limit is wall-clock (2 s), and its memory cases need most of it on a quiet machine (a 2 GB
// array fills the engine's heap in 0.6–1.2 s): with a second Chromium drawing software WebGL
// beside it, that case ran past the limit.
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.e2e.js'],
    globalSetup: ['tests/e2e/setup.js'],
    fileParallelism: false,
    maxWorkers: 1,
    testTimeout: 60_000,
    hookTimeout: 120_000,
  },
});
