// Print / PDF from a window 600 px or narrower (a phone, a narrow browser): the same one page per
// slide as from a wide one, laid out as slides, not as the phone's reading layout, each scene
// printed as a copy of its panel.
import { expect } from 'vitest';
import { describeBrowser, pdfPages, slideCount, test } from './harness';

describeBrowser('print from a narrow window', () => {
  test('a window 600 px or narrower prints one page per slide too', async ({ decks }) => {
    const { page } = await decks.open('#/3', { query: '?print', viewport: { width: 400, height: 800 } });
    await page.waitForFunction(() => document.body.classList.contains('mode-print-ready'), undefined, { timeout: 170_000 });
    expect(await pdfPages(page)).toBe(await slideCount(page));
    // The pages are slides, not the phone's reading layout: the print layout's heading sizes hold.
    expect(await page.evaluate(() => getComputedStyle(document.querySelector('.slide h2')!).fontSize)).toBe('38px');
    // Every scene printed as its panel's copy, its picture at the aspect of the box it fills (±1 %).
    const pictures = await page.evaluate(() =>
      Array.from(document.querySelectorAll('[data-scene]')).map((host) => {
        const img = host.querySelector<HTMLImageElement>(':scope > .print-copy img.print-snapshot');
        const box = img?.getBoundingClientRect();
        return img && box ? img.naturalWidth / img.naturalHeight / (box.width / box.height) : 0;
      }),
    );
    expect(pictures.length).toBeGreaterThan(10);
    expect(pictures.filter((r) => Math.abs(r - 1) > 0.01)).toEqual([]);
  });
});
