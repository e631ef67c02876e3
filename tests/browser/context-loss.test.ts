// WebGL context loss (a GPU reset, a driver update, too many contexts), driven with
// WEBGL_lose_context: on restore the scene draws again by itself and unmounting later is clean
// (no INVALID_OPERATION from objects of the lost context); if the context never comes back, every
// scene panel says so (the no-WebGL message) instead of staying blank while marked ready.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, goTo, instrumentWebGL, mountedScenes, pixelSpread, sceneSettled, sceneSlides, test } from './harness';

type GlProbe = { __gl: { draws: number }; __lose: WEBGL_lose_context };

const go = (page: Page, n: number) => page.evaluate((k) => (location.hash = `#/${k}`), n);
const draws = (page: Page) => page.evaluate(() => (window as unknown as GlProbe).__gl.draws);

/** Loses the deck's WebGL context and waits until the canvas reports it lost. */
async function loseContext(page: Page): Promise<void> {
  await page.evaluate(async () => {
    const canvas = document.querySelector<HTMLCanvasElement>('canvas.scene-canvas')!;
    const gl = canvas.getContext('webgl2')!;
    const w = window as unknown as GlProbe;
    w.__lose = gl.getExtension('WEBGL_lose_context')!;
    const lost = new Promise((r) => canvas.addEventListener('webglcontextlost', r, { once: true }));
    w.__lose.loseContext();
    await lost;
  });
}

/** Pixel spread of the current scene's canvas alone (labels drawn over it hidden). */
async function canvasSpread(page: Page): Promise<number> {
  await page.addStyleTag({ content: '.scene-viewport > :not(canvas) { visibility: hidden !important; }' });
  return pixelSpread(page, 'section[aria-current="page"] canvas.scene-canvas');
}

describeBrowser('WebGL context loss', () => {
  test('redraws by itself on restore, and unmounting afterwards logs nothing', async ({ decks }) => {
    const { page } = await decks.open('#/1', { init: instrumentWebGL });
    const scenes = await sceneSlides(page);
    const scene = scenes.find((s) => s.id === 'quaternion-box') ?? scenes[0];
    await goTo(page, scene.slide);
    const host = page.locator(`section[data-slide="${scene.slide}"] [data-scene]`);
    const before = await canvasSpread(page);
    expect(before).toBeGreaterThan(5);
    await loseContext(page);
    await sceneSettled(page); // a frame already asked for has been drawn, or dropped
    const drawsLost = await draws(page);
    await page.evaluate(() => (window as unknown as GlProbe).__lose.restoreContext());
    // No input: the scene must draw again on its own.
    await expect.poll(() => draws(page), { timeout: 10_000 }).toBeGreaterThan(drawsLost);
    await expect.poll(() => host.getAttribute('data-ready'), { timeout: 10_000 }).toBe('true');
    await sceneSettled(page);
    const after = await canvasSpread(page);
    console.log(`[context] canvas pixel spread: ${before.toFixed(1)} before loss, ${after.toFixed(1)} after restore`);
    expect(after).toBeGreaterThan(5);
    // Leave (unmount) and come back, then go to another scene: clean console, scenes draw.
    await goTo(page, 1);
    await expect.poll(() => mountedScenes(page)).toBe(0);
    await goTo(page, scene.slide);
    const other = scenes.find((s) => s.slide !== scene.slide)!;
    await goTo(page, other.slide);
    await goTo(page, 1);
    await expect.poll(() => mountedScenes(page)).toBe(0);
  });

  test('shows the no-WebGL message when the context never comes back', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const scenes = await sceneSlides(page);
    await goTo(page, scenes[0].slide);
    await loseContext(page);
    const first = page.locator(`section[data-slide="${scenes[0].slide}"] [data-scene]`);
    await first.locator('.scene-fallback-message').waitFor({ timeout: 10_000 });
    expect(await first.locator('.scene-fallback-message').innerText()).toContain('WebGL');
    expect(await first.getAttribute('data-ready')).toBeNull();
    // Later scenes say so too, instead of a blank panel marked ready.
    for (const { slide } of scenes.slice(1, 4)) {
      await go(page, slide);
      const host = page.locator(`section[data-slide="${slide}"] [data-scene]`);
      await host.locator('.scene-fallback-message').waitFor({ timeout: 10_000 });
      expect(await host.getAttribute('data-ready')).toBeNull();
      expect(await host.locator('.scene-fallback-message').isVisible()).toBe(true);
    }
  });
});
