import { defineConfig } from 'vitest/config';

// The real-browser suite: the production build (dist/, built by `npm run test:browser`) served
// under a sub-path, driven in Debian's Chromium by playwright-core. Two files at a time, each
// worker keeping one Chromium for all the files it runs (`isolate: false`, the harness's
// worker-scoped `browser`): this machine has 2 cores and WebGL is software-rendered.
export default defineConfig({
  test: {
    include: ['tests/browser/**/*.test.ts'],
    environment: 'node',
    globalSetup: ['tests/browser/global-setup.ts'],
    pool: 'forks',
    isolate: false,
    fileParallelism: true,
    maxWorkers: 2,
    // The slide walk takes a few minutes alone and longer on a busy machine.
    testTimeout: 600_000,
    hookTimeout: 120_000,
    reporters: ['default'],
  },
});
