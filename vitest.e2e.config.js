import { defineConfig } from 'vitest/config';

// Browser tests against the built page served from dist/ by tests/e2e/setup.js: two files at
// a time, each with its own Chromium. A file spends part of its time waiting (timers, the
// self-check's time limit, lazy parts), so two share the two cores better than one: the suite
// took 107–112 s here with two against 156 s with one.
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.e2e.js'],
    globalSetup: ['tests/e2e/setup.js'],
    fileParallelism: true,
    maxWorkers: 2,
    testTimeout: 60_000,
    hookTimeout: 120_000,
  },
});
