// The deck as a person with assistive technology, a keyboard, reduced motion or a zoomed or narrow
// window meets it: the window's title follows the slide (the presenter window's too); the skip link
// lands on the slide's heading, visibly focused; each slide change (and each step revealed) is
// announced once; the overview, help and QR dialogs take the focus and give it back; axe (WCAG 2.2
// A/AA) finds nothing serious in the overview, the help dialog and the presenter window, light and
// dark; with reduced motion nothing animates on a move and the phone layout jumps; targets are at
// least 24 × 24 px; the reading layout reflows at 320 px and the deck fits a window zoomed to 200 %.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import {
  axeSerious,
  allContent,
  currentSlide,
  describeBrowser,
  differingPixels,
  goTo,
  imagePixels,
  slideCount,
  slideNumber,
  setColorScheme,
  slideReady,
  test,
} from './harness';

const CUR = 'section[aria-current="page"]';
const phone = { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true } as const;

/** The title a window shows on slide `n`, read from the slide's own title. */
async function titleOf(page: Page, n: number, prefix = ''): Promise<string> {
  const [title, total] = await page.evaluate(
    (k) => [
      document.querySelector(`section[data-slide="${k}"]`)!.getAttribute('data-title')!,
      document.querySelectorAll('section[data-slide]').length,
    ],
    n,
  );
  return `${prefix}${n} / ${total} · ${title} — 3차원 오리엔테이션`;
}

/** What has the focus, for the assertions. */
const focused = (page: Page) =>
  page.evaluate(() => {
    const a = document.activeElement as HTMLElement | null;
    return {
      tag: a?.tagName.toLowerCase() ?? '',
      action: a?.dataset.action ?? '',
      inDialog: a?.closest('dialog')?.className ?? '',
      inCurrent: !!a?.closest('section[aria-current="page"]'),
      visible: !!a?.matches(':focus-visible') && getComputedStyle(a).outlineStyle !== 'none',
    };
  });

/** Every text the live region is given from now on (window.__said). */
async function listen(page: Page): Promise<void> {
  await page.evaluate(() => {
    const said: string[] = [];
    (globalThis as unknown as { __said: string[] }).__said = said;
    new MutationObserver(() => said.push(document.getElementById('announcer')!.textContent ?? '')).observe(
      document.getElementById('announcer')!,
      { childList: true, characterData: true, subtree: true },
    );
  });
}
const said = (page: Page) => page.evaluate(() => (globalThis as unknown as { __said: string[] }).__said.slice());

/** axe's serious and critical findings (light: WCAG 2.2 A/AA and best practices; dark: contrast), in `include` less `exclude`. */
function axeIn(page: Page, scheme: 'light' | 'dark', include?: string, exclude?: string): Promise<string[]> {
  return axeSerious(page, { include, exclude, rules: scheme === 'dark' ? ['color-contrast'] : undefined });
}

/** Visible targets of `selector` smaller than 24 × 24 CSS px. For page.evaluate. */
function smallTargets(selector: string): string[] {
  return Array.from(document.querySelectorAll<HTMLElement>(selector))
    .filter((el) => el.checkVisibility({ visibilityProperty: true }))
    .map((el) => ({ el, r: el.getBoundingClientRect() }))
    .filter(({ r }) => r.width < 24 || r.height < 24)
    .map(({ el, r }) => `${el.className || el.tagName} "${el.getAttribute('aria-label') ?? el.textContent}" ${r.width}×${r.height}`);
}

describeBrowser('accessibility of the deck shell', () => {
  test('the window title follows the slide, in the audience and the presenter window', async ({ decks }) => {
    const { page } = await decks.open('#/3');
    expect(await page.title()).toBe(await titleOf(page, 3));
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => page.title()).toBe(await titleOf(page, 4));
    await page.keyboard.press('End');
    const last = await slideCount(page);
    await expect.poll(() => page.title()).toBe(await titleOf(page, last));
    const { presenter } = await decks.openPresenter(page);
    await expect.poll(() => presenter.title(), { timeout: 10_000 }).toBe(await titleOf(page, last, '발표자 보기 — '));
    await presenter.keyboard.press('Home');
    await expect.poll(() => presenter.title(), { timeout: 10_000 }).toBe(await titleOf(page, 1, '발표자 보기 — '));
    await expect.poll(() => page.title(), { timeout: 10_000 }).toBe(await titleOf(page, 1));
  });

  test('the skip link is the first Tab stop and puts the focus, visibly, on the slide’s heading', async ({ decks }) => {
    const { page } = await decks.open('#/5');
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.className)).toBe('skip-link');
    const box = await page.locator('.skip-link').boundingBox();
    expect(box!.y).toBeGreaterThanOrEqual(0); // shown while focused
    // The heading's box (and a little around it) as drawn before and after: the focus ring shows.
    const heading = page.locator(`${CUR} :is(h1, h2)`).first();
    const r = (await heading.boundingBox())!;
    const clip = { x: r.x, y: r.y, width: r.width, height: r.height };
    const before = await imagePixels(page, await page.screenshot({ clip }));
    await page.keyboard.press('Enter');
    const after = await imagePixels(page, await page.screenshot({ clip }));
    expect(differingPixels(before, after, 40), 'the focus ring is drawn').toBeGreaterThan(2 * (r.width + r.height));
    const f = await focused(page);
    expect(f).toMatchObject({ inCurrent: true, visible: true });
    expect(f.tag).toMatch(/^h[12]$/);
    expect(await page.evaluate(() => location.hash)).toBe('#/5'); // not the link's own #deck
    expect(await currentSlide(page)).toBe(5);
  });

  test('each slide change is announced once, a step revealed with its text', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    await allContent(page);
    // A slide with steps, and the slide after it.
    const [k, steps] = await page.evaluate(() => {
      const s = Array.from(document.querySelectorAll<HTMLElement>('section[data-slide]')).find((x) => Number(x.dataset.steps) > 0)!;
      return [Number(s.dataset.slide), Number(s.dataset.steps)];
    });
    await page.evaluate((n) => (location.hash = `#/${n}`), k);
    await slideReady(page, k);
    await listen(page);
    await page.keyboard.press('ArrowRight');
    const stepText = await page.evaluate(
      (sel) => document.querySelector<HTMLElement>(`${sel} .step[data-step="1"]`)!.innerText.replace(/\s+/g, ' ').trim().slice(0, 8),
      CUR,
    );
    await expect.poll(() => said(page)).toHaveLength(1);
    expect((await said(page))[0]).toMatch(new RegExp(`^단계 1 / ${steps}: `));
    expect((await said(page))[0]).toContain(stepText.replace(/\s.*$/, ''));
    await page.keyboard.press('ArrowLeft');
    await expect.poll(() => said(page)).toEqual([expect.any(String), `단계 0 / ${steps}`]);
    for (let i = 0; i <= steps; i++) await page.keyboard.press('ArrowRight');
    await expect.poll(() => currentSlide(page)).toBe(k + 1);
    const total = await slideCount(page);
    const moves = (await said(page)).slice(2);
    expect(moves).toHaveLength(steps + 1); // each step, then the slide, once
    expect(moves.at(-1)).toBe(
      `슬라이드 ${k + 1} / ${total}: ${await page.evaluate((n) => document.querySelector(`section[data-slide="${n}"]`)!.getAttribute('data-title'), k + 1)}`,
    );
    // A jump (the overview) is one announcement too.
    await page.keyboard.press('o');
    await page.keyboard.press('Home');
    await page.keyboard.press('Enter');
    await expect.poll(() => currentSlide(page)).toBe(1);
    expect((await said(page)).slice(2 + steps + 1)).toEqual([expect.stringMatching(/^슬라이드 1 \//)]);
  });

  test('the overview, help and QR dialogs take the focus and give it back', async ({ decks }) => {
    const { page } = await decks.open('#/4');
    const button = (name: string) => page.locator(`nav.toolbar button[data-action="${name}"]`);
    // Overview from its button: the current slide's item has the focus; Tab stays in the dialog; Esc gives it back.
    await button('overview').focus();
    await page.keyboard.press('Enter');
    expect(await page.locator('dialog.overview').evaluate((d: HTMLDialogElement) => d.open)).toBe(true);
    expect(await page.evaluate(() => document.activeElement?.getAttribute('aria-current'))).toBe('true');
    for (let i = 0; i < 3; i++) await page.keyboard.press('Tab');
    expect((await focused(page)).inDialog).toBe('overview');
    await page.keyboard.press('Escape');
    expect(await page.locator('.overview').isHidden()).toBe(true);
    expect(await focused(page)).toMatchObject({ action: 'overview', inDialog: '' });
    // A slide chosen: the deck shows it and the focus is back on the button.
    await page.keyboard.press('Enter');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Enter');
    await expect.poll(() => currentSlide(page)).toBe(5);
    expect(await focused(page)).toMatchObject({ action: 'overview', inDialog: '' });
    // Opened by its key with nothing focused: closed, the focus is on the deck.
    await page.evaluate(() => (document.activeElement as HTMLElement).blur());
    await page.keyboard.press('o');
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('deck');
    // Help: its title has the focus; Esc gives it back to the button.
    await button('help').focus();
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('help-title');
    await page.keyboard.press('Escape');
    expect(await focused(page)).toMatchObject({ action: 'help', inDialog: '' });
    // QR: the focus is in the dialog while it shows, back on the button after.
    await button('qr').focus();
    await page.keyboard.press('Enter');
    await page.locator('dialog.qr-dialog[open]').waitFor();
    expect(await page.evaluate(() => !!document.activeElement?.closest('dialog.qr-dialog'))).toBe(true);
    await page.keyboard.press('Escape');
    expect(await focused(page)).toMatchObject({ action: 'qr', inDialog: '' });
  });

  test('one-character keys can be turned off in the help dialog (WCAG 2.1.4): B, O and 5 Enter then do nothing, the arrows and the toolbar still work, and the choice survives a reload', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/4');
    const toggle = page.locator('#help-character-keys');
    await page.keyboard.press('?');
    expect(await toggle.isChecked()).toBe(true);
    await toggle.uncheck();
    await page.keyboard.press('Escape');
    const state = () =>
      page.evaluate(() => ({
        slide: Number(document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide')),
        black: !!document.querySelector('.blackout:not([hidden])'),
        overview: !!document.querySelector('dialog.overview[open]'),
      }));
    for (const k of ['b', 'o', '5', 'Enter']) await page.keyboard.press(k);
    expect(await state()).toEqual({ slide: 4, black: false, overview: false });
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => currentSlide(page)).toBe(5);
    await page.reload();
    await slideReady(page, 5);
    await page.keyboard.press('b');
    expect(await state()).toEqual({ slide: 5, black: false, overview: false });
    // The toolbar's help button opens the dialog, whose switch turns them on again.
    await page.locator('nav.toolbar button[data-action="help"]').click();
    expect(await toggle.isChecked()).toBe(false);
    await toggle.check();
    await page.keyboard.press('Escape');
    await page.keyboard.press('b');
    await expect.poll(async () => (await state()).black).toBe(true);
  });

  // Light: the WCAG 2.2 A/AA rules and best practices. Dark: only colours change, so the colour
  // rule alone (as print.test.ts does for the slides). The help dialog is checked before the
  // overview first opens (that loads every slide's content, which makes each pass slow); in the
  // overview, the items (their names, the dialog, contrast), not the thumbnails inside them —
  // aria-hidden, inert copies of the slides, which print.test.ts checks as slides.
  test('axe finds nothing serious in the help dialog and the presenter window (light and dark) and the overview (light)', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/12', { colorScheme: 'light' });
    const { presenter } = await decks.openPresenter(page);
    await expect.poll(() => presenter.locator('.presenter-counter').innerText(), { timeout: 10_000 }).toMatch(/^12 \//);
    for (const scheme of ['light', 'dark'] as const) {
      for (const p of [page, presenter]) await setColorScheme(p, scheme);
      await page.keyboard.press('?');
      await page.locator('dialog.help-dialog[open]').waitFor();
      expect(await axeIn(page, scheme, 'dialog.help-dialog'), `help (${scheme})`).toEqual([]);
      await page.keyboard.press('Escape');
      expect(await axeIn(presenter, scheme), `presenter (${scheme})`).toEqual([]);
    }
    // The overview in the light theme (its dark colours are the theme's tokens, checked above and
    // by print.test.ts; a pass over the overview is slow, for it holds every slide). Its items'
    // size is measured by the target-size test below (24 × 24 px each, stricter than axe's rule,
    // which lays out all of the overview's 69,000 elements to find their neighbours).
    await setColorScheme(page, 'light');
    await page.keyboard.press('o');
    await page.locator('dialog.overview[open]').waitFor();
    const overview = { include: 'dialog.overview', exclude: '.overview-frame', disable: ['target-size'] };
    expect(await axeSerious(page, overview), 'overview (light)').toEqual([]);
    await page.keyboard.press('Escape');
  });

  test('with reduced motion nothing animates on a move, and the phone layout jumps', async ({ decks }) => {
    const running = (page: Page) => page.evaluate(() => document.getAnimations().filter((a) => a.playState === 'running').length);
    const stepped = async (page: Page) => {
      await allContent(page);
      const k = await page.evaluate(() =>
        Number(document.querySelector<HTMLElement>('section[data-steps]:not([data-steps="0"])')!.dataset.slide),
      );
      await page.evaluate((n) => (location.hash = `#/${n}`), k - 1);
      await slideReady(page, k - 1);
    };
    // Without the preference a step fades in (the measurement sees a transition)…
    const plain = await decks.open('#/1');
    await stepped(plain.page);
    await plain.page.keyboard.press('ArrowRight');
    await plain.page.keyboard.press('ArrowRight');
    expect(await running(plain.page)).toBeGreaterThan(0);
    // …with it, neither the slide change nor the step runs anything.
    const { page } = await decks.open('#/1', { reducedMotion: 'reduce' });
    await stepped(page);
    await page.keyboard.press('ArrowRight');
    expect(await running(page)).toBe(0);
    await page.keyboard.press('ArrowRight');
    expect(await running(page)).toBe(0);
    // The phone layout: a move scrolls to the next slide without a smooth scroll (every scroll the
    // page asks for is recorded; headless Chromium may draw a smooth one at once, so its frames cannot tell).
    const record = () => {
      const asked: string[] = [];
      (globalThis as unknown as { __scrolls: string[] }).__scrolls = asked;
      const wrap = <T extends object>(proto: T, name: keyof T) => {
        const orig = proto[name] as (...a: unknown[]) => unknown;
        Object.defineProperty(proto, name, {
          configurable: true,
          value(this: unknown, ...a: unknown[]) {
            const o = a[0] as { behavior?: string } | undefined;
            asked.push(typeof o === 'object' && o ? (o.behavior ?? 'auto') : 'auto');
            return orig.apply(this, a);
          },
        });
      };
      wrap(Element.prototype, 'scrollIntoView');
      wrap(Element.prototype, 'scrollTo');
      wrap(window, 'scrollTo');
      wrap(window, 'scrollBy');
    };
    const scrollsOfMove = async (p: Page) => {
      await p.evaluate(() => ((globalThis as unknown as { __scrolls: string[] }).__scrolls.length = 0));
      await p.keyboard.press('ArrowRight');
      await expect.poll(() => currentSlide(p)).toBe(2);
      await p.waitForFunction(() => Math.abs(document.querySelector('section[data-slide="2"]')!.getBoundingClientRect().top) <= 1);
      return p.evaluate(() => (globalThis as unknown as { __scrolls: string[] }).__scrolls.slice());
    };
    const still = await decks.open('#/1', { ...phone, reducedMotion: 'reduce', init: record });
    const jumped = await scrollsOfMove(still.page);
    expect(jumped.length).toBeGreaterThan(0);
    expect(jumped).not.toContain('smooth');
    expect(await still.page.evaluate(() => getComputedStyle(document.documentElement).scrollBehavior)).toBe('auto');
    const smooth = await decks.open('#/1', { ...phone, init: record });
    expect(await scrollsOfMove(smooth.page)).toContain('smooth'); // the control: without the preference the move is smooth
  });

  test('targets are at least 24 × 24 px: toolbar, dialogs, notices, overview, presenter, scene controls, exercise cards', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/12');
    await page.locator(`${CUR} .lil-gui`).first().waitFor();
    await page.evaluate(() =>
      document.dispatchEvent(
        new CustomEvent('deck-notice', { detail: { id: 'a11y', text: '알림', action: { label: '새로 고침', run: () => undefined } } }),
      ),
    );
    // On the slide: the scene's controls (lil-gui's rows, sliders, tick boxes, play and Reset), its
    // focus button, the readout's links, an exercise card's fields and buttons.
    const onSlide = `${CUR} :is(a[href], button, input, select, textarea, summary, .lil-title, .lil-slider)`;
    expect(await page.evaluate(smallTargets, `nav.toolbar button, .deck-notice button, ${onSlide}`)).toEqual([]);
    // A slide with a tick box, the converter's links, an exercise card: each kind is there, and big enough.
    const kinds = [
      ['angle-lerp-setup', 'input[type="checkbox"]'],
      ['euler-fixed-converter', 'a.cv-all'],
      ['angle-lerp-exercise', '.ex-card input'],
    ] as const;
    for (const [id, kind] of kinds) {
      const n = await slideNumber(page, id);
      await goTo(page, n);
      await page.locator(`${CUR} ${kind}`).first().waitFor();
      expect(await page.evaluate(smallTargets, onSlide), `#/${n} ${id}`).toEqual([]);
    }
    await page.keyboard.press('?');
    expect(await page.evaluate(smallTargets, 'dialog.help-dialog button')).toEqual([]);
    await page.keyboard.press('Escape');
    await page.keyboard.press('o');
    expect(await page.evaluate(smallTargets, '.overview-item')).toEqual([]);
    await page.keyboard.press('Escape');
    const { presenter } = await decks.openPresenter(page);
    expect(await presenter.evaluate(smallTargets, 'button')).toEqual([]);
    const onPhone = await decks.open('#/1', phone);
    expect(await onPhone.page.evaluate(smallTargets, 'nav.toolbar button')).toEqual([]);
  });

  test('the reading layout reflows at 320 px, and the deck fits a window zoomed to 200 %', async ({ decks }) => {
    // What sticks out of the window, or of a box that clips it (not a scroller's content, a formula's hidden MathML, KaTeX's stretched SVG).
    const cut = () => {
      const out: string[] = [];
      const overflow = new Map<Element, string>();
      for (const s of Array.from(document.querySelectorAll<HTMLElement>('section[data-slide]')))
        for (const el of Array.from(s.querySelectorAll('*'))) {
          if (el.closest('.katex-mathml, .visually-hidden, aside.notes, .katex svg, svg *')) continue;
          if (!el.checkVisibility({ visibilityProperty: true })) continue;
          const b = el.getBoundingClientRect();
          if (!b.width) continue;
          let clip: DOMRect | null = null;
          let scrolls = false;
          for (let a = el.parentElement; a && a !== document.body; a = a.parentElement) {
            const o = overflow.get(a) ?? overflow.set(a, getComputedStyle(a).overflowX).get(a)!;
            scrolls = o === 'auto' || o === 'scroll'; // a scroller's content: nothing is lost
            if (scrolls || o === 'hidden' || o === 'clip') {
              clip = a.getBoundingClientRect();
              break;
            }
          }
          if (scrolls) continue;
          const box = clip ?? new DOMRect(0, 0, window.innerWidth, window.innerHeight);
          if (b.left < box.left - 1 || b.right > box.right + 1)
            out.push(`#/${s.dataset.slide} ${el.tagName.toLowerCase()}.${el.getAttribute('class') ?? ''}`);
        }
      return [...new Set(out)];
    };
    const narrow = await decks.open('#/1', { viewport: { width: 320, height: 640 }, hasTouch: true });
    await allContent(narrow.page);
    await narrow.page.evaluate(() => document.fonts.ready);
    expect(await narrow.page.evaluate(() => document.body.classList.contains('mode-read'))).toBe(true);
    expect(await narrow.page.evaluate(() => document.scrollingElement!.scrollWidth - window.innerWidth)).toBeLessThanOrEqual(0);
    expect(await narrow.page.evaluate(cut)).toEqual([]);
    // 200 %: a 1280 × 720 window zoomed is 640 × 360 CSS px. The widest slides (a listing, a matrix,
    // an exercise card, a table) lie whole inside the window, with nothing cut.
    const zoomed = await decks.open('#/1', { viewport: { width: 640, height: 360 }, deviceScaleFactor: 2 });
    await allContent(zoomed.page);
    const widest = await zoomed.page.evaluate(() => {
      const n = (sel: string) => Number(document.querySelector(sel)?.closest('section')?.getAttribute('data-slide') ?? 0);
      return [n('section pre'), n('section .katex .mtable'), n('section [data-exercise]'), n('section table')];
    });
    expect(widest.every(Boolean)).toBe(true);
    for (const k of widest) {
      await zoomed.goTo(k);
      const fit = await zoomed.page.evaluate((sel) => {
        const r = document.querySelector(sel)!.getBoundingClientRect();
        return {
          scroll: document.scrollingElement!.scrollWidth - window.innerWidth,
          inside: r.left >= -1 && r.right <= window.innerWidth + 1 && r.top >= -1 && r.bottom <= window.innerHeight + 1,
        };
      }, CUR);
      expect(fit, `#/${k}`).toEqual({ scroll: 0, inside: true });
      expect(
        (await zoomed.page.evaluate(cut)).filter((f) => f.startsWith(`#/${k} `)),
        `#/${k}`,
      ).toEqual([]);
    }
  });
});
