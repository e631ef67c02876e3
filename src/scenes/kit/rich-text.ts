// Scene text with real subscripts: a scene writes `x_t`, `q_x q_y`, `M_{tθ}` as in its formulas,
// and the page shows x with a lowered t — never an underscore. For labels, plot titles, legends and
// notes (HTML elements get <sub>, SVG text a lowered <tspan>); everything else stays plain text.

/** `_` followed by `{…}` or a run of letters, digits or Greek: the subscript. */
const SUBSCRIPT = /_(?:\{([^}]{1,12})\}|([A-Za-z0-9θφψ]+))/g;

const SVG = 'http://www.w3.org/2000/svg';
const shown = new WeakMap<Element, string>();

/** Shows `text` in `el` with its subscripts lowered (unchanged text is left alone). */
export function setRichText(el: Element, text: string): void {
  if (shown.get(el) === text) return;
  shown.set(el, text);
  if (!text.includes('_')) {
    el.textContent = text;
    return;
  }
  const svg = el.namespaceURI === SVG;
  const parts: Node[] = [];
  let at = 0;
  for (const m of text.matchAll(SUBSCRIPT)) {
    if (m.index > at) parts.push(document.createTextNode(text.slice(at, m.index)));
    const sub = svg ? document.createElementNS(SVG, 'tspan') : document.createElement('sub');
    sub.textContent = m[1] ?? m[2];
    sub.setAttribute('class', 'scene-sub'); // its size: scene.css
    if (svg) sub.setAttribute('baseline-shift', 'sub');
    parts.push(sub);
    at = m.index + m[0].length;
  }
  if (at < text.length) parts.push(document.createTextNode(text.slice(at)));
  el.replaceChildren(...parts);
}
