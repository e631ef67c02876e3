// Exercise progress in the browser: a save keeps data this build does not know, a full storage is
// said once, and two tabs saving at once both keep their answers.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, exerciseSlide, test } from './harness';

const KEY = 'orientation:exercises:v1';

/**
 * Opens exercise `id`'s slide, types a (wrong but well-formed) answer into its first field, on
 * Enter, and waits for the card's verdict on it (the card records the attempt as it judges).
 */
async function answer(page: Page, id: string, value = '1'): Promise<void> {
  const n = await exerciseSlide(page, id);
  await page.evaluate((k) => (location.hash = `#/${k}`), n);
  const input = page.locator(`section[data-slide="${n}"] [data-exercise="${id}"] .ex-card input`).first();
  await input.fill(value);
  await input.evaluate((el) => el.removeAttribute('aria-invalid'));
  await input.press('Enter');
  await expect.poll(() => input.getAttribute('aria-invalid')).not.toBeNull();
}

const stored = (page: Page) => page.evaluate((k) => JSON.parse(localStorage.getItem(k) ?? '{}'), KEY);

describeBrowser('exercise progress', () => {
  test('keeps unknown exercises and fields when it saves', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const before = {
      'quat-from-the-future': { attempted: [4], solved: [4], streak: 3 },
      'quat-basics': { attempted: [7], solved: [], hintsUsed: 2 },
    };
    await page.evaluate(([k, v]) => localStorage.setItem(k, v), [KEY, JSON.stringify(before)]);
    await answer(page, 'quat-basics');
    await expect.poll(() => stored(page).then((s) => s['quat-basics']?.attempted), { timeout: 10_000 }).toEqual([7, 0]);
    const after = await stored(page);
    expect(after['quat-from-the-future']).toEqual(before['quat-from-the-future']);
    expect(after['quat-basics'].hintsUsed).toBe(2);
  });

  test(`says "진도를 저장할 수 없습니다" once when storage is full`, async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const filled = await page.evaluate(() => {
      // Fill this origin's storage to its quota with junk keys.
      let chunk = 'x'.repeat(1 << 20);
      let n = 0;
      while (chunk.length > 16) {
        try {
          localStorage.setItem(`junk:${n++}`, chunk);
        } catch {
          chunk = chunk.slice(chunk.length / 2);
        }
      }
      return n;
    });
    expect(filled).toBeGreaterThan(2);
    const notice = page.locator('.deck-notice', { hasText: '진도를 저장할 수 없습니다' });
    await answer(page, 'quat-basics');
    await notice.waitFor({ timeout: 5000 });
    await answer(page, 'quat-basics', '2');
    await answer(page, 'angle-lerp');
    expect(await notice.count()).toBe(1);
    // Readable where it is: inside the window, text at least 16 px.
    const box = (await notice.boundingBox())!;
    expect(box.y + box.height).toBeLessThanOrEqual(720);
    expect(box.x).toBeGreaterThanOrEqual(0);
    expect(await notice.evaluate((el) => parseFloat(getComputedStyle(el).fontSize))).toBeGreaterThanOrEqual(16);
    // Closed, it stays closed for the visit.
    await notice.getByRole('button', { name: '닫기' }).click();
    await answer(page, 'quat-basics', '3');
    expect(await notice.count()).toBe(0);
  });

  test('two tabs saving at once lose nothing: a save that dropped the other tab’s answer is merged back', async ({ decks }) => {
    const { page: a, context } = await decks.open('#/1');
    const b = await context.newPage();
    await b.goto(a.url());
    await b.waitForFunction(() => document.body.classList.contains('mode-ready'));
    // Tab B read the progress before tab A saved…
    const seenByB = await stored(b);
    await answer(a, 'quat-basics');
    await expect.poll(() => stored(a).then((s) => Boolean(s['quat-basics'])), { timeout: 10_000 }).toBe(true);
    // …and saves its own answer over it, as a save racing A's would.
    await b.evaluate(
      ([k, v]) => localStorage.setItem(k, v),
      [KEY, JSON.stringify({ ...seenByB, 'angle-lerp': { attempted: [0], solved: [] } })],
    );
    await expect.poll(() => stored(b).then((s) => Object.keys(s).sort()), { timeout: 10_000 }).toEqual(['angle-lerp', 'quat-basics']);
    expect((await stored(b))['quat-basics'].attempted).toEqual([0]);
  });
});
