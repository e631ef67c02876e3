// Every slide, deep-linked by #/N: clean console, no failed or foreign request, its scene ready and
// drawn (not a blank canvas).
import { expect, it } from 'vitest';
import { deckUrl, currentSlide, describeBrowser, openDeck, pixelSpread, slideCount, useBrowser, waitSceneReady } from './harness';

describeBrowser('every slide, deep-linked', () => {
  const browser = useBrowser();

  it('loads each #/N clean, with its scene ready and not blank', async () => {
    const { context, page, problems } = await openDeck(browser(), '#/1');
    // Requests still in flight (a pre-warmed scene's chunk) must finish before we leave the slide,
    // or leaving would abort them and count as failures the student never sees.
    await page.waitForLoadState('networkidle'); // the first load's requests (favicon…) started before we listened
    const inflight = new Set<unknown>();
    page.on('request', (r) => inflight.add(r));
    page.on('requestfinished', (r) => inflight.delete(r));
    page.on('requestfailed', (r) => inflight.delete(r));
    const count = await slideCount(page);
    expect(count).toBeGreaterThan(50);
    const failures: string[] = [];
    let scenes = 0;
    for (let n = 1; n <= count; n++) {
      problems.length = 0;
      await page.goto('about:blank');
      await page.goto(deckUrl(`#/${n}`), { waitUntil: 'load' });
      await page.waitForFunction(() => document.body.classList.contains('mode-ready'));
      if ((await currentSlide(page)) !== n) failures.push(`#/${n}: shows slide ${await currentSlide(page)}`);
      await waitSceneReady(page);
      const scene = page.locator('section[aria-current="page"] [data-scene]');
      if (await scene.count()) {
        scenes++;
        const id = await scene.getAttribute('data-scene');
        if ((await scene.getAttribute('data-ready')) !== 'true') failures.push(`#/${n}: scene ${id} never drew a frame`);
        else {
          const spread = await pixelSpread(page, 'section[aria-current="page"] .scene-viewport');
          if (spread < 4) failures.push(`#/${n}: scene ${id} looks blank (luminance spread ${spread.toFixed(2)})`);
        }
      }
      await page.evaluate(() => document.fonts.ready); // leave only once the slide's fonts are in
      for (let i = 0; i < 100 && inflight.size > 0; i++) await page.waitForTimeout(20);
      for (const p of problems) failures.push(`#/${n}: ${p}`);
    }
    await context.close();
    expect(scenes).toBeGreaterThan(10);
    expect(failures).toEqual([]);
  }, 600_000); // 99 slides: about 2 minutes alone, much more on a busy machine
});
