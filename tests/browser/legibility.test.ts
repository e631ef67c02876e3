// Readable from the back row (issue 9, part 4): walks every slide at 1280×720 with its scene
// drawn and prints, per slide, the smallest text a person sees inside the scene panel (readouts
// in HTML and KaTeX, plot and figure labels, lil-gui names and values) and outside it. A scene
// panel's text must be at least 16 px and must not scroll or be cut off ("show less, not
// smaller"). The slide text outside the panel is held to 20 px body / 16 px by overflow.test.ts;
// it is printed here too, beside the panel's. KaTeX scripts (sub/superscripts) are reported, not
// limited: the smallest is printed with its ratio to the formula around it.
import { expect, it } from 'vitest';
import { describeBrowser, openDeck, slideCount, useBrowser, waitSceneReady } from './harness';

/** The least size of any text in a scene panel. */
export const MIN_SCENE_PX = 16;

interface Sizes {
  slide: number;
  /** Smallest sizes in px (Infinity: none of that kind on the slide). */
  html: number;
  tex: number;
  script: number;
  /** Smallest script that is only a mark (a degree sign or a prime on a subscript). */
  mark: number;
  svg: number;
  gui: number;
  outside: number;
  outsideScript: number;
  findings: string[];
}

/** Measures the current slide; runs in the page. */
function measure(limit: number): Sizes {
  const sec = document.querySelector<HTMLElement>('section[aria-current="page"]')!;
  const s: Sizes = {
    slide: Number(sec.dataset.slide),
    html: Infinity,
    tex: Infinity,
    script: Infinity,
    mark: Infinity,
    svg: Infinity,
    gui: Infinity,
    outside: Infinity,
    outsideScript: Infinity,
    findings: [],
  };
  const px = (el: Element) => parseFloat(getComputedStyle(el).fontSize);
  const words = (el: Element) => `"${(el.textContent || (el as HTMLInputElement).value || '').trim().replace(/\s+/g, ' ').slice(0, 40)}"`;
  const visible = (el: Element) => {
    if (el.closest('.katex-mathml, .notes, [hidden]')) return false;
    if (!el.checkVisibility({ opacityProperty: true, visibilityProperty: true })) return false;
    const r = el.getBoundingClientRect();
    return r.width > 0 && r.height > 0;
  };
  const small = (kind: string, size: number, el: Element) => {
    if (size < limit - 0.05) s.findings.push(`${kind} ${size.toFixed(1)} px < ${limit}: <${el.tagName.toLowerCase()}> ${words(el)}`);
  };
  const panel = sec.querySelector<HTMLElement>('.slide-scene');
  // Text nodes, by kind.
  const walker = document.createTreeWalker(sec, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const el = node.parentElement;
    if (!el || !/[^\s\u200b]/.test(node.textContent ?? '') || !visible(el)) continue;
    const inPanel = !!panel?.contains(el);
    const katex = el.closest('.katex');
    const svg = el.closest('svg');
    let size = px(el);
    if (svg) size *= (el as unknown as SVGGraphicsElement).getScreenCTM?.()?.a ?? 1;
    if (!inPanel) {
      // Outside the panel: the smallest non-script text, and the smallest script.
      const script = katex && px(el) < px(katex) - 0.01;
      if (script) s.outsideScript = Math.min(s.outsideScript, size);
      else s.outside = Math.min(s.outside, size);
      continue;
    }
    if (katex) {
      const base = px(katex);
      if (size < base - 0.01) {
        if (/^[\s∘′″]+$/.test(node.textContent ?? '')) s.mark = Math.min(s.mark, size);
        else s.script = Math.min(s.script, size);
        continue;
      }
      s.tex = Math.min(s.tex, size);
      small('formula', size, katex);
    } else if (svg) {
      s.svg = Math.min(s.svg, size);
      small('plot/figure label', size, el);
    } else if (el.closest('.lil-gui')) {
      s.gui = Math.min(s.gui, size);
      small('control', size, el);
    } else {
      s.html = Math.min(s.html, size);
      small('text', size, el);
    }
  }
  if (!panel) return s;
  // Values in lil-gui's inputs are not text nodes.
  for (const input of panel.querySelectorAll('input, select')) {
    if (!visible(input) || (input as HTMLInputElement).type === 'checkbox' || (input as HTMLInputElement).type === 'range') continue;
    s.gui = Math.min(s.gui, px(input));
    small('control value', px(input), input);
    if (input.scrollWidth > input.clientWidth + 1) s.findings.push(`control value cut off: ${words(input)}`);
  }
  // Nothing in the panel scrolls or is cut off: a readout that does not fit shows less.
  for (const el of panel.querySelectorAll<HTMLElement>('*')) {
    // Text that is cut off: a slider's knob sticking out of its track is not.
    if (!visible(el) || el.closest('.scene-labels, svg') || !el.textContent?.trim()) continue;
    const cs = getComputedStyle(el);
    const down = el.scrollHeight - el.clientHeight;
    const side = el.scrollWidth - el.clientWidth;
    // overflow-y: scroll keeps its scroll bar always shown: a panel that scrolls on purpose says so (issue 11).
    if (down > 1 && /auto|hidden/.test(cs.overflowY)) s.findings.push(`${el.className} scrolls or clips by ${down} px: ${words(el)}`);
    if (side > 1 && /auto|scroll|hidden/.test(cs.overflowX))
      s.findings.push(`${el.className} clipped sideways by ${side} px: ${words(el)}`);
  }
  // Plot and figure labels stay inside the drawing area (its overflow would cut them).
  for (const view of panel.querySelectorAll('.scene-viewport')) {
    const v = view.getBoundingClientRect();
    for (const t of view.querySelectorAll('svg text, .scene-label')) {
      if (!visible(t) || !t.textContent?.trim()) continue;
      const r = t.getBoundingClientRect();
      const out = Math.max(r.right - v.right, v.left - r.left, r.bottom - v.bottom, v.top - r.top);
      // A label at a 3D point that has left the view is the figure's business; a plot's is cut.
      if (out > 1 && t.closest('svg')) s.findings.push(`plot label cut off by ${Math.round(out)} px: ${words(t)}`);
    }
  }
  const box = panel.getBoundingClientRect();
  for (const el of panel.querySelectorAll('.scene-readout, .scene-controls')) {
    const r = el.getBoundingClientRect();
    if (r.bottom > box.bottom + 1 || r.right > box.right + 1) s.findings.push(`${el.className} sticks out of the panel`);
  }
  return s;
}

const CUR = 'section[aria-current="page"]';
const fmt = (v: number) => (Number.isFinite(v) ? v.toFixed(1).padStart(5) : '    –');

describeBrowser('every text on a projected slide is readable from the back row', () => {
  const browser = useBrowser();

  it(`scene panels: readouts, formulas, plot labels and controls at least ${MIN_SCENE_PX} px, nothing scrolled or cut off`, async () => {
    const { page, context, problems } = await openDeck(browser(), '#/1');
    const count = await slideCount(page);
    const rows: Sizes[] = [];
    let focusedMin = Infinity;
    let focusedScript = Infinity;
    for (let n = 1; n <= count; n++) {
      await page.evaluate((k) => (location.hash = `#/${k}`), n);
      await page.waitForFunction((k) => document.querySelector(`section[aria-current="page"][data-slide="${k}"] > .slide-body`), n);
      await waitSceneReady(page);
      // Readouts are throttled: let them and the fonts settle.
      await page.evaluate(() => Promise.all([document.fonts.ready, new Promise((r) => setTimeout(r, 250))]));
      const row = await page.evaluate(measure, MIN_SCENE_PX);
      rows.push(row);
      if (!(await page.locator(`${CUR} .slide-scene`).count())) continue;
      // Focused (Z), the same panel larger: still nothing under the limit, nothing cut off.
      const width = () => page.evaluate((c) => document.querySelector<HTMLCanvasElement>(`${c} .scene-canvas`)?.width ?? 0, CUR);
      const small = await width();
      await page.keyboard.press('z');
      await expect.poll(width).toBeGreaterThan(small);
      await page.evaluate(() => new Promise((r) => setTimeout(r, 250)));
      const focused = await page.evaluate(measure, MIN_SCENE_PX);
      row.findings.push(...focused.findings.map((f) => `focused: ${f}`));
      focusedMin = Math.min(focusedMin, focused.html, focused.tex, focused.gui);
      focusedScript = Math.min(focusedScript, focused.script);
      await page.keyboard.press('z');
    }
    await context.close();

    const scenes = rows.filter((r) => [r.html, r.tex, r.svg, r.gui].some(Number.isFinite));
    console.log(
      '[legibility] smallest text, px, per slide (panel: html, KaTeX, KaTeX script, plot/figure, controls | outside: text, script)\n' +
        rows
          .map(
            (r) =>
              `  #/${String(r.slide).padEnd(3)} panel ${fmt(r.html)} ${fmt(r.tex)} ${fmt(r.script)} ${fmt(r.svg)} ${fmt(r.gui)}` +
              ` | outside ${fmt(r.outside)} ${fmt(r.outsideScript)}`,
          )
          .join('\n'),
    );
    const least = (f: (r: Sizes) => number) => rows.reduce((a, r) => (f(r) < f(a) ? r : a));
    const kinds: [string, (r: Sizes) => number][] = [
      ['panel text', (r) => r.html],
      ['panel formula', (r) => r.tex],
      ['panel formula script', (r) => r.script],
      ['panel script mark (° ′)', (r) => r.mark],
      ['plot/figure label', (r) => r.svg],
      ['control', (r) => r.gui],
      ['outside text', (r) => r.outside],
      ['outside formula script', (r) => r.outsideScript],
    ];
    console.log(
      `[legibility] ${count} slides, ${scenes.length} with a scene; smallest per kind: ` +
        kinds.map(([k, f]) => `${k} ${f(least(f)).toFixed(1)} px (#/${least(f).slide})`).join(', '),
    );
    console.log(
      `[legibility] focused (Z): smallest panel text ${focusedMin.toFixed(1)} px, smallest formula script ${focusedScript.toFixed(1)} px`,
    );
    expect(scenes.length).toBeGreaterThan(20);
    expect(rows.flatMap((r) => r.findings.map((f) => `#/${r.slide}: ${f}`))).toEqual([]);
    expect(problems).toEqual([]);
  });
});
