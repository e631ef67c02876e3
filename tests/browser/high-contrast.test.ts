// The deck when the system asks for contrast, light and dark. prefers-contrast: more: the text is
// black on white (white on black), the scene draws its palette in the strong shades (7:1 or more,
// measured from the canvas's pixels, and its labels as drawn), axe finds nothing serious.
// forced-colors: active (Windows high contrast): axe finds nothing serious; the toolbar's icons,
// the focus ring, the progress bar and a slider's fill are drawn (their pixels differ from what is
// around them); the drawing keeps its own colours (x red, y green), its labels theirs.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { AXIS_X, AXIS_Y, PALETTE } from '../../src/scenes/kit/constants';
import { axeSerious, deckQuiet, describeBrowser, sceneSlide, type Pixels, test } from './harness';
import { hexRgb, inkContrast, labelContrast, rgbHex, type Ink, type Rgb } from './contrast';
import { decodePng } from './png';
import { grow, viewportShot, type ShownLabel } from './scene-checks';

const CUR = 'section[aria-current="page"]';
const VIEWPORT = `${CUR} .scene-viewport`;

/** The scene viewport's pixels and its labels' boxes in them, once the deck is quiet. */
async function viewport(page: Page): Promise<{ pixels: Pixels; labels: ShownLabel[] }> {
  await deckQuiet(page);
  return viewportShot(page);
}

/** How many pixels of `p` differ from its most common colour by more than `tolerance` in a channel. */
function marked(p: Pixels, tolerance = 60): number {
  const counts = new Map<number, number>();
  for (let i = 0; i < p.data.length; i += 4) {
    const k = (p.data[i] << 16) | (p.data[i + 1] << 8) | p.data[i + 2];
    counts.set(k, (counts.get(k) ?? 0) + 1);
  }
  const bg = [...counts].sort((a, b) => b[1] - a[1])[0][0];
  const [r, g, b] = [bg >> 16, (bg >> 8) & 255, bg & 255];
  let n = 0;
  for (let i = 0; i < p.data.length; i += 4)
    if (Math.max(Math.abs(p.data[i] - r), Math.abs(p.data[i + 1] - g), Math.abs(p.data[i + 2] - b)) > tolerance) n++;
  return n;
}

const rgbOf = (css: string): Rgb => (css.match(/\d+/g) ?? []).slice(0, 3).map(Number) as unknown as Rgb;

describeBrowser('high contrast', () => {
  for (const scheme of ['light', 'dark'] as const) {
    test(`prefers-contrast: more (${scheme}): pure text, the scene's lines and labels at 7:1, axe clean`, async ({ decks }) => {
      const { page, visit } = await decks.open('#/1', { colorScheme: scheme, contrast: 'more' });
      await visit(`#/${await sceneSlide(page, 'rotation-2d')}`); // as its link opens it: the page holds that chapter
      const text = await page.evaluate((cur) => getComputedStyle(document.querySelector(`${cur} .slide-text li`)!).color, CUR);
      expect(text).toBe(scheme === 'light' ? 'rgb(0, 0, 0)' : 'rgb(255, 255, 255)');
      // The strong shades, as base.css gives them for this theme.
      const shades = await page.evaluate(
        ([sel, names]) => names.map((n) => getComputedStyle(document.querySelector(sel)!).getPropertyValue(`--tx-${n}`).trim()),
        [VIEWPORT, Object.keys(PALETTE)] as const,
      );
      const strong: Ink[] = Object.keys(PALETTE).map((name, i) => ({ name, color: hexRgb(shades[i]) }));
      const { pixels, labels } = await viewport(page);
      const skip = labels.map((l) => grow(l.box, 4));
      const drawn = inkContrast(pixels, strong, skip);
      const full = (name: string) => drawn.levels.filter((l) => l.name === name && l.alpha > 0.95);
      // x and y (the frame's axes), the accent (Rp): drawn in their strong shades, at 7:1 or more.
      for (const name of ['x', 'y', 'accent']) {
        expect(full(name).length, `${name} drawn in ${rgbHex(strong.find((s) => s.name === name)!.color)}`).toBeGreaterThan(0);
        for (const l of full(name)) expect(l.ratio, name).toBeGreaterThanOrEqual(7);
      }
      // …and no longer in the ordinary palette.
      const plain = inkContrast(
        pixels,
        [
          { name: 'x', color: hexRgb(AXIS_X) },
          { name: 'y', color: hexRgb(AXIS_Y) },
        ],
        skip,
      );
      expect(plain.levels.filter((l) => l.alpha > 0.95)).toEqual([]);
      expect(labels.length).toBeGreaterThan(3);
      for (const l of labels) expect(labelContrast(pixels, l.box)?.ratio, `label "${l.text}"`).toBeGreaterThanOrEqual(7);
      expect(await axeSerious(page, { include: CUR }), 'the slide').toEqual([]);
      expect(await axeSerious(page, { include: 'nav.toolbar' }), 'the toolbar').toEqual([]);
    });

    test(`forced colours (${scheme}): axe clean, the chrome drawn in system colours, the drawing in its own`, async ({ decks }) => {
      const { page, visit } = await decks.open('#/1', { colorScheme: scheme, forcedColors: 'active' });
      await visit(`#/${await sceneSlide(page, 'rotation-2d')}`); // as its link opens it: the page holds that chapter
      expect(await page.evaluate(() => matchMedia('(forced-colors: active)').matches)).toBe(true);
      expect(await axeSerious(page, { include: CUR }), 'the slide').toEqual([]);
      expect(await axeSerious(page, { include: 'nav.toolbar' }), 'the toolbar').toEqual([]);
      // Every toolbar button shows its icon or its text.
      const buttons = page.locator('nav.toolbar button');
      await page.locator('nav.toolbar').hover();
      const count = await buttons.count();
      expect(count).toBeGreaterThan(5);
      for (let i = 0; i < count; i++) {
        const b = buttons.nth(i);
        expect(marked(decodePng(await b.screenshot())), `toolbar button ${await b.getAttribute('aria-label')}`).toBeGreaterThan(20);
      }
      // The focus ring: a button's surroundings before and after it takes the keyboard focus.
      const first = buttons.first();
      const r = (await first.boundingBox())!;
      const clip = { x: r.x - 6, y: r.y - 6, width: r.width + 12, height: r.height + 12 };
      await page.mouse.move(5, 5);
      const before = decodePng(await page.screenshot({ clip }));
      await first.focus();
      await page.keyboard.press('Shift');
      expect(await first.evaluate((el) => el.matches(':focus-visible'))).toBe(true);
      const after = decodePng(await page.screenshot({ clip }));
      let ring = 0;
      for (let i = 0; i < before.data.length; i += 4)
        if (Math.abs(before.data[i] - after.data[i]) + Math.abs(before.data[i + 1] - after.data[i + 1]) > 60) ring++;
      expect(ring, 'focus ring pixels').toBeGreaterThan(2 * (r.width + r.height));
      await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
      // The progress bar and a slider's fill are drawn.
      expect(marked(decodePng(await page.locator('.progress').screenshot()), 40), 'progress bar').toBeGreaterThan(20);
      expect(marked(decodePng(await page.locator(`${CUR} .lil-slider`).first().screenshot()), 40), 'slider fill').toBeGreaterThan(50);
      // The drawing: x and y in their own colours, at full strength; the labels in their lines' shades.
      const { pixels, labels } = await viewport(page);
      const drawn = inkContrast(
        pixels,
        [
          { name: 'x', color: hexRgb(AXIS_X) },
          { name: 'y', color: hexRgb(AXIS_Y) },
        ],
        [],
      );
      expect(new Set(drawn.levels.filter((l) => l.alpha > 0.95).map((l) => l.name))).toEqual(new Set(['x', 'y']));
      const colours = await page.evaluate(
        (sel) => Array.from(document.querySelectorAll(`${sel} .scene-label`), (el) => getComputedStyle(el).color),
        VIEWPORT,
      );
      const tx = await page.evaluate((sel) => getComputedStyle(document.querySelector(sel)!).getPropertyValue('--tx-x').trim(), VIEWPORT);
      expect(colours.map((c) => rgbHex(rgbOf(c)))).toContain(tx);
      expect(labels.length).toBeGreaterThan(3);
      for (const l of labels) expect(labelContrast(pixels, l.box)?.ratio, `label "${l.text}"`).toBeGreaterThanOrEqual(4.5);
    });
  }
});
