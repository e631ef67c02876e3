// The rotation workbench (issue 10): the converter on its slides and as converter.html (typing
// into each form updates the others, hostile input, gimbal lock, q and −q, copy buttons, URL state
// after a reload, offline after one visit, all under the sub-path), and sphere-paths (t = 0 and 1
// land on the keys, a half turn between the keys).
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { baseUrl, deckReady, describeBrowser, fontsDrawn, sceneSettled, sceneSlides, test } from './harness';

const CURRENT = 'section[aria-current="page"]';
/** z 90° in every form (the converter's field text for it, 6 decimals). */
const Z90: Record<string, string> = {
  'quat-wxyz': '√2/2, 0, 0, √2/2',
  'quat-xyzw': '0 0 sqrt(2)/2 sqrt(2)/2',
  mat3: '0, -1, 0\n1, 0, 0\n0, 0, 1',
  mat4: '0 -1 0 0  1 0 0 0  0 0 1 0  0 0 0 1',
  'axis-angle': '0, 0, 1, 90',
  rotvec: '0, 0, pi/2',
  euler: '0, 0, 90',
};
const Z90_WXYZ = '0.707107, 0, 0, 0.707107';
const Z90_MAT3 = ['0, -1, 0', '1,  0, 0', '0,  0, 1'].join('\n');

const field = (page: Page, form: string, scope = '') => page.locator(`${scope} [data-form="${form}"]`.trim()).first();
const notes = (page: Page, form: string, scope = '') =>
  page
    .locator(`${scope} [data-form="${form}"]`.trim())
    .first()
    .evaluate((e) => {
      // The notes as drawn: without KaTeX's MathML copy of their formulas (for screen readers).
      const copy = document.getElementById(e.getAttribute('aria-describedby') ?? '')?.cloneNode(true) as HTMLElement | undefined;
      copy?.querySelectorAll('.katex-mathml').forEach((m) => m.remove());
      return copy?.textContent ?? '';
    })
    // Read without spaces: the formulas in the notes are KaTeX, whose text runs without them.
    .then((t) => t.replace(/[\s\u200b]/g, ''));

/** Types `text` into a form's field and presses Enter. */
async function type(page: Page, form: string, text: string, scope = ''): Promise<void> {
  const f = field(page, form, scope);
  await f.fill(text);
  await f.press('Enter');
}

/** The converter page under the sub-path (`?nosw` unless offline is tested). */
async function openConverter(page: Page, hash = '', sw = false): Promise<void> {
  await page.goto(`${baseUrl()}converter.html${sw ? '' : '?nosw'}${hash}`, { waitUntil: 'load' });
  await page.waitForSelector('[data-scene="rotation-converter"][data-ready="true"]');
}

describeBrowser('rotation workbench', () => {
  test('converter.html: typing into each form (Enter) updates every other form, under the sub-path', async ({ decks }) => {
    const { page } = await decks.page();
    await openConverter(page);
    expect(new URL(page.url()).pathname).toBe('/course/orientation/converter.html');
    for (const [form, text] of Object.entries(Z90)) {
      await type(page, 'quat-wxyz', '1, 0, 0, 0'); // back to the identity first
      await type(page, form, text);
      if (form !== 'quat-wxyz') expect(await field(page, 'quat-wxyz').inputValue(), form).toBe(Z90_WXYZ);
      if (form !== 'mat3') expect(await field(page, 'mat3').inputValue(), form).toBe(Z90_MAT3);
      if (form !== 'euler') expect(await field(page, 'euler').inputValue(), form).toBe('0, 0, 90');
      if (form !== 'axis-angle') expect(await field(page, 'axis-angle').inputValue(), form).toBe('0, 0, 1, 90');
    }
    // Leaving a field (no Enter) reads it too.
    await field(page, 'rotvec').fill('90, 0, 0');
    await field(page, 'quat-xyzw').focus();
    expect(await field(page, 'quat-wxyz').inputValue()).toBe('0.707107, 0.707107, 0, 0');
    // The Euler order and kind re-state the same rotation.
    await page.selectOption('select[data-euler-kind]', 'fixed');
    await page.selectOption('select[data-euler-order]', 'ZYX');
    expect(await field(page, 'euler').inputValue()).toBe('0, 0, 90');
    expect(await field(page, 'quat-wxyz').inputValue()).toBe('0.707107, 0.707107, 0, 0');
    await page.selectOption('[data-angle-unit]', 'rad');
    expect(await field(page, 'axis-angle').inputValue()).toBe('1, 0, 0, 1.570796');
  });

  test('hostile input gets its Korean message and the page never shows NaN; gimbal lock; q and −q', async ({ decks }) => {
    const { page } = await decks.page();
    await openConverter(page);
    const cases: [string, string, RegExp][] = [
      ['quat-wxyz', '1, 1, 1, 1', /∣q∣=2.{0,2}=1:단위사원수가아닙니다/],
      ['quat-wxyz', '0, 0, 0, 0', /영사원수/],
      ['axis-angle', '0, 0, 0, 45', /회전축이0벡터/],
      ['mat3', '2 0 0 0 2 0 0 0 2', /∥RTR−I∥=5\.19615,det=8\./],
      ['mat3', '-1 0 0 0 1 0 0 0 1', /반사\(reflection\)/],
      ['euler', '30, abc, 1', /2번째값"abc"/],
      ['quat-xyzw', '1, 2, 3', /숫자3개를읽었습니다:이칸에는4개가필요합니다/],
      ['rotvec', '<img src=x onerror=alert(1)>', /1번째값/],
    ];
    for (const [form, text, message] of cases) {
      await type(page, form, text);
      expect(await notes(page, form), text).toMatch(message);
      expect(await page.locator('#converter').innerText()).not.toMatch(/NaN|Infinity|undefined/);
    }
    expect(await page.locator('#converter img').count()).toBe(0);
    // The non-unit quaternion: the others show q/|q| = (0.5, 0.5, 0.5, 0.5).
    await type(page, 'quat-wxyz', '1, 1, 1, 1');
    expect(await field(page, 'quat-xyzw').inputValue()).toBe('0.5, 0.5, 0.5, 0.5');
    // Gimbal lock: a₁ = 90° in x-y-z Euler.
    await type(page, 'euler', '30, 90, 20');
    expect(await notes(page, 'euler')).toMatch(/gimballock\(a1=90∘\):이회전을주는\(a0,a1,a2\)는무수히많습니다\.정해지는것은a0[+−]a2=/);
    // q and −q: the same matrix, and each quaternion field names the other sign.
    await type(page, 'quat-wxyz', '√2/2, 0, 0, √2/2');
    const m = await field(page, 'mat3').inputValue();
    expect(await notes(page, 'quat-wxyz')).toContain('−q=(−0.707107,0,0,−0.707107)도같은회전입니다.');
    await type(page, 'quat-wxyz', '-√2/2, 0, 0, -√2/2');
    expect(await field(page, 'mat3').inputValue()).toBe(m);
    expect(await notes(page, 'quat-wxyz')).toContain('−q=(0.707107,0,0,0.707107)도같은회전입니다.');
  });

  test('copy buttons put each library’s line on the clipboard; the state survives a reload', async ({ decks }) => {
    const { page, context } = await decks.page();
    await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(baseUrl()).origin });
    await openConverter(page);
    await type(page, 'axis-angle', '0, 0, 1, 90');
    await page.locator('.cv-codes summary').click();
    const expected: Record<string, string> = {
      cyclone: 'Quaternion q(0.707106781187, 0, 0, 0.707106781187);',
      'three-quaternion': 'new THREE.Quaternion(0, 0, 0.707106781187, 0.707106781187)',
      'three-euler': "new THREE.Euler(0, 0, 1.57079632679, 'XYZ')",
      glm: 'glm::quat(0.707106781187, 0, 0, 0.707106781187)',
      scipy: 'Rotation.from_quat([0, 0, 0.707106781187, 0.707106781187])',
    };
    for (const [id, code] of Object.entries(expected)) {
      const row = page.locator(`.cv-code[data-code="${id}"]`);
      await row.locator('button[data-copy]').click();
      await expect.poll(() => row.locator('.cv-copied').innerText()).toBe('복사했습니다');
      expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(code);
    }
    expect(await page.locator('.cv-code[data-code="three-euler"] .cv-code-note').innerText()).toContain(
      "three.js 'XYZ' = 이 변환기의 XYZ euler",
    );
    // URL state: the typed form and text come back after a reload.
    await page.selectOption('select[data-euler-order]', 'ZXZ');
    await type(page, 'euler', '10, 20, 30');
    const quat = await field(page, 'quat-wxyz').inputValue();
    expect(page.url()).toContain('form=euler');
    await page.reload({ waitUntil: 'load' });
    await page.waitForSelector('[data-scene="rotation-converter"][data-ready="true"]');
    expect(await field(page, 'euler').inputValue()).toBe('10, 20, 30');
    expect(await page.locator('select[data-euler-order]').inputValue()).toBe('ZXZ');
    expect(await field(page, 'quat-wxyz').inputValue()).toBe(quat);
    // "이 회전을 장면에서 보기" opens quaternion-box on its slide with this rotation.
    const href = await page.locator('a[data-open-scene]').getAttribute('href');
    expect(href).toMatch(/^\.\/#\/\d+\?angle=[\d.]+&axis=[-\d.]+%2C[-\d.]+%2C[-\d.]+&negate=false$/);
  });

  test('converter.html works offline after one visit (the deck’s service worker keeps it under its own name)', async ({ decks }) => {
    // Offline, the reload's requests fail by design: the problems are read below, without those.
    const { page, context, problems } = await decks.page({ problemsExpected: true });
    await openConverter(page, '', true);
    await page.evaluate(async () => {
      await navigator.serviceWorker.ready;
      if (!navigator.serviceWorker.controller)
        await new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r, { once: true }));
    });
    await context.setOffline(true);
    await page.goto('about:blank');
    await openConverter(page, '#form=euler&value=0%2C%200%2C%2090', true);
    expect(await page.title()).toContain('회전 변환기');
    expect(await field(page, 'quat-wxyz').inputValue()).toBe(Z90_WXYZ);
    await page.evaluate(() => document.fonts.ready);
    // Its Korean is drawn with the bundled font, from the cache (the heading: 회전 변환기).
    const [heading] = await fontsDrawn(page, '.converter-page h1');
    expect(heading.length).toBeGreaterThan(0);
    for (const f of heading) expect([f.familyName.startsWith('Noto Sans KR'), f.isCustomFont]).toEqual([true, true]);
    // The deck itself is still the deck offline (the pages are cached under their own names).
    await page.goto(baseUrl(), { waitUntil: 'load' });
    await deckReady(page);
    expect(problems.filter((p) => !/ERR_INTERNET_DISCONNECTED/.test(p))).toEqual([]);
  });

  test('the converter on its slides: typing updates the others in the deck too, text ≥ 16 px', async ({ decks }) => {
    const { page, goTo } = await decks.open('#/1');
    const slides = (await sceneSlides(page)).filter((s) => s.id === 'rotation-converter').map((s) => s.slide);
    expect(slides.length).toBeGreaterThanOrEqual(3);
    for (const n of slides) {
      await goTo(n);
      await type(page, 'quat-wxyz', '√2/2, 0, 0, √2/2', CURRENT);
      expect(await field(page, 'axis-angle', CURRENT).inputValue()).toBe('0, 0, 1, 90');
      const small = await page.locator(`${CURRENT} .converter`).evaluate((root) =>
        Array.from(root.querySelectorAll<HTMLElement>('label, input:not([type=checkbox]), textarea, select, p, summary'))
          .filter((e) => e.getClientRects().length > 0 && (e.textContent || (e as HTMLInputElement).value))
          .map((e) => parseFloat(getComputedStyle(e).fontSize))
          .filter((px) => px < 16),
      );
      expect(small, `slide ${n}`).toEqual([]);
    }
  });

  test('"이 회전을 장면에서 보기" is on every converter slide, fresh from a link, and names the quaternion-box slide converter.html names', async ({
    decks,
  }) => {
    const { page: scout, visit } = await decks.open('#/1');
    const all = await sceneSlides(scout);
    const box = all.find((s) => s.id === 'quaternion-box')!.slide;
    const converterSlides = all.filter((s) => s.id === 'rotation-converter').map((s) => s.slide);
    expect(converterSlides.length).toBeGreaterThanOrEqual(3);
    for (const n of converterSlides) {
      // A fresh load on the slide: the chapters after it have not loaded (the link must not depend on them).
      await visit(`#/${n}`);
      const link = scout.locator(`${CURRENT} a[data-open-scene]`);
      expect(await link.isVisible(), `slide ${n}`).toBe(true);
      expect(await link.getAttribute('href'), `slide ${n}`).toMatch(new RegExp(`^#/${box}\\?angle=\\d+&axis=`));
    }
    const { page } = await decks.page();
    await openConverter(page);
    await type(page, 'axis-angle', '0, 0, 1, 37.25');
    const link = page.locator('a[data-open-scene]');
    expect(await link.getAttribute('href')).toBe(`./#/${box}?angle=37&axis=0%2C0%2C1&negate=false`);
    expect(await link.innerText()).toBe('이 회전을 장면에서 보기 (quaternion-box, 각도는 1° 단위: 37.25° → 37°)');
    // A typed full-precision 4×4 (over 200 characters) is kept in the URL: a reload shows it as typed.
    // (70.7° about (0.2, −0.5, 0.84), shortest round-trip digits, one row per line, a space after each comma)
    const m4 = [
      '0.357364862669089,  -0.8618066353860884,  -0.3599717740795976, 0',
      '0.7273078623992925,  0.4985885743052248,  -0.471627720627674,  0',
      '0.5859297126974148, -0.09326712591686895,  0.8049767791691459, 0',
      '0,                   0,                    0,                  1',
    ].join('\n');
    expect(m4.length).toBeGreaterThan(200);
    await type(page, 'mat4', m4);
    await page.waitForFunction(() => location.hash.includes('form=mat4'));
    await page.reload({ waitUntil: 'load' });
    await page.waitForSelector('[data-scene="rotation-converter"][data-ready="true"]');
    expect(await field(page, 'mat4').inputValue()).toBe(m4);
  });

  test('sphere-paths: t = 0 and t = 1 land on the keys for every method; a half turn between keys stays defined', async ({ decks }) => {
    const { page, visit } = await decks.open('#/1');
    const [slide] = (await sceneSlides(page)).filter((s) => s.id === 'sphere-paths').map((s) => s.slide);
    const rows = () =>
      page.locator(`${CURRENT} .paths-table tbody tr:not([hidden])`).evaluateAll((trs) =>
        Object.fromEntries(
          trs.map((tr) => [
            (tr as HTMLElement).dataset.method,
            // Each cell as drawn: without KaTeX's MathML copy (for screen readers).
            Array.from((tr as HTMLTableRowElement).cells).map((c) => {
              const copy = c.cloneNode(true) as HTMLElement;
              copy.querySelectorAll('.katex-mathml').forEach((m) => m.remove());
              return copy.textContent;
            }),
          ]),
        ),
      );
    const at = async (query: string) => {
      // A fresh load of the slide with this scene state in its URL; the readout is throttled.
      await visit(`#/${slide}?${query}`);
      await sceneSettled(page);
      return rows();
    };
    const start = await at('t=0&ortho=true&squad=true');
    for (const m of ['euler', 'ortho', 'nlerp', 'slerp', 'squad']) expect(start[m]?.[1], m).toBe('0° (회전 없음)');
    // At a key the matrix lerp is that key (issue 24: it said "회전 아님: det 1.000").
    expect(start.matrix[1]).toBe('0° (회전 없음)');
    const end = await at('t=1&ortho=true&squad=true');
    for (const m of ['euler', 'matrix', 'ortho', 'nlerp', 'slerp', 'squad']) expect(end[m]?.[1], m).toBe('127.3° (0.0, 0.7, 0.7)');
    // Between the keys: its det (KaTeX, read without spaces) where the rotation would be, and "회전 아님".
    const between = (await at('t=0.5')).matrix;
    expect(between[1]).toMatch(/^detM=0\.\d{3}$/);
    expect(between[2]).toBe('회전 아님');
    for (const m of ['euler', 'ortho', 'nlerp', 'squad']) expect(end[m]?.[2], m).toBe('0.0°');
    // Half turn about y between the keys (antiparallel x and z tips): the re-orthonormalised lerp has no answer at t = ½.
    const half = await at('t=0.5&ortho=true&k1=0,180,0');
    expect(half.ortho[1]).toBe('특이 행렬: 직교화 불가');
    expect(half.slerp[1]).toBe('90.0° (0.0, 1.0, 0.0)');
    expect(await page.locator(`${CURRENT} .scene-readout`).innerText()).not.toMatch(/NaN|Infinity/);
    const long = await at('t=0.5&long=true');
    expect(long.slerp[1]).toMatch(/^116\.4° \(/); // 360° − 127.3° = 232.7°, half of it
  });
});
