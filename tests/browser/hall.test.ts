// The hall tools other than ink (issue 9, parts 2, 4's presenting aids and 5): the laser pointer
// driven from the audience window and from the presenter's preview, the spotlight, neither printed
// nor in a scene's way; the room's QR code (decoded); the wake lock; the idle cursor.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import jsQR from 'jsqr';
import { deckReady, deckUrl, describeBrowser, gotoScene, holdSession, imagePixels, instrumentWebGL, luminance, test } from './harness';
import { boxOf, drag, path } from './pointer-input';

const CUR = 'section[aria-current="page"]';

/** The laser dot's centre, or null while it is hidden. */
const dot = (page: Page) =>
  page.evaluate(() => {
    const el = document.querySelector<HTMLElement>('[data-laser]');
    if (!el || el.hidden) return null;
    const r = el.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
  });

/** Opaque pixels of the laser's trail canvas. */
const trailPixels = (page: Page) =>
  page.evaluate(() => {
    const c = document.querySelector<HTMLCanvasElement>('.laser-trail');
    if (!c || !c.width) return 0;
    // Read a copy: reading the page's own canvas again and again makes Chromium warn.
    const copy = Object.assign(document.createElement('canvas'), { width: c.width, height: c.height }).getContext('2d')!;
    copy.drawImage(c, 0, 0);
    const d = copy.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
    return n;
  });

/** Mean luminance of a rectangle of the page. */
const meanLuminance = async (page: Page, clip: { x: number; y: number; width: number; height: number }) =>
  luminance(await imagePixels(page, await page.screenshot({ clip }))).mean;

describeBrowser('laser pointer and spotlight', () => {
  test("a laser turned on before the windows' session is in reaches the presenter window once it is", async ({ decks }) => {
    const { page } = await decks.page({ viewport: { width: 1280, height: 720 } });
    const release = await holdSession(page); // until the laser is on
    await page.goto(deckUrl('#/4'), { waitUntil: 'load' });
    await deckReady(page);
    await page.keyboard.press('l');
    expect(await page.locator('.toolbar [data-action="laser"]').getAttribute('aria-pressed')).toBe('true');
    release();
    const { presenter } = await decks.openPresenter(page);
    await presenter.locator('.toolbar [data-action="laser"][aria-pressed="true"]').waitFor({ timeout: 10_000 });
  });

  test('L: a dot with a fading trail follows the mouse, and the mouse over the presenter preview moves it to the same spot', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/4');
    await page.keyboard.press('l');
    expect(await page.locator('.toolbar [data-action="laser"]').getAttribute('aria-pressed')).toBe('true');
    const slide = await boxOf(page, CUR);
    for (const p of path(slide.at(0.3, 0.4), slide.at(0.6, 0.5), 12)) await page.mouse.move(p.x, p.y);
    await expect.poll(() => dot(page)).not.toBeNull();
    const end = slide.at(0.6, 0.5);
    const d = (await dot(page))!;
    expect(Math.hypot(d.x - end.x, d.y - end.y)).toBeLessThan(2);
    expect(await trailPixels(page)).toBeGreaterThan(50);
    await expect.poll(() => trailPixels(page), { timeout: 1500 }).toBe(0); // faded within about a second
    expect(await page.evaluate(() => getComputedStyle(document.querySelector('section[aria-current="page"]')!).cursor)).toBe('none');
    // The presenter window's preview drives it.
    const { presenter } = await decks.openPresenter(page);
    await presenter.bringToFront();
    // Once its session is in, the presenter window knows the laser is on (before, its mouse moves point nowhere).
    await presenter.locator('.toolbar [data-action="laser"][aria-pressed="true"]').waitFor({ timeout: 20_000 });
    const preview = await boxOf(presenter, '.presenter-current .presenter-frame');
    for (const p of path(preview.at(0.5, 0.5), preview.at(0.25, 0.7), 8)) await presenter.mouse.move(p.x, p.y);
    const want = slide.at(0.25, 0.7);
    await expect
      .poll(async () => {
        const p = await dot(page);
        return p ? Math.hypot(p.x - want.x, p.y - want.y) : Infinity;
      })
      .toBeLessThan(2);
    // The presenter sees the dot where it points, on the preview.
    const echo = await presenter.locator('.pointer-echo .laser-dot').boundingBox();
    const there = preview.at(0.25, 0.7);
    expect(Math.hypot(echo!.x + echo!.width / 2 - there.x, echo!.y + echo!.height / 2 - there.y)).toBeLessThan(2);
    // L in the presenter window turns it off in both.
    await presenter.keyboard.press('l');
    await expect.poll(() => dot(page)).toBeNull();
    expect(await page.locator('.toolbar [data-action="laser"]').getAttribute('aria-pressed')).toBe('false');
  });

  test('hold X: everything dims but a circle around the pointer, from either window; neither tool takes a scene drag or prints', async ({
    decks,
  }) => {
    const { page, context } = await decks.open('#/1', { init: instrumentWebGL });
    await gotoScene(page, 'quaternion-box');
    const slide = await boxOf(page, CUR);
    const at = slide.at(0.3, 0.4);
    await page.mouse.move(at.x, at.y);
    const corner = { x: 1180, y: 20, width: 60, height: 40 };
    const spot = { x: at.x - 20, y: at.y - 20, width: 40, height: 40 };
    const [cornerBefore, spotBefore] = [await meanLuminance(page, corner), await meanLuminance(page, spot)];
    await page.keyboard.down('x');
    await page.mouse.move(at.x + 1, at.y);
    await page.locator('.spotlight').waitFor();
    expect(await meanLuminance(page, corner)).toBeLessThan(cornerBefore * 0.4);
    expect(Math.abs((await meanLuminance(page, spot)) - spotBefore)).toBeLessThan(spotBefore * 0.1 + 2);
    // With the spotlight and the laser on, a drag on the scene still orbits it.
    await page.keyboard.press('l');
    const view = await boxOf(page, `${CUR} .scene-viewport`);
    const before = await page.evaluate(() => (window as unknown as { __gl: { draws: number } }).__gl.draws);
    await drag(context, page, 'mouse', path(view.at(0.3, 0.5), view.at(0.7, 0.6)));
    await expect.poll(() => page.evaluate(() => (window as unknown as { __gl: { draws: number } }).__gl.draws)).toBeGreaterThan(before);
    // Not printed.
    await page.emulateMedia({ media: 'print' });
    const shown = await page.evaluate(() =>
      ['[data-laser]', '.spotlight', '.laser-trail'].map((s) => getComputedStyle(document.querySelector(s)!).display),
    );
    expect(shown).toEqual(['none', 'none', 'none']);
    await page.emulateMedia({ media: 'screen' });
    await page.keyboard.up('x');
    await expect.poll(() => page.locator('.spotlight').isVisible()).toBe(false);
    // From the presenter window: hold X there.
    const { presenter } = await decks.openPresenter(page);
    await presenter.bringToFront();
    await presenter.keyboard.down('x');
    await expect.poll(() => page.locator('.spotlight').isVisible()).toBe(true);
    await presenter.keyboard.up('x');
    await expect.poll(() => page.locator('.spotlight').isVisible()).toBe(false);
  });

  test('with prefers-reduced-motion the laser has no trail', async ({ decks }) => {
    const { page } = await decks.open('#/4', { reducedMotion: 'reduce' });
    await page.keyboard.press('l');
    const slide = await boxOf(page, CUR);
    for (const p of path(slide.at(0.3, 0.4), slide.at(0.6, 0.5), 12)) await page.mouse.move(p.x, p.y);
    await expect.poll(() => dot(page)).not.toBeNull();
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))); // a trail would be drawn by now
    expect(await trailPixels(page)).toBe(0);
  });
});

describeBrowser('QR code and presenting aids', () => {
  test('Q shows a QR code whose text is the address, scene state included; Esc closes it; the presenter button opens it', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/1');
    await gotoScene(page, 'slerp-movers', '?t=0.25&mode=nlerp');
    await page.keyboard.press('q');
    await page.locator('[data-qr]').waitFor();
    const href = await page.evaluate(() => location.href);
    expect(href).toContain('t=0.25');
    // Decode what is on screen.
    const qr = await imagePixels(page, await page.locator('[data-qr] svg').screenshot());
    const text = jsQR(new Uint8ClampedArray(qr.data), qr.width, qr.height)?.data ?? null;
    expect(text).toBe(href);
    const size = await page.locator('[data-qr] svg').boundingBox();
    expect(size!.height).toBeGreaterThan(400);
    await page.keyboard.press('Escape');
    await expect.poll(() => page.locator('[data-qr]').isVisible()).toBe(false);
    expect(await page.locator('.overview').isHidden()).toBe(true);
    // The presenter window's button shows it on the audience window.
    const { presenter } = await decks.openPresenter(page);
    await presenter.bringToFront();
    await presenter.click('.toolbar [data-action="qr"]');
    await page.locator('[data-qr]').waitFor();
    await expect.poll(() => presenter.locator('.toolbar [data-action="qr"]').getAttribute('aria-pressed')).toBe('true');
    await presenter.keyboard.press('q');
    await expect.poll(() => page.locator('[data-qr]').isVisible()).toBe(false);
    await expect.poll(() => presenter.locator('.toolbar [data-action="qr"]').getAttribute('aria-pressed')).toBe('false');
  });

  test('an address too long for a code: the slide’s address alone, saying so in Korean broken between words; no code when even that is too long; Q works after', async ({
    decks,
  }) => {
    const deck = await decks.open('#/1');
    const { page } = deck;
    const dialog = page.locator('[data-qr]');
    const decodeShown = async () => {
      const qr = await imagePixels(page, await dialog.locator('svg').screenshot());
      return jsQR(new Uint8ClampedArray(qr.data), qr.width, qr.height)?.data ?? null;
    };
    /** Where `sel`'s text in the dialog breaks a line inside a word (Korean must break at spaces), its font size, whether it shows. */
    const lines = (sel: string) =>
      dialog.locator(sel).evaluate((el) => {
        const text = el.firstChild as Text;
        const range = document.createRange();
        const split: string[] = [];
        let top = -1;
        for (let i = 0; i < text.length; i++) {
          range.setStart(text, i);
          range.setEnd(text, i + 1);
          const r = range.getClientRects()[0];
          if (!r || /\s/.test(text.data[i])) continue;
          if (top >= 0 && r.top > top + 2 && !/[\s—-]/.test(text.data[i - 1])) split.push(text.data.slice(Math.max(0, i - 4), i + 4));
          top = r.top;
        }
        return { split, px: parseFloat(getComputedStyle(el).fontSize), visible: el.getBoundingClientRect().height > 0 };
      });
    // The rotation converter's longest field (600 characters), typed with full-width commas: ~5 kB in the URL.
    const typed = `1${'，'.repeat(594)}0，0，0`; // 600 characters
    const slide = await gotoScene(page, 'rotation-converter', `?form=quat-wxyz&value=${encodeURIComponent(typed)}`);
    await expect.poll(() => page.locator(`${CUR} [data-form="quat-wxyz"]`).inputValue()).toBe(typed);
    const href = await page.evaluate(() => location.href);
    expect(href).toContain('value=');
    expect(new TextEncoder().encode(href).length).toBeGreaterThan(2331); // uqr's most at level M
    const short = href.slice(0, href.indexOf('?', href.indexOf('#')));
    expect(short.endsWith(`#/${slide}`)).toBe(true);
    await page.keyboard.press('q');
    await dialog.waitFor();
    await expect.poll(() => dialog.getAttribute('data-state')).toBe('short');
    expect(await dialog.locator('.qr-note').innerText()).toContain('장면 상태가 길어 QR에는 슬라이드 주소만 담았습니다');
    expect(await decodeShown()).toBe(short);
    expect(await dialog.locator('.qr-url').innerText()).toBe(short);
    expect((await dialog.locator('svg').boundingBox())!.height).toBeGreaterThan(400);
    for (const sel of ['.qr-title', '.qr-note']) {
      const l = await lines(sel);
      expect(l, sel).toMatchObject({ split: [], visible: true });
      expect(l.px, sel).toBeGreaterThanOrEqual(16);
    }
    // Even the slide's address too long (a page address no link has; made here without a reload): the message alone.
    await page.evaluate(() => history.replaceState(history.state, '', `${location.pathname}?${'a'.repeat(2400)}${location.hash}`));
    await expect.poll(() => dialog.getAttribute('data-state')).toBe('none');
    expect(await dialog.locator('.qr-title').innerText()).toBe('주소가 너무 길어 QR 코드로 만들 수 없습니다');
    expect(await dialog.locator('.qr-note').innerText()).toMatch(/2,331바이트까지/);
    expect(await dialog.locator('svg').isVisible()).toBe(false);
    expect(await dialog.locator('.qr-url').isVisible()).toBe(false);
    for (const sel of ['.qr-title', '.qr-note']) {
      const l = await lines(sel);
      expect(l, sel).toMatchObject({ split: [], visible: true });
      expect(l.px, sel).toBeGreaterThanOrEqual(16);
    }
    await page.evaluate((h) => history.replaceState(history.state, '', h), href);
    await expect.poll(() => dialog.getAttribute('data-state')).toBe('short');
    await page.keyboard.press('Escape');
    await expect.poll(() => dialog.isVisible()).toBe(false);
    // Not stuck: on a slide with a short address, Q shows the whole address again.
    await deck.goTo(4);
    await page.keyboard.press('q');
    await dialog.waitFor();
    await expect.poll(() => dialog.getAttribute('data-state')).toBe('full');
    const normal = await page.evaluate(() => location.href);
    expect(normal.endsWith('#/4')).toBe(true);
    expect(await decodeShown()).toBe(normal);
    expect(await dialog.locator('.qr-note').isVisible()).toBe(false);
    await page.keyboard.press('q');
    await expect.poll(() => dialog.isVisible()).toBe(false);
    expect(await page.locator('.toolbar [data-action="qr"]').getAttribute('aria-pressed')).toBe('false');
  });

  test('the help overlay lists the hall keys; those keys typed into a field stay in the field', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    await page.keyboard.press('?');
    // It opens at its top, its title in view (the list is longer than a 720 px window).
    const opened = await page.evaluate(() => {
      const d = document.querySelector<HTMLDialogElement>('.help-dialog')!;
      const t = d.querySelector('h2')!.getBoundingClientRect();
      return {
        scrollTop: d.scrollTop,
        scrolls: d.scrollHeight > d.clientHeight,
        titleTop: t.top,
        dialogTop: d.getBoundingClientRect().top,
      };
    });
    expect(opened.scrolls).toBe(true);
    expect(opened.scrollTop).toBe(0);
    expect(opened.titleTop).toBeGreaterThanOrEqual(opened.dialogTop);
    const rows = await page.locator('.help-dialog tr').allInnerTexts();
    for (const key of ['D', 'Ctrl+Z', 'L', 'X', 'Q', '스타일러스'])
      expect(
        rows.some((r) => r.startsWith(key)),
        key,
      ).toBe(true);
    await page.keyboard.press('Escape');
    const n = await page.evaluate(() => Number(document.querySelector<HTMLElement>('section.has-exercise')!.dataset.slide));
    await page.evaluate((k) => (location.hash = `#/${k}`), n);
    const field = page.locator(`${CUR} .exercise input`).first();
    await field.waitFor();
    await field.pressSequentially('dlqx');
    expect(await field.inputValue()).toBe('dlqx');
    expect(await page.evaluate(() => document.body.classList.contains('mode-drawing'))).toBe(false);
    expect(await page.locator('[data-qr]').count()).toBe(0);
    expect(await page.locator('[data-laser]').count()).toBe(0);
  });

  test('holds a screen wake lock while fullscreen or while a presenter is connected; hides the cursor after 2 s of stillness', async ({
    decks,
  }) => {
    const countLocks = () => {
      const w = window as unknown as { __locks: number };
      w.__locks = 0;
      const orig = WakeLock.prototype.request;
      WakeLock.prototype.request = async function (this: WakeLock, type?: WakeLockType) {
        const s = await orig.call(this, type);
        w.__locks++;
        s.addEventListener('release', () => w.__locks--);
        return s;
      };
    };
    // A browser grants a screen wake lock to a visible page without asking; the headless shell has no
    // screen and refuses it unless told.
    const { page, context } = await decks.open('#/4', { init: countLocks, permissions: ['screen-wake-lock'] });
    const locks = (p: Page) => p.evaluate(() => (window as unknown as { __locks: number }).__locks);
    expect(await locks(page)).toBe(0);
    await page.keyboard.press('f');
    await expect.poll(() => locks(page)).toBe(1);
    await page.keyboard.press('f');
    await expect.poll(() => locks(page)).toBe(0);
    await context.addInitScript(countLocks); // for the presenter window too
    const { presenter } = await decks.openPresenter(page);
    await expect.poll(() => locks(page)).toBe(1);
    await expect.poll(() => locks(presenter)).toBe(1);
    // The idle cursor.
    await page.bringToFront();
    const slide = await boxOf(page, CUR);
    const cursor = () => page.evaluate(() => getComputedStyle(document.querySelector('section[aria-current="page"] .slide-text')!).cursor);
    // When the last mouse move happened, and when the cursor was hidden after it.
    await page.evaluate(() => {
      const w = window as unknown as { __moved: number; __hidden: number };
      addEventListener('pointermove', (e) => ((w.__moved = e.timeStamp), (w.__hidden = 0)), true);
      new MutationObserver(() => {
        if (document.body.classList.contains('mode-cursor-hidden') && !w.__hidden) w.__hidden = performance.now();
      }).observe(document.body, { attributes: true, attributeFilter: ['class'] });
    });
    await page.mouse.move(slide.at(0.3, 0.5).x, slide.at(0.3, 0.5).y);
    expect(await cursor()).not.toBe('none');
    await page.waitForFunction(() => (window as unknown as { __hidden: number }).__hidden > 0, undefined, { timeout: 5000 });
    expect(await cursor()).toBe('none');
    const still = await page.evaluate(() => {
      const w = window as unknown as { __moved: number; __hidden: number };
      return w.__hidden - w.__moved;
    });
    expect(still).toBeGreaterThanOrEqual(1990); // 2 s of stillness, not sooner
    expect(still).toBeLessThan(3000);
    await page.mouse.move(slide.at(0.35, 0.5).x, slide.at(0.35, 0.5).y);
    expect(await cursor()).not.toBe('none');
  });
});
