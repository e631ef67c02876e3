// `npm run i18n:extract` (i18n-extract.ts): Node 20 runs no TypeScript, so Vite's module runner loads it.
import { runnerImport } from 'vite';

const { module } = await runnerImport(new URL('./i18n-extract.ts', import.meta.url).pathname);
module.main();
