// Keys, hash, back/forward, bad hashes, the move announced to screen readers; the deck never
// executes what a URL carries.
// (The URL follows within a moment: writes are spaced, see src/deck/history.ts.)
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { currentSlide, deckReady, describeBrowser, slideCount, slideReady, test } from './harness';

const hashNumber = (page: Page) => page.evaluate(() => location.hash);

describeBrowser('navigation', () => {
  test('moves with → PageDown Space ← PageUp Home End and number+Enter, the hash following', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const count = await slideCount(page);
    // Slide 1 has no steps: each "next" key moves one slide.
    const steps = await page.evaluate(() =>
      Array.from(document.querySelectorAll('section[data-slide]')).map((s) => Number(s.getAttribute('data-steps'))),
    );
    const firstPlain = steps.findIndex((s, i) => s === 0 && steps[i + 1] === 0 && steps[i + 2] === 0 && steps[i + 3] === 0) + 1;
    await page.keyboard.press('Home');
    for (let i = 1; i < firstPlain; i++) await page.keyboard.press('ArrowRight');
    expect(await currentSlide(page)).toBe(Math.min(firstPlain, count));
    const start = await currentSlide(page);
    await page.keyboard.press('ArrowRight');
    expect(await currentSlide(page)).toBe(start + 1);
    await page.keyboard.press('PageDown');
    expect(await currentSlide(page)).toBe(start + 2);
    await page.keyboard.press(' ');
    expect(await currentSlide(page)).toBe(start + 3);
    await expect.poll(() => hashNumber(page)).toBe(`#/${start + 3}`);
    await page.keyboard.press('ArrowLeft');
    expect(await currentSlide(page)).toBe(start + 2);
    await page.keyboard.press('PageUp');
    expect(await currentSlide(page)).toBe(start + 1);
    await page.keyboard.press('End');
    expect(await currentSlide(page)).toBe(count);
    await expect.poll(() => hashNumber(page)).toBe(`#/${count}`);
    await page.keyboard.press('Home');
    expect(await currentSlide(page)).toBe(1);
    await page.keyboard.type('12');
    await page.keyboard.press('Enter');
    expect(await currentSlide(page)).toBe(12);
    await expect.poll(() => hashNumber(page)).toBe('#/12');
  });

  test('the footer follows: counter, progress bar and the chapter of the slide shown', async ({ decks }) => {
    const { page, goTo } = await decks.open('#/1');
    const count = await slideCount(page);
    const footer = () =>
      page.evaluate(() => {
        const current = document.querySelector<HTMLElement>('section[aria-current="page"]')!;
        const bar = document.querySelector<HTMLElement>('.progress-bar')!;
        return {
          counter: document.querySelector('.slide-counter')?.textContent,
          chapter: document.querySelector('.chapter-name')?.textContent,
          expected: current.dataset.chapter,
          scale: new DOMMatrix(getComputedStyle(bar).transform).a,
        };
      });
    const chapters = await page.evaluate(() =>
      Array.from(document.querySelectorAll<HTMLElement>('section[data-slide]'), (s) => s.dataset.chapter),
    );
    // The last slide of the first chapter, then across into the second, and back.
    const lastOfFirst = chapters.findIndex((c) => c !== chapters[0]);
    expect(lastOfFirst).toBeGreaterThan(1);
    const seen: string[] = [];
    for (const n of [lastOfFirst - 1, lastOfFirst, lastOfFirst + 1, lastOfFirst]) {
      await goTo(n);
      // The bar's transition runs to its slide's share of the deck.
      await expect.poll(async () => (await footer()).scale).toBeCloseTo((n - 1) / (count - 1), 2);
      const f = await footer();
      expect(f.counter).toBe(`${n} / ${count}`);
      expect(f.chapter).toBe(f.expected);
      seen.push(f.chapter ?? '');
    }
    expect(seen[0]).toBe(chapters[0]);
    expect(seen[1]).toBe(chapters[0]);
    expect(seen[2]).toBe(chapters[lastOfFirst]);
    expect(seen[2]).not.toBe(seen[1]);
    expect(seen[3]).toBe(chapters[0]);
  });

  test('walks step reveals before leaving a slide', async ({ decks }) => {
    const { page, goTo } = await decks.open('#/1');
    const target = await page.evaluate(() =>
      Number(document.querySelector('section[data-steps]:not([data-steps="0"])')?.getAttribute('data-slide') ?? 0),
    );
    expect(target).toBeGreaterThan(0);
    const steps = await page.evaluate(
      (n) => Number(document.querySelector(`section[data-slide="${n}"]`)!.getAttribute('data-steps')),
      target,
    );
    await goTo(target);
    // Steps shown (a 정정/추가 box comes in with the step before it: one step, two elements).
    const shown = () =>
      page.evaluate(
        () =>
          new Set(Array.from(document.querySelectorAll<HTMLElement>('section[aria-current="page"] .step.is-shown'), (e) => e.dataset.step))
            .size,
      );
    expect(await shown()).toBe(0);
    for (let i = 1; i <= steps; i++) {
      await page.keyboard.press('ArrowRight');
      expect(await shown()).toBe(i);
      expect(await currentSlide(page)).toBe(target);
    }
    await page.keyboard.press('ArrowRight');
    expect(await currentSlide(page)).toBe(target + 1);
    await page.keyboard.press('ArrowLeft');
    expect(await currentSlide(page)).toBe(target);
    expect(await shown()).toBe(steps); // coming back shows the slide whole
  });

  test('honours back, forward and reload', async ({ decks }) => {
    const { page } = await decks.open('#/3');
    await page.keyboard.press('End');
    const count = await currentSlide(page);
    await page.goBack();
    await page.waitForFunction(() => location.hash === '#/3');
    expect(await currentSlide(page)).toBe(3);
    await page.goForward();
    await page.waitForFunction((n) => location.hash === `#/${n}`, count);
    expect(await currentSlide(page)).toBe(count);
    await page.evaluate(() => (location.hash = '#/7'));
    await slideReady(page, 7);
    await page.reload();
    await deckReady(page);
    expect(await currentSlide(page)).toBe(7);
  });

  test('lands bad hashes on a valid slide and executes nothing', async ({ decks }) => {
    for (const [hash, expected] of [
      ['#/0', 1],
      ['#/99999', -1],
      ['#/9999999999999', -1],
      ['#/abc', 1],
      ['#/-3', 1],
      ['#/%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E', 1],
      ['#/<script>alert(1)</script>', 1],
      ['#/5?t=%3Cscript%3E&__proto__=1', 5],
    ] as const) {
      const { page, context, problems } = await decks.open(hash, {
        init: () => ((window as unknown as { __pwned: boolean }).__pwned = false),
        problemsExpected: true, // read below, per hash
      });
      const count = await slideCount(page);
      expect(await currentSlide(page), hash).toBe(expected === -1 ? count : expected);
      expect(await page.evaluate(() => (window as unknown as { __pwned: boolean }).__pwned)).toBe(false);
      expect(await page.evaluate(() => document.querySelectorAll('img[src="x"]').length)).toBe(0);
      expect(await page.evaluate(() => Array.from(document.scripts).some((s) => /alert/.test(s.textContent ?? '')))).toBe(false);
      expect(await page.evaluate(() => location.hash), hash).toMatch(/^#\/\d+(\?.*)?$/);
      // Whatever the hash set off (its slide's content and scene) has finished, cleanly.
      await slideReady(page, await currentSlide(page));
      expect(problems, hash).toEqual([]);
      await context.close();
    }
  });

  test('does not take keys typed into a control as navigation', async ({ decks }) => {
    const { page } = await decks.open('#/2');
    await page.evaluate(() => {
      const input = document.createElement('input');
      input.id = 'probe';
      document.querySelector('section[aria-current="page"] .slide-text')!.append(input);
    });
    await page.focus('#probe');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.type('5 ');
    await page.keyboard.press('End');
    expect(await currentSlide(page)).toBe(2);
  });

  test('announces slide changes in an aria-live region', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    await page.keyboard.press('ArrowRight');
    const live = page.locator('#announcer[aria-live="polite"]');
    await expect.poll(() => live.innerText()).toMatch(/^슬라이드 2 \/ \d+: .+/);
  });
});
