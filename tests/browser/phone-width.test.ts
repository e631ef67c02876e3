// The 600 px phone-layout width: crossing it (a phone turned, a window resized) keeps the current
// slide, both ways; a deep link opened at phone width lands on its slide, every time.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { currentSlide, describeBrowser, openDeck, useBrowser } from './harness';

/** Where slide `n` is: the deck's current slide, the hash, and (in the reading layout) its distance from the top of the screen. */
function where(page: Page, n: number) {
  return page.evaluate((k) => {
    const s = document.querySelector<HTMLElement>(`section[data-slide="${k}"]`)!;
    return {
      current: Number(document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide') ?? 0),
      hash: location.hash,
      reading: document.body.classList.contains('mode-read'),
      top: Math.round(s.getBoundingClientRect().top) + 0, // + 0: −0 (a sub-pixel above) is 0
    };
  }, n);
}

describeBrowser('the phone-layout width', () => {
  const browser = useBrowser();

  it('crossing 600 px keeps the current slide, both ways, four times over', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/12');
    for (let i = 0; i < 4; i++) {
      await page.setViewportSize({ width: 400, height: 800 });
      await page.waitForTimeout(1500);
      expect(await where(page, 12), `to phone width, try ${i + 1}`).toEqual({ current: 12, hash: '#/12', reading: true, top: 0 });
      await page.setViewportSize({ width: 1280, height: 720 });
      await page.waitForTimeout(800);
      expect(await where(page, 12), `to desktop width, try ${i + 1}`).toMatchObject({ current: 12, hash: '#/12', reading: false });
    }
    expect(problems).toEqual([]);
    await context.close();
  });

  it('a deep link at phone width lands on its slide every time', async () => {
    for (let i = 0; i < 5; i++) {
      const { page, context, problems } = await openDeck(browser(), '#/40', {
        viewport: { width: 400, height: 800 },
        isMobile: true,
        hasTouch: true,
      });
      // Fonts, formulas and the slides around it arrive over the next moments: it must stay put.
      for (const wait of [300, 1200, 2500]) {
        await page.waitForTimeout(wait);
        expect(await where(page, 40), `try ${i + 1}, after ${wait} ms more`).toEqual({ current: 40, hash: '#/40', reading: true, top: 0 });
      }
      expect(await currentSlide(page)).toBe(40);
      expect(problems).toEqual([]);
      await context.close();
    }
  });
});
