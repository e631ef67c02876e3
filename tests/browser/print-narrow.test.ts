// Print / PDF from a window 600 px or narrower (a phone, a narrow browser): the same one page per
// slide as from a wide one, laid out as slides, not as the phone's reading layout.
import { expect } from 'vitest';
import { describeBrowser, pdfPages, slideCount, test } from './harness';

describeBrowser('print from a narrow window', () => {
  test('a window 600 px or narrower prints one page per slide too', async ({ decks }) => {
    const { page } = await decks.open('#/3', { query: '?print', viewport: { width: 400, height: 800 } });
    await page.waitForFunction(() => document.body.classList.contains('mode-print-ready'), undefined, { timeout: 170_000 });
    expect(await pdfPages(page)).toBe(await slideCount(page));
    // The pages are slides, not the phone's reading layout: the print layout's heading sizes hold.
    expect(await page.evaluate(() => getComputedStyle(document.querySelector('.slide h2')!).fontSize)).toBe('38px');
  });
});
