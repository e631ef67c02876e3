// What a person sees on the current slide, measured in the page (each function runs there, by
// page.evaluate): the slide's layout and text sizes (measureLayout), the scene panel's text sizes
// and what in it is cut off or scrolls (measurePanel), and whether the readout's results are in
// view (readoutCut). The slide walk (slides.test.ts) and the scene edges (scene-edges.test.ts) use them.

/** Body text: paragraphs and list items of the slide text. */
export const MIN_BODY_PX = 20;
/** Anything else that is read. */
export const MIN_READ_PX = 16;

export interface SlideLayout {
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
export function measureLayout(limits: { body: number; read: number }): SlideLayout {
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

/** The least size of any text in a scene panel. */
export const MIN_SCENE_PX = 16;

export interface Sizes {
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
export function measurePanel(limit: number): Sizes {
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
    // Not on screen: KaTeX's MathML copy and the description for screen readers (1 px boxes that cut their text on purpose), notes, hidden parts.
    if (el.closest('.katex-mathml, .visually-hidden, .notes, [hidden]')) return false;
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

/** What in the current slide's scene readout has content beyond its box (a KaTeX display scrolls sideways on purpose: it may not have anything to scroll to). */
export function readoutCut(): { el: string; w: number; h: number }[] {
  const readout = document.querySelector('section[aria-current="page"] .scene-readout');
  if (!readout) return [{ el: 'no readout', w: Infinity, h: Infinity }];
  // A readout that scrolls on purpose says so: its scroll bar is always shown (overflow-y: scroll).
  const affordance = getComputedStyle(readout).overflowY === 'scroll';
  const excess = (el: Element, vertical: boolean) => ({
    el: el.className,
    w: el.scrollWidth - el.clientWidth,
    h: vertical ? el.scrollHeight - el.clientHeight : 0,
  });
  // A display's few px of vertical overflow are its brackets' overshoot: only its width counts.
  return [excess(readout, !affordance), ...[...readout.querySelectorAll('.katex-display')].map((el) => excess(el, false))].filter(
    (b) => b.w > 1 || b.h > 1,
  );
}

/**
 * Words broken across two lines inside `selector` (two letters with no space between them on
 * different lines): Korean words, or with `{ selector, latin: true }` English ones; with the text
 * around each break; math, code, inputs, hidden and screen-reader-only text skipped. For page.evaluate.
 */
export function midWordBreaks(arg: string | { selector: string; latin: boolean }): string[] {
  const { selector, latin } = typeof arg === 'string' ? { selector: arg, latin: false } : arg;
  const out: string[] = [];
  for (const el of Array.from(document.querySelectorAll(selector))) {
    const walker = document.createTreeWalker(el, NodeFilter.SHOW_TEXT, {
      acceptNode: (n) =>
        n.parentElement?.closest('.katex, .ex-sr, .sr-only, [hidden], pre, code, input')
          ? NodeFilter.FILTER_REJECT
          : NodeFilter.FILTER_ACCEPT,
    });
    const letter = latin ? /[A-Za-z]/ : /[\uac00-\ud7a3]/;
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const t = n.textContent ?? '';
      let prev: { top: number; c: string } | null = null;
      for (let i = 0; i < t.length; i++) {
        const c = t[i];
        if (/\s/.test(c)) {
          prev = null;
          continue;
        }
        const r = document.createRange();
        r.setStart(n, i);
        r.setEnd(n, i + 1);
        const box = r.getClientRects()[0];
        if (!box || !box.width) continue;
        if (prev && letter.test(prev.c) && letter.test(c) && box.top > prev.top + box.height / 2)
          out.push(t.slice(Math.max(0, i - 6), i + 6));
        prev = { top: box.top, c };
      }
    }
  }
  return out;
}

/** Raw markup in the visible text of `selector` — `**`, a backtick, an ASCII subscript like q_t — outside math and code. For page.evaluate. */
export function rawMarkup(selector: string): string[] {
  const out: string[] = [];
  for (const el of Array.from(document.querySelectorAll(selector))) {
    const walker = document.createTreeWalker(el, NodeFilter.SHOW_TEXT, {
      acceptNode: (n) =>
        n.parentElement?.closest('.katex, pre, code, [hidden], script, style, textarea, input')
          ? NodeFilter.FILTER_REJECT
          : NodeFilter.FILTER_ACCEPT,
    });
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const t = n.textContent ?? '';
      const m = /\*\*|`|(?:^|[^\w])[A-Za-z|θ]{1,3}_[A-Za-z0-9θ{]/.exec(t);
      // Monospace text is code (a figure's variable names, as the listing spells them).
      const code = /mono/i.test(getComputedStyle(n.parentElement!).fontFamily);
      if (m && !code && n.parentElement?.getClientRects().length) out.push(t.slice(Math.max(0, m.index - 10), m.index + 14));
    }
  }
  return out;
}

/** Text of the slide's SVG figures that lies outside its figure's viewBox (cut at the edge). For page.evaluate. */
export function svgTextCut(selector: string): string[] {
  const out: string[] = [];
  for (const svg of Array.from(document.querySelectorAll<SVGSVGElement>(`${selector} .slide-text svg`))) {
    const vb = svg.viewBox.baseVal;
    if (!vb || !vb.width) continue;
    for (const t of Array.from(svg.querySelectorAll<SVGTextElement>('text'))) {
      const b = t.getBBox();
      if (b.x < vb.x - 0.5 || b.y < vb.y - 0.5 || b.x + b.width > vb.x + vb.width + 0.5 || b.y + b.height > vb.y + vb.height + 0.5)
        out.push(`"${(t.textContent ?? '').slice(0, 30)}" ${b.x.toFixed(0)}…${(b.x + b.width).toFixed(0)} in ${vb.x}…${vb.x + vb.width}`);
    }
  }
  return out;
}

/**
 * What the current slide's focus button covers: scene labels, chart text, and charts (a chart's
 * box meeting the button's is "(chart)"). For page.evaluate.
 */
export function focusButtonCovers(selector: string): string[] {
  const btn = document.querySelector(`${selector} .scene-focus`);
  if (!btn || !btn.checkVisibility()) return [];
  const b = btn.getBoundingClientRect();
  const meets = (r: DOMRect) => r.width > 0 && r.left < b.right && b.left < r.right && r.top < b.bottom && b.top < r.bottom;
  const out: string[] = [];
  for (const el of Array.from(document.querySelectorAll(`${selector} .scene-label, ${selector} .scene-viewport svg text`))) {
    if ((el as HTMLElement).checkVisibility?.() === false) continue;
    if (meets(el.getBoundingClientRect())) out.push((el.textContent ?? '').slice(0, 30));
  }
  // A chart's drawing area (its lines and axes), not only its text.
  for (const plot of Array.from(document.querySelectorAll<SVGSVGElement>(`${selector} .scene-plot`)))
    if (plot.checkVisibility() && meets(plot.getBoundingClientRect())) out.push('(chart)');
  return out;
}

/**
 * Chart legends that do not say what they show: a colour key without its name beside it, or two
 * names on top of each other. For page.evaluate.
 */
export function wordlessLegends(selector: string): string[] {
  const out: string[] = [];
  for (const plot of Array.from(document.querySelectorAll<SVGSVGElement>(`${selector} .scene-plot`))) {
    if (!plot.checkVisibility()) continue;
    const names = Array.from(plot.querySelectorAll<SVGTextElement>('text.plot-key-name')).filter((t) => t.checkVisibility());
    for (const key of Array.from(plot.querySelectorAll<SVGLineElement>('line.plot-key'))) {
      if (!key.checkVisibility()) continue;
      const name = key.nextElementSibling as SVGTextElement | null;
      if (!name?.textContent?.trim() || !name.checkVisibility()) out.push(`a ${key.getAttribute('stroke')} key without a name`);
    }
    const boxes = names.map((t) => ({ t: t.textContent ?? '', r: t.getBoundingClientRect() }));
    // Names on top of each other: boxes that meet sideways with centres less than 0.6 of a line apart
    // (a subscript's tspan makes its line's box taller than its glyphs, so boxes of lines set apart touch).
    for (let i = 0; i < boxes.length; i++)
      for (let j = i + 1; j < boxes.length; j++) {
        const a = boxes[i].r,
          b = boxes[j].r;
        const sideways = a.left < b.right - 1 && b.left < a.right - 1;
        const apart = Math.abs(a.top + a.height / 2 - (b.top + b.height / 2));
        if (sideways && apart < 0.6 * Math.min(a.height, b.height)) out.push(`"${boxes[i].t}" over "${boxes[j].t}"`);
      }
  }
  return out;
}

/** Tuples of numbers, `(0, 90, 0)`, broken across lines in the visible text of `selector` (math and code aside). For page.evaluate. */
export function brokenTuples(selector: string): string[] {
  const out: string[] = [];
  const tuple = /\((?:[−-]?\d+(?:\.\d+)?°?,\s*)+[−-]?\d+(?:\.\d+)?°?\)/g;
  for (const el of Array.from(document.querySelectorAll(selector))) {
    const walker = document.createTreeWalker(el, NodeFilter.SHOW_TEXT, {
      acceptNode: (n) =>
        n.parentElement?.closest('.katex, pre, code, [hidden], textarea') ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_ACCEPT,
    });
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      for (const m of (n.textContent ?? '').matchAll(tuple)) {
        const r = document.createRange();
        r.setStart(n, m.index);
        r.setEnd(n, m.index + m[0].length);
        const lines = new Set(Array.from(r.getClientRects(), (b) => Math.round(b.top)));
        if (lines.size > 1) out.push(m[0]);
      }
    }
  }
  return out;
}
