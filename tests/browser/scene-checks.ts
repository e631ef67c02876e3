// What the scene checks look at on the current slide, shared by the walk through every scene
// (scene-walk.test.ts) and the tests of one scene: its labels' collisions, its text's math, its
// description, and the contrast of its canvas's pixels.
import type { Page } from 'playwright-core';
import { PALETTE } from '../../src/scenes/kit/constants';
import { sceneSettled, type Pixels } from './harness';
import { hexRgb, inkContrast, labelContrast, rgbHex, type Box as PixelBox, type Ink } from './contrast';
import { decodePng } from './png';

/** Plain-text math: a root sign, a combining overline (U+0305), a caret, an ASCII underscore. */
export const PLAIN_MATH = /√|\u0305|\^|_/;

interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** What a person would object to in the current slide's labels: overlaps, covered handles or button, labels outside the viewport. */
export function labelProblems(): string[] {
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
export async function problemsOn(page: Page, where: string): Promise<string[]> {
  return (await page.evaluate(labelProblems)).map((p) => `${where}: ${p}`);
}

/** Presses Z and waits until focus mode is `on` and the scene has drawn at its new size. */
export async function focus(page: Page, on: boolean): Promise<void> {
  await page.keyboard.press('z');
  await page.waitForFunction((x) => document.body.classList.contains('mode-focus') === x, on);
  await sceneSettled(page);
}

/** What the current slide's scene shows as text: visible readout text outside KaTeX, and each visible label. Runs in the page. */
export function shownText(): { readout: string[]; labels: string[]; readoutAll: string } {
  const sec = document.querySelector('section[aria-current="page"]')!;
  const readout = sec.querySelector<HTMLElement>('.scene-readout');
  const visible = (el: Element) => !el.closest('[hidden]') && el.checkVisibility({ opacityProperty: true, visibilityProperty: true });
  const plain: string[] = [];
  if (readout) {
    const walker = document.createTreeWalker(readout, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      const text = n.textContent?.trim() ?? '';
      // Typed values, menus and the converter's code to copy (API names such as from_quat) are not prose.
      if (!el || !text || el.closest('.katex, code, input, textarea, select, option, .cv-code-list, .visually-hidden') || !visible(el))
        continue;
      plain.push(text);
    }
  }
  const labels = Array.from(sec.querySelectorAll<HTMLElement>('.scene-label'))
    .filter((el) => visible(el) && el.textContent?.trim())
    .map((el) => el.textContent!.trim());
  // The readout as read: text nodes that touch on one line run together ("3" "0" under a degree
  // sign are 30), others get a space — KaTeX lays a matrix out column by column, and its
  // textContent runs the entries together ("0.870.50").
  let all = '';
  let prev: DOMRect | null = null;
  if (readout) {
    const walker = document.createTreeWalker(readout, NodeFilter.SHOW_TEXT);
    const range = document.createRange();
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      // What is drawn: not KaTeX's MathML copy or the description for screen readers (they say the same numbers again).
      if (!n.parentElement || !n.textContent || !visible(n.parentElement) || n.parentElement.closest('.katex-mathml, .visually-hidden'))
        continue;
      range.selectNodeContents(n);
      const r = range.getBoundingClientRect();
      const touches = prev && Math.abs(r.left - prev.right) < 1.5 && Math.abs(r.bottom - prev.bottom) < r.height / 2;
      all += (touches ? '' : ' ') + n.textContent;
      prev = r;
    }
  }
  return { readout: plain, labels, readoutAll: all.replace(/([−-])\s+(?=\d)/g, '$1') };
}

/** What a screen reader has of the current slide's scene: its description, live region, and whether the viewport is described by it. Runs in the page. */
export function sceneDescription(): { description: string; live: string; polite: boolean; describedBy: boolean } {
  const host = document.querySelector('section[aria-current="page"] [data-scene]')!;
  const text = host.querySelector('.scene-description');
  const live = host.querySelector('.scene-announcer');
  const refs = (host.querySelector('.scene-viewport')?.getAttribute('aria-describedby') ?? '').split(' ');
  return {
    description: text?.textContent ?? '',
    live: live?.textContent ?? '',
    polite: live?.getAttribute('aria-live') === 'polite',
    describedBy: !!text?.id && refs.includes(text.id),
  };
}

/** Labels are 17 px bold, the plots' text 16 px: not "large text", so 4.5:1; the palette's lines 3:1 (WCAG 1.4.11). */
export const TEXT_MIN = 4.5;
export const LINE_MIN = 3;
const INKS: readonly Ink[] = Object.entries(PALETTE).map(([name, hex]) => ({ name, color: hexRgb(hex) }));

/** What a walk found on the canvases in one theme: the ratios under the limits, and the worst label and line seen (and where). */
export interface CanvasContrast {
  readonly findings: string[];
  label: { ratio: number; at: string };
  line: { ratio: number; at: string };
}

export const noContrastYet = (): CanvasContrast => ({
  findings: [],
  label: { ratio: Infinity, at: '' },
  line: { ratio: Infinity, at: '' },
});

/** The viewport's rectangle, its labels' boxes and the buttons over the drawing, in viewport px. For page.evaluate. */
function viewportLayout() {
  const vp = document.querySelector<HTMLElement>('section[aria-current="page"] .scene-viewport')!;
  const v = vp.getBoundingClientRect();
  const inside = (r: DOMRect) => r.width > 0 && r.right > v.left && r.left < v.right && r.bottom > v.top && r.top < v.bottom;
  const box = (r: DOMRect) => ({
    x: Math.round(r.left - v.left),
    y: Math.round(r.top - v.top),
    w: Math.round(r.width),
    h: Math.round(r.height),
  });
  const shown = (el: Element) => el.checkVisibility({ opacityProperty: true, visibilityProperty: true });
  const labels = Array.from(vp.querySelectorAll('.scene-label, svg text'))
    .filter((el) => el.textContent?.trim() && shown(el) && inside(el.getBoundingClientRect()))
    .map((el) => ({ text: el.textContent!.trim(), box: box(el.getBoundingClientRect()) }));
  const other = Array.from(vp.querySelectorAll('button'))
    .filter((el) => shown(el) && inside(el.getBoundingClientRect()))
    .map((el) => box(el.getBoundingClientRect()));
  return { clip: { x: v.left, y: v.top, width: v.width, height: v.height }, labels, other };
}

/** A text drawn over the scene (a label, a plot's text) and its box in the viewport's pixels. */
export interface ShownLabel {
  text: string;
  box: PixelBox;
}

/** The current slide's scene viewport as drawn: its pixels, its labels' boxes in them, and the buttons over it. */
export async function viewportShot(page: Page): Promise<{ pixels: Pixels; labels: ShownLabel[]; other: PixelBox[] }> {
  const { clip, labels, other } = await page.evaluate(viewportLayout);
  return { pixels: decodePng(await page.screenshot({ clip })), labels, other };
}

/** `b` grown by `m` px on every side. */
export const grow = (b: PixelBox, m: number): PixelBox => ({ x: b.x - m, y: b.y - m, w: b.w + 2 * m, h: b.h + 2 * m });

/**
 * Measures the current slide's scene from a screenshot of its viewport into `into`: each visible
 * label's text as drawn (scene labels and plot text) against the background drawn around it, and,
 * labels aside, every palette colour at every strength it is drawn at against the canvas's
 * background (the analysis: contrast.ts).
 */
export async function canvasContrast(page: Page, where: string, into: CanvasContrast): Promise<void> {
  await sceneSettled(page);
  const { pixels, labels, other } = await viewportShot(page);
  for (const l of labels) {
    const r = labelContrast(pixels, l.box);
    if (!r) continue;
    if (r.ratio < into.label.ratio) into.label = { ratio: r.ratio, at: `${where} "${l.text}"` };
    if (r.ratio < TEXT_MIN)
      into.findings.push(`${where}: label "${l.text}" ${r.ratio.toFixed(2)} (${rgbHex(r.text)} on ${rgbHex(r.around)})`);
  }
  // The labels with their halo, and the buttons over the drawing, are not its lines (the leader
  // lines are the scene's ink, which no palette colour is).
  const skip = [...labels.map((l) => grow(l.box, 4)), ...other.map((b) => grow(b, 2))];
  const { background, levels } = inkContrast(pixels, INKS, skip);
  for (const lv of levels) {
    if (lv.ratio < into.line.ratio) into.line = { ratio: lv.ratio, at: `${where} ${lv.name}` };
    if (lv.ratio < LINE_MIN)
      into.findings.push(
        `${where}: ${lv.name} at α ${lv.alpha.toFixed(2)} (${lv.pixels} px) ${lv.ratio.toFixed(2)} (${rgbHex(lv.drawn)} on ${rgbHex(background)})`,
      );
  }
}
