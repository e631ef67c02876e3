// Serves dist/ (or $TEST_DIST) under /course/orientation/ for the whole browser suite.
import fs from 'node:fs';
import path from 'node:path';
import type { TestProject } from 'vitest/node';
import { serve } from './server.mjs';

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
  }
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  // TEST_DIST: another build to test (two builds side by side, e.g. while one is being made).
  const dist = path.resolve(process.env.TEST_DIST ?? 'dist');
  if (!fs.existsSync(path.join(dist, 'index.html')))
    throw new Error('dist/index.html is missing: run `npm run build` (npm run test:browser does)');
  const server = (await serve(dist, '/course/orientation/')) as { url: string; close: () => Promise<void> };
  project.provide('baseUrl', server.url);
  return () => server.close();
}
