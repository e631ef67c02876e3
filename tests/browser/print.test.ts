// Print / PDF, prepared once for the file's tests: ink drawn over a scene slide in the deck, then
// the print layout (`?print`) opened in the same browser. One page per slide, every step shown;
// every scene a real picture of it at its panel size; the ink over its slide and its picture; axe
// clean on every slide in both themes. (A window 600 px or narrower: print-narrow.test.ts.)
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { AxeBuilder } from '@axe-core/playwright';
import {
  deckReady,
  deckUrl,
  describeBrowser,
  gotoScene,
  imagePixels,
  luminance,
  pdfPages,
  slideCount,
  test as base,
  watch,
} from './harness';
import { boxOf, drag, inkCount, path } from './pointer-input';

const CUR = 'section[aria-current="page"]';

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

interface Printed {
  /** The print layout, ready. */
  readonly print: Page;
  /** The slide with the ink (a quaternion-box scene) and where its stroke is in the 1280×720 frame. */
  readonly inkSlide: number;
  readonly spot: { x: number; y: number };
  /** Problems of the deck window and of the print page. */
  readonly problems: string[];
}

const test = base.extend('printed', { scope: 'file' }, async ({ browser }, { onCleanup }): Promise<Printed> => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, colorScheme: 'light' });
  onCleanup(() => context.close());
  const problems: string[] = [];
  const page = await context.newPage();
  watch(page, problems);
  await page.goto(deckUrl('#/1'), { waitUntil: 'load' });
  await deckReady(page);
  const inkSlide = await gotoScene(page, 'quaternion-box');
  const view = await boxOf(page, `${CUR} .scene-viewport`);
  await page.keyboard.press('d');
  // A yellow pen: no scene draws in that colour, so the test sees the ink, not the picture.
  await page.click('.ink-palette [data-color="highlight"]');
  await page.click('.ink-palette [data-size="2"]');
  await drag(context, page, 'mouse', path(view.at(0.2, 0.5), view.at(0.8, 0.5), 30));
  await expect.poll(() => inkCount(page, CUR)).toBe(1);
  const spot = await page.evaluate(() => {
    const p = document.querySelector('section[aria-current="page"] [data-ink] path')!.getBoundingClientRect();
    const r = document.querySelector('section[aria-current="page"]')!.getBoundingClientRect();
    return { x: ((p.left + p.width / 2 - r.left) / r.width) * 1280, y: ((p.top + p.height / 2 - r.top) / r.height) * 720 };
  });
  // The print layout opened on that slide: its scene is printed as it is now, the others with their slides' parameters.
  const print = await context.newPage();
  watch(print, problems);
  await print.goto(deckUrl(`#/${inkSlide}`, '?print'));
  await print.waitForFunction(() => document.body.classList.contains('mode-print-ready'), undefined, { timeout: 300_000 });
  return { print, inkSlide, spot, problems };
});

describeBrowser('print', () => {
  test('prints exactly one page per slide, every step shown', async ({ printed: { print } }) => {
    expect(await pdfPages(print)).toBe(await slideCount(print));
    expect(
      await print.evaluate(
        () =>
          document.querySelectorAll('.step:not(.is-shown)').length === 0 ||
          getComputedStyle(document.querySelector('.step')!).visibility === 'visible',
      ),
    ).toBe(true);
  });

  test('prints every scene as a picture of it at its panel size, not a blank box', async ({ printed: { print } }) => {
    const shots = await snapshots(print);
    expect(shots.length).toBe(await print.locator('[data-scene]').count());
    expect(shots.length).toBeGreaterThan(10);
    const wrong = shots.filter(
      (s) => Math.abs(s.width - s.panelWidth) > 2 || Math.abs(s.height - s.panelHeight) > 2 || s.spread < 4 || s.panelHeight < 200,
    );
    expect(wrong).toEqual([]);
    // Slides with the same scene and different parameters print different pictures.
    expect(new Set(shots.map((s) => s.src)).size).toBeGreaterThan(shots.length / 2);
  });

  test('lays the ink over its slide and over the scene snapshot', async ({ printed: { print, inkSlide, spot } }) => {
    const section = `section[data-slide="${inkSlide}"]`;
    expect(await inkCount(print, section)).toBe(1);
    // The picture of that slide: the ink's yellow where the stroke runs, over the snapshot.
    const shot = await imagePixels(print, await print.locator(section).screenshot());
    const scale = shot.width / 1280;
    let yellow = 0;
    for (let dy = -4; dy <= 4; dy++)
      for (let dx = -4; dx <= 4; dx++) {
        const i = 4 * ((Math.round(spot.y * scale) + dy) * shot.width + Math.round(spot.x * scale) + dx);
        if (shot.data[i] > 200 && shot.data[i + 1] > 160 && shot.data[i + 2] < 90) yellow++;
      }
    expect(yellow).toBeGreaterThan(0);
    const under = await print.evaluate(
      ([sel, x, y]) => {
        const s = document.querySelector(sel as string)!.getBoundingClientRect();
        const img = document.querySelector(`${sel} img.print-snapshot`)!.getBoundingClientRect();
        const px = s.left + (x as number);
        const py = s.top + (y as number);
        return px >= img.left && px <= img.right && py >= img.top && py <= img.bottom;
      },
      [section, spot.x, spot.y] as const,
    );
    expect(under).toBe(true);
  });

  // The print layout shows every slide at slide size with every step revealed: one axe pass over
  // it checks every slide's text, formulas, listings, figures and exercise cards at once. In the
  // dark theme only colours change: its pass runs the colour rule alone.
  for (const scheme of ['light', 'dark'] as const)
    test(`axe finds no serious or critical violation on any slide (${scheme})`, async ({ printed: { print } }) => {
      await print.emulateMedia({ colorScheme: scheme });
      await print.waitForFunction((t) => document.documentElement.dataset.theme === t, scheme);
      expect(await print.evaluate(() => document.documentElement.lang)).toBe('ko');
      const axe = new AxeBuilder({ page: print });
      if (scheme === 'dark') axe.withRules(['color-contrast']);
      expect(serious((await axe.analyze()).violations, scheme)).toEqual([]);
    });

  test('the deck and its print layout logged no problem', ({ printed: { problems } }) => {
    expect(problems).toEqual([]);
  });
});
