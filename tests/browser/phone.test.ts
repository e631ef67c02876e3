// The phone's reading layout (390 × 844, touch): one scrolling page with nothing too small or too
// wide, and swipes that move the deck.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { currentSlide, describeBrowser, test } from './harness';

const phone = { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 2 } as const;

async function swipe(page: Page, fromX: number, toX: number, y = 420): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  const point = (x: number) => [{ x, y, id: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: point(fromX) });
  for (let i = 1; i <= 6; i++)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: point(fromX + ((toX - fromX) * i) / 6) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

describeBrowser('phone (390 × 844, touch)', () => {
  test('reads as one scrolling page with no horizontal scroll and text ≥ 16 px', async ({ decks }) => {
    const { page } = await decks.open('#/1', phone);
    expect(await page.evaluate(() => document.body.classList.contains('mode-read'))).toBe(true);
    const overflow = await page.evaluate(() => document.scrollingElement!.scrollWidth - window.innerWidth);
    expect(overflow).toBeLessThanOrEqual(0);
    const wide = await page.evaluate(() =>
      Array.from(document.querySelectorAll('section[data-slide]'))
        .filter((s) => s.getBoundingClientRect().right > window.innerWidth + 0.5 || s.scrollWidth > s.clientWidth + 1)
        .map((s) => s.getAttribute('data-slide')),
    );
    expect(wide).toEqual([]);
    const small = await page.evaluate(() =>
      Array.from(
        document.querySelectorAll('.slide-text p, .slide-text li, .slide-text td, .slide-text th, .erratum, .slide-text figcaption'),
      )
        .filter((el) => parseFloat(getComputedStyle(el).fontSize) < 16)
        .map((el) => `${el.closest('section')?.getAttribute('data-slide')}: ${el.tagName} ${getComputedStyle(el).fontSize}`),
    );
    expect(small).toEqual([]);
  });

  test('swipes to the next and previous slide', async ({ decks }) => {
    const { page } = await decks.open('#/3', phone);
    // The reading layout scrolls a moved-to slide to the top of the screen: wait until it is there.
    const atTop = (n: number) =>
      page.waitForFunction((k) => Math.abs(document.querySelector(`section[data-slide="${k}"]`)!.getBoundingClientRect().top) <= 1, n);
    await page.waitForLoadState('networkidle');
    await atTop(3);
    expect(await currentSlide(page)).toBe(3);
    await swipe(page, 320, 60);
    await page.waitForFunction(() => location.hash === '#/4');
    await atTop(4);
    expect(await currentSlide(page)).toBe(4);
    await swipe(page, 60, 330);
    await page.waitForFunction(() => location.hash === '#/3');
    await atTop(3);
  });
});
