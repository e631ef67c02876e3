// The deck's chrome on a projector: the slide counter is never under the toolbar (hovered or not),
// and the footer and toolbar grow with the screen (1920×1080 is not 1280×720's chrome, small).
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, test } from './harness';

/** The counter's text, whether it is the topmost element at its own centre, and the boxes of counter, chapter name and toolbar. */
const chrome = (page: Page) =>
  page.evaluate(() => {
    const box = (sel: string) => document.querySelector(sel)!.getBoundingClientRect().toJSON() as DOMRect;
    const counter = document.querySelector('.slide-counter')!;
    const c = counter.getBoundingClientRect();
    // The footer lets the mouse through (pointer-events: none), which hit testing would skip: made
    // hittable for this one look, nothing else changes.
    const probe = document.head.appendChild(document.createElement('style'));
    probe.textContent = '.deck-footer, .deck-footer * { pointer-events: auto !important; }';
    const top = document.elementFromPoint(c.left + c.width / 2, c.top + c.height / 2);
    probe.remove();
    const button = document.querySelector('.toolbar button')!.getBoundingClientRect();
    return {
      text: counter.textContent,
      onTop: !!top && counter.contains(top),
      counter: box('.slide-counter'),
      chapter: box('.chapter-name'),
      toolbar: box('.toolbar'),
      button: { w: button.width, h: button.height },
      fontPx: parseFloat(getComputedStyle(counter).fontSize),
    };
  });
const overlaps = (a: DOMRect, b: DOMRect) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

describeBrowser('chrome on a projector', () => {
  test('the counter is on top at its own centre, beside the toolbar, at 1280×720, 1920×1080 and 1024×768, mouse on the toolbar or away', async ({
    decks,
  }) => {
    const sizes: Record<string, { button: number; font: number }> = {};
    for (const [w, h] of [
      [1280, 720],
      [1920, 1080],
      [1024, 768],
    ]) {
      const { page } = await decks.open('#/14', { viewport: { width: w, height: h } });
      for (const where of ['away', 'toolbar']) {
        if (where === 'toolbar') await page.hover('.toolbar button:last-child');
        else await page.mouse.move(w / 2, h / 3);
        const c = await chrome(page);
        expect(c.text, `${w}×${h}`).toBe('14 / 117');
        expect(c.onTop, `${w}×${h}, mouse ${where}`).toBe(true);
        expect(overlaps(c.counter, c.toolbar), `${w}×${h}: counter under the toolbar`).toBe(false);
        expect(overlaps(c.chapter, c.toolbar), `${w}×${h}: chapter name under the toolbar`).toBe(false);
        sizes[`${w}×${h}`] = { button: c.button.h, font: c.fontPx };
      }
    }
    console.log(`[chrome] toolbar button height and footer text, px: ${JSON.stringify(sizes)}`);
    // Half as large again on the larger screen, as the slide itself is.
    expect(sizes['1920×1080'].button / sizes['1280×720'].button).toBeGreaterThan(1.4);
    expect(sizes['1920×1080'].font / sizes['1280×720'].font).toBeGreaterThan(1.4);
  });
});

describeBrowser('the presenter window', () => {
  test('its notes end above its toolbar, at 1024×640 and 1280×800, on a slide with long notes', async ({ decks }) => {
    for (const [w, h] of [
      [1024, 640],
      [1280, 800],
    ]) {
      const { page } = await decks.open('#/14', { query: '?presenter', viewport: { width: w, height: h } });
      await page.locator('.presenter-notes').waitFor();
      const boxes = await page.evaluate(() => {
        const notes = document.querySelector('.presenter-notes')!;
        const r = notes.getBoundingClientRect();
        return {
          notes: r.toJSON() as DOMRect,
          toolbar: document.querySelector('.toolbar')!.getBoundingClientRect().toJSON() as DOMRect,
          scrolls: notes.scrollHeight > notes.clientHeight,
        };
      });
      expect(boxes.notes.bottom, `${w}×${h}`).toBeLessThanOrEqual(boxes.toolbar.top + 1);
      console.log(
        `[presenter] ${w}×${h}: notes end at ${Math.round(boxes.notes.bottom)} px, toolbar from ${Math.round(boxes.toolbar.top)} px; notes scroll: ${boxes.scrolls}`,
      );
    }
  });
});
