import { defineConfig } from 'vitest/config';

// Browser tests: one file at a time (two cores, one software-rendered Chromium),
// against the built page served from dist/ by tests/e2e/setup.js.
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.e2e.js'],
    globalSetup: ['tests/e2e/setup.js'],
    fileParallelism: false,
    testTimeout: 60_000,
    hookTimeout: 120_000,
  },
});
