// Overview, presenter window, print/PDF, theme and blackout.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { allContent, currentSlide, describeBrowser, openDeck, sceneSlides, slideCount, useBrowser, watch } from './harness';

const waitSlide = (page: Page, n: number) =>
  page.waitForFunction((k) => document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide') === String(k), n, {
    timeout: 10_000,
  });

describeBrowser('views', () => {
  const browser = useBrowser();

  it('overview shows every slide as a text-only thumbnail and jumps', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/4');
    const count = await slideCount(page);
    await allContent(page); // so that the scene count below is the whole deck's
    const scenesBefore = await page.locator('[data-scene]').count();
    await page.keyboard.press('o');
    await page.locator('.overview:not([hidden])').waitFor();
    expect(await page.locator('.overview-item').count()).toBe(count);
    expect(await page.locator('.overview [data-scene], .overview canvas').count()).toBe(0);
    expect(await page.locator('[data-scene]').count()).toBe(scenesBefore);
    expect(await page.evaluate(() => document.activeElement?.getAttribute('data-index'))).toBe('3');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Enter');
    await waitSlide(page, 6);
    expect(await page.locator('.overview').isHidden()).toBe(true);
    await page.keyboard.press('Escape');
    await page.locator('.overview-item').nth(9).click();
    await waitSlide(page, 10);
    expect(problems).toEqual([]);
    await context.close();
  });

  it('presenter window and audience window follow each other both ways', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/2');
    const [presenter] = await Promise.all([context.waitForEvent('page'), page.keyboard.press('s')]);
    const pProblems: string[] = [];
    watch(presenter, pProblems);
    await presenter.waitForLoadState('load');
    await presenter.locator('.presenter').waitFor();
    await presenter.waitForFunction(() => document.querySelector('.presenter-counter')?.textContent?.startsWith('2 /'));
    expect(await presenter.locator('.presenter-notes-body').innerText()).not.toBe('');
    expect(await presenter.locator('.presenter-timer').innerText()).toMatch(/^\d\d:\d\d:\d\d$/);
    expect(await presenter.locator('.presenter-clock').innerText()).toMatch(/^\d\d:\d\d$/);
    expect(await presenter.locator('canvas, [data-ready]').count()).toBe(0);
    // Audience → presenter.
    await page.bringToFront();
    await page.keyboard.press('End');
    const count = await slideCount(page);
    await presenter.waitForFunction((n) => document.querySelector('.presenter-counter')?.textContent?.startsWith(`${n} /`), count);
    // Presenter → audience.
    await presenter.bringToFront();
    await presenter.keyboard.press('Home');
    await waitSlide(page, 1);
    await presenter.keyboard.press('ArrowRight');
    await waitSlide(page, 2);
    // A reloaded presenter reconnects and is told where the deck is.
    await page.bringToFront();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    const now = await currentSlide(page);
    await presenter.reload();
    await presenter.waitForFunction((n) => document.querySelector('.presenter-counter')?.textContent?.startsWith(`${n} /`), now);
    // On a scene slide the presenter sees a picture of the audience's live scene (no WebGL of its own).
    const [first] = await sceneSlides(page);
    await page.evaluate((k) => (location.hash = `#/${k}`), first.slide);
    await presenter.locator('.presenter-current .scene-placeholder img[src^="data:image/jpeg"]').waitFor({ timeout: 20_000 });
    expect(await presenter.locator('canvas').count()).toBe(0);
    expect(problems).toEqual([]);
    expect(pProblems).toEqual([]);
    await context.close();
  });

  it('prints exactly one page per slide, scenes as snapshots', async () => {
    const { page, context, problems } = await openDeck(browser(), '', { query: '?print' });
    await page.waitForFunction(() => document.body.classList.contains('mode-print-ready'), undefined, { timeout: 500_000 });
    const count = await slideCount(page);
    const snapshots = await page.locator('img.print-snapshot').count();
    const scenes = await page.locator('[data-scene]').count();
    expect(snapshots).toBe(scenes);
    expect(
      await page.evaluate(
        () =>
          document.querySelectorAll('.step:not(.is-shown)').length === 0 ||
          getComputedStyle(document.querySelector('.step')!).visibility === 'visible',
      ),
    ).toBe(true);
    await page.emulateMedia({ media: 'print' });
    const pdf = await page.pdf({ preferCSSPageSize: true, printBackground: true });
    const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) ?? []).length;
    expect(pages).toBe(count);
    expect(problems).toEqual([]);
    await context.close();
  });

  it('toggles theme (T) and blackout (B)', async () => {
    const { page, context } = await openDeck(browser(), '#/3', { colorScheme: 'light' });
    const bg = () => page.evaluate(() => getComputedStyle(document.body).backgroundColor);
    const light = await bg();
    await page.keyboard.press('t');
    expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('dark');
    expect(await bg()).not.toBe(light);
    await page.keyboard.press('b');
    expect(await page.locator('.blackout').isVisible()).toBe(true);
    await page.keyboard.press('b');
    expect(await page.locator('.blackout').isVisible()).toBe(false);
    await page.reload();
    expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('dark');
    await context.close();
  });
});
