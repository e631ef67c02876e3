// Live formulas: KaTeX rendered into an element, only when the TeX actually changed. KaTeX writes
// each formula twice: MathML for screen readers (visually hidden by its stylesheet) and the drawn
// HTML, which it marks aria-hidden, so a formula is read once, as mathematics.
import katex from 'katex';
import { setRichText } from './rich-text';
import { textColor } from './constants';
import './tex.css';

/** KaTeX's `\color{#rrggbb}` comes out as an inline colour: the text shade of it instead. */
const COLOR = /color:\s*(#[0-9a-f]{6})/gi;

/** KaTeX's MathML and HTML for `tex` in `el`, its colours as text shades (./constants textColor). */
function typeset(el: HTMLElement, tex: string, displayMode: boolean): void {
  const html = katex.renderToString(tex, { displayMode, throwOnError: false, strict: 'ignore', output: 'htmlAndMathml' });
  el.innerHTML = html.replace(COLOR, (_, hex: string) => `color:${textColor(hex)}`);
}

const last = new WeakMap<HTMLElement, string>();

/** Renders `tex` into `el` (display style unless `inline`). Bad TeX shows as red source, never throws. */
export function renderTex(el: HTMLElement, tex: string, inline = false): void {
  if (last.get(el) === tex) return;
  last.set(el, tex);
  typeset(el, tex, !inline);
}

const prose = new WeakMap<HTMLElement, string>();

/** `$…$`: a formula inside a line of prose. */
const INLINE = /\$([^$]+)\$/g;

/**
 * Shows a line of prose in `el` with its formulas typeset: every `$…$` part is inline KaTeX, the
 * words between stay plain text (with rich-text subscripts); unchanged text is left alone.
 */
export function setProse(el: HTMLElement, text: string): void {
  if (prose.get(el) === text) return;
  prose.set(el, text);
  const parts: Node[] = [];
  let at = 0;
  for (const m of text.matchAll(INLINE)) {
    if (m.index > at) parts.push(plain(text.slice(at, m.index)));
    const math = Object.assign(document.createElement('span'), { className: 'readout-math' });
    typeset(math, m[1], false);
    parts.push(math);
    at = m.index + m[0].length;
  }
  if (at < text.length) parts.push(plain(text.slice(at)));
  el.replaceChildren(...parts);
}

/** A run of words: a text node, or a span when it has subscripts. */
function plain(text: string): Node {
  if (!text.includes('_')) return document.createTextNode(text);
  const span = document.createElement('span');
  setRichText(span, text);
  return span;
}

/** A readout block: a caption line and a formula element under it, appended to `parent`. */
export function texBlock(parent: HTMLElement, caption?: string): HTMLElement {
  const wrap = document.createElement('div');
  wrap.className = 'readout-block';
  if (caption) {
    const p = Object.assign(document.createElement('p'), { className: 'readout-caption' });
    setProse(p, caption);
    wrap.append(p);
  }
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
      setProse(b.cap, caption);
      b.cap.hidden = caption === '';
      renderTex(b.tex, tex);
    },
  };
}
