// Scene labels never collide (issue 23): on every scene slide, at 1280×720 and focused (Z), no two
// visible labels overlap, no label covers a drag handle (the boxes the label layer keeps clear,
// data-obstacles in test builds) or the focus button, and every label lies inside its viewport.
// Dragging the θ knob of slide 14 round the circle keeps the labels apart at every step, and a
// label moved off its anchor has a leader line from that anchor (the knob itself for θ's label) to
// its box.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, goTo, sceneSettled, sceneSlides, test } from './harness';

interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** What a person would object to in the current slide's labels: overlaps, covered handles or button, labels outside the viewport. */
function labelProblems(): string[] {
  const sec = document.querySelector<HTMLElement>('section[aria-current="page"]')!;
  const problems: string[] = [];
  const overlap = (a: Box, b: Box, slack = 0.5) =>
    Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0) > slack && Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0) > slack;
  const show = (b: Box) => `[${[b.x0, b.y0, b.x1, b.y1].map(Math.round).join(',')}]`;
  for (const vp of Array.from(sec.querySelectorAll<HTMLElement>('.scene-viewport'))) {
    const v = vp.getBoundingClientRect();
    const k = v.width / (vp.clientWidth || 1);
    const local = (r: DOMRect): Box => ({
      x0: (r.left - v.left) / k,
      y0: (r.top - v.top) / k,
      x1: (r.right - v.left) / k,
      y1: (r.bottom - v.top) / k,
    });
    const labels = Array.from(vp.querySelectorAll<HTMLElement>('.scene-label'))
      .filter((el) => el.checkVisibility() && el.textContent?.trim())
      .map((el) => ({ text: el.textContent!, box: local(el.getBoundingClientRect()) }));
    const layer = vp.querySelector<HTMLElement>('.scene-labels');
    const nums = (layer?.dataset.obstacles ?? '').split(' ').filter(Boolean).map(Number);
    const handles: Box[] = [];
    for (let i = 0; i + 3 < nums.length; i += 4) handles.push({ x0: nums[i], y0: nums[i + 1], x1: nums[i + 2], y1: nums[i + 3] });
    const button = sec.querySelector<HTMLElement>('.scene-focus');
    if (button?.checkVisibility()) handles.push(local(button.getBoundingClientRect()));
    labels.forEach((a, i) => {
      const b = a.box;
      if (b.x0 < -0.5 || b.y0 < -0.5 || b.x1 > vp.clientWidth + 0.5 || b.y1 > vp.clientHeight + 0.5)
        problems.push(`"${a.text}" ${show(b)} outside the ${vp.clientWidth}×${vp.clientHeight} viewport`);
      for (const c of labels.slice(0, i))
        if (overlap(b, c.box)) problems.push(`"${a.text}" ${show(b)} overlaps "${c.text}" ${show(c.box)}`);
      for (const h of handles) if (overlap(b, h)) problems.push(`"${a.text}" ${show(b)} covers a handle ${show(h)}`);
    });
  }
  return problems;
}

/** The current slide's labels' problems, prefixed by where they were seen. */
async function problemsOn(page: Page, where: string): Promise<string[]> {
  return (await page.evaluate(labelProblems)).map((p) => `${where}: ${p}`);
}

/** Presses Z and waits until focus mode is `on` and the scene has drawn at its new size. */
async function focus(page: Page, on: boolean): Promise<void> {
  await page.keyboard.press('z');
  await page.waitForFunction((x) => document.body.classList.contains('mode-focus') === x, on);
  await sceneSettled(page);
}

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

describeBrowser('scene labels never collide', () => {
  test('every scene slide, at 1280×720 and focused: labels apart, clear of handles and the focus button, inside the viewport', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/1');
    const slides = await sceneSlides(page);
    expect(slides.length).toBeGreaterThan(40);
    const problems: string[] = [];
    for (const { slide, id } of slides) {
      await goTo(page, slide);
      await sceneSettled(page);
      problems.push(...(await problemsOn(page, `#/${slide} ${id}`)));
      await focus(page, true);
      problems.push(...(await problemsOn(page, `#/${slide} ${id} focused`)));
      await focus(page, false);
    }
    expect(problems).toEqual([]);
  }, 300_000);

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
