// The rotation converter on its three slides (issue 23, item 1), at 1280×720 and focused (Z): each
// slide shows the forms it is about — nothing in the panel scrolls or is cut, every shown field lies
// inside the panel and the window, the other forms are not shown, Reset is in full view and clear of
// the focus button — and typing into one shown form updates another. "모든 표현 보기" opens the focus
// view, where every form is shown; converter.html, its link, shows the same rotation.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { describeBrowser, sceneSettled, slideNumber, test } from './harness';
import { MIN_SCENE_PX, measurePanel, midWordBreaks } from './measure';

/** An element's text as drawn: without KaTeX's MathML copy (for screen readers) of its formulas. */
const drawn = (page: Page, selector: string) =>
  page.locator(selector).evaluate((el: HTMLElement) => {
    const copies = Array.from(el.querySelectorAll<HTMLElement>('.katex-mathml'));
    for (const c of copies) c.style.display = 'none';
    const text = el.innerText;
    for (const c of copies) c.style.display = '';
    return text;
  });

const CUR = 'section[aria-current="page"]';
const ALL = ['quat-wxyz', 'quat-xyzw', 'mat3', 'mat4', 'axis-angle', 'rotvec', 'euler'];
/** Each converter slide (by its id), the forms it shows, and whether its angle unit select is shown. */
const SLIDES = [
  { id: 'euler-fixed-converter', forms: ['euler', 'quat-wxyz'], unit: true },
  { id: 'quat-to-matrix-converter', forms: ['quat-wxyz', 'mat3', 'mat4'], unit: false },
  { id: 'summary-converter', forms: ALL, unit: true },
];
const Z90_WXYZ = '0.707107, 0, 0, 0.707107';
const Z90_MAT3 = ['0, -1, 0', '1,  0, 0', '0,  0, 1'].join('\n');

interface Look {
  /** Elements of the panel whose content is taller or wider than their box, with overflow that cuts or scrolls it. */
  scrolled: string[];
  /** Forms whose field is shown; fields (and rows, links) not wholly inside the panel and the window, or cut. */
  shown: string[];
  outside: string[];
  unit: boolean;
  paste: boolean;
  /** The Reset button: shown whole (inside panel and window, its text uncut, on top where it is) and clear of the focus button. */
  reset: { inside: boolean; uncut: boolean; onTop: boolean; meetsFocus: boolean } | null;
}

/** What a person sees of the current slide's converter panel; runs in the page. */
function look(cur: string): Look {
  const panel = document.querySelector<HTMLElement>(`${cur} .slide-scene`)!;
  const box = panel.getBoundingClientRect();
  const inside = (r: DOMRect) =>
    r.width > 0 &&
    r.left >= box.left - 0.5 &&
    r.right <= box.right + 0.5 &&
    r.top >= box.top - 0.5 &&
    r.bottom <= box.bottom + 0.5 &&
    r.left >= 0 &&
    r.top >= 0 &&
    r.right <= innerWidth &&
    r.bottom <= innerHeight;
  const seen = (e: Element | null) => !!e && e.checkVisibility({ visibilityProperty: true, opacityProperty: true });
  const name = (e: Element) => `<${e.tagName.toLowerCase()} class="${e.getAttribute('class') ?? ''}" ${e.getAttribute('data-form') ?? ''}>`;
  const scrolled: string[] = [];
  for (const e of [panel, ...panel.querySelectorAll<HTMLElement>('*')]) {
    // Screen-reader copies (the description, KaTeX's MathML) are 1 px boxes that cut their text on purpose.
    if (!seen(e) || e.closest('svg, .visually-hidden, .katex-mathml')) continue;
    const cs = getComputedStyle(e);
    const down = e.scrollHeight - e.clientHeight;
    const side = e.scrollWidth - e.clientWidth;
    if (down > 1 && /auto|hidden|scroll|clip/.test(cs.overflowY)) scrolled.push(`${name(e)} ${down} px down`);
    if (side > 1 && /auto|hidden|scroll|clip/.test(cs.overflowX)) scrolled.push(`${name(e)} ${side} px sideways`);
  }
  const shown: string[] = [];
  const outside: string[] = [];
  for (const f of panel.querySelectorAll<HTMLInputElement | HTMLTextAreaElement>('[data-form]')) {
    if (!seen(f)) continue;
    shown.push(f.dataset.form!);
    // A field's text cut: wider (an input) or taller (a matrix) than the field.
    const cut = f.scrollWidth > f.clientWidth + 1 || f.scrollHeight > f.clientHeight + 1;
    if (!inside(f.getBoundingClientRect()) || cut) outside.push(f.dataset.form!);
  }
  // Every shown row (its messages too) and the links lie inside as well.
  for (const r of panel.querySelectorAll<HTMLElement>('.cv-row, .cv-links'))
    if (seen(r) && !inside(r.getBoundingClientRect())) outside.push(r.className);
  const button = Array.from(panel.querySelectorAll('.scene-controls button')).find((b) => b.textContent?.includes('초기화')) ?? null;
  let reset: Look['reset'] = null;
  if (button && seen(button)) {
    const r = button.getBoundingClientRect();
    const focus = panel.querySelector('.scene-focus')?.getBoundingClientRect();
    const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
    reset = {
      inside: inside(r),
      uncut: button.scrollWidth <= button.clientWidth + 1 && button.scrollHeight <= button.clientHeight + 1,
      onTop: !!hit && button.contains(hit),
      meetsFocus: !!focus && r.left < focus.right && focus.left < r.right && r.top < focus.bottom && focus.top < r.bottom,
    };
  }
  return {
    scrolled,
    shown,
    outside,
    unit: seen(panel.querySelector('[data-angle-unit]')),
    paste: seen(panel.querySelector('[data-paste]')),
    reset,
  };
}

const field = (page: Page, form: string) => page.locator(`${CUR} [data-form="${form}"]`);

/** Types `text` into a form's field and presses Enter. */
async function type(page: Page, form: string, text: string): Promise<void> {
  await field(page, form).fill(text);
  await field(page, form).press('Enter');
}

/** The panel as it is now: everything the brief asks of it, with `forms` shown and the others not. */
async function expectFits(page: Page, where: string, forms: readonly string[], unit: boolean): Promise<void> {
  await sceneSettled(page);
  const l = await page.evaluate(look, CUR);
  expect(l.scrolled, where).toEqual([]);
  expect([...l.shown].sort(), where).toEqual([...forms].sort());
  expect(l.outside, where).toEqual([]);
  expect(l.unit, `${where}: unit select`).toBe(unit);
  expect(l.paste, `${where}: the paste box is converter.html's`).toBe(false);
  expect(l.reset, `${where}: Reset`).toEqual({ inside: true, uncut: true, onTop: true, meetsFocus: false });
  const sizes = await page.evaluate(measurePanel, MIN_SCENE_PX);
  expect(sizes.findings, where).toEqual([]);
  expect(sizes.html, where).toBeGreaterThanOrEqual(MIN_SCENE_PX);
  expect(await page.evaluate(midWordBreaks, `${CUR} .slide-scene`), where).toEqual([]);
}

describeBrowser('the rotation converter on its slides', () => {
  test('each slide shows its forms, fitted (nothing scrolls or is cut), Reset in view; typing updates another shown form; bad input says so and still fits', async ({
    decks,
  }) => {
    const { page, goTo } = await decks.open('#/1');
    for (const s of SLIDES) {
      const n = await slideNumber(page, s.id);
      await goTo(n);
      await expectFits(page, `#/${n}`, s.forms, s.unit);
      // Typing into one shown form updates another (Enter), and the panel still fits.
      if (s.id === 'euler-fixed-converter') {
        await type(page, 'euler', '0, 0, 90');
        expect(await field(page, 'quat-wxyz').inputValue()).toBe(Z90_WXYZ);
        await type(page, 'euler', '30, abc, 1');
        expect(await drawn(page, `${CUR} .cv-euler .cv-error`)).toMatch(/2번째 값 "abc"/);
      } else if (s.id === 'quat-to-matrix-converter') {
        await type(page, 'quat-wxyz', '0.5, 0.5, 0.5, 0.5');
        expect(await field(page, 'mat3').inputValue()).toBe(['0, 0, 1', '1, 0, 0', '0, 1, 0'].join('\n'));
        expect(await field(page, 'mat4').inputValue()).toBe(['0, 0, 1, 0', '1, 0, 0, 0', '0, 1, 0, 0', '0, 0, 0, 1'].join('\n'));
        await type(page, 'mat3', '2 0 0 0 2 0 0 0 2');
        expect(await drawn(page, `${CUR} .cv-mat3 .cv-warn`)).toMatch(/5\.19615,\s*det\s*=\s*8/);
      } else {
        await type(page, 'axis-angle', '0, 0, 1, 90');
        expect(await field(page, 'quat-wxyz').inputValue()).toBe(Z90_WXYZ);
        expect(await field(page, 'mat3').inputValue()).toBe(Z90_MAT3);
        expect(await field(page, 'euler').inputValue()).toBe('0, 0, 90');
        await type(page, 'quat-wxyz', '1, 1, 1, 1');
        expect(await drawn(page, `${CUR} .cv-quat-wxyz .cv-warn`)).toMatch(/∣q∣\s*=\s*2[\s\S]{0,8}1: 단위 사원수가 아닙니다/); // |q| = 2 ≠ 1, in KaTeX
        expect(await field(page, 'quat-xyzw').inputValue()).toBe('0.5, 0.5, 0.5, 0.5');
        await expectFits(page, `#/${n} after a non-unit quaternion`, s.forms, s.unit);
        // A 4×4 with a translation and a projective last row: both said, under the whole-width matrix, still in the panel.
        await type(page, 'mat4', '1 0 0 5  0 1 0 6  0 0 1 7  0.1 0.2 0.3 1');
        const said = await drawn(page, `${CUR} .cv-mat4 .cv-notes`);
        expect(said).toMatch(/이동 부분 d\s*=\s*\(5,\s*6,\s*7\)/); // KaTeX's text: no spaces
        expect(said).toMatch(/마지막 행이 \(0,\s*0,\s*0,\s*1\) 이 아니라 \(0\.1,\s*0\.2,\s*0\.3,\s*1\)/);
        expect(await field(page, 'mat3').inputValue()).toBe(['1, 0, 0', '0, 1, 0', '0, 0, 1'].join('\n'));
      }
      await expectFits(page, `#/${n} after typing`, s.forms, s.unit);
    }
  });

  test('focused (모든 표현 보기, Z), every form fits and typing still updates the others; converter.html opens with the same rotation', async ({
    decks,
  }) => {
    const { page, goTo, context } = await decks.open('#/1');
    for (const s of SLIDES) {
      const n = await slideNumber(page, s.id);
      await goTo(n);
      const all = page.locator(`${CUR} a[data-show-all]`);
      const pageLink = page.locator(`${CUR} a.cv-page`);
      if (s.forms.length < ALL.length) {
        // A slide with some forms: "모든 표현 보기" opens the focus view in place.
        expect(await pageLink.isVisible(), `#/${n}`).toBe(false);
        await all.click();
      } else {
        // A slide with every form: its link goes to the page's paste box and code lines; Z focuses.
        expect(await all.isVisible(), `#/${n}`).toBe(false);
        expect(await pageLink.isVisible(), `#/${n}`).toBe(true);
        await page.keyboard.press('z');
      }
      await expect.poll(() => page.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(true);
      await expectFits(page, `#/${n} focused`, ALL, true);
      expect(await all.isVisible()).toBe(false);
      expect(await pageLink.isVisible()).toBe(true);
      await type(page, 'rotvec', '0, 0, 90');
      expect(await field(page, 'quat-wxyz').inputValue()).toBe(Z90_WXYZ);
      expect(await field(page, 'mat3').inputValue()).toBe(Z90_MAT3);
      await type(page, 'euler', '10, 20, 30');
      const q = await field(page, 'quat-wxyz').inputValue();
      await expectFits(page, `#/${n} focused, after typing`, ALL, true);
      // converter.html, in a new tab, shows this rotation (and every form, the paste box too).
      const href = await pageLink.getAttribute('href');
      expect(href).toMatch(/^converter\.html#form=euler&value=10%2C%2020%2C%2030/);
      const [converter] = await Promise.all([context.waitForEvent('page'), pageLink.click()]);
      decks.watch(converter, 'converter.html');
      await converter.waitForSelector('[data-scene="rotation-converter"][data-ready="true"]');
      expect(new URL(converter.url()).pathname).toBe('/course/orientation/converter.html');
      expect(await converter.locator('[data-form="quat-wxyz"]').inputValue()).toBe(q);
      for (const f of ALL) expect(await converter.locator(`[data-form="${f}"]`).isVisible(), f).toBe(true);
      expect(await converter.locator('[data-paste]').isVisible()).toBe(true);
      expect(await converter.locator('a[data-show-all], a.cv-page').evaluateAll((a) => a.filter((e) => e.checkVisibility()).length)).toBe(
        0,
      );
      await converter.close();
      await page.keyboard.press('Escape');
      await expect.poll(() => page.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(false);
      await expectFits(page, `#/${n} back on the slide`, s.forms, s.unit);
    }
  });
});
