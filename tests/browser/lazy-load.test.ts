// A failed lazy load (offline, a network blip) is not remembered for the visit: the panel says so
// in Korean with a retry button, and scenes, exercise cards and KaTeX load again on the next
// visit, on the button, or when the network comes back. Offline is the browser context's offline mode.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { allContent, describeBrowser, sceneSlides, test, waitSceneReady } from './harness';

const go = (page: Page, n: number) => page.evaluate((k) => (location.hash = `#/${k}`), n);

/** The slides holding an exercise card (once every slide's content is in). */
const exerciseSlides = async (page: Page) => {
  await allContent(page);
  return page.evaluate(() =>
    Array.from(document.querySelectorAll('section[data-slide]:has([data-exercise])')).map((s) => Number(s.getAttribute('data-slide'))),
  );
};

/** Problems other than the failed requests an offline page is expected to log. */
const unexpected = (problems: string[]) => problems.filter((p) => !/ERR_INTERNET_DISCONNECTED|ERR_FAILED|net::ERR_|failed request/.test(p));

describeBrowser('failed lazy loads', () => {
  test('offline at the first scene: a Korean message, then every scene loads once the network is back', async ({ decks }) => {
    const { page, context, problems } = await decks.open('#/1', { problemsExpected: true }); // failed loads are the point: read below
    const scenes = await sceneSlides(page);
    await context.setOffline(true);
    await go(page, scenes[0].slide);
    const host = page.locator(`section[data-slide="${scenes[0].slide}"] [data-scene]`);
    const message = host.locator('.load-error');
    await message.waitFor({ timeout: 10_000 });
    expect(await message.innerText()).toMatch(/장면을 불러오지 못했습니다/);
    expect(await message.getByRole('button', { name: '다시 시도' }).isVisible()).toBe(true);
    // Back online: the scene loads by itself (no click), and so do the next ones.
    await context.setOffline(false);
    await waitSceneReady(page);
    expect(await host.getAttribute('data-ready')).toBe('true');
    let blank = 0;
    for (const { slide } of scenes.slice(1, 6)) {
      await go(page, slide);
      await waitSceneReady(page).catch(() => undefined);
      const ready = await page.locator(`section[data-slide="${slide}"] [data-scene]`).getAttribute('data-ready');
      if (ready !== 'true') blank++;
    }
    console.log(`[lazy] after an offline scene visit: ${blank} of 5 later scenes blank`);
    expect(blank).toBe(0);
    expect(unexpected(problems)).toEqual([]);
  });

  test('a blip on one scene module: "다시 시도" loads it, and the next visit would too', async ({ decks }) => {
    const { page, problems } = await decks.open('#/1', { problemsExpected: true }); // failed loads are the point: read below
    const scenes = await sceneSlides(page);
    await go(page, scenes[0].slide);
    await waitSceneReady(page); // the runtime is loaded
    const other = scenes.find((s) => s.id !== scenes[0].id && s.id !== scenes[1].id)!;
    const pattern = new RegExp(`/assets/${other.id}-[\\w-]+\\.js$`);
    await page.route(pattern, (r) => r.abort('connectionreset'));
    await go(page, other.slide);
    const host = page.locator(`section[data-slide="${other.slide}"] [data-scene]`);
    await host.locator('.load-error').waitFor({ timeout: 10_000 });
    await page.unroute(pattern);
    await host.getByRole('button', { name: '다시 시도' }).click();
    await waitSceneReady(page);
    expect(await host.getAttribute('data-ready')).toBe('true');
    expect(await host.locator('.load-error').count()).toBe(0);
    expect(unexpected(problems)).toEqual([]);
  });

  test('offline at the first exercise card: a message, then the cards mount when the network is back', async ({ decks }) => {
    const { page, context, problems } = await decks.open('#/1', { problemsExpected: true }); // failed loads are the point: read below
    const [first, second] = await exerciseSlides(page);
    await context.setOffline(true);
    await go(page, first);
    const card = page.locator(`section[data-slide="${first}"] [data-exercise]`);
    await card.locator('.load-error').waitFor({ timeout: 10_000 });
    expect(await card.locator('.load-error').innerText()).toMatch(/연습 문제를 불러오지 못했습니다/);
    await context.setOffline(false);
    await card.locator('.ex-card input').first().waitFor({ timeout: 10_000 });
    expect(await card.locator('.load-error').count()).toBe(0);
    await go(page, second);
    await page.locator(`section[data-slide="${second}"] [data-exercise] .ex-card input`).first().waitFor({ timeout: 10_000 });
    expect(unexpected(problems)).toEqual([]);
  });

  test('a load begun offline that fails just after the network is back is tried again a moment later: the cards mount, and a scene', async ({
    decks,
  }) => {
    const { page, context, problems } = await decks.open('#/1', { problemsExpected: true }); // failed loads are the point: read below
    const [first] = await exerciseSlides(page);
    // A scene far from the card, whose module nothing has loaded or pre-warmed yet.
    const scenes = await sceneSlides(page);
    const near = new Set(scenes.filter((s) => s.slide <= first + 1).map((s) => s.id));
    const far = [...scenes].reverse().find((s) => !near.has(s.id))!;
    // The module's first request is held while offline and refused only after the browser says the
    // network is back: the controller's retry on `online` joined that load, still under way.
    const heldWhileOffline = async (pattern: RegExp, slide: number) => {
      let release: (() => void) | null = null;
      await page.route(pattern, (route) => new Promise<void>((r) => (release = r)).then(() => route.abort('internetdisconnected')), {
        times: 1,
      });
      await context.setOffline(true);
      await go(page, slide);
      await expect.poll(() => release !== null).toBe(true);
      await context.setOffline(false);
      await page.evaluate(() => new Promise((r) => setTimeout(r, 50))); // the `online` event handled
      release!();
    };
    await heldWhileOffline(/\/assets\/exercises-[\w-]+\.js$/, first);
    await page.locator(`section[data-slide="${first}"] [data-exercise] .ex-card input`).first().waitFor({ timeout: 10_000 });
    await heldWhileOffline(new RegExp(`/assets/${far.id}-[\\w-]+\\.js$`), far.slide);
    await waitSceneReady(page);
    expect(await page.locator('.load-error').count()).toBe(0);
    expect(unexpected(problems)).toEqual([]);
  });

  test('KaTeX that failed to load typesets the card’s formulas once the network is back', async ({ decks }) => {
    const { page, context, problems } = await decks.open('#/1', { problemsExpected: true }); // failed loads are the point: read below
    const [first] = await exerciseSlides(page);
    await page.route(/\/assets\/katex-[\w-]+\.js$/, (r) => r.abort('internetdisconnected'));
    const refused = page.waitForEvent('requestfailed', (r) => /\/katex-[\w-]+\.js$/.test(r.url()));
    await go(page, first);
    const card = page.locator(`section[data-slide="${first}"] [data-exercise]`);
    await card.locator('.ex-card input').first().waitFor({ timeout: 10_000 });
    await refused;
    await page.evaluate(() => new Promise((r) => setTimeout(r, 0))); // the failed import's rejection handled
    expect(await card.locator('.ex-math .katex').count()).toBe(0); // TeX shown as text meanwhile
    await page.unroute(/\/assets\/katex-[\w-]+\.js$/);
    await context.setOffline(true);
    await context.setOffline(false); // the browser reports the network back
    await expect.poll(() => card.locator('.ex-math .katex').count(), { timeout: 10_000 }).toBeGreaterThan(0);
    expect(await card.locator('.ex-math:not(:has(.katex))').count()).toBe(0);
    expect(unexpected(problems)).toEqual([]);
  });
});
