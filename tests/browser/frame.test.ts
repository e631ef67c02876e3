// The slide's frame follows the window: 16:9 (1280×720) on a wide screen, 4:3 (1024×768) on a 4:3
// projector, so the hall's old projector shows the slide at full size instead of letterboxed to
// 0.8×. The scene's controls float over its picture there, closed until opened; print stays the
// 16:9 page; a phone's reading layout has no frame; the overview's thumbnails take the frame's shape.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, imagePixels, differingPixels, sceneSettled, slideReady, test } from './harness';

const CUR = 'section[aria-current="page"]';

/** The page's frame name, the slide's box on screen, its scale and its text's fit. */
const frame = (page: Page) =>
  page.evaluate((cur) => {
    const s = document.querySelector<HTMLElement>(cur)!;
    const r = s.getBoundingClientRect();
    return {
      frame: document.documentElement.dataset.frame ?? 'wide',
      box: { w: Math.round(r.width), h: Math.round(r.height) },
      layout: { w: s.offsetWidth, h: s.offsetHeight },
      fit: s.style.getPropertyValue('--fit') || '1',
    };
  }, CUR);

const settle = (page: Page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

describeBrowser('the slide frame: 16:9 or 4:3', () => {
  test('a 4:3 window lays the slide out in 1024×768 at full size; back at 16:9 the slide is what it was', async ({ decks }) => {
    const { page } = await decks.open('#/45');
    await slideReady(page, 45);
    await sceneSettled(page);
    expect(await frame(page)).toMatchObject({ frame: 'wide', box: { w: 1280, h: 720 }, layout: { w: 1280, h: 720 } });
    const before = await imagePixels(page, await page.locator(CUR).screenshot());
    await page.setViewportSize({ width: 1024, height: 768 });
    await page.waitForFunction(() => document.documentElement.dataset.frame === 'tall');
    await sceneSettled(page);
    expect(await frame(page)).toMatchObject({ frame: 'tall', box: { w: 1024, h: 768 }, layout: { w: 1024, h: 768 } });
    // A 4:3 projector of another size: the same frame, scaled.
    await page.setViewportSize({ width: 1400, height: 1050 });
    await settle(page);
    expect(await frame(page)).toMatchObject({ frame: 'tall', box: { w: 1400, h: 1050 }, layout: { w: 1024, h: 768 } });
    // A 16:10 laptop keeps 16:9, scaled to the width.
    await page.setViewportSize({ width: 1280, height: 800 });
    await settle(page);
    expect(await frame(page)).toMatchObject({ frame: 'wide', box: { w: 1280, h: 720 } });
    await page.setViewportSize({ width: 1280, height: 720 });
    await sceneSettled(page);
    const after = await imagePixels(page, await page.locator(CUR).screenshot());
    const diff = differingPixels(before, after, 8);
    console.log(`[frame] #/45 after 16:9 → 4:3 → 16:10 → 16:9: ${diff} of ${before.width * before.height} pixels differ`);
    expect(diff / (before.width * before.height)).toBeLessThan(0.002);
  });

  test('a dense slide is measured again for the 4:3 frame: its text fits there without shrinking below 20 px', async ({ decks }) => {
    const { page } = await decks.open('#/45', { viewport: { width: 1024, height: 768 } });
    await slideReady(page, 45); // its content in (a deep link's chunk may come after the deck is ready)
    await settle(page);
    const sizes = await page.evaluate((cur) => {
      const s = document.querySelector<HTMLElement>(cur)!;
      const text = s.querySelector<HTMLElement>('.slide-text')!;
      const items = Array.from(s.querySelectorAll<HTMLElement>('.slide-text li'));
      return {
        overflow: text.scrollHeight - text.clientHeight,
        smallest: Math.min(...items.map((li) => parseFloat(getComputedStyle(li).fontSize))),
      };
    }, CUR);
    expect(sizes.overflow).toBeLessThanOrEqual(1);
    expect(sizes.smallest).toBeGreaterThanOrEqual(20);
  });

  test('in the 4:3 frame the controls float closed over the picture, clear of the focus button; opened, they lie inside the panel and work', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/14', { viewport: { width: 1024, height: 768 } });
    await slideReady(page, 14); // its scene mounted (settled alone may come before the mount under load)
    await sceneSettled(page);
    const boxes = () =>
      page.evaluate((cur) => {
        const box = (sel: string) => document.querySelector(`${cur} ${sel}`)!.getBoundingClientRect().toJSON() as DOMRect;
        const gui = document.querySelector(`${cur} .scene-gui`)!;
        return {
          gui: box('.scene-gui'),
          closed: gui.classList.contains('lil-closed'),
          host: box('.scene-host'),
          focus: box('.scene-focus'),
          view: box('.scene-viewport'),
          readout: box('.scene-readout'),
        };
      }, CUR);
    const inside = (a: DOMRect, b: DOMRect) =>
      a.left >= b.left - 1 && a.right <= b.right + 1 && a.top >= b.top - 1 && a.bottom <= b.bottom + 1;
    const overlaps = (a: DOMRect, b: DOMRect) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    const closed = await boxes();
    expect(closed.closed).toBe(true);
    expect(inside(closed.gui, closed.view)).toBe(true);
    expect(overlaps(closed.gui, closed.focus)).toBe(false);
    // The readout has the panel's width, the controls out of its way.
    expect(closed.readout.width).toBeGreaterThan(closed.host.width * 0.85);
    await page.locator(`${CUR} .scene-gui .lil-title`).first().click();
    // lil-gui opens at the next frame (its class changes there; until then the closed controls
    // scroll nothing), then animates the opening (its children clip meanwhile): settled, nothing
    // scrolls or is cut.
    await expect.poll(async () => (await boxes()).closed).toBe(false);
    const scrolls = () =>
      page.evaluate(
        (cur) =>
          Array.from(document.querySelectorAll<HTMLElement>(`${cur} .scene-controls, ${cur} .scene-controls *`)).filter(
            (el) => el.scrollHeight > el.clientHeight + 1 && /auto|hidden|scroll/.test(getComputedStyle(el).overflowY),
          ).length,
        CUR,
      );
    await expect.poll(scrolls).toBe(0);
    const open = await boxes();
    expect(open.closed).toBe(false);
    expect(inside(open.gui, open.host)).toBe(true);
    const readout = () => page.locator(`${CUR} .scene-readout`).innerText();
    const was = await readout();
    const track = page.locator(`${CUR} .scene-gui .lil-slider`).nth(2); // t
    // Where the slider is once it stays put (on a loaded machine lil-gui's opening may still move it).
    let r = (await track.boundingBox())!;
    for (let same = 0; same < 2;) {
      await page.waitForTimeout(100);
      const b = (await track.boundingBox())!;
      same = b.x === r.x && b.y === r.y && b.width === r.width ? same + 1 : 0;
      r = b;
    }
    await page.mouse.move(r.x + r.width * 0.5, r.y + r.height / 2);
    await page.mouse.down();
    await page.mouse.move(r.x + r.width * 0.9, r.y + r.height / 2, { steps: 4 });
    await page.mouse.up();
    await expect.poll(readout).not.toBe(was);
  });

  test('print from a 4:3 window is the 16:9 page; a phone reading the deck has no frame; the overview takes the frame’s shape', async ({
    decks,
  }) => {
    // Printing from the browser's menu: beforeprint lays the deck out for paper, afterprint back.
    const print = await decks.open('#/14', { viewport: { width: 1024, height: 768 } });
    expect(await frame(print.page)).toMatchObject({ frame: 'tall', layout: { w: 1024, h: 768 } });
    await print.page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
    expect(await frame(print.page)).toMatchObject({ frame: 'wide', layout: { w: 1280, h: 720 } });
    await print.page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
    expect(await frame(print.page)).toMatchObject({ frame: 'tall', layout: { w: 1024, h: 768 } });
    const phone = await decks.open('#/14', { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });
    expect(await phone.page.evaluate(() => document.documentElement.dataset.frame ?? 'none')).toBe('none');
    const { page } = await decks.open('#/14', { viewport: { width: 1024, height: 768 } });
    await page.keyboard.press('o');
    const thumb = await page.evaluate(() => {
      const f = document.querySelector('.overview-frame')!.getBoundingClientRect();
      const t = document.querySelector('.overview-frame .thumb')!.getBoundingClientRect();
      return { ratio: f.width / f.height, tw: t.width / f.width, th: t.height / f.height };
    });
    expect(thumb.ratio).toBeCloseTo(4 / 3, 1);
    expect(thumb.tw).toBeCloseTo(1, 1);
    expect(thumb.th).toBeCloseTo(1, 1);
  });
});
