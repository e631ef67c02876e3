// Keyboard-operable scenes (issue 27, "Keyboard"): with the keyboard alone (page.keyboard, no
// mouse event), Tab reaches a scene's figure (a visible ring inside its box), the arrows orbit a 3D
// figure (the picture and the projected handles move, + zooms) and move a handle — a 2D point by
// 0.05, an angle by 5°, a 3D tip by 5° on its sphere, Shift by a fifth — with the readout and the
// URL following; hidden handles are skipped; the deck's keys do not fire from the figure but a
// clicker's PageDown does; Esc gives the focus to the panel, the next → changes the slide, and in
// focus mode a second Esc leaves it; play and reset are buttons Space and Enter press; a click
// still leaves the keys to the deck; axe finds nothing serious in a panel with its handles shown;
// focusing a handle by the figure's edge does not scroll the picture.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import {
  axeSerious,
  currentSlide,
  describeBrowser,
  differingPixels,
  imagePixels,
  sceneSettled,
  slideNumber,
  slideReady,
  test,
} from './harness';

const CUR = 'section[aria-current="page"]';
const VIEW = `${CUR} .scene-viewport`;

/** What has the focus: its classes, name and value text, and whether it is in the current slide's figure or panel. */
const focused = (page: Page) =>
  page.evaluate(() => {
    const a = document.activeElement as HTMLElement | null;
    return {
      tag: a?.tagName ?? '',
      cls: a?.className ?? '',
      name: a?.getAttribute('aria-label') ?? '',
      value: a?.getAttribute('aria-valuetext') ?? '',
      text: a?.textContent ?? '',
      inFigure: !!a?.closest('section[aria-current="page"] .scene-viewport'),
      visible: !!a?.matches(':focus-visible'),
    };
  });

/** Presses Tab until `done` holds for the focused element (at most `max` presses); fails the test otherwise. */
async function tabUntil(page: Page, done: (f: Awaited<ReturnType<typeof focused>>) => boolean, max = 25): Promise<void> {
  for (let i = 0; i < max; i++) {
    await page.keyboard.press('Tab');
    if (done(await focused(page))) return;
  }
  throw new Error(`Tab did not get there in ${max} presses (last: ${JSON.stringify(await focused(page))})`);
}
const toFigure = (page: Page) => tabUntil(page, (f) => f.cls.includes('scene-viewport'));

/** The scene's state in the URL (`#/N?key=value`). */
const query = (page: Page) => page.evaluate(() => Object.fromEntries(new URLSearchParams(location.hash.split('?')[1] ?? '')));
const vec = (s: string | undefined) => (s ?? '').split(',').map(Number);
const angleDeg = (a: number[], b: number[]) => {
  const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return (Math.acos(Math.min(1, dot / (Math.hypot(...a) * Math.hypot(...b)))) * 180) / Math.PI;
};

/** The readout's text without KaTeX's spacing. */
const readout = async (page: Page) => (await page.locator(`${CUR} .scene-readout`).innerText()).replace(/[\s\u200b]/g, '');

/** What the deck's own keys would change: the slide, the page's modes and theme, an open dialog, the black screen, fullscreen. */
const deckLook = (page: Page) =>
  page.evaluate(() => ({
    slide: document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide'),
    modes: document.body.className.replace(/\bmode-cursor-hidden\b/, '').trim(),
    root: Array.from(document.documentElement.attributes, (a) => `${a.name}=${a.value}`).join(' '),
    dialogs: document.querySelectorAll('dialog[open]').length,
    black: !(document.querySelector('.blackout') as HTMLElement | null)?.hidden,
    fullscreen: !!document.fullscreenElement,
    jump: !(document.querySelector('.jump-badge') as HTMLElement | null)?.hidden,
  }));

/** The deck's keys of every kind, pressed with a figure's element focused (none of them may reach the deck). */
const DECK_KEYS = ['b', 'f', 't', 'o', 'h', '?', 'z', 'i', 'l', 'd', 'q', 'Home', 'End', 'Space', '3', 'Enter'];

/** The centres of the current figure's shown handle elements, px. */
const handleCentres = (page: Page) =>
  page.evaluate(() =>
    Array.from(document.querySelectorAll<HTMLElement>('section[aria-current="page"] .scene-handle'))
      .filter((h) => !h.hidden)
      .map((h) => {
        const r = h.getBoundingClientRect();
        return [r.x + r.width / 2, r.y + r.height / 2];
      }),
  );

/** Opens the deck at slide `id` (by its address: no mouse, no key) and waits for its scene. */
async function openAt(decks: { open(hash: string): Promise<{ page: Page }> }, id: string): Promise<{ page: Page; n: number }> {
  const { page } = await decks.open('#/1');
  const n = await slideNumber(page, id);
  await page.evaluate((h) => (location.hash = h), `#/${n}`);
  await slideReady(page, n);
  await sceneSettled(page);
  return { page, n };
}

/** The share of the figure's edge band (2 px inside its box, clear of the focus button's corner) drawn in the focus colour. */
async function ringShare(page: Page): Promise<number> {
  const focus = await page.evaluate(() => getComputedStyle(document.documentElement).getPropertyValue('--focus').trim());
  const rgb = [1, 3, 5].map((i) => parseInt(focus.slice(i, i + 2), 16));
  const pic = await imagePixels(page, await page.locator(VIEW).screenshot());
  const near = (x: number, y: number) => {
    const i = (y * pic.width + x) * 4;
    return rgb.every((c, k) => Math.abs(pic.data[i + k] - c) <= 40);
  };
  let hit = 0;
  let all = 0;
  for (let y = 70; y < pic.height - 10; y++, all += 2) hit += Number(near(1, y)) + Number(near(pic.width - 2, y));
  for (let x = 70; x < pic.width - 10; x++, all++) hit += Number(near(x, pic.height - 2));
  return hit / all;
}

describeBrowser('keyboard-operable scenes', () => {
  test('2D: Tab to the figure (a ring inside it) and its handles; arrows move p by 0.05 and θ by 5°, Shift by a fifth; the deck keeps still; Esc, then →', async ({
    decks,
  }) => {
    const { page, n } = await openAt(decks, 'rotation-2d');
    expect(await ringShare(page)).toBeLessThan(0.05); // no ring before it has the focus
    await toFigure(page);
    const figure = await focused(page);
    expect(figure).toMatchObject({ name: '2D 회전과 회전 행렬', visible: true });
    expect(await page.locator(VIEW).getAttribute('role')).toBe('application');
    // The ring: an outline drawn inside the figure's box (its overflow would cut one outside), there on screen.
    const ring = await page.locator(VIEW).evaluate((v) => {
      const cs = getComputedStyle(v, '::after');
      return { style: cs.outlineStyle, width: parseFloat(cs.outlineWidth), offset: parseFloat(cs.outlineOffset), inset: cs.inset };
    });
    expect(ring.style).toBe('solid');
    expect(ring.width).toBeGreaterThanOrEqual(3);
    expect(ring.offset).toBeLessThanOrEqual(-ring.width);
    expect(ring.inset).toBe('0px');
    expect(await ringShare(page)).toBeGreaterThan(0.9);

    // A 2D figure does not orbit: its arrows take the first handle, p, and move it 0.05 (Shift: 0.01).
    await page.keyboard.press('ArrowRight');
    expect(await focused(page)).toMatchObject({
      cls: 'scene-handle',
      name: '점 p',
      value: 'p = (1.05, 0.50)',
      inFigure: true,
      visible: true,
    });
    await expect.poll(() => query(page)).toMatchObject({ x: '1.05' });
    await page.keyboard.press('Shift+ArrowUp');
    await expect.poll(() => query(page)).toMatchObject({ x: '1.05', y: '0.51' });
    expect((await focused(page)).value).toBe('p = (1.05, 0.51)');
    await expect.poll(() => readout(page)).toContain('1.05'); // p's column in R p
    expect(await readout(page)).toContain('0.51');
    // The handle's ring: an outline round it, its box inside the figure's.
    const handle = await page.evaluate(() => {
      const h = document.activeElement as HTMLElement;
      const v = h.closest('.scene-viewport')!.getBoundingClientRect();
      const r = h.getBoundingClientRect();
      return {
        style: getComputedStyle(h).outlineStyle,
        inside: r.left >= v.left && r.right <= v.right && r.top >= v.top && r.bottom <= v.bottom,
      };
    });
    expect(handle).toEqual({ style: 'solid', inside: true });

    // Tab: the next handle, R p, turns θ by 5° (Shift+←: −1°).
    await page.keyboard.press('Tab');
    expect(await focused(page)).toMatchObject({ name: '회전한 점 Rp', value: 'θ = 30°' });
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => query(page)).toMatchObject({ theta: '35' });
    await page.keyboard.press('Shift+ArrowLeft');
    await expect.poll(() => query(page)).toMatchObject({ theta: '34' });
    expect((await focused(page)).value).toBe('θ = 34°');
    await expect.poll(() => readout(page)).toContain('R(34∘)');

    // The deck's keys do nothing from a handle: no slide change, mode, dialog, black screen, jump.
    const before = await deckLook(page);
    for (const key of DECK_KEYS) await page.keyboard.press(key);
    expect(await deckLook(page)).toEqual(before);
    expect(await focused(page)).toMatchObject({ name: '회전한 점 Rp', inFigure: true });
    expect(await query(page)).toMatchObject({ theta: '34', x: '1.05', y: '0.51' });

    // Esc: the focus goes to the scene's panel on the same slide (visibly), and the deck's → works again.
    await page.keyboard.press('Escape');
    const panel = await focused(page);
    expect(panel).toMatchObject({ inFigure: false, visible: true });
    expect(panel.cls).toContain('scene-host');
    expect(await currentSlide(page)).toBe(n);
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => currentSlide(page)).toBe(n + 1);
  });

  test('2D: hidden handles are not Tab stops; one that appears is; Tab leaves the figure (no trap)', async ({ decks }) => {
    // The first angle slide: φ = 0, so φ's knob is not shown (it would sit on θ's frame).
    const { page } = await openAt(decks, 'angle-2d');
    await toFigure(page);
    const names: string[] = [];
    for (;;) {
      await page.keyboard.press('Tab');
      const f = await focused(page);
      if (!f.inFigure) break;
      names.push(f.name);
    }
    expect(names).toEqual(['각도 θ 의 손잡이', 'θ 다음 φ 만큼 돈 좌표계의 x축 끝']);
    expect(await page.locator(`${CUR} .scene-handle`).count()).toBe(3);
    // Back to the end frame's tip: turning it gives φ = 5°, and φ's knob becomes a Tab stop before it.
    await page.keyboard.press('Shift+Tab');
    expect((await focused(page)).name).toBe('θ 다음 φ 만큼 돈 좌표계의 x축 끝');
    await page.keyboard.press('ArrowUp');
    await expect.poll(() => query(page)).toMatchObject({ phi: '5' });
    await sceneSettled(page);
    await page.keyboard.press('Shift+Tab');
    expect(await focused(page)).toMatchObject({ name: '각도 φ 의 손잡이', value: 'φ = 5°' });
    await page.keyboard.press('Shift+Tab');
    await page.keyboard.press('Shift+Tab');
    expect((await focused(page)).cls).toContain('scene-viewport');
    await page.keyboard.press('Shift+Tab');
    expect((await focused(page)).inFigure).toBe(false);
  });

  test('3D: the arrows orbit the camera (the picture and the handles move), + zooms; a tip goes 5° on its sphere, Shift 1°; PageDown still changes the slide', async ({
    decks,
  }) => {
    const { page, n } = await openAt(decks, 'quat-two-vectors');
    await toFigure(page);
    expect(await focused(page)).toMatchObject({ name: '두 벡터 사이의 사원수', visible: true });
    expect(await ringShare(page)).toBeGreaterThan(0.9);
    const shot = async () => imagePixels(page, await page.locator(VIEW).screenshot());
    const picture = await shot();
    const tips = await handleCentres(page);
    expect(tips).toHaveLength(2);
    for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    await sceneSettled(page);
    const turned = await handleCentres(page);
    expect(differingPixels(picture, await shot(), 8)).toBeGreaterThan(picture.width * picture.height * 0.02);
    // The camera went round its target: the tips' projections moved (the tips themselves did not).
    expect(Math.hypot(turned[0][0] - tips[0][0], turned[0][1] - tips[0][1])).toBeGreaterThan(8);
    expect(await query(page)).toEqual({});
    expect((await focused(page)).cls).toContain('scene-viewport');
    // + twice: nearer, the tips' projections spread apart; − twice: back.
    const spread = (c: number[][]) => Math.hypot(c[0][0] - c[1][0], c[0][1] - c[1][1]);
    await page.keyboard.press('+');
    await page.keyboard.press('+');
    await sceneSettled(page);
    const near = await handleCentres(page);
    expect(spread(near)).toBeGreaterThan(spread(turned) * 1.1);
    await page.keyboard.press('-');
    await page.keyboard.press('-');
    await sceneSettled(page);
    expect(spread(await handleCentres(page))).toBeCloseTo(spread(turned), 0);

    // Tab: v₁'s tip; → moves it 5° along the unit sphere, Shift+↑ 1°.
    await page.keyboard.press('Tab');
    expect(await focused(page)).toMatchObject({ cls: 'scene-handle', name: '벡터 v₁ 의 끝', value: 'v₁ = (1.00, 0.00, 0.00)' });
    const readout0 = await readout(page);
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await query(page)).v1 ?? '').not.toBe('');
    const v1a = vec((await query(page)).v1);
    expect(Math.hypot(...v1a)).toBeCloseTo(1, 9);
    expect(angleDeg([1, 0, 0], v1a)).toBeCloseTo(5, 6);
    const first = (await query(page)).v1;
    await page.keyboard.press('Shift+ArrowUp');
    await expect.poll(async () => (await query(page)).v1).not.toBe(first);
    const v1b = vec((await query(page)).v1);
    expect(angleDeg(v1a, v1b)).toBeCloseTo(1, 6);
    expect(v1b[1]).toBeGreaterThan(v1a[1]); // ↑: towards the camera's up, which has a positive world y
    await expect.poll(() => readout(page)).not.toBe(readout0);
    expect((await focused(page)).value).toMatch(/^v₁ = \(/);
    // v₂'s tip is the next stop; the deck's keys do nothing from it.
    await page.keyboard.press('Tab');
    expect((await focused(page)).name).toBe('벡터 v₂ 의 끝');
    const before = await deckLook(page);
    for (const key of DECK_KEYS) await page.keyboard.press(key);
    expect(await deckLook(page)).toEqual(before);
    // A clicker's PageDown is not the figure's: it changes the slide.
    await page.keyboard.press('PageDown');
    await expect.poll(() => currentSlide(page)).toBe(n + 1);
  });

  test('3D: only the keys in use have handle stops, in order; in focus mode Esc first gives the focus back, then leaves focus', async ({
    decks,
  }) => {
    const { page } = await openAt(decks, 'sphere-paths');
    expect(await page.locator(`${CUR} .scene-handle`).count()).toBe(12); // four keys' x, y, z tips
    await page.keyboard.press('z');
    await expect.poll(() => page.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(true);
    await sceneSettled(page);
    await toFigure(page);
    const names: string[] = [];
    for (;;) {
      await page.keyboard.press('Tab');
      const f = await focused(page);
      if (!f.inFigure) break;
      names.push(f.name);
    }
    // Two keys on this slide: q₂ and q₃'s tips are hidden, and skipped.
    expect(names).toEqual([
      '키 q₀ 의 x축 끝',
      '키 q₀ 의 y축 끝',
      '키 q₀ 의 z축 끝',
      '키 q₁ 의 x축 끝',
      '키 q₁ 의 y축 끝',
      '키 q₁ 의 z축 끝',
    ]);
    await page.keyboard.press('Shift+Tab');
    expect((await focused(page)).name).toBe('키 q₁ 의 z축 끝');
    await page.keyboard.press('ArrowLeft');
    await expect.poll(async () => (await query(page)).k1 ?? '').not.toBe('');
    // Esc: the focus leaves the figure, focus mode stays; Esc again does what it did, leaves focus mode.
    await page.keyboard.press('Escape');
    expect((await focused(page)).cls).toContain('scene-host');
    expect(await page.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(true);
    await page.keyboard.press('Escape');
    await expect.poll(() => page.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(false);
  });

  test('play and reset are buttons: Space plays, Enter stops, Enter resets, the slide stays', async ({ decks }) => {
    const { page, n } = await openAt(decks, 'sphere-paths');
    await toFigure(page);
    await tabUntil(page, (f) => f.text.startsWith('▶ 재생'));
    expect((await focused(page)).tag).toBe('BUTTON');
    await page.keyboard.press('Space');
    await expect.poll(async () => (await focused(page)).text).toBe('■ 정지');
    await page.waitForTimeout(400);
    await page.keyboard.press('Enter');
    await expect.poll(async () => (await focused(page)).text).toMatch(/^▶ 재생/);
    await expect.poll(async () => (await query(page)).t ?? '0.5').not.toBe('0.5');
    await tabUntil(page, (f) => f.text === '초기화 (Reset)');
    expect((await focused(page)).tag).toBe('BUTTON');
    await page.keyboard.press('Enter');
    await expect.poll(async () => (await query(page)).t ?? '0.5').toBe('0.5');
    expect(await currentSlide(page)).toBe(n);
  });

  test('a click in the figure leaves the keys to the deck, as before; axe: nothing serious with the handles shown', async ({ decks }) => {
    const { page, n } = await openAt(decks, 'quat-two-vectors');
    const box = (await page.locator(VIEW).boundingBox())!;
    await page.mouse.click(box.x + 12, box.y + box.height - 12);
    expect((await focused(page)).inFigure).toBe(false);
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('deck'); // where a click put it before: the deck
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => currentSlide(page)).toBe(n + 1);
    for (const id of ['quat-two-vectors', 'rotation-2d']) {
      const at = await slideNumber(page, id);
      await page.evaluate((h) => (location.hash = h), `#/${at}`);
      await slideReady(page, at);
      await sceneSettled(page);
      await toFigure(page);
      await page.keyboard.press('Tab'); // a handle: the handles' elements are shown
      expect((await focused(page)).cls).toBe('scene-handle');
      expect(await axeSerious(page, { include: `${CUR} .scene-host` }), id).toEqual([]);
    }
    // A handle's element by the figure's corner, focused, must not scroll the picture (the figure clips, it does not scroll).
    const scrolled = await page.evaluate(() => {
      const v = document.querySelector<HTMLElement>('section[aria-current="page"] .scene-viewport')!;
      const h = v.querySelector<HTMLElement>('.scene-handle:not([hidden])')!;
      h.style.transform = `translate(${v.clientWidth - 2}px, ${v.clientHeight - 2}px)`;
      h.blur();
      h.focus();
      return [v.scrollLeft, v.scrollTop, document.activeElement === h];
    });
    expect(scrolled).toEqual([0, 0, true]);
  });
});
