// KaTeX for the exercise cards, loaded on first use so it stays out of the first-load bundle.
// A failed load is not remembered: formulas show their TeX meanwhile, and are typeset when a later
// load succeeds — the next formula to typeset, a revisit of the slide, or the network coming back.
type KatexModule = typeof import('katex');

let katex: KatexModule | null = null;
let loading: Promise<KatexModule | null> | null = null;
/** Elements still showing their TeX source because KaTeX has not loaded, with their display mode. */
const waiting = new Map<HTMLElement, boolean>();

/** KaTeX, or null if it cannot be loaded now (a later call tries again). */
export function loadKatex(): Promise<KatexModule | null> {
  loading ??= import('katex').then(
    (k) => (katex = k),
    () => {
      loading = null;
      return null;
    },
  );
  return loading;
}

function render(k: KatexModule, el: HTMLElement, displayMode: boolean): void {
  const src = el.dataset.tex ?? '';
  try {
    k.render(src, el, { displayMode, throwOnError: false, output: 'htmlAndMathml' });
  } catch {
    el.textContent = src;
  }
}

/**
 * Typesets each element's `data-tex` (its text shows the TeX until then): at once if KaTeX is
 * loaded, else when it loads. Resolves when done (or when this load failed).
 */
export async function typeset(els: readonly HTMLElement[], displayMode = false): Promise<void> {
  for (const el of els) waiting.set(el, displayMode);
  const k = katex ?? (await loadKatex());
  if (!k) {
    window.addEventListener('online', retryTypeset, { once: true });
    return;
  }
  for (const [el, mode] of waiting) {
    waiting.delete(el);
    if (el.isConnected) render(k, el, mode);
  }
}

/** Tries again to typeset what a failed load left as TeX. */
export function retryTypeset(): void {
  for (const el of waiting.keys()) if (!el.isConnected) waiting.delete(el);
  if (waiting.size) void typeset([]);
}
