// One typesetting in the scenes' readouts and labels (issue 23, item 11), as the room sees them at
// 1280×720: where a label and the readout show the same quantity they show it with the same digits
// (never 0.77 beside 0.766). That no readout or label writes math in plain text is checked on every
// scene slide by the walk in scene-walk.test.ts.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { allContent, describeBrowser, sceneSettled, test } from './harness';
import { shownText } from './scene-checks';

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
