// Offline: once the deck has been opened, it loads again without a network, scenes included.
import { expect } from 'vitest';
import { currentSlide, deckUrl, describeBrowser, sceneSlides, slideCount, test, waitSceneReady } from './harness';

describeBrowser('offline', () => {
  test('reloads and runs a scene with the network off after one visit', async ({ decks }) => {
    const { page, context } = await decks.open('#/1', { offline: true });
    const count = await slideCount(page);
    await page.evaluate(async () => {
      await navigator.serviceWorker.ready;
      // Installed and controlling this page.
      if (!navigator.serviceWorker.controller)
        await new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r, { once: true }));
    });
    const [scene] = await sceneSlides(page);
    await context.setOffline(true);
    await page.goto('about:blank');
    await page.goto(deckUrl(`#/${scene.slide}`, '', true));
    await page.waitForFunction(() => document.body.classList.contains('mode-ready'));
    expect(await slideCount(page)).toBe(count);
    expect(await currentSlide(page)).toBe(scene.slide);
    await waitSceneReady(page);
    expect(await page.locator('section[aria-current="page"] [data-scene]').getAttribute('data-ready')).toBe('true');
    // Every slide's text, formulas and fonts (the Korean subsets the deck uses included) come from the cache.
    for (let n = 1; n <= count; n++) {
      await page.evaluate((k) => (location.hash = `#/${k}`), n);
      // Its content (a lazily loaded chunk for most slides) comes from the cache too.
      await page.waitForFunction((k) => document.querySelector(`section[aria-current="page"][data-slide="${k}"] > .slide-body`), n);
      await page.evaluate(() => document.fonts.ready);
    }
    expect(await page.evaluate(() => document.fonts.check('16px KaTeX_Main'))).toBe(true);
  });

  test('can be opted out with ?nosw', async ({ decks }) => {
    const { page } = await decks.open('#/1', { query: '?nosw', offline: true });
    // Past the moment the deck registers its worker: the first visit settled (loaded, idle twice).
    await page.waitForLoadState('networkidle');
    await page.evaluate(() => new Promise((r) => requestIdleCallback(() => requestIdleCallback(r))));
    expect(await page.evaluate(() => navigator.serviceWorker.getRegistrations().then((r) => r.length))).toBe(0);
  });
});
