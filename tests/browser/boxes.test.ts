// 정정 and 추가 boxes on the projector: each shows as its tag, a chip; a click or I opens it over
// the text below, inside the slide, without making the text column scroll; leaving the slide
// closes it. The phone shows every box whole, and the presenter's notes carry its text.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { currentSlide, describeBrowser, slideNumber, test } from './harness';

const CUR = 'section[aria-current="page"]';

/** The current slide's boxes: their own height, whether their text shows, its box in the slide, and its text size. */
const boxes = (page: Page) =>
  page.evaluate((cur) => {
    const slide = document.querySelector(cur)!;
    const s = slide.getBoundingClientRect();
    const scale = s.width / 1280;
    const text = slide.querySelector<HTMLElement>('.slide-text')!;
    return {
      scrolls: text.scrollHeight > text.clientHeight + 1,
      list: Array.from(slide.querySelectorAll<HTMLElement>('.erratum, .added')).map((box) => {
        const body = box.querySelector<HTMLElement>('.box-body')!;
        const b = body.getBoundingClientRect();
        return {
          kind: box.className,
          height: box.getBoundingClientRect().height / scale,
          shown: body.checkVisibility(),
          inside: b.left >= s.left - 1 && b.right <= s.right + 1 && b.top >= s.top - 1 && b.bottom <= s.bottom + 1,
          px: parseFloat(getComputedStyle(body).fontSize) / 1,
          expanded: box.querySelector('.box-toggle')?.getAttribute('aria-expanded'),
          text: body.textContent ?? '',
        };
      }),
    };
  }, CUR);

describeBrowser('정정 and 추가 boxes', () => {
  test('on the projector: a chip; I or a click opens it over the text, inside the slide; leaving closes it', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const n = await slideNumber(page, 'quat-negation');
    await page.evaluate((k) => (location.hash = `#/${k}`), n);
    await expect.poll(() => currentSlide(page)).toBe(n);
    await page.locator(`${CUR} .box-toggle`).first().waitFor();
    const closed = await boxes(page);
    expect(closed.list.map((b) => b.kind)).toEqual(['added', 'erratum']);
    for (const b of closed.list) {
      expect(b.shown).toBe(false);
      expect(b.height).toBeLessThan(48);
      expect(b.expanded).toBe('false');
    }
    await page.keyboard.press('i');
    const open = await boxes(page);
    for (const b of open.list) {
      expect(b.shown, b.kind).toBe(true);
      expect(b.inside, `${b.kind} inside the slide`).toBe(true);
      expect(b.px).toBeGreaterThanOrEqual(16);
      expect(b.expanded).toBe('true');
    }
    expect(open.scrolls).toBe(false);
    await page.screenshot({ path: '/tmp/boxes-open.png' });
    // A click on a chip closes that box alone.
    await page.locator(`${CUR} .erratum .box-toggle`).click();
    expect((await boxes(page)).list.map((b) => b.shown)).toEqual([true, false]);
    // Leaving the slide closes its boxes.
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowLeft');
    await expect.poll(() => currentSlide(page)).toBe(n);
    expect((await boxes(page)).list.map((b) => b.shown)).toEqual([false, false]);
  });

  test('the phone shows every box whole; the presenter’s notes carry the text', async ({ decks }) => {
    const { page: desk } = await decks.open('#/1');
    const n = await slideNumber(desk, 'quat-negation');
    await desk.evaluate((k) => (location.hash = `#/${k}`), n);
    const { presenter } = await decks.openPresenter(desk);
    // Words of that slide's 정정 box (slides/08-quaternion.md).
    const text = '사원수로서는';
    expect((await boxes(desk)).list.find((b) => b.kind === 'erratum')!.text).toContain(text);
    await expect.poll(() => presenter.locator('.presenter-notes-body').innerText(), { timeout: 10_000 }).toContain(text);
    const { page: phone } = await decks.open(`#/${n}`, { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });
    const body = phone.locator(`section[data-slide="${n}"] .erratum .box-body`);
    await body.scrollIntoViewIfNeeded();
    expect(await body.isVisible()).toBe(true);
    expect(await body.innerText()).toContain(text);
  });
});
