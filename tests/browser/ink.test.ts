// Ink (issue 9, part 1): a stylus draws without a mode switch while fingers and the mouse keep
// orbiting the scene; draw mode; both windows in step within 200 ms (stroke, undo, clear); reload;
// steps, resize and the presenter preview keep the ink in place; export/import; print; axe.
import fs from 'node:fs';
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { axeSerious, describeBrowser, gotoScene, instrumentWebGL, sceneSettled, test } from './harness';
import { boxOf, drag, eventAt, inkChangedAt, inkCount, inkMark, path, stampEvents, watchInk } from './pointer-input';

const CUR = 'section[aria-current="page"]';
const PREVIEW = '.presenter-current';
const draws = (page: Page) => page.evaluate(() => (window as unknown as { __gl: { draws: number } }).__gl.draws);

/** The box of the current slide's first stroke, in fractions of the box of `frame`. */
const strokeBox = (page: Page, scope: string, frame: string) =>
  page.evaluate(
    ([s, f]) => {
      const p = document.querySelector(`${s} [data-ink] path`)!.getBoundingClientRect();
      const r = document.querySelector(f)!.getBoundingClientRect();
      return [(p.left - r.left) / r.width, (p.top - r.top) / r.height, p.width / r.width, p.height / r.height];
    },
    [scope, frame],
  );

const near = (a: number[], b: number[], tol = 0.004) => a.every((v, i) => Math.abs(v - b[i]) <= tol);

describeBrowser('ink', () => {
  test('a stylus draws over a live scene without a mode switch; fingers and the mouse still orbit it; D lets the mouse draw', async ({
    decks,
  }) => {
    const { page, context } = await decks.open('#/1', { init: instrumentWebGL, hasTouch: true });
    await gotoScene(page, 'euler-gimbal');
    await sceneSettled(page);
    const view = await boxOf(page, `${CUR} .scene-viewport`);
    // Pen: a stroke, and the scene draws nothing (it never saw the press).
    let before = await draws(page);
    await drag(context, page, 'pen', path(view.at(0.2, 0.3), view.at(0.8, 0.4)));
    await expect.poll(() => inkCount(page, CUR)).toBe(1);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))); // a frame the press asked for would be drawn by now
    expect(await draws(page)).toBe(before);
    expect(await page.evaluate(() => document.body.classList.contains('mode-drawing'))).toBe(false);
    // Finger and mouse: the scene orbits (it draws frames), no ink.
    for (const kind of ['touch', 'mouse'] as const) {
      before = await draws(page);
      await drag(context, page, kind, path(view.at(0.3, 0.7), view.at(0.7, 0.6)));
      await expect.poll(() => draws(page), { message: kind }).toBeGreaterThan(before);
      await sceneSettled(page);
      expect(await inkCount(page, CUR), kind).toBe(1);
    }
    // Draw mode: the mouse draws, over the scene too; Esc and D leave it.
    await page.keyboard.press('d');
    expect(await page.evaluate(() => document.body.classList.contains('mode-drawing'))).toBe(true);
    await page.locator('.ink-palette').waitFor();
    expect(await page.locator('.toolbar [data-action="draw"]').getAttribute('aria-pressed')).toBe('true');
    await drag(context, page, 'mouse', path(view.at(0.2, 0.8), view.at(0.6, 0.8)));
    await expect.poll(() => inkCount(page, CUR)).toBe(2);
    // axe, with ink and the palette on screen (the slide, the palette and the toolbar).
    expect(await axeSerious(page, { include: [CUR, '.ink-palette', '.toolbar'] })).toEqual([]);
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => document.body.classList.contains('mode-drawing'))).toBe(false);
    expect(await page.locator('.overview').isHidden()).toBe(true);
    expect(await page.locator('.ink-palette').isHidden()).toBe(true);
    await page.keyboard.press('d');
    await page.keyboard.press('d');
    expect(await page.evaluate(() => document.body.classList.contains('mode-drawing'))).toBe(false);
    // The eraser takes whole strokes; Ctrl+Z brings them back.
    await page.keyboard.press('d');
    await page.click('.ink-palette [data-tool="eraser"]');
    await drag(context, page, 'mouse', path(view.at(0.4, 0.1), view.at(0.4, 0.95), 30));
    await expect.poll(() => inkCount(page, CUR)).toBe(0);
    await page.keyboard.press('Control+z');
    await expect.poll(() => inkCount(page, CUR)).toBe(2);
  });

  test('both windows show the same ink within 200 ms, both ways, with undo and clear; reloads keep it; steps and resizes do not move it', async ({
    decks,
  }) => {
    const { page, context } = await decks.open('#/4');
    const { presenter } = await decks.openPresenter(page);
    await presenter.waitForFunction(() => document.querySelector('.presenter-counter')?.textContent?.startsWith('4 /'));
    await watchInk(presenter, PREVIEW);
    await watchInk(page, CUR);
    const figures: Record<string, number> = {};
    const timed = async (name: string, from: Page, to: Page, type: string, n: number, act: () => Promise<unknown>) => {
      await stampEvents(from, type);
      const mark = await inkMark(to);
      await act();
      figures[name] = (await inkChangedAt(to, n, mark)) - (await eventAt(from, type));
    };
    // Audience → presenter: a mouse stroke in draw mode.
    await page.bringToFront();
    await page.keyboard.press('d');
    const slide = await boxOf(page, CUR);
    await timed('audience → presenter: stroke', page, presenter, 'pointerup', 1, () =>
      drag(context, page, 'mouse', path(slide.at(0.3, 0.55), slide.at(0.6, 0.62))),
    );
    // The preview shows it at the same spot of the slide.
    expect(near(await strokeBox(presenter, PREVIEW, `${PREVIEW} .presenter-frame`), await strokeBox(page, CUR, CUR))).toBe(true);
    // Presenter → audience: a pen on the preview of the current slide.
    await presenter.bringToFront();
    const preview = await boxOf(presenter, `${PREVIEW} .presenter-frame`);
    await timed('presenter → audience: stroke', presenter, page, 'pointerup', 2, () =>
      drag(context, presenter, 'pen', path(preview.at(0.2, 0.8), preview.at(0.7, 0.85))),
    );
    await timed('presenter → audience: undo (Ctrl+Z)', presenter, page, 'keydown', 1, () => presenter.keyboard.press('Control+z'));
    await page.bringToFront();
    await timed('audience → presenter: clear slide', page, presenter, 'click', 0, () => page.click('.ink-palette [data-act="clear"]'));
    await timed('audience → presenter: undo of the clear', page, presenter, 'keydown', 1, () => page.keyboard.press('Control+z'));
    console.log(
      `[ink sync latency, ms] ${Object.entries(figures)
        .map(([k, v]) => `${k}: ${v.toFixed(1)}`)
        .join('; ')}`,
    );
    for (const [k, v] of Object.entries(figures)) expect(v, k).toBeLessThan(200);
    // Step reveals, other slides and a resize leave it where it was on the slide.
    const at = await strokeBox(page, CUR, CUR);
    await page.keyboard.press('Escape');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowLeft');
    await page.setViewportSize({ width: 900, height: 700 });
    expect(await inkCount(page, CUR)).toBe(1);
    expect(near(await strokeBox(page, CUR, CUR), at)).toBe(true);
    // A reload of either window keeps it.
    await page.reload();
    await page.waitForFunction(() => document.body.classList.contains('mode-ready'));
    await expect.poll(() => inkCount(page, CUR)).toBe(1);
    await presenter.reload();
    await presenter.locator('.presenter').waitFor();
    await expect.poll(() => inkCount(presenter, PREVIEW)).toBe(1);
  });

  test('ink survives a step reveal on a slide with steps', async ({ decks }) => {
    const { page, context } = await decks.open('#/1');
    const n = await page.evaluate(() =>
      Number(document.querySelector<HTMLElement>('section[data-steps]:not([data-steps="0"])')!.dataset.slide),
    );
    await page.evaluate((k) => (location.hash = `#/${k}`), n);
    await page.keyboard.press('d');
    const slide = await boxOf(page, CUR);
    await drag(context, page, 'mouse', path(slide.at(0.1, 0.9), slide.at(0.4, 0.9)));
    await page.keyboard.press('Escape');
    await page.keyboard.press('ArrowRight');
    expect(await page.evaluate(() => document.querySelector('section[aria-current="page"] .step.is-shown'))).not.toBeNull();
    expect(await inkCount(page, CUR)).toBe(1);
    expect(await page.locator(`${CUR} [data-ink] path`).isVisible()).toBe(true);
  });

  test('exports the ink as JSON and imports it into a fresh browser; a bad file gets a message', async ({ decks }) => {
    const { page, context } = await decks.open('#/6');
    await page.keyboard.press('d');
    const slide = await boxOf(page, CUR);
    await drag(context, page, 'mouse', path(slide.at(0.2, 0.5), slide.at(0.5, 0.5)));
    await drag(context, page, 'mouse', path(slide.at(0.2, 0.6), slide.at(0.5, 0.7)));
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('.ink-palette [data-act="exportFile"]')]);
    const file = await download.path();
    const data = JSON.parse(fs.readFileSync(file, 'utf8'));
    expect(data.format).toBe('orientation-ink');
    // Kept by the slide's id, not its number, so a deck with slides inserted still puts it right.
    const id = await page.evaluate(() => document.querySelector<HTMLElement>('section[data-slide="6"]')!.dataset.id);
    expect(id).toMatch(/^[a-z0-9-]+$/);
    expect(Object.keys(data.slides)).toEqual([id]);
    expect(data.slides[id!]).toHaveLength(2);
    const fresh = await decks.open('#/6');
    await fresh.page.keyboard.press('d');
    const input = fresh.page.locator('.ink-palette input[type="file"]');
    await input.setInputFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('{"format":"orientation-ink"') });
    await expect.poll(() => fresh.page.locator('.ink-status').innerText()).toContain('JSON');
    await input.setInputFiles(file);
    await expect.poll(() => inkCount(fresh.page, CUR)).toBe(2);
    expect(await fresh.page.locator('.ink-status').innerText()).toContain('가져왔습니다');
    expect(fresh.problems).toEqual([]);
    await fresh.context.close();
  });
});
