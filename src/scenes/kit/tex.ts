// Live formulas: KaTeX rendered into an element, only when the TeX actually changed.
import katex from 'katex';

const last = new WeakMap<HTMLElement, string>();

/** Renders `tex` into `el` (display style unless `inline`). Bad TeX shows as red source, never throws. */
export function renderTex(el: HTMLElement, tex: string, inline = false): void {
  if (last.get(el) === tex) return;
  last.set(el, tex);
  katex.render(tex, el, { displayMode: !inline, throwOnError: false, strict: 'ignore', output: 'html' });
}

/** A readout block: a caption line and a formula element under it, appended to `parent`. */
export function texBlock(parent: HTMLElement, caption?: string): HTMLElement {
  const wrap = document.createElement('div');
  wrap.className = 'readout-block';
  if (caption) wrap.append(Object.assign(document.createElement('p'), { className: 'readout-caption', textContent: caption }));
  const f = document.createElement('div');
  f.className = 'readout-tex';
  wrap.append(f);
  parent.append(wrap);
  return f;
}
