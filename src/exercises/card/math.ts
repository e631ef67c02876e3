// KaTeX for the card's own TeX strings (never the student's input), loaded on first use so it
// stays out of the first-load bundle. Until it arrives, or if it cannot load, the TeX shows.
import { h } from './dom';

export type KatexModule = typeof import('katex');
let katexPromise: Promise<KatexModule | null> | null = null;

/** KaTeX, loaded once on first use; null if it cannot be loaded (the TeX source stays visible). */
export function loadKatex(): Promise<KatexModule | null> {
  katexPromise ??= import('katex').catch(() => null);
  return katexPromise;
}

/** Splits "text $tex$ text" into plain and math parts. */
function splitMath(s: string): { math: boolean; text: string }[] {
  const parts: { math: boolean; text: string }[] = [];
  const re = /\$([^$]+)\$/g;
  let last = 0;
  for (let m = re.exec(s); m; m = re.exec(s)) {
    if (m.index > last) parts.push({ math: false, text: s.slice(last, m.index) });
    parts.push({ math: true, text: m[1] });
    last = m.index + m[0].length;
  }
  if (last < s.length) parts.push({ math: false, text: s.slice(last) });
  return parts;
}

/** Fills `el` with text and math spans; the math spans show their TeX until KaTeX renders them. */
function fillRich(el: HTMLElement, s: string): HTMLElement[] {
  const math: HTMLElement[] = [];
  for (const part of splitMath(s)) {
    if (!part.math) {
      el.append(document.createTextNode(part.text));
      continue;
    }
    const span = h('span', 'ex-math', part.text);
    span.dataset.tex = part.text;
    el.append(span);
    math.push(span);
  }
  return math;
}

/** Renders the TeX in `el.dataset.tex` into `el`; on a KaTeX error the source stays. */
export function renderMath(k: KatexModule, el: HTMLElement, displayMode: boolean): void {
  const src = el.dataset.tex ?? '';
  try {
    k.render(src, el, { displayMode, throwOnError: false, output: 'htmlAndMathml' });
  } catch {
    el.textContent = src;
  }
}

/** Fills `target` with "text $tex$" and renders the math once KaTeX is in (unless `gone()` by then). */
export function renderRich(target: HTMLElement, s: string, gone: () => boolean): void {
  const math = fillRich(target, s);
  if (!math.length) return;
  void loadKatex().then((k) => {
    if (!k || gone()) return;
    for (const m of math) if (m.isConnected) renderMath(k, m, false);
  });
}
