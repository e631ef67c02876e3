import { defineConfig } from 'vitest/config';

// Unit tests run in Node; the real-browser suite (tests/browser) has its own config.
export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts'],
    exclude: ['tests/browser/**', 'node_modules/**'],
    environment: 'node',
    // Property tests and whole-deck builds take a few seconds alone; more on a busy shared machine.
    testTimeout: 30_000,
    benchmark: { include: ['tests/**/*.bench.ts'] },
  },
});
