// Overview, presenter window, print/PDF, theme and blackout.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { allContent, currentSlide, describeBrowser, sceneSlides, slideCount, test } from './harness';

const waitSlide = (page: Page, n: number) =>
  page.waitForFunction((k) => document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide') === String(k), n, {
    timeout: 10_000,
  });

describeBrowser('views', () => {
  test('overview shows every slide as a text-only thumbnail and jumps', async ({ decks }) => {
    const { page } = await decks.open('#/4');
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
  });

  test('presenter window and audience window follow each other both ways', async ({ decks }) => {
    const { page } = await decks.open('#/2');
    const { presenter } = await decks.openPresenter(page);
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
    await presenter.locator('.presenter-current .print-copy img.print-snapshot[src^="data:image/jpeg"]').waitFor({ timeout: 20_000 });
    expect(await presenter.locator('canvas').count()).toBe(0);
  });

  test('toggles theme (T) and blackout (B)', async ({ decks }) => {
    const { page } = await decks.open('#/3', { colorScheme: 'light' });
    const bg = () => page.evaluate(() => getComputedStyle(document.body).backgroundColor);
    const light = await bg();
    await page.keyboard.press('t');
    expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('dark');
    expect(await bg()).not.toBe(light);
    // B before the shared session has loaded waits for it, so the cover may come a moment later.
    await page.keyboard.press('b');
    await expect.poll(() => page.locator('.blackout').isVisible()).toBe(true);
    await page.keyboard.press('b');
    await expect.poll(() => page.locator('.blackout').isVisible()).toBe(false);
    await page.reload();
    expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('dark');
  });
});
