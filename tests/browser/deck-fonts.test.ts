// The deck's own Korean fonts (src/build/font-subset.ts, src/build/fonts.ts): the text a phone
// shows first comes from two small files, a slide further on from two more, never from the Korean
// font's slices; and either looks exactly as the slices draw it.
import { expect, it } from 'vitest';
import type { Browser, BrowserContextOptions } from 'playwright-core';
import { deckUrl, describeBrowser, differingPixels, imagePixels, useBrowser, watch } from './harness';

const PHONE: BrowserContextOptions = { viewport: { width: 412, height: 823 }, isMobile: true, hasTouch: true };
const DESKTOP: BrowserContextOptions = { viewport: { width: 1280, height: 720 } };
const SLICE = /^noto-sans-kr-\d+-(400|700)-normal/;
const FIRST_SCREEN = /^korean-first-screen-(400|700)-/;
const DECK = /^korean-deck-(400|700)-/;

/** Opens `hash` with the woff2 files matching `block` refused; returns the woff2 files asked for and a screenshot once the fonts are in. */
async function render(browser: Browser, hash: string, options: BrowserContextOptions, block?: RegExp) {
  const context = await browser.newContext(options);
  const page = await context.newPage();
  const problems: string[] = [];
  if (!block) watch(page, problems);
  const fonts: string[] = [];
  page.on('request', (r) => {
    if (r.url().endsWith('.woff2')) fonts.push(r.url().split('/').pop()!);
  });
  if (block)
    await page.route(
      (url) => block.test(url.pathname.split('/').pop()!),
      (r) => r.abort(),
    );
  await page.goto(deckUrl(hash), { waitUntil: 'load' });
  await page.waitForFunction(() => document.body.classList.contains('mode-ready'));
  await page.evaluate(() => document.fonts.ready);
  // The toolbar's icons are SVG, drawn by the GPU with a pixel or two of jitter: not text, left out.
  await page.addStyleTag({ content: '.toolbar { visibility: hidden; }' });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const shot = await imagePixels(page, await page.screenshot());
  await context.close();
  return { fonts, shot, problems };
}

describeBrowser('the deck’s own Korean fonts', () => {
  const browser = useBrowser();

  it('a phone’s first screen asks for the two first-screen files and no slice of the Korean font', async () => {
    const { fonts, problems } = await render(browser(), '#/1', PHONE);
    expect(fonts.filter((f) => FIRST_SCREEN.test(f)).length).toBe(2);
    expect(fonts.filter((f) => SLICE.test(f) || DECK.test(f))).toEqual([]);
    expect(problems).toEqual([]);
  });

  it('a deep link fetches the deck’s fonts with the page, before its slide’s content, and uses every font it preloads', async () => {
    const context = await browser().newContext(DESKTOP);
    const page = await context.newPage();
    const problems: string[] = [];
    watch(page, problems);
    const asked: string[] = [];
    page.on('request', (r) => asked.push(r.url().split('/').pop()!));
    await page.goto(deckUrl('#/40'), { waitUntil: 'load' });
    await page.waitForFunction(() => document.body.classList.contains('mode-ready'));
    const chunk = asked.findIndex((f) => /^slides-\d+/.test(f));
    const fonts = asked.flatMap((f, i) => (DECK.test(f) ? [i] : []));
    expect(chunk).toBeGreaterThan(0);
    expect(fonts.length).toBe(2); // both weights: slide 40 has Korean of its own in each
    for (const i of fonts) expect(i).toBeLessThan(chunk);
    expect(asked.filter((f) => SLICE.test(f))).toEqual([]);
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
    expect(problems).toEqual([]);
    await context.close();
  });

  for (const [name, hash, options, own] of [
    ['a phone’s first screen', '#/1', PHONE, FIRST_SCREEN],
    ['a desktop’s first slide', '#/1', DESKTOP, FIRST_SCREEN],
    ['a slide further on', '#/40', DESKTOP, DECK],
  ] as const) {
    it(`${name} drawn from them is pixel for pixel the one the slices draw`, async () => {
      const mine = await render(browser(), hash, options);
      const sliced = await render(browser(), hash, options, own);
      expect(mine.fonts.some((f) => own.test(f))).toBe(true);
      expect(sliced.fonts.some((f) => SLICE.test(f))).toBe(true); // the slices did stand in
      expect([mine.shot.width, mine.shot.height]).toEqual([sliced.shot.width, sliced.shot.height]);
      expect(differingPixels(mine.shot, sliced.shot)).toBe(0);
    });
  }
});
