// The 2D scenes at their edges, as a student meets them: which handle a drag takes, what the URL
// keeps, and readouts and labels that stay inside their boxes.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, test, waitSceneReady } from './harness';

/** The current slide's figure: its world half-size, the stage margin, and whether a plot takes part of the viewport. */
interface Fit {
  readonly hh: number;
  readonly margin?: number;
  readonly plot?: boolean;
}

/** Client px of world (x, y) on the current slide's 2D stage (the fit of kit/2d/stage.ts and kit/plot.ts splitForPlot). */
async function toClient(page: Page, fit: Fit, x: number, y: number): Promise<[number, number]> {
  const vp = await page.locator('section[aria-current="page"] .scene-viewport').evaluate((e) => {
    const r = e.getBoundingClientRect();
    return { x: r.left, y: r.top, w: e.clientWidth, h: e.clientHeight, k: r.width / e.clientWidth };
  });
  const { hh, margin = 14, plot = false } = fit;
  let [fw, fh] = [vp.w, vp.h];
  if (plot && vp.w / vp.h >= 1.25) fw = vp.w - Math.min(280, Math.max(190, vp.w * 0.42));
  else if (plot) fh = Math.round(vp.h * 0.62);
  const scale = Math.min((fw - 2 * margin) / (2 * hh), (fh - 2 * margin) / (2 * hh));
  return [vp.x + (fw / 2 + x * scale) * vp.k, vp.y + (fh / 2 - y * scale) * vp.k];
}

/** Presses at world (x0, y0), moves to (x1, y1) in steps, releases. */
async function drag(page: Page, fit: Fit, from: [number, number], to: [number, number]): Promise<void> {
  const [ax, ay] = await toClient(page, fit, ...from);
  const [bx, by] = await toClient(page, fit, ...to);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(ax + ((bx - ax) * i) / 10, ay + ((by - ay) * i) / 10);
  await page.mouse.up();
}

const deg = (d: number): [number, number] => [Math.cos((d * Math.PI) / 180), Math.sin((d * Math.PI) / 180)];
/** The scene's state in the URL's query (only what differs from the slide). */
const query = async (page: Page) => Object.fromEntries(new URLSearchParams((await page.evaluate(() => location.hash)).split('?')[1] ?? ''));

describeBrowser('2D scenes at the edges', () => {
  test('angle-2d slide 12 (φ = 0): dragging the knob turns θ, as the note says; a click on it makes the next drag take the end frame (φ)', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/12');
    await waitSceneReady(page);
    const fit = { hh: 1.4 };
    await drag(page, fit, deg(30), deg(90));
    await page.waitForFunction(() => /[?&](theta|phi)=/.test(location.hash));
    expect(await query(page)).toEqual({ theta: '90' });
    // A click (press, release) on the stack, then a drag: the end frame's handle, which sets φ.
    const [cx, cy] = await toClient(page, fit, ...deg(90));
    await page.mouse.click(cx, cy);
    await drag(page, fit, deg(90), deg(150));
    await page.waitForFunction(() => location.hash.includes('phi='));
    const q = await query(page);
    expect(Number(q.theta)).toBe(90);
    expect(Number(q.phi)).toBeCloseTo(60, -1);
  });
});
