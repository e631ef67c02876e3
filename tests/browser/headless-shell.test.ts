// The suite runs in Chromium's headless shell (tests/browser/chromium.mjs), for its cheaper windows;
// students run the browser. Here both open the same slides — text, a formula-heavy page, scenes, the
// 4:3 frame, a phone — and must lay every element out at the same place and size and draw the same
// pixels, so what the suite measures in the shell is what the browser shows.
import fs from 'node:fs';
import { expect } from 'vitest';
import type { Browser, BrowserContextOptions } from 'playwright-core';
import { CHROMIUM_PATH } from './chromium.mjs';
import { Decks, describeBrowser, differingPixels, imagePixels, IN_CI, launch, sceneSettled, test as base } from './harness';

const CUR = 'section[aria-current="page"]';
const DESKTOP: BrowserContextOptions = { viewport: { width: 1280, height: 720 } };
const TALL: BrowserContextOptions = { viewport: { width: 1024, height: 768 } };
const PHONE: BrowserContextOptions = { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 2 };

/**
 * Every element of the current slide (its section on a phone) with its box relative to the slide's,
 * rounded to 1/64 px as layout is (a phone's scroll position may differ by a fraction of a pixel).
 * An element that is not rendered (KaTeX's MathML annotation) has no box: its zero rectangle sits at
 * the window's corner, not in the slide, so only its absence of a box is compared.
 */
function boxes(cur: string): string[] {
  const root = document.querySelector(cur) ?? document.querySelector('section[data-slide]')!;
  const o = root.getBoundingClientRect();
  const q = (v: number) => Math.round(v * 64) / 64;
  return [root, ...Array.from(root.querySelectorAll('*'))].map((el) => {
    const name = `${el.tagName.toLowerCase()}.${el.getAttribute('class') ?? ''}`;
    if (!el.getClientRects().length) return `${name} (no box)`;
    const r = el.getBoundingClientRect();
    return `${name} ${q(r.x - o.x)},${q(r.y - o.y)} ${q(r.width)}×${q(r.height)}`;
  });
}

/** Opens `hash` in `browser` once everything is in and still; its element boxes and a screenshot of its slide. */
async function look(decks: Decks, browser: Browser, hash: string, options: BrowserContextOptions) {
  const { page } = await decks.open(hash, { ...options, browser });
  await page.waitForFunction((cur) => {
    const host = document.querySelector(`${cur} [data-scene]`);
    return !!document.querySelector(`${cur} > .slide-body`) && (!host || host.getAttribute('data-ready') === 'true');
  }, CUR);
  await sceneSettled(page);
  // The same scroll position in both (a phone scrolls to the slide, to a fraction of a pixel that may differ).
  await page.evaluate((cur) => {
    const top = document.querySelector(cur)!.getBoundingClientRect().top;
    window.scrollTo(0, Math.round(window.scrollY + top));
  }, CUR);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  // The toolbar over the slide fades on its own clock: not the slide, left out (as deck-fonts.test.ts does).
  await page.addStyleTag({ content: '.toolbar { visibility: hidden; }' });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const layout = await page.evaluate(boxes, CUR);
  // The slide's own size from a whole-pixel corner: an element's screenshot rounds its box outward,
  // so a slide at a fraction of a pixel (a phone's, by what lies above it) came out a row taller.
  const clip = await page.evaluate((cur) => {
    const r = document.querySelector(cur)!.getBoundingClientRect();
    return { x: Math.round(r.x), y: Math.round(r.y), width: Math.round(r.width), height: Math.round(r.height) };
  }, CUR);
  const shot = await imagePixels(page, await page.screenshot({ clip }));
  return { layout, shot };
}

const haveBrowser = fs.existsSync(CHROMIUM_PATH);
if (!haveBrowser && !IN_CI) console.warn(`[browser tests] SKIPPED the shell-against-browser check: no Chromium at ${CHROMIUM_PATH}`);

/** The full browser, one for the file. */
// eslint-disable-next-line no-empty-pattern -- vitest reads a fixture's dependencies from this pattern: none
const test = base.extend('full', { scope: 'file' }, async ({}, { onCleanup }) => {
  if (!haveBrowser)
    throw new Error(`Chromium not found at ${CHROMIUM_PATH}: install it (apt-get install -y chromium); CI=true makes this a failure`);
  const browser = await launch([], {}, CHROMIUM_PATH);
  onCleanup(() => browser.close());
  return browser;
});

describeBrowser('the headless shell draws what the browser draws', () => {
  // text, a formula-heavy slide, scenes (2D, 3D, a chart), the 4:3 frame, a phone.
  for (const [what, hash, options] of [
    ['a text slide', '#/14', DESKTOP],
    ['a formula-heavy slide', '#/84', DESKTOP],
    ['a 3D scene slide', '#/35', DESKTOP],
    ['a scene with a chart', '#/76', DESKTOP],
    ['a scene slide in the 4:3 frame', '#/35', TALL],
    ['a phone', '#/23', PHONE],
  ] as const) {
    (haveBrowser || IN_CI ? test : test.skip)(
      `${what} (${hash}): the same boxes and the same pixels`,
      async ({ decks, browser: shell, full }) => {
        const ours = await look(decks, shell, hash, options);
        const theirs = await look(decks, full, hash, options);
        expect(ours.layout.length).toBeGreaterThan(20);
        const moved = ours.layout.flatMap((b, i) => (b === theirs.layout[i] ? [] : [`${b} (browser: ${theirs.layout[i]})`]));
        expect(moved.length, moved.slice(0, 5).join('\n')).toBe(0);
        expect(ours.layout.length).toBe(theirs.layout.length);
        expect([ours.shot.width, ours.shot.height]).toEqual([theirs.shot.width, theirs.shot.height]);
        // Drawings jitter by a few pixels from one frame to the next (a chart's edge: 12, the browser
        // against itself; a scene under CI's load: 66 of 786,432); glyphs hinted otherwise differ in
        // 4–10 % of the pixels (35,089 to 95,460 on these slides with the shell's own hinting).
        expect(differingPixels(ours.shot, theirs.shot)).toBeLessThanOrEqual(ours.shot.width * ours.shot.height * 0.001);
      },
    );
  }
});
