// A tab left open across a deploy. Two builds of the deck are served in turn from one URL: the
// second has one slide inserted (ORIENTATION_EXTRA_SLIDE, src/build/slides.ts: as slide 3, so the
// later slides' numbers move) and every file name changed, so the first's files are gone from the
// server. The old tab keeps loading scenes and exercise cards it had not reached; it learns of the
// deploy from the server's version file (version.json) and says "새 버전이 있습니다" with a
// 새로 고침 button that reloads onto the same slide (by its id) in the new version — a tab without
// a service worker (?nosw) too; a new tab gets the new version at once, and the old version's
// cache is deleted once no tab uses it.
// Also: the service worker is registered only after the first visit has settled.
import { afterAll, beforeAll, expect } from 'vitest';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { build } from 'vite';
import type { Page } from 'playwright-core';
import { allContent, currentSlide, deckReady, Decks, describeBrowser, test } from './harness';
import { serve } from './server.mjs';
import { strokeAt } from './pointer-input';

const DIST_A = path.resolve(process.env.TEST_DIST ?? 'dist');
const DIST_B = path.join(os.tmpdir(), `orientation-deploy-b-${process.pid}`);
/** Where version B has its inserted slide, and that slide's id (src/build/slides.ts, EXTRA_SLIDE). */
const INSERTED_AT = 3;
const INSERTED = 'deploy-test-inserted';

const moduleScript = (page: Page) =>
  page.evaluate(() => document.querySelector<HTMLScriptElement>('script[type="module"][src]')?.src ?? '');
/** Finished strokes drawn on slide `n`. */
const inkOn = (page: Page, n: number) =>
  page.evaluate((k) => document.querySelectorAll(`section[data-slide="${k}"] [data-ink] path:not([data-live])`).length, n);
const go = (page: Page, n: number) => page.evaluate((k) => (location.hash = `#/${k}`), n);
/** The id of the slide shown. */
const slideId = (page: Page) => page.evaluate(() => document.querySelector('section[aria-current="page"]')?.getAttribute('data-id') ?? '');
/** The id of slide `n`. */
const idOf = (page: Page, n: number) => page.locator(`section[data-slide="${n}"]`).getAttribute('data-id');
/** The version a build wrote into its version file. */
const builtVersion = (dir: string) => (JSON.parse(fs.readFileSync(path.join(dir, 'version.json'), 'utf8')) as { version: string }).version;
/** The page's next read of the version file, answered (its JSON). */
const versionRead = (page: Page) =>
  page
    .waitForResponse((r) => new URL(r.url()).pathname.endsWith('/version.json'), { timeout: 40_000 })
    .then((r) => r.json() as Promise<{ version: string }>);
/** A moment for the page to act on what it read. */
const settle = (page: Page) => page.evaluate(() => new Promise((r) => setTimeout(r, 200)));
const newVersionNotice = (page: Page) => page.locator('.deck-notice[data-notice="new-version"]');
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
    expect(found.every((n) => n > INSERTED_AT)).toBe(true);
    return found;
  }
  let live = DIST_A;
  let server: { url: string; close(): Promise<void> };

  beforeAll(async () => {
    // Version B: the deck with one slide inserted, built with every output name changed.
    const names = {
      entryFileNames: 'assets/[name]-b-[hash].js',
      chunkFileNames: 'assets/[name]-b-[hash].js',
      assetFileNames: 'assets/[name]-b-[hash][extname]',
    };
    // A production build, as `vite build` makes it (vitest sets NODE_ENV=test, which would not be).
    const env = { NODE_ENV: process.env.NODE_ENV, ORIENTATION_EXTRA_SLIDE: process.env.ORIENTATION_EXTRA_SLIDE };
    process.env.NODE_ENV = 'production';
    process.env.ORIENTATION_EXTRA_SLIDE = String(INSERTED_AT);
    try {
      await build({ logLevel: 'error', build: { outDir: DIST_B, emptyOutDir: true, rolldownOptions: { output: names } } });
    } finally {
      for (const [k, v] of Object.entries(env))
        if (v === undefined) delete process.env[k];
        else process.env[k] = v;
    }
    server = await serve(() => live, '/course/orientation/');
  }, 180_000);
  afterAll(async () => {
    await server?.close();
    fs.rmSync(DIST_B, { recursive: true, force: true });
  });

  test('the old tab keeps working, is offered the new version (with or without a worker), and a new tab gets it at once', async ({
    decks,
  }) => {
    const [versionA, versionB] = [builtVersion(DIST_A), builtVersion(DIST_B)];
    expect(versionA).toMatch(/^[0-9a-f]{12}$/);
    expect(versionB).toMatch(/^[0-9a-f]{12}$/);
    expect(versionB).not.toBe(versionA);
    live = DIST_A;
    const origin = new URL(server.url).origin; // this file's own server, serving the builds in turn
    const { page: old, context, problems: oldProblems } = await decks.page({ origin });
    await old.goto(`${server.url}#/1`);
    await deckReady(old);
    await old.waitForFunction(() => navigator.serviceWorker.controller !== null, undefined, { timeout: 30_000 });
    const scriptA = await moduleScript(old);
    const [sceneSlide, exerciseSlide] = await slidesToReach(decks, server.url);

    // A tab with no worker at all (?nosw, a context of its own), past where B inserts a slide: once
    // its first visit has settled it reads the server's version, its own.
    const { page: bare, context: bareContext } = await decks.page({ origin });
    const bareFirstRead = versionRead(bare);
    await bare.goto(`${server.url}?nosw#/${INSERTED_AT + 1}`);
    await deckReady(bare);
    expect((await bareFirstRead).version).toBe(versionA);
    const bareId = await slideId(bare);
    // Ink in version A, on this slide and on one before the insertion: kept by slide id, it must
    // be on the same slides in version B, whose numbers moved.
    await bare.keyboard.press('d');
    await strokeAt(bare, Date.now(), 0.4);
    await go(bare, 2);
    await expect.poll(() => currentSlide(bare)).toBe(2);
    await strokeAt(bare, Date.now(), 0.5);
    await strokeAt(bare, Date.now(), 0.6);
    await go(bare, INSERTED_AT + 1);
    await expect.poll(() => currentSlide(bare)).toBe(INSERTED_AT + 1);
    await bare.keyboard.press('Escape');
    await expect.poll(() => inkOn(bare, INSERTED_AT + 1)).toBe(1);
    // Its version's files all in before they go (this tab has no worker to keep them).
    await allContent(bare);

    // Deploy: the server now has only version B's files; the old tab finds the new worker.
    live = DIST_B;
    await old.evaluate(async () => {
      const changed = new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r, { once: true }));
      await (await navigator.serviceWorker.getRegistration())!.update();
      await changed;
    });
    const notice = old.locator('.deck-notice', { hasText: '새 버전이 있습니다' });
    await notice.waitFor({ timeout: 10_000 });
    expect(await notice.getAttribute('data-notice')).toBe('new-version');
    expect(await notice.getByRole('button', { name: '새로 고침' }).isVisible()).toBe(true);

    // The tab without a worker learns of it too, from the version file: here when the network comes back.
    await bareContext.setOffline(true);
    await bareContext.setOffline(false);
    await newVersionNotice(bare).waitFor({ timeout: 10_000 });
    expect(await newVersionNotice(bare).innerText()).toContain('새 버전이 있습니다');
    await Promise.all([bare.waitForEvent('load'), newVersionNotice(bare).getByRole('button', { name: '새로 고침' }).click()]);
    await deckReady(bare);
    expect(await moduleScript(bare)).toMatch(/-b-[\w-]+\.js$/);
    expect(await idOf(bare, INSERTED_AT)).toBe(INSERTED);
    // The same slide, now one further on, with its ink; the slide before the insertion keeps its own.
    expect([await slideId(bare), await currentSlide(bare)]).toEqual([bareId, INSERTED_AT + 2]);
    await expect.poll(() => inkOn(bare, INSERTED_AT + 2), { timeout: 10_000 }).toBe(1);
    expect([await inkOn(bare, INSERTED_AT), await inkOn(bare, INSERTED_AT + 1), await inkOn(bare, 2)]).toEqual([0, 0, 2]);
    expect(await bare.evaluate(() => navigator.serviceWorker.getRegistrations().then((r) => r.length))).toBe(0);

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
    const exerciseId = await slideId(old);
    expect(oldProblems).toEqual([]);

    // A new tab gets version B at once, on the same exercise (its number there is one more), and is
    // not told about a new version: its check (once the visit settled and the worker registered) read its own.
    const fresh = await context.newPage();
    const freshProblems = decks.watch(fresh, 'new tab', false, origin);
    const freshRead = versionRead(fresh);
    await fresh.goto(`${server.url}#/${exerciseSlide + 1}`);
    await deckReady(fresh);
    expect(await moduleScript(fresh)).toMatch(/-b-[\w-]+\.js$/);
    expect(await idOf(fresh, INSERTED_AT)).toBe(INSERTED);
    expect(await idOf(fresh, exerciseSlide + 1)).toBe(exerciseId);
    await fresh
      .locator(`section[data-slide="${exerciseSlide + 1}"] [data-exercise] .ex-card input`)
      .first()
      .waitFor({ timeout: 15_000 });
    expect((await freshRead).version).toBe(versionB);
    await settle(fresh);
    expect(await fresh.evaluate(async () => !!(await navigator.serviceWorker.getRegistration()))).toBe(true);
    expect(await newVersionNotice(fresh).count()).toBe(0);
    // The old tab, still on version A, is not followed by slide number: the new tab says so, and stays.
    await fresh.locator('[data-notice="other-version"]').waitFor({ timeout: 10_000 });
    expect(await currentSlide(fresh)).toBe(exerciseSlide + 1);
    expect(freshProblems).toEqual([]);
    await fresh.close();

    // 새로 고침 in the old tab: version B, on the same slide (its new number); the old version's cache then goes.
    // (Back on the exercise first: windows of one deck may follow each other's moves.)
    await go(old, exerciseSlide);
    await old.waitForFunction(
      (n) => document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide') === String(n),
      exerciseSlide,
    );
    expect((await deckCaches(old)).length).toBe(2);
    await Promise.all([old.waitForEvent('load'), notice.getByRole('button', { name: '새로 고침' }).click()]);
    await deckReady(old);
    expect(await moduleScript(old)).toMatch(/-b-[\w-]+\.js$/);
    expect([await slideId(old), await currentSlide(old)]).toEqual([exerciseId, exerciseSlide + 1]);
    await expect.poll(() => deckCaches(old), { timeout: 15_000 }).toHaveLength(1);
    console.log(
      `[deploy] versions ${versionA} → ${versionB}; old tab: scene and card of its version loaded after the deploy, reloaded from #/${exerciseSlide} onto #/${exerciseSlide + 1} (${exerciseId}); caches after reload: ${(await deckCaches(old)).join(', ')}`,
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
