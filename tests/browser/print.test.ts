// Print / PDF: every scene prints as a real picture of its scene, drawn at the size of its panel;
// a window 600 px or narrower prints the same one page per slide.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, imagePixels, luminance, openDeck, slideCount, useBrowser } from './harness';

/** Each print snapshot: its pixel size, its panel's content size, and the spread of its luminance (0 = one flat colour). */
async function snapshots(page: Page) {
  const shots = await page.evaluate(async () => {
    const out = [];
    for (const img of Array.from(document.querySelectorAll<HTMLImageElement>('img.print-snapshot'))) {
      await img.decode();
      const host = img.parentElement!;
      const cs = getComputedStyle(host);
      out.push({
        slide: host.closest('section')!.getAttribute('data-slide'),
        scene: host.getAttribute('data-scene'),
        width: img.naturalWidth,
        height: img.naturalHeight,
        panelWidth: host.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight),
        panelHeight: host.clientHeight - parseFloat(cs.paddingTop) - parseFloat(cs.paddingBottom),
        src: img.src,
      });
    }
    return out;
  });
  const out = [];
  for (const { src, ...shot } of shots) out.push({ ...shot, spread: luminance(await imagePixels(page, src)).spread, src: src.length });
  return out;
}

const pdfPages = async (page: Page) => {
  await page.emulateMedia({ media: 'print' });
  const pdf = await page.pdf({ preferCSSPageSize: true, printBackground: true });
  return (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) ?? []).length;
};

describeBrowser('print', () => {
  const browser = useBrowser();

  it('prints every scene as a picture of it at its panel size, not a blank box', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/35', { query: '?print' });
    await page.waitForFunction(() => document.body.classList.contains('mode-print-ready'), undefined, { timeout: 170_000 });
    const shots = await snapshots(page);
    expect(shots.length).toBe(await page.locator('[data-scene]').count());
    expect(shots.length).toBeGreaterThan(10);
    const wrong = shots.filter(
      (s) => Math.abs(s.width - s.panelWidth) > 2 || Math.abs(s.height - s.panelHeight) > 2 || s.spread < 4 || s.panelHeight < 200,
    );
    expect(wrong).toEqual([]);
    // Slides with the same scene and different parameters print different pictures.
    expect(new Set(shots.map((s) => s.src)).size).toBeGreaterThan(shots.length / 2);
    expect(await pdfPages(page)).toBe(await slideCount(page));
    expect(problems).toEqual([]);
    await context.close();
  });

  it('a window 600 px or narrower prints one page per slide too', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/3', { query: '?print', viewport: { width: 400, height: 800 } });
    await page.waitForFunction(() => document.body.classList.contains('mode-print-ready'), undefined, { timeout: 170_000 });
    expect(await pdfPages(page)).toBe(await slideCount(page));
    // The pages are slides, not the phone's reading layout: the print layout's heading sizes hold.
    expect(await page.evaluate(() => getComputedStyle(document.querySelector('.slide h2')!).fontSize)).toBe('38px');
    expect(problems).toEqual([]);
    await context.close();
  });
});
