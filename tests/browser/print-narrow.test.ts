// Print / PDF from a window 600 px or narrower (a phone, a narrow browser), in English: the same
// one page per slide as from a wide one, laid out as slides, not as the phone's reading layout,
// each scene printed as a copy of its panel — and every page in English (no Hangul), axe clean.
// (The wide window's print, in Korean with ink and both themes: print.test.ts.)
import { expect } from 'vitest';
import { axeSerious, describeBrowser, pdfPages, slideCount, test } from './harness';

describeBrowser('print from a narrow window, in English', () => {
  test('a window 600 px or narrower prints one page per slide too, every page in English, axe clean', async ({ decks }) => {
    const { page, problems } = await decks.open('#/3', { query: '?print&lang=en', viewport: { width: 400, height: 800 } });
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
    // English on every page: titles, text, boxes, scene copies, cards — no Hangul but text marked lang="ko".
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('en');
    const hangul = await page.evaluate(() => {
      const out: string[] = [];
      const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
      for (let n = walk.nextNode(); n; n = walk.nextNode()) {
        const el = n.parentElement!;
        if (!/[\u1100-\u11ff\u3130-\u318f\uac00-\ud7a3]/.test(n.textContent ?? '') || el.closest('[lang="ko"], script, style')) continue;
        if (el.checkVisibility({ visibilityProperty: true }))
          out.push(`${el.closest('section')?.getAttribute('data-slide')}: ${n.textContent!.trim().slice(0, 50)}`);
      }
      return out;
    });
    expect(hangul).toEqual([]);
    // axe over every page at once (each slide with every step shown). Its colour-contrast rule is left
    // to print.test.ts, the English pages being the Korean ones' elements in the same colours; so is
    // target-size: the pages are laid out as the wide window's (above), whose pass runs it.
    expect(await axeSerious(page, { disable: ['color-contrast', 'target-size'] })).toEqual([]);
    expect(problems).toEqual([]);
  });
});
