// Every slide at 1280×720, walked once for several checks: it shows clean (console, requests) with
// its scene ready and drawn; it fits its frame without being shrunk below the projector sizes
// (20 px body, 16 px text); its scene panel is readable from the back row (16 px, nothing scrolled
// or cut off), focused too; its readout's results are in view; and axe finds nothing serious in
// the first panel of each scene, as the slide shows it and focused (Z). Two pages walk the deck's
// slides between them, side by side, each moving slide to slide in the deck as a class does; the
// first slide of each chapter and of each scene is opened instead as a student's link opens it
// (#/N in a fresh document).
import { expect } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import {
  axeSerious,
  deckReady,
  deckUrl,
  describeBrowser,
  pixelSpread,
  sceneSettled,
  sceneSlides,
  slideCount,
  slideReady,
  watch,
  test as base,
} from './harness';
import {
  measureLayout,
  measurePanel,
  midWordBreaks,
  MIN_BODY_PX,
  MIN_READ_PX,
  MIN_SCENE_PX,
  focusButtonCovers,
  rawMarkup,
  wordlessLegends,
  brokenTuples,
  readoutCut,
  svgTextCut,
  type SlideLayout,
  type Sizes,
} from './measure';

const CUR = 'section[aria-current="page"]';

/** What the walk saw on one slide. */
interface SlideVisit {
  readonly slide: number;
  /** Console and request problems while it loaded and was looked at. */
  readonly problems: string[];
  /** The slide the page showed (it must be `slide`). */
  readonly shown: number;
  /** Its scene's id, and the luminance spread of its drawing (0: blank), if it has one. */
  readonly scene: { id: string; ready: boolean; spread: number } | null;
  readonly layout: SlideLayout;
  readonly panel: Sizes;
  /** The same panel focused (Z): its findings and smallest sizes. */
  readonly focused: Sizes | null;
  /** What the readout has beyond its box. */
  readonly readout: { el: string; w: number; h: number }[];
  /**
   * axe's serious and critical findings on the first slide of each scene (opened as a link): the
   * slide, then its scene focused (Z).
   */
  readonly axe: string[] | null;
  /** Korean words broken across lines (titles, text, boxes, scene labels and readouts), with every step shown. */
  readonly breaks: string[];
  /** Raw markup on screen: `**`, backticks, ASCII subscripts. */
  readonly markup: string[];
  /** 정정/추가 boxes that, opened, do not show whole inside the slide. */
  readonly boxesOut: string[];
  /** Figure text cut at its SVG's edge. */
  readonly svgCut: string[];
  /** Scene labels and plot text under the focus button. */
  readonly covered: string[];
  /** Tuples of numbers broken across lines. */
  readonly tuples: string[];
  /** Chart legends with a colour key but no name, or names on top of each other. */
  readonly legends: string[];
  /** The same slide on a 4:3 projector (1024×768, its own frame): layout, panel and readout. */
  readonly tall: { frame: string; scale: string; layout: SlideLayout; panel: Sizes; readout: { el: string; w: number; h: number }[] };
}

interface Walk {
  readonly count: number;
  /** How many slides were opened as a link (#/N in a fresh document). */
  readonly fresh: number;
  readonly scale: string;
  readonly visits: SlideVisit[];
}

/**
 * Goes to slide `n` (in a fresh document when `fresh`, else in the deck) and looks at it, with axe
 * too when `withAxe` (the first slide of a scene, opened as a link: the page has not yet filled in
 * every chapter's content, and a pass costs 0.5 s there against 2.3 s in a deck holding it all,
 * for axe's target-size rule lays out the whole document).
 */
async function visit(page: Page, problems: string[], n: number, fresh: boolean, withAxe: boolean): Promise<SlideVisit> {
  problems.length = 0;
  // Requests still in flight (a pre-warmed scene's chunk) must finish before the slide is left, or
  // leaving would abort them and count as failures a student never sees.
  const inflight = new Set<unknown>();
  const add = (r: unknown) => inflight.add(r);
  const done = (r: unknown) => inflight.delete(r);
  page.on('request', add);
  page.on('requestfinished', done);
  page.on('requestfailed', done);
  if (fresh) {
    await page.goto('about:blank');
    await page.goto(deckUrl(`#/${n}`), { waitUntil: 'load' });
    await deckReady(page);
  } else await page.evaluate((h) => (location.hash = h), `#/${n}`);
  await slideReady(page, n).catch(() => undefined); // a scene that never draws is a finding below, not a timeout
  // An exercise card mounts asynchronously; the readouts are throttled; the fonts come on demand.
  await page.waitForFunction(() =>
    Array.from(document.querySelectorAll('section[aria-current="page"] [data-exercise]')).every((el) => el.querySelector('.ex-card input')),
  );
  await sceneSettled(page);
  await page.evaluate(() => Promise.all([document.fonts.ready, new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))]));
  const shown = Number(await page.locator(CUR).getAttribute('data-slide'));
  const host = page.locator(`${CUR} [data-scene]`);
  let scene: SlideVisit['scene'] = null;
  let focused: Sizes | null = null;
  let readout: SlideVisit['readout'] = [];
  let axe: string[] | null = null;
  const layout = await page.evaluate(measureLayout, { body: MIN_BODY_PX, read: MIN_READ_PX });
  // Text as the last step shows it (every reveal in), where it is at its fullest.
  const steps = Number(await page.locator(CUR).getAttribute('data-steps')) || 0;
  for (let i = 0; i < steps; i++) await page.keyboard.press('ArrowRight');
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  // Its 정정/추가 boxes open (I), as the instructor opens them: their text is checked too, and must lie inside the slide.
  await page.keyboard.press('i');
  const boxesOut = await page.evaluate((cur) => {
    const s = document.querySelector(cur)!.getBoundingClientRect();
    return Array.from(document.querySelectorAll<HTMLElement>(`${cur} .box-body`))
      .filter((b) => {
        const r = b.getBoundingClientRect();
        return !b.checkVisibility() || r.left < s.left - 1 || r.right > s.right + 1 || r.top < s.top - 1 || r.bottom > s.bottom + 1;
      })
      .map((b) => (b.textContent ?? '').slice(0, 30));
  }, CUR);
  const breaks = await page.evaluate(midWordBreaks, CUR);
  const markup = await page.evaluate(rawMarkup, CUR);
  const svgCut = await page.evaluate(svgTextCut, CUR);
  const covered = await page.evaluate(focusButtonCovers, CUR);
  const legends = await page.evaluate(wordlessLegends, CUR);
  const tuples = await page.evaluate(brokenTuples, CUR);
  await page.keyboard.press('i');
  const panel = await page.evaluate(measurePanel, MIN_SCENE_PX);
  if (await host.count()) {
    const id = (await host.getAttribute('data-scene')) ?? '';
    const ready = (await host.getAttribute('data-ready')) === 'true';
    scene = { id, ready, spread: ready ? await pixelSpread(page, `${CUR} .scene-viewport`) : 0 };
    readout = await page.evaluate(readoutCut);
    if (withAxe) axe = await axeSerious(page, { include: CUR });
    // Focused (Z), the same panel larger: still nothing under the limit, nothing cut off.
    const width = () => page.evaluate((c) => document.querySelector<HTMLCanvasElement>(`${c} .scene-canvas`)?.width ?? 0, CUR);
    const small = await width();
    await page.keyboard.press('z');
    await expect.poll(width).toBeGreaterThan(small);
    await sceneSettled(page);
    focused = await page.evaluate(measurePanel, MIN_SCENE_PX);
    if (axe !== null) for (const f of await axeSerious(page, { include: `${CUR} .slide-scene` })) axe.push(`focused: ${f}`);
    await page.keyboard.press('z');
  }
  // A 4:3 projector: the same slide laid out in the 1024×768 frame, at scale 1 (nothing shrinks).
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.waitForFunction(() => document.documentElement.dataset.frame === 'tall');
  await sceneSettled(page);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const tall = {
    frame: await page.evaluate(() => document.documentElement.dataset.frame ?? ''),
    scale: await page.evaluate(() => getComputedStyle(document.getElementById('deck')!).getPropertyValue('--slide-scale').trim()),
    // The bar for a 4:3 hall: nothing read under 16 CSS px (body text may go below 20 there).
    layout: await page.evaluate(measureLayout, { body: MIN_READ_PX, read: MIN_READ_PX }),
    panel: await page.evaluate(measurePanel, MIN_SCENE_PX),
    readout: scene ? await page.evaluate(readoutCut) : [],
  };
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.evaluate(() => document.fonts.ready); // leave only once the slide's fonts are in
  await expect.poll(() => inflight.size, { timeout: 5000 }).toBe(0);
  page.off('request', add);
  page.off('requestfinished', done);
  page.off('requestfailed', done);
  return {
    slide: n,
    problems: [...problems],
    shown,
    scene,
    layout,
    panel,
    focused,
    readout,
    axe,
    breaks,
    markup,
    boxesOut,
    svgCut,
    covered,
    legends,
    tuples,
    tall,
  };
}

/**
 * Walks slides `numbers` in one page of its own, opening those in `fresh` (and the first) in a fresh
 * document; axe runs on those in `axeAt`, which are opened fresh.
 */
async function walkSlides(
  browser: Browser,
  numbers: readonly number[],
  fresh: ReadonlySet<number>,
  axeAt: ReadonlySet<number>,
): Promise<SlideVisit[]> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  try {
    const page = await context.newPage();
    const problems: string[] = [];
    watch(page, problems);
    const visits: SlideVisit[] = [];
    for (const n of numbers) visits.push(await visit(page, problems, n, !visits.length || fresh.has(n), axeAt.has(n)));
    return visits;
  } finally {
    await context.close();
  }
}

/** The walk, made once for the file's tests: every slide, by two pages side by side. */
const test = base.extend('walk', { scope: 'file' }, async ({ browser }): Promise<Walk> => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await page.goto(deckUrl('#/1'), { waitUntil: 'load' });
  await deckReady(page);
  const count = await slideCount(page);
  // One logical frame: at this window size the stage is not scaled.
  const scale = await page.evaluate(() => getComputedStyle(document.documentElement).getPropertyValue('--slide-scale').trim());
  // Opened as a link: the first slide of each chapter (its content chunk) and of each scene.
  const chapterFirsts = await page.evaluate(() => {
    const firsts = new Map<string, number>();
    for (const s of Array.from(document.querySelectorAll('section[data-slide]')))
      if (!firsts.has(s.getAttribute('data-chapter') ?? ''))
        firsts.set(s.getAttribute('data-chapter') ?? '', Number(s.getAttribute('data-slide')));
    return [...firsts.values()];
  });
  const sceneFirsts = new Map<string, number>();
  for (const { slide, id } of await sceneSlides(page)) if (!sceneFirsts.has(id)) sceneFirsts.set(id, slide);
  const axeAt = new Set(sceneFirsts.values());
  const fresh = new Set([...chapterFirsts, ...axeAt]);
  await context.close();
  const all = Array.from({ length: count }, (_, i) => i + 1);
  const halves = await Promise.all(
    [0, 1].map((h) =>
      walkSlides(
        browser,
        all.filter((n) => n % 2 === h),
        fresh,
        axeAt,
      ),
    ),
  );
  return { count, scale, fresh: fresh.size, visits: halves.flat().sort((a, b) => a.slide - b.slide) };
});

const fmt = (v: number) => (Number.isFinite(v) ? v.toFixed(1).padStart(5) : '    –');

describeBrowser('every slide', () => {
  test('shows each slide clean, with its scene ready and not blank; each chapter and scene opened as a link (#/N) too', ({ walk }) => {
    expect(walk.count).toBeGreaterThan(50);
    expect(walk.fresh).toBeGreaterThan(20);
    const failures = walk.visits.flatMap((v) => [
      ...(v.shown !== v.slide ? [`#/${v.slide}: shows slide ${v.shown}`] : []),
      ...(v.scene && !v.scene.ready ? [`#/${v.slide}: scene ${v.scene.id} never drew a frame`] : []),
      ...(v.scene?.ready && v.scene.spread < 4
        ? [`#/${v.slide}: scene ${v.scene.id} looks blank (luminance spread ${v.scene.spread.toFixed(2)})`]
        : []),
      ...v.problems.map((p) => `#/${v.slide}: ${p}`),
    ]);
    expect(walk.visits.filter((v) => v.scene).length).toBeGreaterThan(10);
    expect(failures).toEqual([]);
  });

  test('Korean breaks between words on every slide (titles, text, opened boxes, scenes), no raw markup is on screen, an opened box lies inside its slide, no figure text is cut at its edge, the focus button covers no scene text or chart, every chart legend names its colours, and no tuple of numbers breaks across lines', ({
    walk,
  }) => {
    const breaks = walk.visits.flatMap((v) => v.breaks.map((b) => `#/${v.slide}: …${b}…`));
    const markup = walk.visits.flatMap((v) => v.markup.map((b) => `#/${v.slide}: ${b}`));
    console.log(`[text] words broken across lines: ${breaks.length}; raw markup: ${markup.length}`);
    expect(breaks).toEqual([]);
    expect(markup).toEqual([]);
    expect(walk.visits.flatMap((v) => v.boxesOut.map((b) => `#/${v.slide}: ${b}`))).toEqual([]);
    expect(walk.visits.flatMap((v) => v.svgCut.map((b) => `#/${v.slide}: ${b}`))).toEqual([]);
    const covered = walk.visits.flatMap((v) => v.covered.map((b) => `#/${v.slide}: "${b}"`));
    console.log(`[text] scene text and charts under the focus button: ${covered.length ? covered.join(', ') : 'none'}`);
    expect(covered).toEqual([]);
    expect(walk.visits.flatMap((v) => v.legends.map((b) => `#/${v.slide}: legend ${b}`))).toEqual([]);
    expect(walk.visits.flatMap((v) => v.tuples.map((b) => `#/${v.slide}: ${b} broken across lines`))).toEqual([]);
  });

  test('no slide overflows 1280×720 or is shrunk below 20 px body / 16 px text', ({ walk }) => {
    expect(walk.scale).toBe('1');
    const layouts = walk.visits.map((v) => v.layout);
    const min = (f: (l: SlideLayout) => number) => layouts.reduce((a, l) => (f(l) < f(a) ? l : a));
    const body = min((l) => l.minBody);
    const read = min((l) => l.minRead);
    const script = min((l) => l.minScript);
    console.log(
      `[overflow] ${walk.count} slides at 1280×720; smallest body text ${body.minBody.toFixed(1)} px (#/${body.slide}), ` +
        `smallest read text ${read.minRead.toFixed(1)} px (#/${read.slide}), smallest formula script ${script.minScript.toFixed(1)} px ` +
        `(#/${script.slide}); slides shrunk by the fit controller: ${layouts.filter((l) => l.fit < 1).length}`,
    );
    expect(layouts.flatMap((l) => l.findings.map((f) => `#/${l.slide} "${l.title}": ${f}`))).toEqual([]);
  });

  test(`scene panels: readouts, formulas, plot labels and controls at least ${MIN_SCENE_PX} px, nothing scrolled or cut off, focused too`, ({
    walk,
  }) => {
    const rows = walk.visits.map((v) => v.panel);
    const focused = walk.visits.flatMap((v) => (v.focused ? [v.focused] : []));
    console.log(
      '[legibility] smallest text, px, per slide (panel: html, KaTeX, KaTeX script, plot/figure, controls | outside: text, script)\n' +
        rows
          .map(
            (r) =>
              `  #/${String(r.slide).padEnd(3)} panel ${fmt(r.html)} ${fmt(r.tex)} ${fmt(r.script)} ${fmt(r.svg)} ${fmt(r.gui)}` +
              ` | outside ${fmt(r.outside)} ${fmt(r.outsideScript)}`,
          )
          .join('\n'),
    );
    const least = (f: (r: Sizes) => number) => rows.reduce((a, r) => (f(r) < f(a) ? r : a));
    const kinds: [string, (r: Sizes) => number][] = [
      ['panel text', (r) => r.html],
      ['panel formula', (r) => r.tex],
      ['panel formula script', (r) => r.script],
      ['panel script mark (° ′)', (r) => r.mark],
      ['plot/figure label', (r) => r.svg],
      ['control', (r) => r.gui],
      ['outside text', (r) => r.outside],
      ['outside formula script', (r) => r.outsideScript],
    ];
    const scenes = rows.filter((r) => [r.html, r.tex, r.svg, r.gui].some(Number.isFinite));
    console.log(
      `[legibility] ${walk.count} slides, ${scenes.length} with a scene; smallest per kind: ` +
        kinds.map(([k, f]) => `${k} ${f(least(f)).toFixed(1)} px (#/${least(f).slide})`).join(', '),
    );
    const fMin = Math.min(...focused.map((f) => Math.min(f.html, f.tex, f.gui)));
    const fScript = Math.min(...focused.map((f) => f.script));
    console.log(`[legibility] focused (Z): smallest panel text ${fMin.toFixed(1)} px, smallest formula script ${fScript.toFixed(1)} px`);
    expect(scenes.length).toBeGreaterThan(20);
    expect(focused.length).toBeGreaterThan(20);
    expect(
      walk.visits.flatMap((v) => [
        ...v.panel.findings.map((f) => `#/${v.slide}: ${f}`),
        ...(v.focused?.findings ?? []).map((f) => `#/${v.slide}: focused: ${f}`),
      ]),
    ).toEqual([]);
  });

  test('every scene readout fits its box as its slide sets it: nothing to scroll to, the results in view', ({ walk }) => {
    const withScene = walk.visits.filter((v) => v.scene);
    expect(withScene.length).toBeGreaterThan(10);
    expect(
      withScene.flatMap((v) =>
        v.readout.map((c) => `#/${v.slide} (${v.scene!.id}): ${c.el} content ${c.w}px wider, ${c.h}px taller than its box`),
      ),
    ).toEqual([]);
  });

  test('on a 4:3 projector (1024×768) every slide has the 4:3 frame at scale 1: nothing overflows, nothing read under 16 px, no readout cut', ({
    walk,
  }) => {
    const least = (f: (v: SlideVisit) => number) => walk.visits.reduce((a, v) => (f(v) < f(a) ? v : a));
    const body = least((v) => v.tall.layout.minBody);
    const panel = least((v) => Math.min(v.tall.panel.html, v.tall.panel.tex, v.tall.panel.svg, v.tall.panel.gui));
    console.log(
      `[4:3] ${walk.count} slides at 1024×768: smallest body text ${body.tall.layout.minBody.toFixed(1)} px (#/${body.slide}), ` +
        `smallest scene text ${Math.min(panel.tall.panel.html, panel.tall.panel.tex, panel.tall.panel.svg, panel.tall.panel.gui).toFixed(1)} px (#/${panel.slide}); ` +
        `slides shrunk by the fit controller: ${walk.visits.filter((v) => v.tall.layout.fit < 1).length}`,
    );
    expect(new Set(walk.visits.map((v) => `${v.tall.frame} ${v.tall.scale}`))).toEqual(new Set(['tall 1']));
    expect(
      walk.visits.flatMap((v) => [
        ...v.tall.layout.findings.map((f) => `#/${v.slide} "${v.tall.layout.title}": ${f}`),
        ...v.tall.panel.findings.map((f) => `#/${v.slide} panel: ${f}`),
        ...v.tall.readout.map((c) => `#/${v.slide} readout: ${c.el} content ${c.w}px wider, ${c.h}px taller than its box`),
      ]),
    ).toEqual([]);
  });

  test('axe finds no serious or critical violation in any live scene panel, as its slide shows it and focused', ({ walk }) => {
    const checked = walk.visits.filter((v) => v.axe);
    expect(checked.length).toBe(new Set(walk.visits.flatMap((v) => (v.scene ? [v.scene.id] : []))).size);
    expect(checked.flatMap((v) => v.axe!.map((f) => `#/${v.slide} ${v.scene!.id} ${f}`))).toEqual([]);
  });
});
