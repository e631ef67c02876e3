// Accessibility (axe-core on every slide) and the phone reading layout.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { AxeBuilder } from '@axe-core/playwright';
import { currentSlide, describeBrowser, openDeck, sceneSlides, useBrowser, waitSceneReady } from './harness';

describeBrowser('accessibility', () => {
  const browser = useBrowser();

  const serious = (violations: { id: string; impact?: string | null; nodes: { target: unknown[] }[] }[], where: string) =>
    violations
      .filter((v) => v.impact === 'serious' || v.impact === 'critical')
      .map(
        (v) =>
          `${where} ${v.id} (${v.impact}): ${v.nodes
            .slice(0, 4)
            .map((x) => x.target.join(' '))
            .join(' | ')}`,
      );

  // The print layout shows every slide at slide size with every step revealed: one axe pass over
  // it checks every slide's text, formulas, listings, figures and exercise cards at once.
  for (const scheme of ['light', 'dark'] as const) {
    it(`axe finds no serious or critical violation on any slide (${scheme})`, async () => {
      const { page, context } = await openDeck(browser(), '', { colorScheme: scheme, query: '?print' });
      await page.waitForFunction(() => document.body.classList.contains('mode-print-ready'), undefined, { timeout: 500_000 });
      expect(await page.evaluate(() => document.documentElement.lang)).toBe('ko');
      const res = await new AxeBuilder({ page }).analyze();
      expect(serious(res.violations, scheme)).toEqual([]);
      await context.close();
    });
  }

  it('axe finds no serious or critical violation in any live scene panel', async () => {
    const { page, context } = await openDeck(browser(), '#/1');
    const seen = new Set<string>();
    const found: string[] = [];
    for (const { slide, id } of await sceneSlides(page)) {
      if (seen.has(id)) continue;
      seen.add(id);
      await page.evaluate((k) => (location.hash = `#/${k}`), slide);
      await waitSceneReady(page);
      const res = await new AxeBuilder({ page }).include('section[aria-current="page"]').analyze();
      found.push(...serious(res.violations, `#/${slide} ${id}`));
    }
    expect(seen.size).toBeGreaterThan(0);
    expect(found).toEqual([]);
    await context.close();
  });

  it('announces slide changes in an aria-live region', async () => {
    const { page, context } = await openDeck(browser(), '#/1');
    await page.keyboard.press('ArrowRight');
    const live = page.locator('#announcer[aria-live="polite"]');
    await expect.poll(() => live.innerText()).toMatch(/^슬라이드 2 \/ \d+: .+/);
    await context.close();
  });
});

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
  const browser = useBrowser();

  it('reads as one scrolling page with no horizontal scroll and text ≥ 16 px', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/1', phone);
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
    expect(problems).toEqual([]);
    await context.close();
  });

  it('swipes to the next and previous slide', async () => {
    const { page, context } = await openDeck(browser(), '#/3', phone);
    await page.waitForTimeout(800);
    expect(await currentSlide(page)).toBe(3);
    await swipe(page, 320, 60);
    await page.waitForFunction(() => location.hash === '#/4');
    await page.waitForTimeout(900);
    expect(await currentSlide(page)).toBe(4);
    await swipe(page, 60, 330);
    await page.waitForFunction(() => location.hash === '#/3');
    await context.close();
  });
});
