// Scene lifecycle in a real browser: the WebGL fallback, the memory and context budget across
// walks of the whole deck, and render-on-demand (no draw call while idle).
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, instrumentWebGL, openDeck, sceneSlides, slideCount, useBrowser, waitSceneReady } from './harness';

type Stats = { geometries: number; textures: number; programs: number; calls: number; mounted: number };
const stats = (page: Page) =>
  page.evaluate(() => (globalThis as unknown as { __orientation?: { stats(): Stats } }).__orientation?.stats() ?? null);
const gl = (page: Page) => page.evaluate(() => (window as unknown as { __gl: { contexts: number; lost: number; draws: number } }).__gl);

async function walk(page: Page, count: number): Promise<void> {
  await page.keyboard.press('Home');
  for (let n = 1; n < count; n++) {
    await page.evaluate((k) => (location.hash = `#/${k}`), n + 1);
    await page.waitForFunction(
      (k) => document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide') === String(k),
      n + 1,
    );
    await waitSceneReady(page);
  }
  // Leave the deck on a slide without a scene so every scene is unmounted.
  await page.evaluate(() => (location.hash = '#/1'));
  await page.waitForFunction(() => document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide') === '1');
  await page.waitForTimeout(300);
}

describeBrowser('scenes', () => {
  const browser = useBrowser();

  it('frees GPU memory on leave: 3 walks, ≤ 2 live contexts, memory back to its first-walk value', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/1', { init: instrumentWebGL });
    const count = await slideCount(page);
    await walk(page, count);
    const first = await stats(page);
    expect(first).not.toBeNull();
    expect(first!.mounted).toBe(0);
    await walk(page, count);
    await walk(page, count);
    const third = await stats(page);
    const g = await gl(page);
    expect(g.contexts - g.lost).toBeLessThanOrEqual(2);
    expect(third!.geometries).toBe(first!.geometries);
    expect(third!.textures).toBe(first!.textures);
    expect(third!.mounted).toBe(0);
    expect(problems).toEqual([]);
    await context.close();
  });

  it("pre-warms the next slide's scene while a slide without one is shown: shaders compiled, nothing shown", async () => {
    const { page, context, problems } = await openDeck(browser(), '#/1', { init: instrumentWebGL });
    const slides = await sceneSlides(page);
    const withScene = new Set(slides.map((s) => s.slide));
    const target = slides.find((s) => s.slide > 2 && !withScene.has(s.slide - 1))!;
    expect(target).toBeDefined();
    await page.evaluate((k) => (location.hash = `#/${k}`), target.slide - 1);
    await page.waitForFunction(
      () => (globalThis as unknown as { __orientation?: { stats?(): Stats | null } }).__orientation?.stats?.()?.mounted === 1,
    );
    await page.waitForTimeout(1000);
    const warm = await stats(page);
    expect(warm!.programs).toBeGreaterThan(0); // drawn once, unseen: its shaders are compiled
    const shown = await page.evaluate(() => ({
      canvases: document.querySelectorAll('canvas.scene-canvas').length,
      ready: document.querySelectorAll('[data-scene][data-ready]').length,
    }));
    expect(shown).toEqual({ canvases: 0, ready: 0 });
    await page.evaluate((k) => (location.hash = `#/${k}`), target.slide);
    await waitSceneReady(page);
    expect(await page.evaluate(() => !!document.querySelector('section[aria-current="page"] .scene-viewport canvas'))).toBe(true);
    expect(problems).toEqual([]);
    await context.close();
  });

  it('draws nothing while idle on a scene slide', async () => {
    const { page, context } = await openDeck(browser(), '#/1', { init: instrumentWebGL });
    const slides = await sceneSlides(page);
    expect(slides.length).toBeGreaterThan(0);
    const idle: string[] = [];
    for (const { slide, id } of slides.filter((_, i) => i % 3 === 0)) {
      await page.evaluate((k) => (location.hash = `#/${k}`), slide);
      await waitSceneReady(page);
      await page.waitForTimeout(800); // let damping and the first frames settle
      const before = (await gl(page)).draws;
      await page.waitForTimeout(2000);
      const after = (await gl(page)).draws;
      if (after !== before) idle.push(`#/${slide} ${id}: ${after - before} draw calls in 2 s without input`);
    }
    expect(idle).toEqual([]);
    await context.close();
  });
});

describeBrowser('without WebGL', () => {
  const browser = useBrowser(['--disable-webgl', '--disable-webgl2']);

  it('every scene panel says so in Korean; the text stays; no uncaught error', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/1');
    const slides = await sceneSlides(page);
    for (const { slide } of slides) {
      await page.evaluate((k) => (location.hash = `#/${k}`), slide);
      const host = page.locator('section[aria-current="page"] [data-scene]');
      await host.locator('.scene-fallback-message').waitFor({ timeout: 10_000 });
      expect(await host.locator('.scene-fallback-message').innerText()).toContain('WebGL');
      expect((await page.locator('section[aria-current="page"] .slide-text').innerText()).length).toBeGreaterThan(5);
    }
    expect(problems.filter((p) => p.startsWith('pageerror'))).toEqual([]);
    expect(problems).toEqual([]);
    await context.close();
  });
});
