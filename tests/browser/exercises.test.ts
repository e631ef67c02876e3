// Exercise cards in the production build: type a wrong answer, see the Korean hint and
// aria-invalid; type a right one, see it accepted; −q accepted; worked solution; new variant;
// progress kept across a reload; typing never moves the deck.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { AxeBuilder } from '@axe-core/playwright';
import { currentSlide, describeBrowser, exerciseSlide, test } from './harness';

async function openExercise(page: Page, id: string): Promise<number> {
  const n = await exerciseSlide(page, id);
  await page.evaluate((k) => (location.hash = `#/${k}`), n);
  await page.waitForSelector(`section[data-slide="${n}"] [data-exercise="${id}"] .ex-card input`);
  return n;
}

describeBrowser('exercise cards', () => {
  test('quat-basics: a wrong answer gets a Korean hint and aria-invalid, a right one is accepted', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const n = await openExercise(page, 'quat-basics');
    const card = page.locator(`section[data-slide="${n}"] [data-exercise="quat-basics"]`);
    const norm = card.getByLabel('|q| (크기)');
    const feedback = card.locator(`#${await norm.getAttribute('aria-describedby').then((d) => (d ?? '').split(' ')[0])}`);
    const live = card.locator('.ex-card > [aria-live="polite"]');

    // Bad input: a parse error in Korean, next to the field, announced.
    await norm.click();
    await norm.pressSequentially('abc');
    await expect.poll(() => norm.getAttribute('aria-invalid')).toBe('true');
    await expect.poll(() => feedback.innerText()).toMatch(/알 수 없는 이름/);

    // A wrong number, checked as typed (debounced), without pressing Enter.
    await norm.fill('');
    await norm.pressSequentially('4');
    await expect.poll(() => norm.getAttribute('aria-invalid')).toBe('true');
    await expect.poll(() => feedback.innerText()).toMatch(/다시 계산해 보세요/);
    await expect.poll(() => live.innerText()).toMatch(/틀림/);

    // The right answer as an expression, on Enter.
    await norm.fill('√9');
    await norm.press('Enter');
    await expect.poll(() => norm.getAttribute('aria-invalid')).toBe('false');
    await expect.poll(() => feedback.innerText()).toContain('✓');
    await expect.poll(() => live.innerText()).toMatch(/정답/);

    // Digits and Enter typed into the card did not move the deck.
    expect(await currentSlide(page)).toBe(n);

    // A whole quaternion: q' = (2/3, 2/3, 0, 1/3).
    const qn = card.locator('fieldset[data-group="normalized"]');
    const vals = ['2/3', '0.667', '0', '1/3'];
    for (let i = 0; i < 4; i++) await qn.locator('input').nth(i).fill(vals[i]);
    await qn.locator('input').nth(3).press('Enter');
    await expect.poll(() => qn.locator('.ex-group-msg').innerText()).toMatch(/정답/);
    expect(await qn.locator('input[aria-invalid="true"]').count()).toBe(0);

    // Progress is stored locally, per exercise.
    const stored = await page.evaluate(() => localStorage.getItem('orientation:exercises:v1'));
    expect(JSON.parse(stored ?? '{}')['quat-basics']?.attempted).toEqual([0]);
  });

  test('quat-rotate-vector: −q is accepted and the card says why; the worked solution renders with KaTeX', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const n = await openExercise(page, 'quat-rotate-vector');
    const card = page.locator(`section[data-slide="${n}"] [data-exercise="quat-rotate-vector"]`);
    const q = card.locator('fieldset[data-group="q"] input');
    const minusQ = ['-√3/2', '-√2/4', '0', '√2/4'];
    for (let i = 0; i < 4; i++) await q.nth(i).fill(minusQ[i]);
    await q.nth(3).press('Enter');
    await expect.poll(() => card.locator('fieldset[data-group="q"] .ex-group-msg').innerText()).toMatch(/같은 회전/);
    await expect(card.locator('.ex-note').innerText()).resolves.toMatch(/−q/);

    const p = card.locator('fieldset[data-group="rotated"] input');
    const pr = ['1/2 + √6/4', '1/2 - √6/2', '1.112'];
    for (let i = 0; i < 3; i++) await p.nth(i).fill(pr[i]);
    await p.nth(2).press('Enter');
    await expect.poll(() => card.locator('.ex-status').innerText()).toMatch(/모두 정답/);

    const show = card.getByRole('button', { name: '풀이 보기' });
    await show.click();
    await expect.poll(() => card.getByRole('button', { name: '풀이 숨기기' }).getAttribute('aria-expanded')).toBe('true');
    await card.locator('.ex-solution .katex').first().waitFor();
    expect(await card.locator('.ex-solution .ex-step').count()).toBeGreaterThan(4);
    expect(await card.locator('.ex-solution .katex-error').count()).toBe(0);

    // A new variant replaces the numbers and clears the answers.
    const before = await card.locator('.ex-prompt').innerText();
    await card.getByRole('button', { name: '새 문제' }).click();
    await expect.poll(() => card.locator('.ex-prompt').innerText()).not.toBe(before);
    expect(await card.locator('input').first().inputValue()).toBe('');
    expect(await card.locator('.ex-solution').isHidden()).toBe(true);

    // Progress survives a reload.
    await page.reload({ waitUntil: 'load' });
    await page.waitForSelector(`section[data-slide="${n}"] .ex-card`);
    await expect.poll(() => page.locator(`section[data-slide="${n}"] .ex-progress`).innerText()).toMatch(/푼 문제 1/);
  });

  for (const scheme of ['light', 'dark'] as const) {
    test(`axe: a filled card with its solution open has no violation on a phone (${scheme})`, async ({ decks }) => {
      const phone = { colorScheme: scheme, viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true } as const;
      const { page } = await decks.open('#/1', phone);
      const n = await exerciseSlide(page, 'quat-basics');
      await page.evaluate((k) => (location.hash = `#/${k}`), n); // a link to the slide, as a student follows one
      const card = page.locator('[data-exercise="quat-basics"] .ex-card');
      const inputs = card.locator('input');
      await inputs.first().waitFor();
      const typed = ['3', 'abc', '2/3', '-2/3', '1//2'];
      for (let i = 0; i < typed.length; i++) await inputs.nth(i).fill(typed[i]);
      await inputs.nth(typed.length - 1).press('Enter');
      await inputs.nth(1).press('Enter');
      await card.getByRole('button', { name: '풀이 보기' }).click();
      await card.locator('.ex-solution .katex').first().waitFor();
      const res = await new AxeBuilder({ page }).include('[data-exercise="quat-basics"]').analyze();
      expect(
        res.violations.map(
          (v) =>
            `${v.id} (${v.impact}): ${v.nodes
              .slice(0, 2)
              .map((x) => x.target.join(' '))
              .join(' | ')}`,
        ),
      ).toEqual([]);
      expect(await page.evaluate(() => document.scrollingElement!.scrollWidth - window.innerWidth)).toBeLessThanOrEqual(0);
    });
  }
});
