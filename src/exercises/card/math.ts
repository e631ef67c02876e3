// KaTeX for the card's own TeX strings (never the student's input), loaded on first use so it
// stays out of the first-load bundle. Until it arrives, or if it cannot load, the TeX shows. A
// failed load is not remembered: what it left as TeX is typeset when a later load succeeds — the
// next formula to typeset, a revisit of the slide (`retryTypeset`), or the network coming back.
import { h } from './dom';

export type KatexModule = typeof import('katex');
let katex: KatexModule | null = null;
let katexPromise: Promise<KatexModule | null> | null = null;
/** Elements still showing their TeX because KaTeX has not loaded, with their display mode. */
const waiting = new Map<HTMLElement, boolean>();

/** KaTeX, loaded on first use; null if it cannot be loaded now (a later call tries again). */
export function loadKatex(): Promise<KatexModule | null> {
  katexPromise ??= import('katex').then(
    (k) => (katex = k),
    () => {
      katexPromise = null;
      return null;
    },
  );
  return katexPromise;
}

/** Typesets each element's `data-tex`: at once if KaTeX is in, else when a load succeeds. */
export async function typeset(els: readonly HTMLElement[], displayMode = false): Promise<void> {
  for (const el of els) waiting.set(el, displayMode);
  const k = katex ?? (await loadKatex());
  if (!k) {
    window.addEventListener('online', retryTypeset, { once: true });
    return;
  }
  for (const [el, mode] of waiting) {
    waiting.delete(el);
    if (el.isConnected) renderMath(k, el, mode);
  }
}

/** Tries again to typeset what a failed load left as TeX (the deck calls it on each visit). */
export function retryTypeset(): void {
  for (const el of waiting.keys()) if (!el.isConnected) waiting.delete(el);
  if (waiting.size) void typeset([]);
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
function renderMath(k: KatexModule, el: HTMLElement, displayMode: boolean): void {
  const src = el.dataset.tex ?? '';
  try {
    k.render(src, el, { displayMode, throwOnError: false, output: 'htmlAndMathml' });
  } catch {
    el.textContent = src;
  }
}

/** Fills `target` with "text $tex$" and renders the math once KaTeX is in (not once removed from the page). */
export function renderRich(target: HTMLElement, s: string): void {
  const math = fillRich(target, s);
  if (math.length) void typeset(math);
}
