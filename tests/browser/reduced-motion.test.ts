// prefers-reduced-motion, counted in animation frames: after a change settles — a slide move, a
// scene's play pressed, the view dragged, a move on the phone's scrolling page — no animation frame
// runs any more (every requestAnimationFrame callback the page runs is counted), and the laser
// leaves no trail. Each has its control without the preference, which does animate.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { currentSlide, deckQuiet, describeBrowser, goTo, gotoScene, imagePixels, test, type OpenOptions } from './harness';

const CUR = 'section[aria-current="page"]';
const phone = { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true } as const;

/** Counts the animation-frame callbacks the page runs (window.__frames), from before its own scripts. */
function countFrames(): void {
  const g = globalThis as unknown as { __frames: number };
  g.__frames = 0;
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) =>
    raf((t) => {
      g.__frames++;
      cb(t);
    });
}

/** Animation frames the page runs in `ms` of stillness (the test touches nothing meanwhile). */
async function framesIn(page: Page, ms = 1000): Promise<number> {
  await page.evaluate(() => ((globalThis as unknown as { __frames: number }).__frames = 0));
  await page.waitForTimeout(ms);
  return page.evaluate(() => (globalThis as unknown as { __frames: number }).__frames);
}

/** Frames in the second after `act`, once what it started has had `settle` ms (0: counted at once). */
async function framesAfter(page: Page, act: () => Promise<unknown>, settle: number): Promise<number> {
  await act();
  if (settle) {
    await page.waitForTimeout(settle);
    await deckQuiet(page);
  }
  return framesIn(page);
}

const playButton = (page: Page) => page.locator(`${CUR} .scene-controls button`, { hasText: '재생' }).first();

describeBrowser('reduced motion, in animation frames', () => {
  for (const reduce of [true, false]) {
    const options: OpenOptions = { init: countFrames, ...(reduce ? { reducedMotion: 'reduce' } : {}) };
    const name = reduce ? 'with reduced motion' : 'without it (the control)';

    test(`${name}: a slide move, a play and a drag of the view ${reduce ? 'leave no frame behind' : 'animate'}`, async ({ decks }) => {
      const { page } = await decks.open('#/1', options);
      // A move to a scene slide (from the one before it): once it has drawn, nothing more.
      const n = await gotoScene(page, 'slerp-movers');
      await goTo(page, n - 1);
      await deckQuiet(page);
      const afterMove = await framesAfter(page, () => goTo(page, n), 600);
      expect(await currentSlide(page)).toBe(n);
      // Play: with reduced motion it jumps to its end (v = 1), drawn once; the control plays for seconds.
      await deckQuiet(page);
      const playing = await framesAfter(page, () => playButton(page).click(), reduce ? 300 : 0);
      if (reduce) {
        expect(afterMove, 'frames after a move').toBe(0);
        expect(playing, 'frames after play').toBe(0);
        expect(await page.evaluate(() => location.hash)).toMatch(/[?&]t=1(&|$)/);
      } else expect(playing, 'a play animates').toBeGreaterThan(20);
      // A drag of the 3D view: without damping it stops where the pointer let go.
      await page.waitForTimeout(reduce ? 0 : 3500); // the control's play runs out first
      await deckQuiet(page);
      const box = (await page.locator(`${CUR} .scene-viewport`).boundingBox())!;
      const afterDrag = await framesAfter(
        page,
        async () => {
          await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
          await page.mouse.down();
          await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.45, { steps: 4 });
          await page.mouse.up();
        },
        0,
      );
      if (reduce) expect(afterDrag, 'frames after a drag').toBe(0);
      else expect(afterDrag, 'the view glides on after a drag (damping)').toBeGreaterThan(5);
    });

    test(`${name}: the laser ${reduce ? 'leaves no trail and no frame' : 'draws a fading trail'}`, async ({ decks }) => {
      const { page } = await decks.open('#/3', options);
      await deckQuiet(page);
      await page.keyboard.press('l');
      await page.mouse.move(300, 300);
      await page.mouse.move(700, 420, { steps: 8 });
      // The trail as it is when the pointer stops; then the frames of the second after (with reduced
      // motion once the last move's frame has run; the control's trail fades over that second).
      const url = await page.locator('.laser-trail').evaluate((c: HTMLCanvasElement) => c.toDataURL());
      if (reduce) await page.waitForTimeout(300);
      const frames = await framesIn(page);
      const trail = await imagePixels(page, url);
      let drawn = 0;
      for (let i = 3; i < trail.data.length; i += 4) if (trail.data[i] > 0) drawn++;
      if (reduce) {
        expect(drawn, 'trail pixels').toBe(0);
        expect(frames, 'frames after the pointer stopped').toBe(0);
      } else {
        expect(drawn, 'trail pixels').toBeGreaterThan(500);
        expect(frames, 'the trail fades frame by frame').toBeGreaterThan(10);
      }
      await page.keyboard.press('l');
    });

    // The phone's move: a jump, then nothing (headless Chromium may draw a smooth scroll at once, so
    // the control, a smooth scroll asked for, is a11y.test.ts's, which records the scrolls asked for).
    if (reduce)
      test(`${name}: a move on the phone's page jumps, leaving no frame behind`, async ({ decks }) => {
        const { page } = await decks.open('#/1', { ...phone, ...options });
        await deckQuiet(page);
        const frames = await framesAfter(page, () => page.keyboard.press('ArrowRight'), 600);
        await expect.poll(() => currentSlide(page)).toBe(2);
        expect(frames, 'frames after the jump').toBe(0);
      });
  }
});
