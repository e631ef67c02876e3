// Print / PDF, prepared once for the file's tests: ink drawn over a scene slide in the deck, then
// the print layout (`?print`) opened in the same browser. One page per slide, every step shown;
// every scene printed as its panel showed it on screen at 1280×720 (the same readout, labels and
// charts, its picture at the viewport's size and aspect), nothing of it left live; the ink over
// its slide and its picture; axe clean on every slide in both themes. (A window 600 px or
// narrower: print-narrow.test.ts.)
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import {
  axeSerious,
  deckReady,
  deckUrl,
  describeBrowser,
  gotoScene,
  imagePixels,
  luminance,
  pdfPages,
  sceneSettled,
  sceneSlides,
  setColorScheme,
  slideCount,
  slideReady,
  test as base,
  watch,
} from './harness';
import { boxOf, drag, inkCount, path } from './pointer-input';

const CUR = 'section[aria-current="page"]';
/** Each print snapshot: its pixel size, its drawing area's size, and the spread of its luminance (0 = one flat colour). */
async function snapshots(page: Page) {
  const shots = await page.evaluate(async () => {
    const out = [];
    for (const img of Array.from(document.querySelectorAll<HTMLImageElement>('img.print-snapshot'))) {
      await img.decode();
      const view = img.parentElement!;
      out.push({
        slide: img.closest('section')!.getAttribute('data-slide'),
        scene: img.closest('[data-scene]')!.getAttribute('data-scene'),
        width: img.naturalWidth,
        height: img.naturalHeight,
        viewWidth: view.clientWidth,
        viewHeight: view.clientHeight,
        src: img.src,
      });
    }
    return out;
  });
  const out = [];
  for (const { src, ...shot } of shots) out.push({ ...shot, spread: luminance(await imagePixels(page, src)).spread, src: src.length });
  return out;
}

/** What a scene panel shows a person: its readout, labels and charts (text), the drawing area's size, the printed picture's. */
interface PanelSeen {
  readout: string;
  labels: string[];
  charts: string[];
  view: { width: number; height: number } | null;
  picture: { width: number; height: number; boxWidth: number; boxHeight: number } | null;
  /** Readout, labels and charts not whole inside the slide's page box. */
  outside: string[];
  /** Live parts in the print copy: canvases, lil-gui. */
  live: number;
}

/** The panel of slide `n`'s scene as shown (the visible parts only: the print copy in print, the live panel on screen). For page.evaluate. */
function panelSeen(n: number): PanelSeen {
  const section = document.querySelector(`section[data-slide="${n}"]`)!;
  const host = section.querySelector<HTMLElement>('[data-scene]')!;
  const norm = (t: string | null) => (t ?? '').replace(/\s+/g, ' ').trim();
  // An element laid out as `display: contents` (the converter's every-form grid) has no box of its own: seen if a child is.
  const seen = (el: Element): boolean =>
    el.checkVisibility() || (getComputedStyle(el).display === 'contents' && Array.from(el.children).some(seen));
  const shown = <T extends Element>(sel: string) =>
    Array.from(host.querySelectorAll<T>(sel)).filter((el) => seen(el) && norm(el.textContent));
  const page = section.getBoundingClientRect();
  const inside = (r: DOMRect) =>
    r.left >= page.left - 0.5 && r.right <= page.right + 0.5 && r.top >= page.top - 0.5 && r.bottom <= page.bottom + 0.5;
  // Inside the page: the element's box, or for one laid out as its children (display: contents) each child's.
  const within = (el: Element): boolean =>
    getComputedStyle(el).display === 'contents' ? Array.from(el.children).filter(seen).every(within) : inside(el.getBoundingClientRect());
  const readout = shown<HTMLElement>('.scene-readout');
  const labels = shown<HTMLElement>('.scene-label');
  const charts = shown<SVGSVGElement>('svg.scene-plot');
  const view = Array.from(host.querySelectorAll<HTMLElement>('.scene-viewport')).find((v) => v.checkVisibility());
  const img = view?.querySelector<HTMLImageElement>('img.print-snapshot');
  const box = img?.getBoundingClientRect();
  return {
    readout: readout.map((el) => norm(el.textContent)).join(' | '),
    labels: labels.map((el) => norm(el.textContent)).sort(),
    charts: charts.map((el) => norm(el.textContent)),
    view: view ? { width: view.clientWidth, height: view.clientHeight } : null,
    picture: img && box ? { width: img.naturalWidth, height: img.naturalHeight, boxWidth: box.width, boxHeight: box.height } : null,
    outside: [...readout, ...labels, ...charts].filter((el) => !within(el)).map((el) => norm(el.textContent).slice(0, 30)),
    live: host.querySelectorAll('.print-copy canvas, .print-copy .lil-gui').length,
  };
}

/** Where two texts first differ, with a little of each from there. */
function firstDifference(a: string, b: string): string {
  let i = 0;
  while (i < a.length && a[i] === b[i]) i++;
  return `at ${i}: «${a.slice(Math.max(0, i - 20), i + 40)}» ≠ «${b.slice(Math.max(0, i - 20), i + 40)}»`;
}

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

  test('prints every scene as a picture of it at the size of its drawing area, not a blank box', async ({ printed: { print } }) => {
    const shots = await snapshots(print);
    expect(shots.length).toBe(await print.locator('[data-scene]').count());
    expect(shots.length).toBeGreaterThan(10);
    const wrong = shots.filter(
      (s) => Math.abs(s.width - s.viewWidth) > 2 || Math.abs(s.height - s.viewHeight) > 2 || s.spread < 4 || s.viewHeight < 150,
    );
    expect(wrong).toEqual([]);
    // Slides with the same scene and different parameters print different pictures.
    expect(new Set(shots.map((s) => s.src)).size).toBeGreaterThan(shots.length / 2);
  });

  test('prints every scene slide as its panel showed it on screen: readout, labels, charts, picture aspect', async ({
    browser,
    printed: { print, problems },
  }) => {
    // The deck as the room sees it, in a window of its own (the print page does not follow it).
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, colorScheme: 'light' });
    const deck = await context.newPage();
    watch(deck, problems);
    await deck.goto(deckUrl('#/1'), { waitUntil: 'load' });
    await deckReady(deck);
    const slides = await sceneSlides(deck);
    expect(slides.length).toBeGreaterThan(10);
    const differ: string[] = [];
    for (const { slide, id } of slides) {
      const printed = await print.evaluate(panelSeen, slide);
      await deck.evaluate((h) => (location.hash = h), `#/${slide}`);
      await slideReady(deck, slide);
      await sceneSettled(deck);
      const screen = await deck.evaluate(panelSeen, slide);
      const where = `#/${slide} ${id}`;
      if (!printed.readout) differ.push(`${where}: no readout printed`);
      if (printed.readout !== screen.readout) differ.push(`${where} readout: ${firstDifference(printed.readout, screen.readout)}`);
      if (printed.labels.join() !== screen.labels.join())
        differ.push(`${where} labels: ${printed.labels.join()} ≠ ${screen.labels.join()}`);
      if (printed.charts.join() !== screen.charts.join())
        differ.push(`${where} charts: ${printed.charts.join()} ≠ ${screen.charts.join()}`);
      if (printed.outside.length) differ.push(`${where} outside the page: ${printed.outside.join(', ')}`);
      if (printed.live) differ.push(`${where}: ${printed.live} live parts printed`);
      const p = printed.picture;
      const v = screen.view;
      if (!p || !v) differ.push(`${where}: no picture printed or no drawing area on screen`);
      else {
        // The picture, its box and the on-screen drawing area: one aspect ratio (±1 %), one size.
        const aspect = v.width / v.height;
        for (const [what, a] of [
          ['picture', p.width / p.height],
          ['its box', p.boxWidth / p.boxHeight],
        ] as const)
          if (Math.abs(a / aspect - 1) > 0.01) differ.push(`${where}: ${what} aspect ${a.toFixed(3)} ≠ screen ${aspect.toFixed(3)}`);
        if (Math.abs(p.boxWidth - v.width) > 1 || Math.abs(p.boxHeight - v.height) > 1)
          differ.push(`${where}: picture ${p.boxWidth}×${p.boxHeight} ≠ screen ${v.width}×${v.height}`);
      }
    }
    await context.close();
    expect(differ).toEqual([]);
  });

  test('leaves no scene mounted but those of its current slide: the copies are static', async ({ printed: { print, inkSlide } }) => {
    // Another scene slide made current (another window leading, say) mounts its scene live; the copies stay.
    const other = (await sceneSlides(print)).find((s) => s.slide !== inkSlide)!.slide;
    for (const n of [other, inkSlide]) {
      await print.evaluate((h) => (location.hash = h), `#/${n}`);
      await print.waitForFunction((k) => document.querySelector(`section[data-slide="${k}"] [data-scene] > .scene-viewport`), n);
    }
    const stats = await print.evaluate(() =>
      (globalThis as unknown as { __orientation: { stats(): { mounted: number; geometries: number } | null } }).__orientation.stats()!,
    );
    // The current slide's scene and the next one's, pre-warmed, at most; not one per printed scene.
    expect(stats.mounted).toBeLessThanOrEqual(2);
    expect(await print.locator('.print-copy').count()).toBe(await print.locator('[data-scene]').count());
    expect(await print.locator('.print-copy canvas, .print-copy .lil-gui').count()).toBe(0);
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
  // it (the WCAG 2.2 A/AA rules and axe's best practices) checks every slide's text, formulas,
  // listings, figures and exercise cards at once. In the dark theme only colours change: its pass
  // runs the colour rule alone.
  for (const scheme of ['light', 'dark'] as const)
    test(`axe finds no serious or critical violation on any slide (${scheme})`, async ({ printed: { print } }) => {
      await setColorScheme(print, scheme);
      expect(await print.evaluate(() => document.documentElement.lang)).toBe('ko');
      // The printed readouts included: their colour-coded numbers are the colours' text shades (4.5:1).
      expect(await axeSerious(print, { rules: scheme === 'dark' ? ['color-contrast'] : undefined }), scheme).toEqual([]);
    });

  test('the deck and its print layout logged no problem', ({ printed: { problems } }) => {
    expect(problems).toEqual([]);
  });
});
