// Real pen, touch and mouse input for the hall tools' browser tests, dispatched through the
// DevTools protocol (so the page gets genuine PointerEvents with pointerType 'pen' or 'touch').
import type { BrowserContext, Page } from 'playwright-core';

export type Kind = 'pen' | 'touch' | 'mouse';
export interface Point {
  readonly x: number;
  readonly y: number;
}

/** `n + 1` points from `a` to `b` along a gentle wave (a stroke, or a drag across a scene). */
export function path(a: Point, b: Point, n = 24): Point[] {
  return Array.from({ length: n + 1 }, (_, i) => ({
    x: a.x + ((b.x - a.x) * i) / n,
    y: a.y + ((b.y - a.y) * i) / n + Math.sin((i / n) * Math.PI * 2) * 12,
  }));
}

/** Drags along `points` with a stylus, a finger or the mouse. */
export async function drag(context: BrowserContext, page: Page, kind: Kind, points: readonly Point[]): Promise<void> {
  const cdp = await context.newCDPSession(page);
  const [first, ...rest] = points;
  const last = points[points.length - 1];
  if (kind === 'touch') {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ ...first, id: 1 }] });
    for (const p of rest) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ ...p, id: 1 }] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  } else {
    const pointerType = kind === 'pen' ? 'pen' : 'mouse';
    const ev = (type: 'mouseMoved' | 'mousePressed' | 'mouseReleased', p: Point, buttons: number) =>
      cdp.send('Input.dispatchMouseEvent', { type, ...p, button: 'left', buttons, clickCount: 1, pointerType, force: 0.6 });
    await ev('mouseMoved', first, 0);
    await ev('mousePressed', first, 1);
    for (const p of rest) await ev('mouseMoved', p, 1);
    await ev('mouseReleased', last, 0);
  }
  await cdp.detach();
}

/** The centre of `selector`'s box, and a point at fractions (fx, fy) of it. */
export async function boxOf(page: Page, selector: string): Promise<{ at(fx: number, fy: number): Point }> {
  const b = await page.locator(selector).first().boundingBox();
  if (!b) throw new Error(`${selector} has no box`);
  return { at: (fx, fy) => ({ x: b.x + b.width * fx, y: b.y + b.height * fy }) };
}

/** Committed (not live) ink strokes under `scope`. */
export function inkCount(page: Page, scope: string): Promise<number> {
  return page.evaluate((s) => document.querySelectorAll(`${s} [data-ink] path:not([data-live])`).length, scope);
}

/**
 * Starts logging, in `page`, the time (epoch ms, high resolution) at which the number of
 * committed strokes under `scope` changes. `inkMark` then `inkChangedAt` time one change.
 */
export function watchInk(page: Page, scope: string): Promise<void> {
  return page.evaluate((s) => {
    const w = window as unknown as { __inkLog: { n: number; t: number }[] };
    const count = () => document.querySelectorAll(`${s} [data-ink] path:not([data-live])`).length;
    w.__inkLog = [{ n: count(), t: performance.timeOrigin + performance.now() }];
    new MutationObserver(() => {
      const n = count();
      if (w.__inkLog[w.__inkLog.length - 1].n !== n) w.__inkLog.push({ n, t: performance.timeOrigin + performance.now() });
    }).observe(document.body, { subtree: true, childList: true, attributes: true, attributeFilter: ['data-live'] });
  }, scope);
}

/** The log's length now: `inkChangedAt` looks only at changes after it. */
export function inkMark(page: Page): Promise<number> {
  return page.evaluate(() => (window as unknown as { __inkLog: unknown[] }).__inkLog.length);
}

/** Waits until, after `mark`, `page` shows `n` committed strokes, and returns when that happened. */
export async function inkChangedAt(page: Page, n: number, mark: number): Promise<number> {
  const find = ([k, m]: [number, number]) =>
    (window as unknown as { __inkLog: { n: number; t: number }[] }).__inkLog.slice(m).find((e) => e.n === k)?.t ?? 0;
  await page.waitForFunction(find, [n, mark] as [number, number], { timeout: 5000 });
  return page.evaluate(find, [n, mark] as [number, number]);
}

/** Starts recording, in `page`, when the browser created the last event of `type` (epoch ms). */
export function stampEvents(page: Page, type: string): Promise<void> {
  return page.evaluate((t) => {
    addEventListener(t, (e) => ((window as unknown as Record<string, number>)[`__at_${t}`] = performance.timeOrigin + e.timeStamp), true);
  }, type);
}

export function eventAt(page: Page, type: string): Promise<number> {
  return page.evaluate((t) => (window as unknown as Record<string, number>)[`__at_${t}`], type);
}

/**
 * Draws, in `page` (in draw mode), a stroke across the current slide at height `fy` whose
 * pointerup comes at wall-clock time `t0` (all windows share the machine's clock); with `end`
 * false the pen stays down. Synthetic mouse events, as the ink controller reads them.
 */
export const strokeAt = (page: Page, t0: number, fy: number, end = true) =>
  page.evaluate(
    ([t, y, up]) => {
      const section = document.querySelector<HTMLElement>('section[aria-current="page"]')!;
      const r = section.getBoundingClientRect();
      const ev = (type: string, fx: number) =>
        section.dispatchEvent(
          new PointerEvent(type, {
            pointerId: 1,
            pointerType: 'mouse',
            isPrimary: true,
            button: 0,
            buttons: type === 'pointerup' ? 0 : 1,
            clientX: r.left + r.width * fx,
            clientY: r.top + r.height * y,
            bubbles: true,
            cancelable: true,
          }),
        );
      ev('pointerdown', 0.2);
      for (let k = 1; k <= 8; k++) ev('pointermove', 0.2 + k * 0.05);
      while (Date.now() < t);
      const at = Date.now();
      if (up) ev('pointerup', 0.62);
      return at;
    },
    [t0, fy, end] as const,
  );
