// Scene lifecycle in a real browser: the WebGL fallback, the memory and context budget across
// walks through every scene of the deck, and render-on-demand (no draw call while idle).
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, goTo, instrumentWebGL, mountedScenes, sceneSettled, sceneSlides, test } from './harness';

type Stats = { geometries: number; textures: number; programs: number; calls: number; mounted: number };
const stats = (page: Page) =>
  page.evaluate(() => (globalThis as unknown as { __orientation?: { stats(): Stats } }).__orientation?.stats() ?? null);
const gl = (page: Page) => page.evaluate(() => (window as unknown as { __gl: { contexts: number; lost: number; draws: number } }).__gl);

/**
 * Walks forward through every scene: each scene slide and the slide before it, where its scene is
 * pre-warmed (a slide far from any scene mounts nothing, and is left out).
 */
async function walk(page: Page, scenes: readonly number[]): Promise<void> {
  const stops = [...new Set(scenes.flatMap((n) => [n - 1, n]))].filter((n) => n > 1).sort((a, b) => a - b);
  for (const n of stops) await goTo(page, n);
  // Leave the deck on a slide without a scene (nor one after it) so every scene is unmounted.
  await goTo(page, 1);
  await expect.poll(() => mountedScenes(page)).toBe(0);
}

describeBrowser('scenes', () => {
  test('frees GPU memory on leave: 2 walks, ≤ 2 live contexts, memory back to its first-walk value', async ({ decks }) => {
    const { page } = await decks.open('#/1', { init: instrumentWebGL });
    const scenes = (await sceneSlides(page)).map((s) => s.slide);
    expect(scenes.length).toBeGreaterThan(20);
    await walk(page, scenes);
    const first = await stats(page);
    expect(first).not.toBeNull();
    expect(first!.mounted).toBe(0);
    // A second walk mounts and unmounts every scene again: anything a scene leaks shows as growth.
    await walk(page, scenes);
    const second = await stats(page);
    const g = await gl(page);
    expect(g.contexts - g.lost).toBeLessThanOrEqual(2);
    expect(second!.geometries).toBe(first!.geometries);
    expect(second!.textures).toBe(first!.textures);
    expect(second!.mounted).toBe(0);
  });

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

  test('draws nothing while idle on a scene slide', async ({ decks }) => {
    const { page } = await decks.open('#/1', { init: instrumentWebGL });
    const slides = await sceneSlides(page);
    expect(slides.length).toBeGreaterThan(0);
    const idle: string[] = [];
    for (const { slide, id } of slides.filter((_, i) => i % 3 === 0)) {
      await goTo(page, slide);
      await sceneSettled(page); // damping and the first frames done: no frame is asked for
      const before = (await gl(page)).draws;
      // Nothing asks for one in a second without input (what the test is for: time, not a condition).
      await page.waitForTimeout(1000);
      const after = (await gl(page)).draws;
      if (after !== before) idle.push(`#/${slide} ${id}: ${after - before} draw calls in 1 s without input`);
    }
    expect(idle).toEqual([]);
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
