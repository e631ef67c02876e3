// One typesetting in the scenes' readouts and labels (issue 23, item 11), as the room sees them at
// 1280×720: on every scene slide no visible readout or label text writes math in plain text (a
// "√", a combining overline, "^" or "_" outside KaTeX), and where a label and the readout show
// the same quantity they show it with the same digits (never 0.77 beside 0.766).
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { allContent, describeBrowser, sceneSettled, test } from './harness';

/** Plain-text math: a root sign, a combining overline (U+0305), a caret, an ASCII underscore. */
const PLAIN_MATH = /√|\u0305|\^|_/;

/** A scene slide: its number, scene id and the parameters the slide gives it. */
interface SceneSlide {
  slide: number;
  id: string;
  params: Record<string, unknown>;
}

/** Every slide with a scene, with the parameters of its `::: scene` line. */
async function sceneSlidesWithParams(page: Page): Promise<SceneSlide[]> {
  await allContent(page);
  return page.evaluate(() =>
    Array.from(document.querySelectorAll<HTMLElement>('section[data-slide] [data-scene]')).map((el) => ({
      slide: Number(el.closest('section')!.getAttribute('data-slide')),
      id: el.dataset.scene ?? '',
      params: JSON.parse(el.dataset.params ?? '{}') as Record<string, unknown>,
    })),
  );
}

/** What the current slide's scene shows as text: visible readout text outside KaTeX, and each visible label. Runs in the page. */
function shownText(): { readout: string[]; labels: string[]; readoutAll: string } {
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
      if (!el || !text || el.closest('.katex, code, input, textarea, select, option, .cv-code-list') || !visible(el)) continue;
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

/** The numbers written in `text` ("0.766", "−0.50", "30"), with the minus sign they show. */
const numbersIn = (text: string): string[] => text.match(/[−-]?\d+(?:\.\d+)?/g) ?? [];

/** True when `n` stands in `text` as a whole number (not part of a longer one: 0.77 is not in 0.766). */
function shows(text: string, n: string): boolean {
  for (let i = text.indexOf(n); i >= 0; i = text.indexOf(n, i + 1)) {
    const before = text.slice(Math.max(0, i - 1), i);
    const after = text.slice(i + n.length, i + n.length + 2);
    if (!/[\d.]$/.test(before) && !/^(\d|\.\d)/.test(after)) return true;
  }
  return false;
}

/**
 * Scenes whose labels show a number the readout shows too, the same quantity: the slide (scene id
 * and its parameters) and which labels to compare (the others name a point or show another quantity,
 * e.g. quaternion-box's label θ against the readout's θ/2, or a lerp frame's t the readout omits).
 */
const SAME_QUANTITY: readonly { id: string; params: Record<string, unknown>; labels: RegExp; what: string }[] = [
  { id: 'angle-2d', params: { mode: 'concat', phi: 60 }, labels: /^[θφ] = /, what: 'θ and φ' },
  { id: 'rotation-2d', params: { theta: 30 }, labels: /=/, what: "x′, y′ (R's columns), p and Rp" },
  { id: 'circle-lerp-slerp', params: { mode: 'lerp' }, labels: /^\|[xy]t\| = /, what: '|x_t|, |y_t|' },
  { id: 'circle-lerp-slerp', params: { mode: 'chord' }, labels: /^[\d.]+°$/, what: "the chord's angles" },
  { id: 'circle-lerp-slerp', params: { mode: 'slerp' }, labels: /^[\d.]+°$/, what: "the arc's angles" },
  { id: 'circle-lerp-slerp', params: { mode: 'steps' }, labels: /θ = /, what: 'θ and tθ' },
  { id: 'complex-plane', params: { view: 'conjugate' }, labels: /^z/, what: 'z, z* = z⁻¹' },
  { id: 'complex-plane', params: { view: 'multiply' }, labels: /^z[₁₂]: /, what: 'the arguments θ, φ' },
  { id: 'complex-plane', params: { view: 'slerp', theta: 20 }, labels: /^α = /, what: 'α' },
  { id: 'euler-gimbal', params: { demo: 'ghost' }, labels: /^ghost: /, what: "the ghost's angles" },
];

/** True when the slide's parameters include every entry of `want`. */
const matches = (params: Record<string, unknown>, want: Record<string, unknown>) => Object.entries(want).every(([k, v]) => params[k] === v);

describeBrowser('readout typesetting', () => {
  test('no readout or label on a scene slide writes math in plain text (√, U+0305, ^, _ outside KaTeX)', async ({ decks }) => {
    const { page, goTo } = await decks.open('#/1');
    const slides = await sceneSlidesWithParams(page);
    expect(slides.length).toBeGreaterThanOrEqual(40);
    const found: string[] = [];
    let checked = 0;
    for (const { slide, id } of slides) {
      await goTo(slide);
      await sceneSettled(page); // the readout's throttled first render
      const { readout, labels } = await page.evaluate(shownText);
      expect(readout.length, `#/${slide} ${id}: a readout with text`).toBeGreaterThan(0);
      checked += readout.length + labels.length;
      for (const t of readout) if (PLAIN_MATH.test(t)) found.push(`#/${slide} ${id} readout: "${t}"`);
      for (const t of labels) if (PLAIN_MATH.test(t)) found.push(`#/${slide} ${id} label: "${t}"`);
    }
    expect(checked).toBeGreaterThan(300);
    expect(found).toEqual([]);
  });

  test('a number a label shows is in the readout with the same digits, where both show the same quantity', async ({ decks }) => {
    const { page, goTo } = await decks.open('#/1');
    const slides = await sceneSlidesWithParams(page);
    const differ: string[] = [];
    for (const c of SAME_QUANTITY) {
      const s = slides.find((x) => x.id === c.id && matches(x.params, c.params));
      expect(s, `a slide shows ${c.id} ${JSON.stringify(c.params)}`).toBeDefined();
      await goTo(s!.slide);
      await sceneSettled(page);
      const { labels, readoutAll } = await page.evaluate(shownText);
      const compared = labels.filter((l) => c.labels.test(l));
      expect(compared.length, `#/${s!.slide} ${c.id}: labels showing ${c.what}`).toBeGreaterThan(0);
      const numbers = compared.flatMap(numbersIn);
      expect(numbers.length, `#/${s!.slide} ${c.id}: numbers in the labels of ${c.what}`).toBeGreaterThan(0);
      // KaTeX draws the U+2212 minus kit/format writes, in labels and TeX alike: the strings compare as they are.
      for (const n of numbers) if (!shows(readoutAll, n)) differ.push(`#/${s!.slide} ${c.id} (${c.what}): label ${n} not in the readout`);
    }
    expect(differ).toEqual([]);
  });
});
