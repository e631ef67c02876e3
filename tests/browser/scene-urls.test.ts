// A scene's URL reproduces what was shown (issue 11): the state in `#/N?key=value` after a
// reload, for euler-gimbal's lock demo and spline-paths' edited keyframes.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, openDeck, useBrowser, waitSceneReady } from './harness';

/** The slide whose scene has these directive params (a substring of data-params). */
const slideWith = (page: Page, id: string, params: string) =>
  page.evaluate(
    ([i, p]) =>
      Number(
        Array.from(document.querySelectorAll('section[data-slide]'))
          .find((s) => s.querySelector(`[data-scene="${i}"]`)?.getAttribute('data-params')?.includes(p))
          ?.getAttribute('data-slide') ?? 0,
      ),
    [id, params] as const,
  );

const readout = (page: Page) => page.locator('section[aria-current="page"] .scene-readout').innerText();
const slider = (page: Page, name: string) =>
  page
    .locator('section[aria-current="page"] .lil-controller')
    .filter({ has: page.locator('.lil-name', { hasText: new RegExp(`^${name}`) }) })
    .locator('input')
    .last();

/** The scene has drawn and the fonts are in (nothing is still loading when the test reloads). */
async function settled(page: Page): Promise<void> {
  await waitSceneReady(page);
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
}

describeBrowser('scene URLs', () => {
  const browser = useBrowser();

  it('euler-gimbal demo=lock: a reload shows the URL’s a1 = 45, not the lock pose', async () => {
    const first = await openDeck(browser(), '#/1');
    const n = await slideWith(first.page, 'euler-gimbal', '"demo":"lock"');
    await first.context.close();
    expect(n).toBeGreaterThan(0);
    const { page, context, problems } = await openDeck(browser(), `#/${n}?a1=45`);
    await settled(page);
    expect(await slider(page, 'a1').inputValue()).toBe('45');
    expect(await readout(page)).toContain('Ry(45°)');
    expect(page.url()).toContain('a1=45');
    // A change is saved; reloading that URL shows the same state again.
    await slider(page, 'a0').fill('10');
    await slider(page, 'a0').press('Enter');
    await page.waitForFunction(() => location.hash.includes('a0=10'));
    await page.reload({ waitUntil: 'load' });
    await settled(page);
    expect(await slider(page, 'a0').inputValue()).toBe('10');
    expect(await slider(page, 'a1').inputValue()).toBe('45');
    expect(await readout(page)).toContain('Rz(10°) Ry(45°)');
    expect(problems).toEqual([]);
    await context.close();
  });
});
