// Exercise cards in the production build: type a wrong answer, see the Korean hint and
// aria-invalid; type a right one, see it accepted; −q accepted; worked solution; new variant;
// progress, typed answers and the variant kept across a reload; typing never moves the deck; the
// audit's inputs (issue 29) each named, with marks that agree; Korean never broken mid-word.
import { expect } from 'vitest';
import type { Locator, Page } from 'playwright-core';
import { axeSerious, currentSlide, describeBrowser, exerciseSlide, test } from './harness';
import { midWordBreaks } from './measure';

async function openExercise(page: Page, id: string): Promise<number> {
  const n = await exerciseSlide(page, id);
  await page.evaluate((k) => (location.hash = `#/${k}`), n);
  await page.waitForSelector(`section[data-slide="${n}"] [data-exercise="${id}"] .ex-card input`);
  return n;
}

/** The card of exercise `id` (on its slide, shown). */
async function cardOf(page: Page, id: string): Promise<Locator> {
  const n = await openExercise(page, id);
  return page.locator(`section[data-slide="${n}"] [data-exercise="${id}"]`);
}

/** Types `values` into group `gid`'s fields (fill: as a paste would) and presses Enter in the last. */
async function typeInto(card: Locator, gid: string, values: readonly string[]): Promise<void> {
  const inputs = card.locator(`fieldset[data-group="${gid}"] input`);
  for (let i = 0; i < values.length; i++) await inputs.nth(i).fill(values[i]);
  await inputs.nth(values.length - 1).press('Enter');
}

/** What group `gid` shows: its line, each field's mark and words (a lone field's words are its line). */
async function shown(card: Locator, gid: string): Promise<{ line: string; marks: string[]; words: string[] }> {
  const g = card.locator(`fieldset[data-group="${gid}"]`);
  return g.evaluate((el) => ({
    line: (el.querySelector('.ex-group-msg') as HTMLElement).innerText.trim(),
    marks: Array.from(el.querySelectorAll('.ex-feedback'), (f) => f.querySelector('.ex-mark')?.textContent ?? ''),
    words: Array.from(
      el.querySelectorAll('.ex-feedback'),
      (f) => (f.querySelector('.ex-feedback-text') as HTMLElement | null)?.innerText.trim() ?? '',
    ),
  }));
}

/** Types an answer into a group and waits until the group shows what `want` says. */
async function expectShown(
  card: Locator,
  gid: string,
  values: readonly string[],
  want: { line?: string; marks: string[]; words?: string[] },
) {
  await typeInto(card, gid, values);
  await expect.poll(() => shown(card, gid).then((s) => s.marks), { message: `${gid} [${values.join(', ')}]` }).toEqual(want.marks);
  const s = await shown(card, gid);
  if (want.line !== undefined) expect(s.line, `${gid} [${values.join(', ')}]`).toBe(want.line);
  if (want.words) expect(s.words, `${gid} [${values.join(', ')}]`).toEqual(want.words);
  expect(`${s.line} ${s.words.join(' ')}`).not.toMatch(/NaN|undefined/);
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
      const { page, visit } = await decks.open('#/1', phone);
      const n = await exerciseSlide(page, 'quat-basics');
      await visit(`#/${n}`); // a link to the slide, as a student follows one: a fresh page holding that chapter
      const card = page.locator('[data-exercise="quat-basics"] .ex-card');
      const inputs = card.locator('input');
      await inputs.first().waitFor();
      const typed = ['3', 'abc', '2/3', '-2/3', '1//2'];
      for (let i = 0; i < typed.length; i++) await inputs.nth(i).fill(typed[i]);
      await inputs.nth(typed.length - 1).press('Enter');
      await inputs.nth(1).press('Enter');
      await card.getByRole('button', { name: '풀이 보기' }).click();
      await card.locator('.ex-solution .katex').first().waitFor();
      expect(await axeSerious(page, { include: '[data-exercise="quat-basics"]', everyImpact: true })).toEqual([]);
      expect(await page.evaluate(() => document.scrollingElement!.scrollWidth - window.innerWidth)).toBeLessThanOrEqual(0);
    });
  }

  test('the audit: the conjugate, the (x, y, z, w) order, rounding, radians and cos(0.785) are named, with marks that agree', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/1');
    const rotate = await cardOf(page, 'quat-rotate-vector'); // q = (√3/2, √2/4, 0, −√2/4)
    // The conjugate: the reverse rotation; w (cos 30°) stays marked right.
    await expectShown(rotate, 'q', ['0.866', '-0.354', '0', '0.354'], {
      line: '벡터 부분 (x, y, z) 의 부호가 반대입니다: 그것은 켤레 q* = q⁻¹, 곧 반대 방향으로 도는 회전입니다',
      marks: ['✓', '✗', '✓', '✗'],
    });
    // Scalar-last order.
    await expectShown(rotate, 'q', ['0.354', '0', '-0.354', '0.866'], {
      line: '(x, y, z, w) 순서로 썼습니다: 여기서는 (w, x, y, z) 순서이므로 스칼라 w 를 첫 칸에 쓰세요',
      marks: ['✗', '✗', '✗', '✗'],
    });
    // −q: right, and the card says why.
    await expectShown(rotate, 'q', ['-0.866', '-0.354', '0', '0.354'], { marks: ['✓', '✓', '✓', '✓'] });
    expect((await shown(rotate, 'q')).line).toMatch(/^✓ 정답입니다\. −q 도 정답입니다: q 와 −q 는 같은 회전입니다/);

    const axisAngle = await cardOf(page, 'quat-from-axis-angle'); // (1) 90° about z: (√2/2, 0, 0, √2/2)
    // Two decimals: rounding, not "not a unit quaternion".
    await expectShown(axisAngle, 'q1', ['0.71', '0', '0', '0.71'], {
      line: '거의 맞습니다: 반올림 오차입니다 (|q| ≈ 1.004 인 것도 반올림 때문입니다). 소수 셋째 자리까지 정확히, 또는 √ 같은 식으로 입력하세요',
      marks: ['≈', '✓', '✓', '≈'],
      words: ['거의 맞음', '', '', '거의 맞음'],
    });
    // cos(0.785) where the field reads degrees.
    await expectShown(axisAngle, 'q1', ['cos(0.785)', '0', '0', 'sin(0.785)'], {
      line: '삼각함수 안의 숫자는 도(°)로 읽습니다: 라디안이면 cos(π/4) 처럼 π 를 넣어 쓰거나, cos(45) 처럼 도로 쓰세요',
      marks: ['✗', '✓', '✓', '✗'],
    });

    const lerp = await cardOf(page, 'angle-lerp'); // (1) 210°, (2) 30°, (3) 30°
    const radians = '라디안 값 같습니다: 도(°) 단위로 입력하세요 (π 를 쓰면 라디안으로 읽습니다)';
    for (const typed of ['3.665', '3.67']) await expectShown(lerp, 'naive', [typed], { line: '', marks: ['✗'], words: [radians] });
    await expectShown(lerp, 'right', ['0.52'], { line: '', marks: ['✗'], words: [radians] });

    const two = await cardOf(page, 'quat-two-vectors'); // (1, 0, 0) onto (0, 1, 1): q = (√2/2, 0, −1/2, 1/2)
    await expectShown(two, 'q', ['0.707', '0', '-0.707', '0.707'], {
      line: '정규화하지 않은 외적을 축으로 썼습니다: v = sin(θ/2) r̂ 이어야 합니다 (r̂ = r / |r|)',
      marks: ['✓', '✓', '✗', '✗'],
    });
  });

  test('the audit: a lone field says one line; angle-lerp (1) with (3)’s answer; parsing messages say what they mean', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/1');
    const lerp = await cardOf(page, 'angle-lerp');
    // One line, not "다시 계산해 보세요" beside "같은 각이지만 …".
    await expectShown(lerp, 'wrapped', ['390'], { line: '', marks: ['✗'], words: ['같은 각이지만 0° 이상 360° 미만으로 줄이세요'] });
    expect(await lerp.locator('fieldset[data-group="wrapped"]').innerText()).not.toMatch(/다시 계산해 보세요/);
    await expectShown(lerp, 'naive', ['30'], {
      line: '',
      marks: ['✗'],
      words: ['그것은 (3) 올바른 보간의 값입니다: (1) 은 φ 를 줄이지 않고 (1 − t)θ + tφ 를 그대로 계산합니다'],
    });
    await expectShown(lerp, 'right', ['210'], {
      line: '',
      marks: ['✗'],
      words: ['그것은 (1) 단순 선형 보간의 값입니다: 먼저 φ 를 [0°, 360°) 로 줄인 뒤 보간하세요'],
    });

    const basics = await cardOf(page, 'quat-basics'); // |q| = 3
    const parse = [
      ['cos π/6', '모호한 식입니다: cos(π/6) 인지 cos(π)/6 인지 괄호로 밝혀 쓰세요'],
      ['1/2√3', '모호한 식입니다: 1/(2√3) 인지 (1/2)√3 인지 괄호로 밝혀 쓰세요'],
      ['1'.repeat(10_000), '식이 너무 깁니다: 200자까지 입력할 수 있습니다 (지금 10000자)'],
      ['x', 'x 는 값이 아닙니다: 이 칸의 값을 숫자나 식으로 입력하세요 (예: 0.5, √2/2)'],
    ];
    for (const [typed, said] of parse) {
      await expectShown(basics, 'norm', [typed], { line: '', marks: ['⚠'], words: [said] });
      // A paste reaches the parser whole, not cut to 200 characters by the field.
      expect(await basics.locator('fieldset[data-group="norm"] input').inputValue()).toHaveLength(typed.length);
    }
    // A zero-width space pasted along is nothing.
    await expectShown(basics, 'norm', ['\u200b3'], { line: '', marks: ['✓'], words: [''] });
  });

  test('typed answers and the current "새 문제" variant survive a reload', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const n = await exerciseSlide(page, 'quat-compose');
    let card = await cardOf(page, 'quat-compose');
    await card.getByRole('button', { name: '새 문제' }).click();
    const prompt = await card.locator('.ex-prompt').innerText();
    await typeInto(card, 'first', ['0.5', '', '', '']);
    // 5 is wrong whatever the variant (a unit quaternion's components are within ±1; 0 may be right).
    await typeInto(card, 'world', ['abc', '5', '', '']);
    await expect.poll(() => shown(card, 'world').then((s) => s.marks)).toEqual(['⚠', '✗', '', '']);
    const first = await shown(card, 'first');

    await page.reload({ waitUntil: 'load' });
    await page.waitForSelector(`section[data-slide="${n}"] [data-exercise="quat-compose"] .ex-card input`);
    card = page.locator(`section[data-slide="${n}"] [data-exercise="quat-compose"]`);
    await expect.poll(() => card.locator('.ex-prompt').innerText()).toBe(prompt);
    expect(await card.locator('.ex-title').innerText()).toMatch(/^추가 연습/);
    expect(await card.getByRole('button', { name: '슬라이드 문제로' }).isVisible()).toBe(true);
    const values = (gid: string) =>
      card.locator(`fieldset[data-group="${gid}"] input`).evaluateAll((els) => els.map((e) => (e as HTMLInputElement).value));
    expect(await values('first')).toEqual(['0.5', '', '', '']);
    expect(await values('world')).toEqual(['abc', '5', '', '']);
    // …judged again, as they were.
    await expect.poll(() => shown(card, 'first')).toEqual(first);
    expect((await shown(card, 'world')).marks).toEqual(['⚠', '✗', '', '']);

    // Back on the slide's problem with nothing typed: nothing is kept.
    await card.getByRole('button', { name: '슬라이드 문제로' }).click();
    const drafts = await page.evaluate(() => JSON.parse(localStorage.getItem('orientation:exercises:answers:v1') ?? '{}'));
    expect(drafts['quat-compose']).toBeUndefined();
  });

  test('quat-compose: the solution has its headers, real subscripts and 가 after q_y', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    const card = await cardOf(page, 'quat-compose');
    await card.getByRole('button', { name: '풀이 보기' }).click();
    await card.locator('.ex-solution .katex').first().waitFor();
    const heads = card.locator('.ex-solution .ex-step-head');
    await expect.poll(() => heads.count()).toBe(4);
    expect(await heads.allInnerTexts()).toEqual([
      expect.stringMatching(/^먼저 하는 회전 [\s\S]*: y축, θ = 45°$/),
      expect.stringMatching(/^나중에 하는 회전 [\s\S]*: x축, θ = 90°$/),
      '(a) 월드 x축 기준',
      '(b) 박스의 로컬 x축 기준',
    ]);
    // Steps 1–6 (the two turns) are numbered under their headers, one count through the list.
    expect(await card.locator('.ex-solution li.ex-step').evaluateAll((els) => els.map((e) => (e as HTMLLIElement).value))).toEqual([
      1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
    ]);
    // Every q_y is typeset (KaTeX), none left as "q_y"; the particle after it is 가.
    const prose = await card.locator('.ex-solution, fieldset legend').evaluateAll((els) =>
      els
        .map((el) => {
          const c = el.cloneNode(true) as HTMLElement;
          c.querySelectorAll('.katex').forEach((k) => k.replaceWith('Q'));
          return c.textContent ?? '';
        })
        .join('\n'),
    );
    expect(prose).not.toMatch(/_/);
    expect(prose).toMatch(/Q 가 먼저, Q 가 나중이면/);
    expect(prose).not.toMatch(/Q 이 /);
    expect(await card.locator('fieldset[data-group="first"] legend .katex').count()).toBe(1);
    expect(await card.locator('.ex-solution .katex-error').count()).toBe(0);
  });

  for (const [where, options] of [
    ['on the projected slide', {}],
    ['on a phone', { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true }],
  ] as const) {
    test(`Korean is not broken mid-word in the 4-column groups and the solutions (${where})`, async ({ decks }) => {
      const { page } = await decks.open('#/1', options);
      for (const id of ['quat-from-axis-angle', 'quat-compose', 'quat-rotate-vector']) {
        const card = await cardOf(page, id);
        const gid = id === 'quat-compose' ? 'world' : id === 'quat-rotate-vector' ? 'q' : 'q1';
        await typeInto(card, gid, ['0.71', '0', '0', '0.7']); // "거의 맞음", "틀림" under the fields, a long line under the group
        await expect.poll(() => shown(card, gid).then((s) => s.line.length)).toBeGreaterThan(10);
        await card.getByRole('button', { name: '풀이 보기' }).click();
        await card.locator('.ex-solution .ex-step').first().waitFor();
        expect(await page.evaluate(midWordBreaks, `[data-exercise="${id}"]`), id).toEqual([]);
      }
    });
  }
});
