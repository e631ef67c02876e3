// The scene state in the URL is live: a query edited by hand on the current slide, or back and
// forward between two states of one slide, moves the scene there (issue 11); values off a
// slider's end are clamped to it.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { currentSlide, deckQuiet, describeBrowser, gotoScene, sceneSlides, test, waitSceneReady } from './harness';

/** The current slide's control labelled `name` (lil-gui labels its inputs by their names). */
const control = (page: Page, name: string) => page.locator('section[aria-current="page"]').getByLabel(name, { exact: true }).first();
/** The value shown in the current slide's slider labelled `name` (lil-gui's number box). */
const slider = (page: Page, name: string) => control(page, name).inputValue().then(Number);
/** The option shown by the current slide's dropdown labelled `name`. */
const option = (page: Page, name: string) =>
  control(page, name).evaluate((s: HTMLSelectElement) => s.selectedOptions[0]?.textContent ?? '');

/** The current slide's readout text. */
const readout = (page: Page) => page.locator('section[aria-current="page"] .scene-readout').first().innerText();

describeBrowser('the scene state in a live URL', () => {
  test('an edited query on the current slide, and back/forward between two of its states, move the scene there', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const slide = (await sceneSlides(page)).find((s) => s.id === 'slerp-movers')!.slide;
    const go = (q: string) => page.evaluate((h) => (location.hash = h), `#/${slide}${q}`);
    await go('');
    await waitSceneReady(page);
    const t = () => slider(page, 'v (testValue)');
    const initial = await t();
    const readAtStart = await readout(page);

    await go('?t=0.9');
    await expect.poll(t).toBe(0.9);
    await expect.poll(() => readout(page)).not.toBe(readAtStart);
    await go('?t=0.2&mode=nlerp');
    await expect.poll(t).toBe(0.2);
    expect(await option(page, '보간 방법')).toMatch(/^nlerp/);

    await page.goBack();
    await expect.poll(t).toBe(0.9);
    expect(await option(page, '보간 방법')).toMatch(/^slerp/);
    await page.goForward();
    await expect.poll(t).toBe(0.2);

    // A query taken away: the slide's own values again.
    await go('');
    await expect.poll(t).toBe(initial);
    await expect.poll(() => readout(page)).toBe(readAtStart);

    // Off the slider's ends: clamped to them, the URL left as typed until the scene is moved.
    await go('?t=7');
    await expect.poll(t).toBe(1);
    await go('?t=-3');
    await expect.poll(t).toBe(0);
    expect(await page.evaluate(() => document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide'))).toBe(
      String(slide),
    );
  });

  test('a state the scene saved itself does not remount it (the URL follows the scene, not the other way)', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    await gotoScene(page, 'slerp-movers');
    // Mark the mounted scene's controls: a remount would build new ones.
    await page
      .locator('section[aria-current="page"] .lil-gui')
      .first()
      .evaluate((el) => el.setAttribute('data-marker', 'first'));
    // Type into the slider's box: the scene writes t into the URL.
    const input = control(page, 'v (testValue)');
    await input.fill('0.35');
    await input.press('Enter');
    await page.waitForFunction(() => location.hash.includes('t=0.35'));
    await deckQuiet(page); // a remount, if the URL had set one off, would have happened
    // The same controls (not rebuilt by a remount), still at the value typed.
    expect(await page.locator('section[aria-current="page"] .lil-gui[data-marker="first"]').count()).toBe(1);
    expect(await slider(page, 'v (testValue)')).toBe(0.35);
  });

  test('a slide reached by key knows its own URL: the same address typed again does not remount its scene', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const slide = (await sceneSlides(page)).find((s) => s.id === 'slerp-movers')!.slide;
    await page.evaluate((h) => (location.hash = h), `#/${slide - 1}`);
    await page.waitForFunction(
      (k) => document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide') === String(k),
      slide - 1,
    );
    while ((await currentSlide(page)) !== slide) await page.keyboard.press('ArrowRight'); // its steps, then the slide
    await page.waitForFunction((k) => location.hash === `#/${k}`, slide);
    await waitSceneReady(page);
    await page
      .locator('section[aria-current="page"] .lil-gui')
      .first()
      .evaluate((el) => el.setAttribute('data-marker', 'first'));
    await page.evaluate((h) => (location.hash = h), `#/${slide}?`); // the same slide, its query empty as it was
    await deckQuiet(page); // the hashchange heard, and a remount, if it had set one off, done
    expect(await page.locator('section[aria-current="page"] .lil-gui[data-marker="first"]').count()).toBe(1);
  });

  test('a play stopped midway leaves t at its slider’s step in the URL, not 0.42773422222232654', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    await gotoScene(page, 'slerp-movers', '?t=0');
    const gui = page.locator('section[aria-current="page"] .lil-gui');
    await gui.getByRole('button', { name: /재생/ }).click();
    await expect.poll(() => slider(page, 'v (testValue)')).toBeGreaterThan(0.1); // midway
    await gui.getByRole('button', { name: /정지/ }).click();
    await page.waitForFunction(() => !['0', null].includes(new URLSearchParams(location.hash.split('?')[1] ?? '').get('t')));
    const t = new URLSearchParams((await page.evaluate(() => location.hash)).split('?')[1]).get('t')!;
    expect(t).toMatch(/^(0\.\d{1,2}|1)$/);
    expect(Number(t)).toBeGreaterThan(0);
    expect(await slider(page, 'v (testValue)')).toBe(Number(t));
  });
});
