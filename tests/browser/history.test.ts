// The URL under fast navigation: after 500 quick moves the URL names the slide shown, a burst is
// one history entry (Back leaves it), and the browsers' rate limits on pushState/replaceState
// (Chrome ignores calls past ~200 in 10 s; Safari throws past 100 in 30 s) never break the deck.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { currentSlide, deckReady, describeBrowser, slideReady, test } from './harness';

/** 500 moves, a few ms apart, back and forth (every move a slide change), ending well inside the deck. */
function fastMoves(page: Page): Promise<void> {
  return page.evaluate(async () => {
    for (let i = 0; i < 500; i++) {
      const key = i % 2 === 1 && i % 20 !== 19 ? 'PageUp' : 'PageDown';
      window.dispatchEvent(new KeyboardEvent('keydown', { key, bubbles: true }));
      await new Promise((r) => setTimeout(r, 2));
    }
  });
}

/** Counts pushState/replaceState calls in `window.__historyCalls`, emulating Safari, which throws SecurityError past 100 calls in 30 s. */
function countCalls(this: void): void {
  const w = window as unknown as { __historyCalls: number };
  w.__historyCalls = 0;
  const recent: number[] = [];
  for (const name of ['pushState', 'replaceState'] as const) {
    const orig = History.prototype[name];
    History.prototype[name] = function (this: History, ...args: Parameters<History['pushState']>) {
      w.__historyCalls++;
      const now = Date.now();
      while (recent.length && now - recent[0] > 30_000) recent.shift();
      recent.push(now);
      if (recent.length > 100)
        throw new DOMException('Attempt to use history.pushState() more than 100 times per 30 seconds', 'SecurityError');
      return orig.apply(this, args);
    };
  }
}

const counter = (page: Page) => page.evaluate(() => document.querySelector('.slide-counter')?.textContent ?? '');

describeBrowser('history under fast navigation', () => {
  // Under a Safari-like limit, the stricter of the two: a run that stays under its 100 calls never
  // reaches Chromium's ~200 either, so it is the run without a limit too.
  test('500 fast moves: the URL follows the deck and Back leaves the burst (a Safari-like limit)', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    await page.addInitScript(countCalls);
    await page.reload();
    await deckReady(page);
    const length0 = await page.evaluate(() => history.length);
    await fastMoves(page);
    const shown = await currentSlide(page);
    expect(shown).toBeGreaterThan(5);
    // The URL catches up within a moment (writes are spaced; a scene mounting can hold the timer).
    await expect.poll(() => page.evaluate(() => location.hash), { timeout: 10_000 }).toBe(`#/${shown}`);
    // And stays so: no write still waiting (they are spaced by up to 400 ms) changes it. Time is the point here.
    await page.waitForTimeout(500);
    const hash = await page.evaluate(() => location.hash);
    const entries = (await page.evaluate(() => history.length)) - length0;
    const calls = await page.evaluate(() => (window as unknown as { __historyCalls: number }).__historyCalls);
    console.log(`[history] deck on ${shown}, URL ${hash}, ${calls} History API calls, ${entries} new entries`);
    expect(hash).toBe(`#/${shown}`);
    // Well under Safari's 100 calls; about one entry per burst (a main-thread stall over BURST_MS,
    // as 500 slide changes on software WebGL cause, starts a new one; Chromium keeps 50 at most).
    expect(calls).toBeLessThan(100);
    expect(entries).toBeGreaterThanOrEqual(1);
    expect(entries).toBeLessThan(25);
    // The rest of the deck followed too (a throwing pushState used to stop the change listeners after it).
    expect(await counter(page)).toBe(`${shown} / ${await page.evaluate(() => document.querySelectorAll('section[data-slide]').length)}`);
    // Back walks the entries, the deck following each, to where the burst began.
    for (let i = 0; i < entries; i++) {
      await page.goBack();
      await page.waitForFunction(
        () => document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide') === /^#\/(\d+)/.exec(location.hash)?.[1],
      );
    }
    expect(await page.evaluate(() => location.hash)).toBe('#/1');
    expect(await currentSlide(page)).toBe(1);
    for (let i = 1; i < entries; i++) await page.goForward();
    await page.goForward();
    await page.waitForFunction((n) => location.hash === `#/${n}`, shown);
    expect(await currentSlide(page)).toBe(shown);
  });

  test('a move writes its URL at once, before the new slide is drawn (a reload right after lands there)', async ({ decks }) => {
    const { page } = await decks.open('#/3');
    // Each History API call notes the URL written and the slide the page showed at that moment.
    await page.evaluate(() => {
      const w = window as unknown as { __writes: string[] };
      w.__writes = [];
      for (const name of ['pushState', 'replaceState'] as const) {
        const orig = History.prototype[name];
        History.prototype[name] = function (this: History, ...args: Parameters<History['pushState']>) {
          const shown = document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide');
          w.__writes.push(`${String(args[2])} while ${shown} shown`);
          return orig.apply(this, args);
        };
      }
    });
    // Writing the URL makes Chromium bring style and layout up to date: done before the slides
    // change, that costs nothing; after, it is a full style pass inside the key press.
    await page.keyboard.press('PageDown');
    expect(await page.evaluate(() => location.hash)).toBe('#/4');
    await page.keyboard.press('PageDown');
    expect(await page.evaluate(() => location.hash)).toBe('#/5');
    expect(await page.evaluate(() => (window as unknown as { __writes: string[] }).__writes)).toEqual([
      '#/4 while 3 shown',
      '#/5 while 4 shown',
    ]);
    await page.reload();
    await deckReady(page);
    expect(await currentSlide(page)).toBe(5);
  });

  test('moves a moment apart still get an entry each', async ({ decks }) => {
    const { page } = await decks.open('#/3');
    for (const key of ['PageDown', 'PageDown', 'PageUp']) {
      await page.keyboard.press(key);
      // Moves further apart than a burst (BURST_MS = 700 ms in src/deck/history.ts): the time is what is tested.
      await page.waitForTimeout(900);
    }
    expect(await page.evaluate(() => location.hash)).toBe(`#/${await currentSlide(page)}`);
    const walked: string[] = [];
    for (let i = 0; i < 3; i++) {
      await page.goBack();
      const hash = await page.evaluate(() => location.hash);
      await slideReady(page, Number(hash.slice(2))); // the deck followed Back
      walked.push(hash);
    }
    expect(walked).toEqual(['#/5', '#/4', '#/3']);
  });
});
