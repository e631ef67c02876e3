// Scene labels never collide while a knob is dragged (issue 23; every scene slide's labels at rest,
// at 1280×720 and focused, are checked by the walk in scene-walk.test.ts): dragging the θ knob of
// slide 14 round the circle keeps the labels apart at every step, and a label moved off its anchor
// has a leader line from that anchor (the knob itself for θ's label) to its box.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, sceneSettled, test } from './harness';
import { problemsOn } from './scene-checks';

const CUR = 'section[aria-current="page"]';

/** Viewport px (and client px) of world (x, y) on slide 14's stage: extent ±1.4, margin 14, the plot at the right (kit/2d/stage.ts, angle-2d/lerp.ts region). */
async function slide14Point(page: Page, x: number, y: number): Promise<{ local: [number, number]; client: [number, number] }> {
  const vp = await page.locator(`${CUR} .scene-viewport`).evaluate((e) => {
    const r = e.getBoundingClientRect();
    return { x: r.left, y: r.top, w: e.clientWidth, h: e.clientHeight, k: r.width / e.clientWidth };
  });
  const fw = vp.w / vp.h >= 1.25 ? vp.w - Math.min(270, Math.max(190, vp.w * 0.4)) : vp.w;
  const fh = vp.w / vp.h >= 1.25 ? vp.h : Math.round(vp.h * 0.62);
  const scale = Math.min((fw - 28) / 2.8, (fh - 28) / 2.8);
  const local: [number, number] = [fw / 2 + x * scale, fh / 2 - y * scale];
  return { local, client: [vp.x + local[0] * vp.k, vp.y + local[1] * vp.k] };
}

/** The visible leader lines: their label's text, the anchor end and the distance of the other end from the label's box (viewport px). */
function leaders(): { key: string; text: string; anchor: [number, number]; gap: number; anchorGap: number }[] {
  const vp = document.querySelector<HTMLElement>('section[aria-current="page"] .scene-viewport')!;
  const v = vp.getBoundingClientRect();
  const k = v.width / (vp.clientWidth || 1);
  return Array.from(vp.querySelectorAll<SVGLineElement>('.scene-leader'))
    .filter((l) => l.checkVisibility())
    .map((l) => {
      const key = l.dataset.label ?? '';
      const el = vp.querySelector<HTMLElement>(`.scene-label[data-label="${key}"]`)!;
      const r = el.getBoundingClientRect();
      const [x0, y0, x1, y1] = [(r.left - v.left) / k, (r.top - v.top) / k, (r.right - v.left) / k, (r.bottom - v.top) / k];
      const distance = (x: number, y: number) => Math.hypot(Math.max(x0 - x, 0, x - x1), Math.max(y0 - y, 0, y - y1));
      const n = (a: string) => Number(l.getAttribute(a));
      return {
        key,
        text: el.textContent ?? '',
        anchor: [n('x1'), n('y1')],
        gap: distance(n('x2'), n('y2')),
        anchorGap: distance(n('x1'), n('y1')),
      };
    });
}

/** Two animation frames: the drag's frame is drawn and its labels laid out. */
const frames = (page: Page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

describeBrowser('scene labels never collide while dragged', () => {
  test('#/14: dragging θ round the circle, labels stay apart and a moved label has a leader from its anchor to its box', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/14');
    await sceneSettled(page);
    const deg = (d: number): [number, number] => [Math.cos((d * Math.PI) / 180), Math.sin((d * Math.PI) / 180)];
    const start = await slide14Point(page, ...deg(30));
    await page.mouse.move(...start.client);
    await page.mouse.down();
    const problems: string[] = [];
    let displaced = 0;
    for (let d = 30; d <= 360; d += 5) {
      const at = await slide14Point(page, ...deg(d));
      await page.mouse.move(...at.client);
      if (d % 30 !== 0) continue;
      await frames(page);
      problems.push(...(await problemsOn(page, `θ at ${d}°`)));
      for (const l of await page.evaluate(leaders)) {
        displaced++;
        // The line ends on its label's box and starts away from it, at the anchor.
        expect(l.gap, `${l.text} at ${d}°`).toBeLessThan(1.5);
        expect(l.anchorGap, `${l.text} at ${d}°`).toBeGreaterThan(4);
        // θ's label names the knob under the pointer: its leader starts there.
        if (l.key === 'theta')
          expect(Math.hypot(l.anchor[0] - at.local[0], l.anchor[1] - at.local[1]), `θ's anchor at ${d}°`).toBeLessThan(4);
      }
    }
    await page.mouse.up();
    expect(problems).toEqual([]);
    // The drag reached θ = 0 (360 wraps), so the knob moved with the pointer all the way.
    await page.waitForFunction(() => /[?&]theta=(0|360)\b/.test(location.hash));
    expect(displaced).toBeGreaterThan(0);
  });
});
