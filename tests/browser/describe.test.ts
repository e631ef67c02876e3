// Scenes described to screen readers (issue 27): a polite live region says the new state after the
// user changes something: the readout's numbers, at most once a second while a slider is dragged,
// nothing during a play and the end state after it, nothing when a slide's scene mounts. That every
// scene panel keeps a description of its state as text, its viewport described by it, is checked on
// every scene slide by the walk in scene-walk.test.ts (and axe looks at each panel in slides.test.ts).
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { quat, toRadians } from '../../src/math';
import { allContent, describeBrowser, sceneSettled, test, waitSceneReady } from './harness';
import { ANNOUNCE_INTERVAL_MS } from '../../src/scenes/kit/description';

const CUR = 'section[aria-current="page"]';

/** The slide whose scene has these directive params (a substring of data-params). */
const slideWith = async (page: Page, id: string, params: string): Promise<number> => {
  await allContent(page);
  const n = await page.evaluate(
    ([i, p]) =>
      Number(
        Array.from(document.querySelectorAll('section[data-slide]'))
          .find((s) => s.querySelector(`[data-scene="${i}"]`)?.getAttribute('data-params')?.includes(p))
          ?.getAttribute('data-slide') ?? 0,
      ),
    [id, params] as const,
  );
  expect(n, `a slide shows ${id} ${params}`).toBeGreaterThan(0);
  return n;
};

/** The controller of the current scene whose name starts with `name`. */
const controller = (page: Page, name: string) =>
  page
    .locator(`${CUR} .lil-controller`)
    .filter({ has: page.locator('.lil-name', { hasText: new RegExp(`^${name}`) }) })
    .first();

/** The current scene's description, live region and the viewport's description reference. */
const texts = (page: Page) =>
  page.evaluate((cur) => {
    const host = document.querySelector(`${cur} [data-scene]`)!;
    const text = host.querySelector('.scene-description');
    const live = host.querySelector('.scene-announcer');
    return {
      description: text?.textContent ?? '',
      live: live?.textContent ?? '',
      polite: live?.getAttribute('aria-live') === 'polite',
      describedBy:
        !!text?.id && (host.querySelector('.scene-viewport')?.getAttribute('aria-describedby') ?? '').split(' ').includes(text.id),
    };
  }, CUR);

/** Starts recording the current scene's announcements (each change of the live region's text, with its time). */
const record = (page: Page) =>
  page.evaluate((cur) => {
    const live = document.querySelector(`${cur} .scene-announcer`)!;
    const w = window as unknown as { __said: { t: number; text: string }[]; __saying?: MutationObserver };
    w.__saying?.disconnect();
    w.__said = [];
    w.__saying = new MutationObserver(() => w.__said.push({ t: performance.now(), text: live.textContent ?? '' }));
    w.__saying.observe(live, {
      childList: true,
      characterData: true,
      subtree: true,
    });
  }, CUR);

const said = (page: Page) => page.evaluate(() => (window as unknown as { __said: { t: number; text: string }[] }).__said);

/** The numbers in `text` from `before` up to the next ")": "q = (0.924, 0, 0, 0.383)" → [0.924, 0, 0, 0.383]. */
function tupleAfter(text: string, before: string): number[] {
  const i = text.indexOf(before);
  expect(i, `"${before}" in "${text}"`).toBeGreaterThanOrEqual(0);
  const body = text.slice(i + before.length, text.indexOf(')', i + before.length));
  return (body.match(/[−-]?\d+(?:\.\d+)?/g) ?? []).map((s) => Number(s.replace('−', '-')));
}

/** The TeX source (KaTeX's MathML annotation) of the readout's formulas, the numbers as the readout shows them. */
const readoutTex = (page: Page) =>
  page.evaluate((cur) => Array.from(document.querySelectorAll(`${cur} .scene-readout annotation`)).map((a) => a.textContent ?? ''), CUR);

describeBrowser('scene descriptions for screen readers', () => {
  test('quaternion-box: a typed angle is announced with the readout’s q; a slider dragged for 2 s is announced at most once a second, its end state last', async ({
    decks,
  }) => {
    const first = await decks.open('#/1');
    const n = await slideWith(first.page, 'quaternion-box', '{"angle":90,"axis":[0,0,1]}');
    const { page, goTo } = first;
    await goTo(n);
    await sceneSettled(page);
    await record(page);
    await page.waitForTimeout(ANNOUNCE_INTERVAL_MS + 200);
    expect(await said(page), 'nothing said at mount').toEqual([]);
    expect((await texts(page)).description).toContain('상자는 z축으로 90° 회전, q = (0.707, 0, 0, 0.707)');

    const angle = controller(page, '각도 θ').locator('input');
    await angle.fill('45');
    await angle.press('Enter');
    await page.waitForFunction((cur) => !!document.querySelector(`${cur} .scene-announcer`)?.textContent, CUR);
    const live = (await texts(page)).live;
    expect(live).toContain('상자는 z축으로 45° 회전');
    const q = quat.fromAxisAngle([0, 0, 1], toRadians(45));
    const spoken = tupleAfter(live, 'q = (');
    [q.w, q.x, q.y, q.z].forEach((c, i) => expect(spoken[i]).toBeCloseTo(c, 3));
    // The readout's q line says the same numbers.
    await sceneSettled(page);
    const qTex = (await readoutTex(page)).find((t) => t.includes('(w, x, y, z) ='));
    expect(qTex).toBeDefined();
    const shown = tupleAfter(qTex!.replace(/\\ /g, ' '), '(w, x, y, z) = (');
    expect(shown).toEqual(spoken);
    expect((await texts(page)).description).toBe(live);

    // Drag the angle's slider across its track for about two seconds: many changes, few announcements.
    await page.waitForTimeout(ANNOUNCE_INTERVAL_MS + 100);
    await record(page);
    const track = controller(page, '각도 θ').locator('.lil-slider');
    const box = (await track.boundingBox())!;
    const y = box.y + box.height / 2;
    const start = await page.evaluate(() => performance.now());
    await page.mouse.move(box.x + 2, y);
    await page.mouse.down();
    for (let i = 1; i <= 40; i++) {
      // The last move goes past the track's end: the slider stops at its maximum.
      await page.mouse.move(box.x + 2 + ((box.width - 4) * i) / 40 + (i === 40 ? 30 : 0), y);
      await page.waitForTimeout(50);
    }
    await page.mouse.up();
    const dragged = (await page.evaluate(() => performance.now())) - start;
    await page.waitForTimeout(ANNOUNCE_INTERVAL_MS + 500);
    const events = await said(page);
    expect(dragged).toBeGreaterThan(1800);
    expect(events.length, JSON.stringify(events)).toBeGreaterThanOrEqual(2);
    expect(events.length).toBeLessThanOrEqual(Math.ceil(dragged / ANNOUNCE_INTERVAL_MS) + 1);
    for (let i = 1; i < events.length; i++) expect(events[i].t - events[i - 1].t).toBeGreaterThanOrEqual(ANNOUNCE_INTERVAL_MS - 20);
    // The last one is the final state: the slider's angle (its maximum, 360°), as the readout says it.
    expect(await controller(page, '각도 θ').locator('input').inputValue()).toBe('360');
    expect(events[events.length - 1].text).toContain('상자는 z축으로 360° 회전, q = (−1, 0, 0, 0)');
    expect((await readoutTex(page)).some((t) => t.replace(/\\ /g, ' ').includes('(w, x, y, z) = (−1, 0, 0, 0)'))).toBe(true);
    for (const e of events) expect(e.text).not.toMatch(/NaN|undefined|—/);
  });

  test('slerp-movers: nothing is announced while a play runs; its end state is, after it', async ({ decks }) => {
    const first = await decks.open('#/1');
    const n = await slideWith(first.page, 'slerp-movers', '"t":0.5,"mode":"slerp"}');
    const { page, goTo } = first;
    await goTo(n);
    await sceneSettled(page);
    await record(page);
    // The play button's name while it plays, and when it ends.
    await page.evaluate((cur) => {
      const w = window as unknown as { __play: { t: number; name: string }[] };
      w.__play = [];
      const name = Array.from(document.querySelectorAll(`${cur} .lil-controller .lil-name`)).find((e) => e.textContent?.includes('재생'))!;
      new MutationObserver(() => w.__play.push({ t: performance.now(), name: name.textContent ?? '' })).observe(name, {
        childList: true,
        characterData: true,
        subtree: true,
      });
    }, CUR);
    await page.locator(`${CUR} .lil-controller .lil-name`, { hasText: '▶ 재생 (v: 0 → 1)' }).click();
    await page.waitForFunction(() => {
      const p = (window as unknown as { __play: { name: string }[] }).__play;
      return p.length >= 2 && p[p.length - 1].name.includes('재생');
    });
    await page.waitForFunction((cur) => !!document.querySelector(`${cur} .scene-announcer`)?.textContent, CUR, { timeout: 5000 });
    await page.waitForTimeout(ANNOUNCE_INTERVAL_MS + 300);
    const play = await page.evaluate(() => (window as unknown as { __play: { t: number; name: string }[] }).__play);
    const started = play.find((p) => p.name.includes('정지'))!.t;
    const ended = play[play.length - 1].t;
    expect(ended - started).toBeGreaterThan(2500); // the 3 s play ran
    const events = await said(page);
    expect(events.length, JSON.stringify(events)).toBe(1);
    expect(events[0].t).toBeGreaterThan(ended);
    // The end state: v = 1, B at C's place (0, 10.5, 0).
    expect(events[0].text).toMatch(/^slerp, v = 1: B는 위치 \(0, 10\.5, 0\), B의 사원수 \(/);
    expect((await texts(page)).description).toBe(events[0].text);
    await waitSceneReady(page);
  });

  test('euler-gimbal: a₁ set to 90° announces the gimbal lock the readout states', async ({ decks }) => {
    const first = await decks.open('#/1');
    const n = await slideWith(first.page, 'euler-gimbal', '"a0":30,"a1":30,"a2":30');
    const { page, goTo } = first;
    await goTo(n, '?a0=20');
    await sceneSettled(page);
    await record(page);
    await page.waitForTimeout(ANNOUNCE_INTERVAL_MS);
    expect(await said(page), 'a slide mounted from its URL says nothing').toEqual([]);
    expect((await texts(page)).description).toContain('a₀ = 20°, a₁ = 30°, a₂ = 30°');

    const a1 = controller(page, 'a₁').locator('input');
    await a1.fill('90');
    await a1.press('Enter');
    await page.waitForFunction((cur) => !!document.querySelector(`${cur} .scene-announcer`)?.textContent, CUR);
    const live = (await texts(page)).live;
    expect(live).toContain('XYZ Euler (움직이는 축), a₀ = 20°, a₁ = 90°, a₂ = 30°');
    expect(live).toContain('gimbal lock: 바깥 링(x)과 안쪽 링(z)의 축이 겹쳐 자유도 하나를 잃음 (a₀ + a₂ 만 의미).');
    // The readout's status line says the same rings, and R is the rotation the description names.
    await sceneSettled(page);
    const status = await page.locator(`${CUR} .scene-readout [role="status"]`).first().innerText();
    expect(status).toContain('바깥 링(x)과 안쪽 링(z)의 축이 겹침');
    expect(live).not.toMatch(/NaN|undefined|—/);
  });
});
