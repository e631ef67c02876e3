// Live formulas: KaTeX rendered into an element, only when the TeX actually changed.
import katex from 'katex';
import { setRichText } from './rich-text';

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

/** `count` caption + formula lines and a closing note under them, appended to `parent`. */
export function texLines(
  parent: HTMLElement,
  count: number,
): { line(i: number, caption: string, tex: string | null): void; note: HTMLElement } {
  const blocks = Array.from({ length: count }, () => {
    const wrap = Object.assign(document.createElement('div'), { className: 'readout-block' });
    const cap = Object.assign(document.createElement('p'), { className: 'readout-caption' });
    const tex = Object.assign(document.createElement('div'), { className: 'readout-tex' });
    wrap.append(cap, tex);
    parent.append(wrap);
    return { wrap, cap, tex };
  });
  const note = Object.assign(document.createElement('p'), { className: 'readout-caption' });
  parent.append(note);
  return {
    note,
    /** Shows line `i` with its caption (hidden when empty) and formula; `tex` null hides the line. */
    line(i, caption, tex) {
      const b = blocks[i];
      b.wrap.hidden = tex === null;
      if (tex === null) return;
      setRichText(b.cap, caption);
      b.cap.hidden = caption === '';
      renderTex(b.tex, tex);
    },
  };
}
