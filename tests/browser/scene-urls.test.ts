// A scene's URL reproduces what was shown (issue 11): the state in `#/N?key=value` after a
// reload, for euler-gimbal's lock demo (its angles on their slider's step) and spline-paths' edited keyframes.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { allContent, describeBrowser, test, waitSceneReady } from './harness';

/** The slide whose scene has these directive params (a substring of data-params). */
const slideWith = async (page: Page, id: string, params: string) => {
  await allContent(page);
  return page.evaluate(
    ([i, p]) =>
      Number(
        Array.from(document.querySelectorAll('section[data-slide]'))
          .find((s) => s.querySelector(`[data-scene="${i}"]`)?.getAttribute('data-params')?.includes(p))
          ?.getAttribute('data-slide') ?? 0,
      ),
    [id, params] as const,
  );
};

/** The readout's text as drawn (not KaTeX's MathML copy or the description for screen readers), KaTeX's non-breaking spaces as plain ones. */
const readout = (page: Page) =>
  page.evaluate(() => {
    const el = document.querySelector<HTMLElement>('section[aria-current="page"] .scene-readout')!;
    const unseen = Array.from(el.querySelectorAll<HTMLElement>('.katex-mathml, .visually-hidden'));
    for (const u of unseen) u.style.display = 'none';
    const text = el.innerText;
    for (const u of unseen) u.style.display = '';
    return text.replace(/\s+/g, ' ');
  });
const slider = (page: Page, name: string) =>
  page
    .locator('section[aria-current="page"] .lil-controller')
    .filter({ has: page.locator('.lil-name', { hasText: new RegExp(`^${name}`) }) })
    .first()
    .locator('input')
    .last();

/** The scene has drawn and the fonts are in (nothing is still loading when the test reloads). */
async function settled(page: Page): Promise<void> {
  await waitSceneReady(page);
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  await page.waitForLoadState('networkidle'); // e.g. the favicon: a reload would abort it
}

describeBrowser('scene URLs', () => {
  test('euler-gimbal demo=lock: a reload shows the URL’s a₁ = 45, not the lock pose', async ({ decks }) => {
    const first = await decks.open('#/1');
    const n = await slideWith(first.page, 'euler-gimbal', '"demo":"lock"');
    await first.context.close();
    expect(n).toBeGreaterThan(0);
    const { page } = await decks.open(`#/${n}?a1=45`);
    await settled(page);
    expect(await slider(page, 'a₁').inputValue()).toBe('45');
    expect((await readout(page)).replace(/[\s\u200b]/g, '')).toContain('Ry(45∘)'); // KaTeX's text: R, y, (45∘) (its degree sign is ∘)
    expect(page.url()).toContain('a1=45');
    // A change is saved; reloading that URL shows the same state again.
    await slider(page, 'a₀').fill('10');
    await slider(page, 'a₀').press('Enter');
    await page.waitForFunction(() => location.hash.includes('a0=10'));
    await page.waitForLoadState('networkidle');
    await page.reload({ waitUntil: 'load' });
    await settled(page);
    expect(await slider(page, 'a₀').inputValue()).toBe('10');
    expect(await slider(page, 'a₁').inputValue()).toBe('45');
    expect((await readout(page)).replace(/[\s\u200b]/g, '')).toContain('Rz(10∘)Ry(45∘)');
  });

  test('euler-gimbal: an angle in the URL is put on its slider’s step (a₁ = 89.6 is 90°: the lock its slider shows)', async ({ decks }) => {
    const first = await decks.open('#/1');
    const n = await slideWith(first.page, 'euler-gimbal', '"demo":"lock"');
    await first.context.close();
    const { page } = await decks.open(`#/${n}?a1=89.6&a0=10.4`);
    await settled(page);
    expect(await slider(page, 'a₁').inputValue()).toBe('90');
    expect(await slider(page, 'a₀').inputValue()).toBe('10');
    // The caption and the lock note are typeset (KaTeX: R_z(10^\circ), |\cos a_1|): read without spaces.
    const text = (await readout(page)).replace(/[\s\u200b]/g, '');
    expect(text).toContain('Rz(10∘)Ry(90∘)');
    expect(text).toContain('gimballock(∣cosa1∣=0.000)');
  });

  test('spline-paths: edited control points, Hermite tangents and "다른 곡선도 흐리게" are in the URL and survive a reload', async ({
    decks,
  }) => {
    const first = await decks.open('#/1');
    const n = await slideWith(first.page, 'spline-paths', '"curve"');
    await first.context.close();
    expect(n).toBeGreaterThan(0);
    const points = '-5,2,1;-3.5,1.5,-2.5;0.5,1.5,2;2.5,1.5,-1.5;6,1.5,1';
    const { page } = await decks.open(`#/${n}?points=${points}&others=true&curve=hermite&tangents=1,0,0;5,0,0;5,0,0;5,0,0;5,0,0`);
    await settled(page);
    expect(await readout(page)).toContain('p=(−5.00, 2.00, 1.00)');
    const others = page.locator('section[aria-current="page"] .lil-controller', { hasText: '다른 곡선도 흐리게' }).locator('input');
    expect(await others.isChecked()).toBe(true);
    // The keyboard equivalent of a drag: point 0's x → 4 (its folder), then Hermite tangent m_x → −3.
    await page.locator('section[aria-current="page"] .lil-title', { hasText: '제어점' }).click();
    await slider(page, 'x').fill('4');
    await slider(page, 'x').press('Enter');
    await slider(page, 'Hermite 접선 m').fill('-3');
    await slider(page, 'Hermite 접선 m').press('Enter');
    await page.waitForFunction(
      () => decodeURIComponent(location.hash).includes('points=4,2,1;') && decodeURIComponent(location.hash).includes('tangents=-3,0,0;'),
    );
    await page.waitForLoadState('networkidle');
    await page.reload({ waitUntil: 'load' });
    await settled(page);
    expect(await readout(page)).toContain('p=(4.00, 2.00, 1.00)');
    expect(await others.isChecked()).toBe(true);
    const hash = decodeURIComponent(new URL(page.url()).hash);
    expect(hash).toContain('others=true');
    expect(hash).toContain('tangents=-3,0,0;5,0,0');
  });
});
