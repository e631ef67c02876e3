// Contrast on the scenes' canvas, measured from its pixels (not from CSS): every scene slide, in the
// light and the dark theme, its viewport screenshot. (a) Each visible label's text as drawn (the
// scene labels and the plots' text) reads at 4.5:1 or more against the background drawn around it
// (the labels are 17 px bold, the plots' text 16 px: not "large text", so 4.5:1). (b) Labels aside,
// every palette colour (kit/constants.ts PALETTE) is drawn, at every strength it is drawn at, at
// 3:1 or more against the canvas's background (WCAG 1.4.11; the analysis: tests/browser/contrast.ts).
// The worst ratios are printed per theme.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { PALETTE } from '../../src/scenes/kit/constants';
import { describeBrowser, goTo, sceneSettled, sceneSlides, test } from './harness';
import { hexRgb, inkContrast, labelContrast, rgbHex, type Box, type Ink } from './contrast';
import { decodePng } from './png';

const CUR = 'section[aria-current="page"]';
const TEXT_MIN = 4.5;
const LINE_MIN = 3;
const INKS: readonly Ink[] = Object.entries(PALETTE).map(([name, hex]) => ({ name, color: hexRgb(hex) }));

type Scheme = 'light' | 'dark';

/** What one theme's walk found: the ratios under the limits, and the worst label and line seen (and where). */
interface Walk {
  readonly findings: string[];
  label: { ratio: number; at: string };
  line: { ratio: number; at: string };
}

/** The viewport's rectangle, its labels' boxes and the buttons over the drawing, in viewport px. For page.evaluate. */
function layout(cur: string) {
  const vp = document.querySelector<HTMLElement>(`${cur} .scene-viewport`)!;
  const v = vp.getBoundingClientRect();
  const inside = (r: DOMRect) => r.width > 0 && r.right > v.left && r.left < v.right && r.bottom > v.top && r.top < v.bottom;
  const box = (r: DOMRect) => ({
    x: Math.round(r.left - v.left),
    y: Math.round(r.top - v.top),
    w: Math.round(r.width),
    h: Math.round(r.height),
  });
  const shown = (el: Element) => el.checkVisibility({ opacityProperty: true, visibilityProperty: true });
  const labels = Array.from(vp.querySelectorAll('.scene-label, svg text'))
    .filter((el) => el.textContent?.trim() && shown(el) && inside(el.getBoundingClientRect()))
    .map((el) => ({ text: el.textContent!.trim(), box: box(el.getBoundingClientRect()) }));
  const other = Array.from(vp.querySelectorAll('button'))
    .filter((el) => shown(el) && inside(el.getBoundingClientRect()))
    .map((el) => box(el.getBoundingClientRect()));
  return { clip: { x: v.left, y: v.top, width: v.width, height: v.height }, labels, other };
}

const grow = (b: Box, m: number): Box => ({ x: b.x - m, y: b.y - m, w: b.w + 2 * m, h: b.h + 2 * m });

/** Measures the current slide's viewport into `walk`. */
async function measure(page: Page, where: string, walk: Walk): Promise<void> {
  await sceneSettled(page);
  const { clip, labels, other } = await page.evaluate(layout, CUR);
  const pixels = decodePng(await page.screenshot({ clip }));
  for (const l of labels) {
    const r = labelContrast(pixels, l.box);
    if (!r) continue;
    if (r.ratio < walk.label.ratio) walk.label = { ratio: r.ratio, at: `${where} "${l.text}"` };
    if (r.ratio < TEXT_MIN)
      walk.findings.push(`${where}: label "${l.text}" ${r.ratio.toFixed(2)} (${rgbHex(r.text)} on ${rgbHex(r.around)})`);
  }
  // The labels with their halo, and the buttons over the drawing, are not its lines (the leader
  // lines are the scene's ink, which no palette colour is).
  const skip = [...labels.map((l) => grow(l.box, 4)), ...other.map((b) => grow(b, 2))];
  const { background, levels } = inkContrast(pixels, INKS, skip);
  for (const lv of levels) {
    if (lv.ratio < walk.line.ratio) walk.line = { ratio: lv.ratio, at: `${where} ${lv.name}` };
    if (lv.ratio < LINE_MIN)
      walk.findings.push(
        `${where}: ${lv.name} at α ${lv.alpha.toFixed(2)} (${lv.pixels} px) ${lv.ratio.toFixed(2)} (${rgbHex(lv.drawn)} on ${rgbHex(background)})`,
      );
  }
}

async function setScheme(page: Page, scheme: Scheme): Promise<void> {
  await page.emulateMedia({ colorScheme: scheme });
  await page.waitForFunction((t) => document.documentElement.dataset.theme === t, scheme);
}

describeBrowser('contrast on the scenes’ canvas', () => {
  test('labels read at 4.5:1 and the palette’s lines at 3:1 on every scene slide, light and dark', async ({ decks }) => {
    const { page } = await decks.open('#/1', { colorScheme: 'light' });
    const slides = await sceneSlides(page);
    expect(slides.length).toBeGreaterThan(40);
    const walks: Record<Scheme, Walk> = {
      light: { findings: [], label: { ratio: Infinity, at: '' }, line: { ratio: Infinity, at: '' } },
      dark: { findings: [], label: { ratio: Infinity, at: '' }, line: { ratio: Infinity, at: '' } },
    };
    // One page, each slide in both themes, the theme already set first: a theme change only
    // recolours, where a page per theme would mount every scene twice (the CPU is what is short).
    let scheme: Scheme = 'light';
    for (const { slide, id } of slides) {
      await goTo(page, slide);
      const order: Scheme[] = scheme === 'light' ? ['light', 'dark'] : ['dark', 'light'];
      for (const s of order) {
        if (s !== scheme) await setScheme(page, (scheme = s));
        await measure(page, `#/${slide} ${id}`, walks[s]);
      }
    }
    const row = (s: Scheme) =>
      `  ${s.padEnd(6)} labels ${walks[s].label.ratio.toFixed(2)} (${walks[s].label.at})   lines ${walks[s].line.ratio.toFixed(2)} (${walks[s].line.at})`;
    console.log(['worst contrast on the canvas (limits: labels 4.5, lines 3)', row('light'), row('dark')].join('\n'));
    expect(walks.light.findings, 'light').toEqual([]);
    expect(walks.dark.findings, 'dark').toEqual([]);
  });
});
