// The 600 px phone-layout width: crossing it (a phone turned, a window resized) keeps the current
// slide, both ways; a deep link opened at phone width lands on its slide, every time, and shows
// its title at once while the slide's content is on its way.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { currentSlide, deckUrl, describeBrowser, differingPixels, imagePixels, luminance, test } from './harness';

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

/** Two painted frames: what was laid out is on screen. */
const frames = (page: Page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/** Everything the page was fetching has arrived (content, fonts, formulas) and is laid out and painted. */
async function laidOut(page: Page): Promise<void> {
  await page.waitForLoadState('networkidle');
  await page.evaluate(() => document.fonts.ready);
  await frames(page);
}

describeBrowser('the phone-layout width', () => {
  test('crossing 600 px keeps the current slide, both ways, four times over', async ({ decks }) => {
    const { page } = await decks.open('#/12');
    for (let i = 0; i < 4; i++) {
      await page.setViewportSize({ width: 400, height: 800 });
      await expect
        .poll(() => where(page, 12), { message: `to phone width, try ${i + 1}` })
        .toEqual({ current: 12, hash: '#/12', reading: true, top: 0 });
      // It stays there once the slides around it have been put in and laid out.
      await laidOut(page);
      expect(await where(page, 12), `to phone width, settled, try ${i + 1}`).toEqual({ current: 12, hash: '#/12', reading: true, top: 0 });
      await page.setViewportSize({ width: 1280, height: 720 });
      await expect
        .poll(() => where(page, 12), { message: `to desktop width, try ${i + 1}` })
        .toMatchObject({ current: 12, hash: '#/12', reading: false });
    }
  });

  test('a deep link at phone width lands on its slide every time', async ({ decks }) => {
    for (let i = 0; i < 5; i++) {
      const { page, context } = await decks.open('#/40', {
        viewport: { width: 400, height: 800 },
        isMobile: true,
        hasTouch: true,
      });
      // Fonts, formulas and the slides around it arrive over the next moments: it is there at once, and stays put.
      expect(await where(page, 40), `try ${i + 1}, at once`).toEqual({ current: 40, hash: '#/40', reading: true, top: 0 });
      await laidOut(page);
      expect(await where(page, 40), `try ${i + 1}, once all arrived`).toEqual({ current: 40, hash: '#/40', reading: true, top: 0 });
      expect(await currentSlide(page)).toBe(40);
      await context.close();
    }
  });

  // Slide 40 has a heading (h2); slide 38 opens a chapter (h1).
  for (const [n, kind] of [
    [40, 'slide'],
    [38, 'chapter'],
  ] as const)
    test(`a deep link shows its slide’s title at once, where the heading then comes, while the content is on its way (${kind} ${n})`, async ({
      decks,
    }) => {
      const context = await decks.context({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });
      // The slide's chapter is held back until the test lets it through.
      let release = () => {};
      const held = new Promise<void>((r) => (release = r));
      await context.route(/\/slides-[^/]*\.js$/, async (route) => {
        await held;
        await route.continue();
      });
      const page = await context.newPage();
      decks.watch(page, `#/${n}`);
      await page.goto(deckUrl(`#/${n}`), { waitUntil: 'domcontentloaded' });
      const section = `section[data-slide="${n}"]`;
      // The deck runs, and the title's own font is in (a deep link preloads it) — the title is drawn in it.
      await page.waitForFunction(
        (sel) =>
          document.body.classList.contains('mode-ready') &&
          document.fonts.status === 'loaded' &&
          document.fonts.check('700 23px "Noto Sans KR"', document.querySelector<HTMLElement>(sel)!.dataset.title!),
        section,
      );
      await frames(page);
      expect(await page.evaluate((sel) => !!document.querySelector(`${sel} > .slide-body`), section)).toBe(false);
      expect(await page.evaluate((sel) => document.querySelector(sel)!.classList.contains('slide-chapter'), section)).toBe(
        kind === 'chapter',
      );
      expect(await where(page, n)).toEqual({ current: n, hash: `#/${n}`, reading: true, top: 0 });
      const band = { x: 0, y: 0, width: 390, height: 70 }; // the heading and its rule
      const before = await imagePixels(page, await page.screenshot({ clip: band }));
      expect(luminance(before).spread, 'the title is drawn, not a blank screen').toBeGreaterThan(20);
      release();
      await page.waitForFunction((sel) => !!document.querySelector(`${sel} > .slide-body :is(h1, h2)`), section);
      await laidOut(page);
      // Within a pixel: the slides above it took their heights, which need not be whole pixels.
      const { top, ...rest } = await where(page, n);
      expect(rest).toEqual({ current: n, hash: `#/${n}`, reading: true });
      expect(Math.abs(top)).toBeLessThanOrEqual(1);
      const after = await imagePixels(page, await page.screenshot({ clip: band }));
      expect(differingPixels(after, before, 8), 'pixels of the heading band that changed when the content came').toBe(0);
    });
});
