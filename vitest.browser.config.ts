import { defineConfig } from 'vitest/config';

// The real-browser suite: the production build (dist/, built by `npm run test:browser`) served
// under a sub-path, driven in Debian's Chromium by playwright-core. Files run one at a time:
// this machine has 2 cores and WebGL is software-rendered.
export default defineConfig({
  test: {
    include: ['tests/browser/**/*.test.ts'],
    environment: 'node',
    globalSetup: ['tests/browser/global-setup.ts'],
    fileParallelism: false,
    // Whole-deck walks take 1–2 minutes alone and several times that on a busy machine.
    testTimeout: 600_000,
    hookTimeout: 120_000,
    reporters: ['default'],
  },
});
