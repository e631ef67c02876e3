// What the browser tests and the benchmark read of the deck's insides, on `globalThis.__orientation`.
// It exists in test builds only: `vite build --mode test` (what `npm run test:browser` and
// `npm run bench:browser` run). In any other build TEST_BUILD is the constant false, so the
// bundler drops the hook and the production deck puts nothing on `globalThis`.

/** True in a `--mode test` build. */
export const TEST_BUILD = import.meta.env.MODE === 'test';

export interface TestHook {
  /** The scene renderer's resource counters (SceneRuntime.stats). */
  stats: () => unknown;
  /** True when no scene has a frame or a readout still to draw (SceneRuntime.settled). */
  settled: () => boolean;
  /** Tears the running deck down (startDeck's handle). */
  destroy: () => void;
  /** Puts every slide's content in (Deck.ensureAll), so a test can read any slide. */
  ensureAll: () => Promise<boolean>;
  /** Messages the window provider refused, and the longest a refusal took (ms). */
  refusals: () => { refused: number; slowest: number };
}

/** Adds `part` to the test hook (test builds only). */
export function exposeForTests(part: Partial<TestHook>): void {
  if (!TEST_BUILD) return;
  const g = globalThis as { __orientation?: Partial<TestHook> };
  g.__orientation = { ...g.__orientation, ...part };
}
