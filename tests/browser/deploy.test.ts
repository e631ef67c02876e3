// A tab left open across a deploy. Two builds of the deck are served in turn from one URL (the
// second with every file name changed, so the first's files are gone from the server): the old
// tab keeps loading scenes and exercise cards it had not reached, it says "새 버전이 있습니다"
// with a 새로 고침 button that reloads onto the same slide in the new version, a new tab gets the
// new version at once, and the old version's cache is deleted once no tab uses it.
// Also: the service worker is registered only after the first visit has settled.
import { afterAll, beforeAll, expect } from 'vitest';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { build } from 'vite';
import type { Page } from 'playwright-core';
import { allContent, currentSlide, deckReady, Decks, describeBrowser, test } from './harness';
// @ts-expect-error plain ESM helper without types
import { serve } from './server.mjs';

const DIST_A = path.resolve('dist');
const DIST_B = path.join(os.tmpdir(), `orientation-deploy-b-${process.pid}`);

const moduleScript = (page: Page) =>
  page.evaluate(() => document.querySelector<HTMLScriptElement>('script[type="module"][src]')?.src ?? '');
const go = (page: Page, n: number) => page.evaluate((k) => (location.hash = `#/${k}`), n);
/** Asks the page's controlling worker, as the page's version check does, whether the page's module script is one of its files. */
const askWorkerHas = (page: Page) =>
  page.evaluate(async () => {
    const url = document.querySelector<HTMLScriptElement>('script[type="module"][src]')!.src;
    const reply = new MessageChannel();
    const answer = new Promise<unknown>((r) => (reply.port1.onmessage = (e) => r((e.data as { has?: unknown })?.has)));
    navigator.serviceWorker.controller!.postMessage({ type: 'has', url }, [reply.port2]);
    return answer;
  });
const deckCaches = (page: Page) => page.evaluate(async () => (await caches.keys()).filter((k) => k.startsWith('orientation-')));

describeBrowser('a new deploy under an open tab', () => {
  /** A scene slide and an exercise slide past the first chapter, found in another window (the old tab must not have reached them). */
  async function slidesToReach(decks: Decks, url: string): Promise<[number, number]> {
    const { page, context: scout } = await decks.page({ origin: new URL(url).origin });
    await page.goto(`${url}?nosw#/1`);
    await deckReady(page);
    await allContent(page);
    const found = await page.evaluate(() => {
      const at = (sel: string) =>
        Array.from(document.querySelectorAll(`section[data-slide]:has(${sel})`)).map((s) => Number(s.getAttribute('data-slide')));
      return [at('[data-scene]').find((n) => n > 20) ?? 0, at('[data-exercise]')[0] ?? 0] as [number, number];
    });
    await scout.close();
    expect(found.every((n) => n > 0)).toBe(true);
    return found;
  }
  let live = DIST_A;
  let server: { url: string; close(): Promise<void> };

  beforeAll(async () => {
    // Version B: the same deck built with every output name changed.
    const names = {
      entryFileNames: 'assets/[name]-b-[hash].js',
      chunkFileNames: 'assets/[name]-b-[hash].js',
      assetFileNames: 'assets/[name]-b-[hash][extname]',
    };
    // A production build, as `vite build` makes it (vitest sets NODE_ENV=test, which would not be).
    const env = process.env.NODE_ENV;
    process.env.NODE_ENV = 'production';
    try {
      await build({ logLevel: 'error', build: { outDir: DIST_B, emptyOutDir: true, rolldownOptions: { output: names } } });
    } finally {
      process.env.NODE_ENV = env;
    }
    server = await serve(() => live, '/course/orientation/');
  }, 180_000);
  afterAll(async () => {
    await server?.close();
    fs.rmSync(DIST_B, { recursive: true, force: true });
  });

  test('the old tab keeps working, offers the new version, and a new tab gets it at once', async ({ decks }) => {
    live = DIST_A;
    const origin = new URL(server.url).origin; // this file's own server, serving the builds in turn
    const { page: old, context, problems: oldProblems } = await decks.page({ origin });
    await old.goto(`${server.url}#/1`);
    await deckReady(old);
    await old.waitForFunction(() => navigator.serviceWorker.controller !== null, undefined, { timeout: 30_000 });
    const scriptA = await moduleScript(old);
    const [sceneSlide, exerciseSlide] = await slidesToReach(decks, server.url);

    // Deploy: the server now has only version B's files; the old tab finds the new worker.
    live = DIST_B;
    await old.evaluate(async () => {
      const changed = new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r, { once: true }));
      await (await navigator.serviceWorker.getRegistration())!.update();
      await changed;
    });
    const notice = old.locator('.deck-notice', { hasText: '새 버전이 있습니다' });
    await notice.waitFor({ timeout: 10_000 });
    expect(await notice.getByRole('button', { name: '새로 고침' }).isVisible()).toBe(true);

    // The old tab still loads what it had not reached: a scene and an exercise card of its version.
    await go(old, sceneSlide);
    await old.waitForFunction(
      (n) => document.querySelector(`section[data-slide="${n}"] [data-scene]`)?.getAttribute('data-ready') === 'true',
      sceneSlide,
      { timeout: 30_000 },
    );
    await go(old, exerciseSlide);
    await old.locator(`section[data-slide="${exerciseSlide}"] [data-exercise] .ex-card input`).first().waitFor({ timeout: 15_000 });
    expect(await moduleScript(old)).toBe(scriptA);
    expect(oldProblems).toEqual([]);

    // A new tab gets version B at once, and is not told about a new version. (It opens on the old
    // tab's slide: windows of one deck follow each other's moves.)
    const fresh = await context.newPage();
    const freshProblems = decks.watch(fresh, 'new tab', false, origin);
    await fresh.goto(`${server.url}#/${exerciseSlide}`);
    await deckReady(fresh);
    expect(await moduleScript(fresh)).toMatch(/-b-[\w-]+\.js$/);
    await fresh.locator('section[aria-current="page"] [data-exercise] .ex-card input').first().waitFor({ timeout: 15_000 });
    // Its version check has had its answer: it registered the worker, which then answered a same
    // question of ours (it answers in order).
    await fresh.waitForFunction(async () => !!(await navigator.serviceWorker.getRegistration()), undefined, { timeout: 40_000 });
    expect(await askWorkerHas(fresh)).toBe(true);
    expect(await fresh.locator('.deck-notice').count()).toBe(0);
    expect(freshProblems).toEqual([]);

    // 새로 고침 in the old tab: version B, on the same slide; the old version's cache then goes.
    expect((await deckCaches(old)).length).toBe(2);
    await Promise.all([old.waitForEvent('load'), notice.getByRole('button', { name: '새로 고침' }).click()]);
    await deckReady(old);
    expect(await moduleScript(old)).toMatch(/-b-[\w-]+\.js$/);
    expect(await currentSlide(old)).toBe(exerciseSlide);
    await expect.poll(() => deckCaches(old), { timeout: 15_000 }).toHaveLength(1);
    console.log(
      `[deploy] old tab: scene and card of its version loaded after the deploy; caches after reload: ${(await deckCaches(old)).join(', ')}`,
    );
  });

  test('registers the service worker only after the first visit has settled (painted, loaded, scene drawn)', async ({ decks }) => {
    live = DIST_A;
    const { page } = await decks.page({ origin: new URL(server.url).origin });
    await page.addInitScript(() => {
      const w = window as unknown as { __swAt: number; __sceneAt: number };
      const register = ServiceWorkerContainer.prototype.register;
      ServiceWorkerContainer.prototype.register = function (this: ServiceWorkerContainer, ...args: Parameters<typeof register>) {
        w.__swAt ??= performance.now();
        return register.apply(this, args);
      };
      new MutationObserver(() => {
        if (!w.__sceneAt && document.querySelector('section[aria-current="page"] [data-scene][data-ready]'))
          w.__sceneAt = performance.now();
      }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
    });
    const sceneSlide = 35; // a scene slide (its scene's drawing is what the worker waits for)
    await page.goto(`${server.url}#/${sceneSlide}`);
    await page.waitForFunction(() => (window as unknown as { __swAt?: number }).__swAt !== undefined, undefined, { timeout: 40_000 });
    const t = await page.evaluate(() => {
      const w = window as unknown as { __swAt: number; __sceneAt: number };
      const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming;
      const fcp = performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? NaN;
      return { register: w.__swAt, load: nav.loadEventEnd, fcp, scene: w.__sceneAt };
    });
    console.log(
      `[deploy] #/${sceneSlide}: FCP ${t.fcp.toFixed(0)} ms, load ${t.load.toFixed(0)} ms, scene drawn ${t.scene?.toFixed(0)} ms, worker registered ${t.register.toFixed(0)} ms`,
    );
    expect(t.register).toBeGreaterThan(t.fcp);
    expect(t.register).toBeGreaterThan(t.load);
    expect(t.scene).toBeGreaterThan(0);
    expect(t.register).toBeGreaterThan(t.scene);
  });
});
