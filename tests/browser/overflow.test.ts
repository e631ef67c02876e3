// Every slide fits its 16:9 frame at 1280×720 in the normal deck view, without being shrunk below
// the legibility sizes of the projector goal: body text (paragraphs and list items) at least 20 px,
// anything else a student reads (boxes, captions, tables, code, exercise cards, formulas, figure
// labels) at least 16 px. Measured after the fit controller has scaled the slide (`--fit`) and its
// exercise card has mounted, so a slide that only fits by shrinking fails too.
import { expect, it } from 'vitest';
import { describeBrowser, openDeck, slideCount, useBrowser } from './harness';

/** Body text: paragraphs and list items of the slide text. */
export const MIN_BODY_PX = 20;
/** Anything else that is read. */
export const MIN_READ_PX = 16;

interface SlideLayout {
  readonly slide: number;
  readonly title: string;
  /** Problems found, in words. */
  readonly findings: string[];
  /** Smallest body text, and smallest read text, in px (Infinity if none). */
  readonly minBody: number;
  readonly minRead: number;
  /** Smallest KaTeX script (sub/superscript) size, in px: reported, not limited. */
  readonly minScript: number;
  readonly fit: number;
}

/** Measures the current slide; runs in the page. */
function measureCurrent(limits: { body: number; read: number }): SlideLayout {
  const sec = document.querySelector<HTMLElement>('section[aria-current="page"]')!;
  const text = sec.querySelector<HTMLElement>('.slide-text')!;
  const frame = sec.getBoundingClientRect();
  const findings: string[] = [];
  const name = (el: Element): string => {
    const cls = typeof el.className === 'string' && el.className ? `.${el.className.trim().split(/\s+/).join('.')}` : '';
    const words = (el.textContent ?? '').trim().replace(/\s+/g, ' ').slice(0, 40);
    return `<${el.tagName.toLowerCase()}${cls}> "${words}"`;
  };
  const px = (el: Element): number => parseFloat(getComputedStyle(el).fontSize);
  const unseen = (el: Element): boolean => !!el.closest('[hidden], .ex-sr, .katex-mathml, .notes, .slide-scene');

  // 1. Nothing sticks out of the frame or is cut off inside it.
  for (const part of sec.querySelectorAll('.slide-text, .slide-scene')) {
    const r = part.getBoundingClientRect();
    const out = Math.max(r.right - frame.right, r.bottom - frame.bottom, frame.left - r.left, frame.top - r.top);
    if (out > 1) findings.push(`${name(part)} sticks out of the 1280×720 frame by ${Math.round(out)} px`);
  }
  const down = text.scrollHeight - text.clientHeight;
  // Even 1 px makes the column a scroll container (axe: scrollable-region-focusable).
  if (down > 0) findings.push(`the text column overflows by ${down} px (scrolls)`);
  for (const el of [text, ...text.querySelectorAll('*')]) {
    if (unseen(el)) continue;
    const side = el.scrollWidth - el.clientWidth;
    const ox = getComputedStyle(el).overflowX;
    if (side > 1 && (ox === 'auto' || ox === 'scroll' || ox === 'hidden')) findings.push(`${name(el)} is clipped sideways by ${side} px`);
  }

  // 2. Legible sizes.
  let minBody = Infinity;
  let minRead = Infinity;
  let minScript = Infinity;
  const reported = new Set<Element>();
  const walker = document.createTreeWalker(text, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const el = node.parentElement;
    if (!el || !node.textContent?.trim() || unseen(el) || el.closest('svg')) continue;
    const inMath = el.closest('.katex');
    if (inMath) {
      if (el.closest('.katex-mathml')) continue; // the MathML copy is for screen readers
      if (/[^\s\u200b]/.test(node.textContent)) minScript = Math.min(minScript, px(el));
      continue;
    }
    const size = px(el);
    const body = !el.closest('.erratum, .added, .figure, .exercise, pre, code, table, h1, h2, h3') && !!el.closest('p, li');
    if (body) minBody = Math.min(minBody, size);
    minRead = Math.min(minRead, size);
    // One finding per paragraph, list item or listing, not per highlighted token.
    const block = el.closest('pre, p, li, td, th, figcaption, h1, h2, h3') ?? el;
    const small = body ? size < limits.body - 0.01 : size < limits.read - 0.01;
    if (!small || reported.has(block)) continue;
    reported.add(block);
    findings.push(`${body ? 'body text' : 'text'} ${size.toFixed(1)} px < ${body ? limits.body : limits.read}: ${name(block)}`);
  }
  for (const k of text.querySelectorAll('.katex')) {
    if (unseen(k)) continue;
    const size = px(k);
    minRead = Math.min(minRead, size);
    if (size < limits.read - 0.01) findings.push(`formula ${size.toFixed(1)} px < ${limits.read}: ${name(k)}`);
  }
  for (const t of text.querySelectorAll<SVGTextElement>('svg text')) {
    if (unseen(t) || !t.textContent?.trim()) continue;
    const size = px(t) * (t.getScreenCTM()?.a ?? 1);
    minRead = Math.min(minRead, size);
    if (size < limits.read - 0.01) findings.push(`figure label ${size.toFixed(1)} px < ${limits.read}: ${name(t)}`);
  }
  const fit = parseFloat(sec.style.getPropertyValue('--fit') || '1');
  return { slide: Number(sec.dataset.slide), title: sec.dataset.title ?? '', findings, minBody, minRead, minScript, fit };
}

describeBrowser('every slide fits its frame, legibly', () => {
  const browser = useBrowser();

  it('no slide overflows 1280×720 or is shrunk below 20 px body / 16 px text', async () => {
    const { page, context } = await openDeck(browser(), '#/1', { viewport: { width: 1280, height: 720 } });
    await page.evaluate(() => document.fonts.ready);
    // One logical frame: at this window size the stage is not scaled.
    expect(await page.evaluate(() => getComputedStyle(document.documentElement).getPropertyValue('--slide-scale').trim())).toBe('1');
    const count = await slideCount(page);
    const layouts: SlideLayout[] = [];
    for (let n = 1; n <= count; n++) {
      await page.evaluate((k) => (location.hash = `#/${k}`), n);
      // The slide is current and its content is in (it may arrive after the move).
      await page.waitForFunction((k) => document.querySelector(`section[aria-current="page"][data-slide="${k}"] > .slide-body`), n);
      // An exercise card mounts asynchronously; measure it as the audience sees it.
      await page.waitForFunction(() =>
        Array.from(document.querySelectorAll('section[aria-current="page"] [data-exercise]')).every((el) =>
          el.querySelector('.ex-card input'),
        ),
      );
      await page.evaluate(() =>
        Promise.all([document.fonts.ready, new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))]),
      );
      layouts.push(await page.evaluate(measureCurrent, { body: MIN_BODY_PX, read: MIN_READ_PX }));
    }
    await context.close();

    const min = (f: (l: SlideLayout) => number) => layouts.reduce((a, l) => (f(l) < f(a) ? l : a));
    const body = min((l) => l.minBody);
    const read = min((l) => l.minRead);
    const script = min((l) => l.minScript);
    console.log(
      `[overflow] ${count} slides at 1280×720; smallest body text ${body.minBody.toFixed(1)} px (#/${body.slide}), ` +
        `smallest read text ${read.minRead.toFixed(1)} px (#/${read.slide}), smallest formula script ${script.minScript.toFixed(1)} px ` +
        `(#/${script.slide}); slides shrunk by the fit controller: ${layouts.filter((l) => l.fit < 1).length}`,
    );
    expect(count).toBeGreaterThan(50);
    expect(layouts.flatMap((l) => l.findings.map((f) => `#/${l.slide} "${l.title}": ${f}`))).toEqual([]);
  });
});
