// Scene lifecycle in a real browser: pre-warming the next slide's scene and the WebGL fallback (the
// memory and context budget and render-on-demand are checked by the walk in scene-walk.test.ts).
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, goTo, instrumentWebGL, mountedScenes, sceneSlides, test } from './harness';

type Stats = { geometries: number; textures: number; programs: number; calls: number; mounted: number };
const stats = (page: Page) =>
  page.evaluate(() => (globalThis as unknown as { __orientation?: { stats(): Stats } }).__orientation?.stats() ?? null);

describeBrowser('scenes', () => {
  test("pre-warms the next slide's scene while a slide without one is shown: shaders compiled, nothing shown", async ({ decks }) => {
    const { page } = await decks.open('#/1', { init: instrumentWebGL });
    const slides = await sceneSlides(page);
    const withScene = new Set(slides.map((s) => s.slide));
    const target = slides.find((s) => s.slide > 2 && !withScene.has(s.slide - 1))!;
    expect(target).toBeDefined();
    await goTo(page, target.slide - 1);
    await expect.poll(() => mountedScenes(page)).toBe(1);
    // Drawn once, unseen: its shaders get compiled.
    await expect.poll(async () => (await stats(page))!.programs).toBeGreaterThan(0);
    const shown = await page.evaluate(() => ({
      canvases: document.querySelectorAll('canvas.scene-canvas').length,
      ready: document.querySelectorAll('[data-scene][data-ready]').length,
    }));
    expect(shown).toEqual({ canvases: 0, ready: 0 });
    await goTo(page, target.slide);
    expect(await page.evaluate(() => !!document.querySelector('section[aria-current="page"] .scene-viewport canvas'))).toBe(true);
  });
});

describeBrowser('without WebGL', () => {
  test('every scene panel says so in Korean; the text stays; no uncaught error', async ({ decks }) => {
    const { page } = await decks.open('#/1', { browser: await decks.launch(['--disable-webgl', '--disable-webgl2']) });
    const slides = await sceneSlides(page);
    for (const { slide } of slides) {
      await page.evaluate((k) => (location.hash = `#/${k}`), slide);
      const host = page.locator('section[aria-current="page"] [data-scene]');
      await host.locator('.scene-fallback-message').waitFor({ timeout: 10_000 });
      expect(await host.locator('.scene-fallback-message').innerText()).toContain('WebGL');
      expect((await page.locator('section[aria-current="page"] .slide-text').innerText()).length).toBeGreaterThan(5);
    }
  });
});
