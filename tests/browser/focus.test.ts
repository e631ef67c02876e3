// Focus a scene (issue 9, part 3): Z or the panel's button makes the scene fill the slide, drawn
// again at that size (its drawing buffer grows), with larger readouts and controls; the scene is
// the same object with the same state; Esc or Z returns; leaving the slide returns; ink still
// draws over it; the presenter window's preview follows and its Z toggles the audience's focus;
// axe finds nothing serious in focus mode.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import {
  axeSerious,
  deckUrl,
  describeBrowser,
  gotoScene,
  holdSession,
  pixelSpread,
  sceneSettled,
  SESSION_CHUNK,
  slideReady,
  test,
} from './harness';
import { boxOf, drag, inkCount, path } from './pointer-input';

const CUR = 'section[aria-current="page"]';

/** What focus changes and what it must keep, read from the audience window. */
const look = (page: Page) =>
  page.evaluate(() => {
    const sec = document.querySelector<HTMLElement>('section[aria-current="page"]')!;
    const host = sec.querySelector<HTMLElement>('.scene-host')!;
    const canvas = host.querySelector<HTMLCanvasElement>('.scene-canvas');
    const r = host.getBoundingClientRect();
    const s = sec.getBoundingClientRect();
    const w = window as unknown as { __viewportMark?: Element };
    const viewport = host.querySelector('.scene-viewport')!;
    w.__viewportMark ??= viewport;
    const gui = host.querySelector('.lil-gui .lil-name');
    return {
      focus: document.body.classList.contains('mode-focus'),
      buffer: canvas ? [canvas.width, canvas.height] : null,
      css: canvas ? [canvas.clientWidth, canvas.clientHeight] : null,
      share: (r.width * r.height) / (s.width * s.height),
      sameViewport: w.__viewportMark === viewport,
      readout: host.querySelector('.scene-readout')?.textContent ?? '',
      textPx: parseFloat(getComputedStyle(host).fontSize),
      guiPx: gui ? parseFloat(getComputedStyle(gui).fontSize) : 0,
      query: location.hash,
      pressed: sec.querySelector('.scene-focus')?.getAttribute('aria-pressed') ?? null,
    };
  });

describeBrowser('focus a scene', () => {
  test('Z: the scene fills the slide, drawn again at that size, same scene and state; Esc, Z and the button return', async ({ decks }) => {
    const { page, context } = await decks.open('#/1');
    await gotoScene(page, 'axis-angle', '?theta=135&p=1,0.5,0');
    await sceneSettled(page);
    const before = await look(page);
    expect(before.focus).toBe(false);
    expect(before.readout).toContain('135');
    expect(before.pressed).toBe('false');
    const statsBefore = await page.evaluate(() =>
      (globalThis as unknown as { __orientation: { stats(): { mounted: number } } }).__orientation.stats(),
    );

    await page.keyboard.press('z');
    await expect.poll(async () => (await look(page)).buffer?.[0] ?? 0).toBeGreaterThan(before.buffer![0] * 1.3);
    const on = await look(page);
    expect(on.focus).toBe(true);
    expect(on.pressed).toBe('true');
    // It covers the slide (but the footer strip), and its drawing buffer is its new size, not a stretched picture.
    expect(on.share).toBeGreaterThan(0.85);
    expect(on.buffer![0]).toBe(Math.floor(on.css![0]));
    expect(on.buffer![1]).toBe(Math.floor(on.css![1]));
    expect(on.buffer![1]).toBeGreaterThan(before.buffer![1]);
    expect(await pixelSpread(page, `${CUR} .scene-viewport`)).toBeGreaterThan(8);
    // The same mounted scene with the same state, readouts and controls larger.
    expect(on.sameViewport).toBe(true);
    expect(on.readout).toBe(before.readout);
    expect(on.query).toBe(before.query);
    expect(on.textPx).toBeGreaterThan(before.textPx * 1.15);
    expect(on.guiPx).toBeGreaterThan(before.guiPx * 1.2);
    expect(
      await page.evaluate(() => (globalThis as unknown as { __orientation: { stats(): { mounted: number } } }).__orientation.stats()),
    ).toMatchObject({ mounted: statsBefore.mounted });

    // A stylus still draws over the focused scene.
    const view = await boxOf(page, `${CUR} .scene-viewport`);
    await drag(context, page, 'pen', path(view.at(0.2, 0.3), view.at(0.6, 0.5)));
    await expect.poll(() => inkCount(page, CUR)).toBe(1);

    // Esc returns (and does not open the overview); the buffer shrinks back to the panel's size.
    // With draw mode turned on since, Esc leaves the newer mode first (draw), then focus.
    await page.keyboard.press('d');
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => document.body.classList.contains('mode-drawing'))).toBe(false);
    expect((await look(page)).focus).toBe(true);
    await page.keyboard.press('Escape');
    await expect.poll(async () => (await look(page)).buffer?.[0]).toBe(before.buffer![0]);
    const off = await look(page);
    expect(off.focus).toBe(false);
    expect(off.readout).toBe(before.readout);
    expect(off.sameViewport).toBe(true);
    expect(await page.locator('.overview').isHidden()).toBe(true);
    // Z twice, then the button.
    await page.keyboard.press('z');
    await expect.poll(async () => (await look(page)).focus).toBe(true);
    await page.keyboard.press('Z');
    await expect.poll(async () => (await look(page)).focus).toBe(false);
    await page.click(`${CUR} .scene-focus`);
    await expect.poll(async () => (await look(page)).focus).toBe(true);
    await page.click(`${CUR} .scene-focus`);
    await expect.poll(async () => (await look(page)).focus).toBe(false);
    // Leaving the slide leaves focus; a slide without a scene ignores Z.
    await page.keyboard.press('z');
    await expect.poll(async () => (await look(page)).focus).toBe(true);
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => page.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(false);
    await page.evaluate(() => (location.hash = '#/2'));
    await page.keyboard.press('z');
    expect(await page.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(false);
  });

  test("a scene focused before the windows' session is in stays focused when it comes, and the presenter window sees it", async ({
    decks,
  }) => {
    const { page } = await decks.page({ viewport: { width: 1280, height: 720 } });
    const release = await holdSession(page); // until Z is pressed
    await page.goto(deckUrl('#/14'), { waitUntil: 'load' });
    await slideReady(page, 14);
    await page.keyboard.press('z');
    const focused = () => page.evaluate(() => document.body.classList.contains('mode-focus'));
    expect(await focused()).toBe(true);
    const loaded = page.waitForResponse(SESSION_CHUNK);
    release();
    await loaded;
    // The presenter window, opened now, is told of the focus (the session carries it); the window keeps it.
    const { presenter } = await decks.openPresenter(page);
    await expect.poll(() => presenter.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(true);
    expect(await focused()).toBe(true);
  });

  test('the presenter window follows: its preview shows the focused scene filling the slide, and its Z toggles it', async ({ decks }) => {
    const { page, context } = await decks.open('#/1');
    await gotoScene(page, 'quaternion-box');
    const { presenter } = await decks.openPresenter(page);
    const FRAME = '.presenter-current .presenter-frame';
    const previewShare = () =>
      presenter.evaluate((f) => {
        const frame = document.querySelector(f)!.getBoundingClientRect();
        const r = document.querySelector(`${f} .thumb .slide-scene`)?.getBoundingClientRect();
        return r ? (r.width * r.height) / (frame.width * frame.height) : 0;
      }, FRAME);
    const small = await previewShare();
    expect(small).toBeLessThan(0.6);
    await page.bringToFront();
    await page.keyboard.press('z');
    await expect.poll(() => presenter.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(true);
    await expect.poll(previewShare).toBeGreaterThan(0.85);
    // The presenter's Z brings the audience's scene back, and the preview with it.
    await presenter.bringToFront();
    await presenter.keyboard.press('z');
    await expect.poll(() => page.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(false);
    await expect.poll(() => presenter.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(false);
    await presenter.keyboard.press('z');
    await expect.poll(() => page.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(true);
    // A presenter opened while a scene is focused is told at once.
    await presenter.close();
    const again = await context.newPage();
    await again.goto(deckUrl('#/1', 'presenter'));
    await again.locator('.presenter').waitFor();
    await expect.poll(() => again.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(true);
  });

  test('axe: nothing serious in focus mode', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    await gotoScene(page, 'euler-gimbal');
    await page.keyboard.press('z');
    await expect.poll(() => page.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(true);
    await sceneSettled(page); // drawn again at its focused size
    expect(await axeSerious(page, { include: [CUR, '.toolbar'] })).toEqual([]);
  });
});
