// The deck's own text fonts (src/build/fonts.ts): the text a phone shows first comes from two
// small files, a slide further on from two more (fetched with the page when it is deep-linked);
// and the page they draw is the page the full fonts they were cut from draw.
import { expect } from 'vitest';
import type { Browser, BrowserContextOptions } from 'playwright-core';
import { deckReady, Decks, deckUrl, describeBrowser, differingPixels, imagePixels, test } from './harness';
import { fileURLToPath } from 'node:url';
import { fullFont } from '../../src/build/fonts';

const PHONE: BrowserContextOptions = { viewport: { width: 412, height: 823 }, isMobile: true, hasTouch: true };
const DESKTOP: BrowserContextOptions = { viewport: { width: 1280, height: 720 } };
const FIRST_SCREEN = /^text-first-screen-(400|700)-/;
const DECK = /^text-deck-(400|700)-/;
/** Any of the deck's text fonts, with its weight. */
const OWN = /^text-(?:first-screen|deck)-(400|700)-/;

/**
 * Opens `hash`; returns the woff2 files asked for and a screenshot once the fonts are in. With
 * `full`, every one of the deck's fonts is answered with the whole font of its weight it was cut
 * from (its @font-face and unicode-range stay: the same characters, drawn from the full font).
 */
async function render(decks: Decks, hash: string, options: BrowserContextOptions & { browser?: Browser }, full = false) {
  const { page } = await decks.page(options);
  const fonts: string[] = [];
  page.on('request', (r) => {
    if (r.url().endsWith('.woff2')) fonts.push(r.url().split('/').pop()!);
  });
  if (full)
    await page.route(
      (url) => OWN.test(url.pathname.split('/').pop()!),
      (r) => r.fulfill({ contentType: 'font/ttf', body: fullFont(Number(OWN.exec(r.request().url().split('/').pop()!)![1]) as 400 | 700) }),
    );
  await page.goto(deckUrl(hash), { waitUntil: 'load' });
  await deckReady(page);
  await page.evaluate(() => document.fonts.ready);
  // The toolbar's icons are SVG, drawn by the GPU with a pixel or two of jitter: not text, left out.
  await page.addStyleTag({ content: '.toolbar { visibility: hidden; }' });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const shot = await imagePixels(page, await page.screenshot());
  return { fonts, shot };
}

describeBrowser('the deck’s own text fonts', () => {
  test('a phone’s first screen asks for the two first-screen files and no other text font', async ({ decks }) => {
    const { fonts } = await render(decks, '#/1', PHONE);
    expect(fonts.filter((f) => FIRST_SCREEN.test(f)).length).toBe(2);
    expect(fonts.filter((f) => !FIRST_SCREEN.test(f) && !/^(KaTeX|jetbrains-mono)/.test(f))).toEqual([]);
  });

  test('a deep link fetches the deck’s fonts with the page, before its slide’s content, and uses every font it preloads', async ({
    decks,
  }) => {
    const { page } = await decks.page(DESKTOP);
    const asked: string[] = [];
    page.on('request', (r) => asked.push(r.url().split('/').pop()!));
    await page.goto(deckUrl('#/40'), { waitUntil: 'load' });
    await deckReady(page);
    const chunk = asked.findIndex((f) => /^slides-\d+/.test(f));
    const fonts = asked.flatMap((f, i) => (DECK.test(f) ? [i] : []));
    expect(chunk).toBeGreaterThan(0);
    expect(fonts.length).toBe(2); // both weights: slide 40 has text of its own in each
    for (const i of fonts) expect(i).toBeLessThan(chunk);
    // Every font the page preloaded is one its text is drawn with (its face has been loaded for use).
    await page.evaluate(() => document.fonts.ready);
    const unused = await page.evaluate(() => {
      const norm = (r: string) => r.replace(/\s/g, '').toLowerCase();
      const rules = [...document.styleSheets].flatMap((s) => [...s.cssRules].filter((r) => r instanceof CSSFontFaceRule));
      return [...document.querySelectorAll<HTMLLinkElement>('link[rel=preload][as=font]')].flatMap((link) => {
        const file = link.href.split('/').pop()!;
        const rule = rules.find((r) => r.style.getPropertyValue('src').includes(file));
        const range = norm(rule?.style.getPropertyValue('unicode-range') ?? '');
        const weight = rule?.style.getPropertyValue('font-weight');
        const face = [...document.fonts].find((f) => f.weight === weight && norm(f.unicodeRange) === range);
        return face?.status === 'loaded' ? [] : [`${file}: ${face?.status ?? 'no face'}`];
      });
    });
    expect(unused).toEqual([]);
  });

  for (const [name, hash, options, own] of [
    ['a phone’s first screen', '#/1', PHONE, FIRST_SCREEN],
    ['a desktop’s first slide', '#/1', DESKTOP, FIRST_SCREEN],
    ['a slide further on', '#/40', DESKTOP, DECK],
  ] as const) {
    test(`${name} drawn from them is pixel for pixel the one the full fonts draw (glyph hinting off)`, async ({ decks }) => {
      // Glyph hinting off: FreeType's auto-hinter (Linux, Android) snaps glyphs by blue zones it
      // reads from reference characters of the font (Latin 'o', 'H', …, CJK 他, 面, …), which a
      // subset of the deck's characters lacks, so with it the same outlines may fall a pixel apart
      // (as they did from fontsource's slices). Without it the page shows whether the outlines,
      // advances and kerning are the full fonts'.
      // The headless shell takes its hinting from its flag (the last one given wins), the browser from fontconfig.
      const browser = await decks.launch(['--font-render-hinting=none'], {
        FONTCONFIG_FILE: fileURLToPath(new URL('./unhinted-fonts.conf', import.meta.url)),
      });
      const mine = await render(decks, hash, { ...options, browser });
      const whole = await render(decks, hash, { ...options, browser }, true);
      expect(mine.fonts.some((f) => own.test(f))).toBe(true);
      expect([mine.shot.width, mine.shot.height]).toEqual([whole.shot.width, whole.shot.height]);
      expect(differingPixels(mine.shot, whole.shot)).toBe(0);
    });
  }
});
