// The browser tests' hook on globalThis (src/deck/test-hook.ts) is in test builds only: a
// production build (what `npm run build` deploys) has no trace of it, a `--mode test` build has it.
import { describe, expect, it } from 'vitest';
import { build, type Rolldown } from 'vite';

/** Every script the build writes, as text (built in memory, nothing written to dist/). */
async function builtScripts(mode: string): Promise<string> {
  const out = (await build({ mode, logLevel: 'silent', build: { write: false } })) as Rolldown.RolldownOutput;
  return out.output
    .filter((o): o is Rolldown.OutputChunk => o.type === 'chunk')
    .map((c) => c.code)
    .join('\n');
}

describe('test hook', () => {
  it('is absent from the production build and present in the test build', { timeout: 120_000 }, async () => {
    const production = await builtScripts('production');
    expect(production.length).toBeGreaterThan(100_000);
    expect(production).not.toContain('__orientation');
    expect(await builtScripts('test')).toContain('__orientation');
  });
});
