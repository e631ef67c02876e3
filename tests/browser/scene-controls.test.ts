// Scene controls as a student uses them: a vec3 parameter's sliders (one per component) still drive
// the scene after Reset, and show the reset values.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, gotoScene, test } from './harness';

/** The number input of the current slide's control named `name`. */
const input = (page: Page, name: string) =>
  page.locator('section[aria-current="page"] .lil-gui .lil-controller', { hasText: name }).locator('input').first();

async function setNumber(page: Page, name: string, value: number): Promise<void> {
  await input(page, name).fill(String(value));
  await input(page, name).press('Enter');
}

/** Waits until the URL's query has `key=value` (or, with value null, no `key`). */
async function waitQuery(page: Page, key: string, value: string | null): Promise<void> {
  await page.waitForFunction(([k, v]) => new URLSearchParams(location.hash.split('?')[1] ?? '').get(k) === v, [key, value] as const, {
    timeout: 5_000,
  });
}

describeBrowser('scene controls', () => {
  const cases = [
    { id: 'homogeneous', key: 'translate', name: '이동 d 의 x', initial: '2', set: [-3, 1], first: '-3,0,1', after: '1,0,1' },
    {
      slide: 58,
      id: 'quaternion-box',
      key: 'axis',
      name: '축 r 의 x',
      initial: '0',
      set: [0.5, -0.25],
      first: '0.5,0,1',
      after: '-0.25,0,1',
    },
  ];
  for (const c of cases) {
    test(`${c.id}: after Reset, a vec3 slider shows the reset value and still moves the scene`, async ({ decks }) => {
      const { page } = await decks.open('#/1');
      await gotoScene(page, c.id);
      expect(await page.locator('section[aria-current="page"] [data-scene]').getAttribute('data-scene')).toBe(c.id);
      await setNumber(page, c.name, c.set[0]);
      await waitQuery(page, c.key, c.first);
      await page.locator('section[aria-current="page"] .lil-gui button', { hasText: '초기화' }).click();
      await waitQuery(page, c.key, null);
      expect(await input(page, c.name).inputValue()).toBe(c.initial);
      await setNumber(page, c.name, c.set[1]);
      await waitQuery(page, c.key, c.after);
    });
  }
});
