// The exercise cards under `?lang=en` (issue 28): no Hangul on a filled card or in its solution,
// no English word broken inside in the 4-column groups (a parse error's words go to the group's
// full-width line there), on the projected slide and on a phone.
import { expect } from 'vitest';
import type { Locator, Page } from 'playwright-core';
import { describeBrowser, exerciseSlide, test } from './harness';
import { midWordBreaks } from './measure';

async function cardOf(page: Page, id: string): Promise<Locator> {
  const n = await exerciseSlide(page, id);
  await page.evaluate((k) => (location.hash = `#/${k}`), n);
  const sel = `section[data-slide="${n}"] [data-exercise="${id}"]`;
  await page.waitForSelector(`${sel} .ex-card input`);
  return page.locator(sel);
}

async function typeInto(card: Locator, gid: string, values: readonly string[]): Promise<void> {
  const inputs = card.locator(`fieldset[data-group="${gid}"] input`);
  for (let i = 0; i < values.length; i++) await inputs.nth(i).fill(values[i]);
  await inputs.nth(values.length - 1).press('Enter');
}

describeBrowser('exercise cards in English', () => {
  for (const [where, options] of [
    ['on the projected slide', {}],
    ['on a phone', { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true }],
  ] as const) {
    test(`no Hangul and no word broken inside, with a parse error in a 4-column group (${where})`, async ({ decks }) => {
      const { page } = await decks.open('#/1', { ...options, query: '?lang=en' });
      for (const [id, gid, other] of [
        ['quat-from-axis-angle', 'q1', 'q2'],
        ['quat-compose', 'world', 'local'],
        ['quat-rotate-vector', 'q', 'rotated'],
      ] as const) {
        const card = await cardOf(page, id);
        await typeInto(card, gid, ['0.71', '0', '0', '0.7']);
        await typeInto(card, other, ['cos(']);
        const line = card.locator(`fieldset[data-group="${other}"] .ex-group-msg`);
        // The other group's first field: w of a quaternion, x of a vector.
        const first = id === 'quat-rotate-vector' ? 'x' : 'w';
        await expect.poll(() => line.innerText()).toBe(`⚠ ${first}: The expression is unfinished: a value is needed at the end`);
        await expect.poll(() => card.locator(`fieldset[data-group="${other}"] .ex-feedback`).first().innerText()).toBe('⚠ Invalid');
        await card.getByRole('button', { name: 'Show solution' }).click();
        await card.locator('.ex-solution .ex-step').first().waitFor();
        expect(await card.innerText(), id).not.toMatch(/[\uac00-\ud7a3]/);
        expect(await page.evaluate(midWordBreaks, { selector: `[data-exercise="${id}"]`, latin: true }), id).toEqual([]);
      }
    });
  }
});
