// The English deck in the page (issue 28): `?lang=en` shows every slide's English and the shell in
// English, lays out no Hangul and asks for none of the deck's Korean font files; E switches and
// keeps slide, step, scene state and ink; the presenter window keeps its own language; the Korean
// page is the build's as it was.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import {
  allContent,
  baseUrl,
  deckReady,
  deckUrl,
  describeBrowser,
  goTo,
  sceneSettled,
  sceneSlides,
  slideCount,
  slideNumber,
  slideReady,
  test,
} from './harness';
import {
  measureLayout,
  measurePanel,
  midWordBreaks,
  MIN_BODY_PX,
  MIN_READ_PX,
  MIN_SCENE_PX,
  rawMarkup,
  readoutCut,
  svgTextCut,
} from './measure';
import { boxOf, drag, inkCount, path } from './pointer-input';

const CUR = 'section[aria-current="page"]';
const HANGUL = /[\u1100-\u11ff\u3130-\u318f\uac00-\ud7a3]/;
/** The deck's own text fonts (src/build/fonts.ts), cut from Noto Sans KR. */
const KOREAN_FONT = /^text-(?:first-screen|deck)-(400|700)-/;
/** The Latin cut of the same font, which the English deck is drawn with. */
const LATIN_FONT = /^text-latin-(400|700)-/;

/** The page's visible text with Hangul in it, but for text marked `lang="ko"` on purpose (a Korean term the English quotes). */
function hangulShown(page: Page): Promise<string[]> {
  return page.evaluate((re) => {
    const hangul = new RegExp(re);
    const out: string[] = [];
    const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walk.nextNode(); n; n = walk.nextNode()) {
      const el = n.parentElement!;
      if (!hangul.test(n.textContent ?? '') || el.closest('[lang="ko"], script, style')) continue;
      if (!el.checkVisibility({ visibilityProperty: true, opacityProperty: false })) continue;
      out.push(`${el.tagName.toLowerCase()}.${el.className}: ${n.textContent!.trim().slice(0, 60)}`);
    }
    return out;
  }, HANGUL.source);
}

const title = (page: Page) => page.locator(`${CUR} h1, ${CUR} h2`).first().textContent();

describeBrowser('the English deck', () => {
  test('?lang=en shows the English slides and shell, lays out no Hangul and asks for no Korean font', async ({ decks }) => {
    const { page } = await decks.page();
    const fonts: string[] = [];
    page.on('request', (r) => {
      if (r.url().endsWith('.woff2')) fonts.push(r.url().split('/').pop()!);
    });
    await page.goto(deckUrl('#/1', '?lang=en'), { waitUntil: 'load' });
    await deckReady(page);
    await slideReady(page, 1);
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('en');
    expect(await title(page)).toBe('About the Immersive Media Program');
    // The address keeps no lang: a link made from it leaves each device its own choice.
    expect(new URL(page.url()).searchParams.has('lang')).toBe(false);
    expect(await page.title()).toBe('1 / 117 · About the Immersive Media Program — Representing orientation in 3D');
    expect(await page.locator('footer, .progress').first().textContent()).not.toMatch(HANGUL);
    expect(await hangulShown(page)).toEqual([]);
    // The help list and the toolbar speak English.
    await page.keyboard.press('?');
    await page.locator('.help-dialog').waitFor();
    expect(await page.locator('.help-dialog').textContent()).toContain('View in Korean');
    expect(await hangulShown(page)).toEqual([]);
    await page.keyboard.press('Escape');
    const labels = await page.locator('.toolbar button').evaluateAll((bs) => bs.map((b) => b.getAttribute('aria-label') ?? ''));
    expect(labels.filter((l) => HANGUL.test(l) && l !== '한국어 (E)')).toEqual([]);
    expect(labels).toContain('한국어 (E)'); // the other language, by its own name
    // Every slide before the first live scene, and not its neighbour (which lays the scene's slide out
    // ahead, src/deck/deck.ts is-near): English text, none of the deck's Korean fonts (the walk below
    // goes through all of them).
    const firstScene = Math.min(...(await sceneSlides(page)).map((s) => s.slide));
    for (let n = 2; n < firstScene - 1; n++) {
      await page.evaluate((h) => (location.hash = h), `#/${n}`);
      await slideReady(page, n);
      expect(await hangulShown(page), `slide ${n}`).toEqual([]);
    }
    await page.evaluate(() => document.fonts.ready);
    expect(firstScene).toBeGreaterThan(10);
    expect(fonts.filter((f) => KOREAN_FONT.test(f))).toEqual([]);
    // Its text is drawn from the Latin cut of the deck's font, both weights, preloaded with the page.
    expect(fonts.filter((f) => LATIN_FONT.test(f)).length).toBe(2);
    // Known slides, their titles as the PO gives them (slide shells too: the overview and title use them).
    for (const [id, en] of [
      ['matrix-2d', 'Matrix representation'],
      ['axis-angle-rotate-vector', 'Rotating a vector with axis–angle'],
      ['quat-multiply', 'Quaternion multiplication (concatenation)'],
    ]) {
      const n = await slideNumber(page, id);
      expect(await page.locator(`section[data-id="${id}"]`).getAttribute('data-title')).toBe(en);
      expect(await page.locator(`section[data-id="${id}"]`).getAttribute('aria-label')).toBe(`${n} / 117: ${en}`);
      await page.evaluate((h) => (location.hash = h), `#/${n}`);
      await slideReady(page, n);
      expect(await title(page)).toBe(en);
      expect(await hangulShown(page)).toEqual([]);
    }
  });

  test('a phone opening the English link reads its first chapter before any touch, as in Korean', async ({ decks }) => {
    const phone = { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 2 } as const;
    for (const query of ['?lang=en', '?lang=ko']) {
      const { page, context } = await decks.open('#/1', { query, ...phone });
      await slideReady(page, 1);
      // Slides 1–4 (the first chapter) have their text in the reading layout, no input yet; slide 3 is on the first screen.
      const shown = await page.evaluate(() =>
        [1, 2, 3, 4].map((n) => {
          const body = document.querySelector(`section[data-slide="${n}"] > .slide-body`);
          return body ? (body.querySelector('h1, h2')?.textContent ?? '').trim() : '';
        }),
      );
      expect(
        shown.filter((t) => !t),
        query,
      ).toEqual([]);
      if (query === '?lang=en') expect(shown.filter((t) => HANGUL.test(t))).toEqual([]);
      expect(await page.evaluate(() => document.querySelector('section[data-slide="3"]')!.getBoundingClientRect().top < innerHeight)).toBe(
        true,
      );
      await context.close();
    }
  });

  test('converter.html in English: its own text, title and description, the panel, no Hangul and no Korean font', async ({ decks }) => {
    const { page } = await decks.page();
    const fonts: string[] = [];
    page.on('request', (r) => {
      if (r.url().endsWith('.woff2')) fonts.push(r.url().split('/').pop()!);
    });
    await page.goto(`${baseUrl()}converter.html?nosw&lang=en#form=axis-angle&value=0%2C%200%2C%201%2C%2090`, { waitUntil: 'load' });
    await page.waitForFunction(() => document.querySelector('[data-scene="rotation-converter"]')?.getAttribute('data-ready') === 'true');
    expect(await page.evaluate(() => [document.documentElement.lang, document.documentElement.dataset.lang])).toEqual(['en', 'en']);
    expect(await page.locator('h1').textContent()).toBe('Rotation converter');
    expect(await page.title()).toBe('Rotation converter — Representing orientation in 3D');
    expect(await page.locator('meta[name="description"]').getAttribute('content')).toMatch(/^Rotation converter: /);
    // The page is shown (the head's guard let it be laid out once in English), the panel in English too.
    expect(await page.locator('.cv-page-header').isVisible()).toBe(true);
    expect(await hangulShown(page)).toEqual([]);
    await page.evaluate(() => document.fonts.ready);
    expect(fonts.filter((f) => KOREAN_FONT.test(f))).toEqual([]);
  });

  test('E switches the language and keeps the slide, the step, the scene state and the ink', async ({ decks }) => {
    const { page, context } = await decks.open('#/1');
    const n = await slideNumber(page, 'axis-angle-rotate-vector');
    await page.evaluate((h) => (location.hash = h), `#/${n}?theta=45`);
    await slideReady(page, n);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('d');
    const slide = await boxOf(page, CUR);
    await drag(context, page, 'mouse', path(slide.at(0.1, 0.8), slide.at(0.4, 0.85)));
    await expect.poll(() => inkCount(page, CUR)).toBe(1);
    await page.keyboard.press('Escape');
    const korean = await title(page);
    await Promise.all([page.waitForEvent('load'), page.keyboard.press('e')]);
    await deckReady(page);
    await slideReady(page, n);
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('en');
    expect(await title(page)).toBe('Rotating a vector with axis–angle');
    expect(await page.evaluate(() => location.hash)).toBe(`#/${n}?theta=45`);
    expect(await page.locator(`${CUR} .step.is-shown`).count()).toBe(2);
    await expect.poll(() => inkCount(page, CUR)).toBe(1);
    // And back.
    await Promise.all([page.waitForEvent('load'), page.keyboard.press('e')]);
    await deckReady(page);
    await slideReady(page, n);
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('ko');
    expect(await title(page)).toBe(korean);
    expect(await page.locator(`${CUR} .step.is-shown`).count()).toBe(2);
    await expect.poll(() => inkCount(page, CUR)).toBe(1);
  });

  test('the presenter window keeps its own language; ?lang=ko brings the Korean back', async ({ decks }) => {
    const { page } = await decks.open('#/1', { query: '?lang=en' });
    expect(await title(page)).toBe('About the Immersive Media Program');
    const { presenter } = await decks.openPresenter(page);
    expect(await presenter.evaluate(() => document.documentElement.lang)).toBe('ko');
    await Promise.all([presenter.waitForEvent('load'), presenter.keyboard.press('e')]);
    await presenter.locator('.presenter').waitFor();
    expect(await presenter.evaluate(() => document.documentElement.lang)).toBe('en');
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('en');
    // The presenter's E switched only itself: back to Korean there leaves the audience in English.
    await Promise.all([presenter.waitForEvent('load'), presenter.keyboard.press('e')]);
    await presenter.locator('.presenter').waitFor();
    expect(await presenter.evaluate(() => document.documentElement.lang)).toBe('ko');
    await page.reload();
    await deckReady(page);
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('en');
    await page.goto(deckUrl('#/1', '?lang=ko'), { waitUntil: 'load' });
    await deckReady(page);
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('ko');
    expect(await title(page)).toBe('실감사업단 소개');
  });
  test('every slide in English, at 1280×720 and on a 4:3 projector, every step and box shown: no Hangul but marked terms, titles unique, nothing overflows or is under 20 px body / 16 px text, scene panels too', async ({
    decks,
  }) => {
    const { page, problems } = await decks.open('#/1', { query: '?lang=en' });
    const fonts: string[] = [];
    page.on('request', (r) => {
      if (r.url().endsWith('.woff2')) fonts.push(r.url().split('/').pop()!);
    });
    await allContent(page);
    const count = await slideCount(page);
    const titles = await page.evaluate(() =>
      Array.from(document.querySelectorAll('section[data-slide]')).map((s) => s.getAttribute('data-title') ?? ''),
    );
    expect(titles.filter((t) => HANGUL.test(t))).toEqual([]);
    expect(titles.filter((t, i) => titles.indexOf(t) !== i)).toEqual([]);
    const findings: string[] = [];
    const min = { body: Infinity, read: Infinity, scene: Infinity };
    // The 16:9 frame, then the 1024×768 one (4:3: body text may go below 20 px there, nothing read below 16).
    for (const [frame, body] of [
      ['16:9', MIN_BODY_PX],
      ['4:3', MIN_READ_PX],
    ] as const) {
      if (frame === '4:3') {
        await page.setViewportSize({ width: 1024, height: 768 });
        await page.waitForFunction(() => document.documentElement.dataset.frame === 'tall');
      }
      for (let n = 1; n <= count; n++) {
        await goTo(page, n);
        await page.waitForFunction(() =>
          Array.from(document.querySelectorAll('section[aria-current="page"] [data-exercise]')).every((el) =>
            el.querySelector('.ex-card input'),
          ),
        );
        await sceneSettled(page);
        const steps = Number(await page.locator(CUR).getAttribute('data-steps')) || 0;
        for (let i = 0; i < steps; i++) await page.keyboard.press('ArrowRight');
        await page.keyboard.press('i'); // its 정정/추가 boxes open, as the instructor opens them
        await page.evaluate(() =>
          Promise.all([document.fonts.ready, new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))]),
        );
        const layout = await page.evaluate(measureLayout, { body, read: MIN_READ_PX });
        if (frame === '16:9') min.body = Math.min(min.body, layout.minBody);
        min.read = Math.min(min.read, layout.minRead);
        const at = `${frame} #/${n} "${layout.title}"`;
        findings.push(...layout.findings.map((f) => `${at}: ${f}`));
        if (await page.locator(`${CUR} [data-scene]`).count()) {
          const panel = await page.evaluate(measurePanel, MIN_SCENE_PX);
          min.scene = Math.min(min.scene, panel.html, panel.svg, panel.gui);
          findings.push(...panel.findings.map((f) => `${at}: scene ${f}`));
          findings.push(...(await page.evaluate(readoutCut)).map((r) => `${at}: readout cut ${r.el} by ${r.w}×${r.h} px`));
        }
        if (frame === '16:9') {
          findings.push(...(await page.evaluate(rawMarkup, CUR)).map((f) => `${at}: markup ${f}`));
          findings.push(...(await page.evaluate(svgTextCut, CUR)).map((f) => `${at}: figure text cut ${f}`));
          findings.push(...(await page.evaluate(midWordBreaks, { selector: CUR, latin: true })).map((f) => `${at}: word broken ${f}`));
          findings.push(...(await hangulShown(page)).map((h) => `${at}: Hangul ${h}`));
        }
        await page.keyboard.press('i');
      }
    }
    console.log(
      `[english] ${count} slides at 16:9 and 4:3: smallest body text ${min.body.toFixed(1)} px (16:9), read text ${min.read.toFixed(1)} px, scene text ${min.scene.toFixed(1)} px`,
    );
    expect(findings).toEqual([]);
    expect(problems).toEqual([]);
    expect(fonts.filter((f) => KOREAN_FONT.test(f))).toEqual([]); // no slide quotes Korean: no Korean font
  });
});
