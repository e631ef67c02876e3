import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

// Unit tests run in Node; the real-browser suite (tests/browser) has its own config.
const UNIT = ['tests/**/*.test.ts'];
const NOT_UNIT = ['tests/browser/**', 'node_modules/**'];

// Test files that mock modules, stub globals or load modules afresh need a module cache of their
// own (a module an earlier file loaded would keep its real import). The others share one per
// worker: a fresh one per file cost more than half the run here (63 s against 35 s).
const OWN_MODULES = /\bvi\.(mock|doMock|stubGlobal|stubEnv|resetModules)\(|\bsetLangForTests\(/;
const TESTS = fileURLToPath(new URL('./tests/', import.meta.url));
const isolated = fs
  .readdirSync(TESTS, { recursive: true, encoding: 'utf8' })
  .filter((f) => f.endsWith('.test.ts') && !f.startsWith('browser/') && OWN_MODULES.test(fs.readFileSync(TESTS + f, 'utf8')))
  .map((f) => `tests/${f}`);

export default defineConfig({
  test: {
    environment: 'node',
    // Property tests and whole-deck builds take a few seconds alone; more on a busy shared machine.
    testTimeout: 30_000,
    // One worker per core: vitest's default leaves one core to its main process, which waits, and
    // on this 2-core machine that ran the files one at a time (38 s against 26 s alone).
    maxWorkers: '100%',
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          include: UNIT,
          exclude: [...NOT_UNIT, ...isolated],
          isolate: false,
          benchmark: { include: ['tests/**/*.bench.ts'] },
        },
      },
      { extends: true, test: { name: 'unit (own modules)', include: isolated, exclude: NOT_UNIT, benchmark: { include: [] } } },
    ],
  },
});
