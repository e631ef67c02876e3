// Markdown → HTML for one slide, at build time: markdown-it for the prose, KaTeX for `$…$` and
// `$$…$$`, highlight.js for fenced code. Math is cut out before markdown-it sees it (so `_` and `\\`
// inside formulas survive) and pasted back as HTML afterwards.
import MarkdownIt from 'markdown-it';
import katex from 'katex';
import hljs from 'highlight.js/lib/core';
import cpp from 'highlight.js/lib/languages/cpp';
import { SourceError } from './errors.ts';

hljs.registerLanguage('cpp', cpp);

const md: InstanceType<typeof MarkdownIt> = new MarkdownIt({
  html: true,
  linkify: false,
  typographer: false,
  highlight(code, lang) {
    const language = lang && hljs.getLanguage(lang) ? lang : null;
    const body = language ? hljs.highlight(code, { language, ignoreIllegals: true }).value : md.utils.escapeHtml(code);
    return `<pre class="code" data-lang="${md.utils.escapeHtml(lang || 'text')}"><code class="hljs">${body}</code></pre>`;
  },
});

// External links open in a new tab, so a student never loses the deck.
const defaultLinkOpen = md.renderer.rules.link_open ?? ((tokens, idx, options, _env, self) => self.renderToken(tokens, idx, options));
md.renderer.rules.link_open = (tokens, idx, options, env, self) => {
  const href = String(tokens[idx].attrGet('href') ?? '');
  if (/^https?:/i.test(href)) {
    tokens[idx].attrSet('target', '_blank');
    tokens[idx].attrSet('rel', 'noopener noreferrer');
  }
  return defaultLinkOpen(tokens, idx, options, env, self);
};

/** A placeholder that markdown-it passes through untouched (an HTML comment). */
export const placeholder = (kind: string, n: number): string => `<!--${kind}:${n}-->`;

/** Replaces every placeholder of `kind` in `html` by its entry in `parts`. */
export function fillPlaceholders(html: string, kind: string, parts: readonly string[]): string {
  const re = new RegExp(`(<p>\\s*)?<!--${kind}:(\\d+)-->(\\s*</p>)?`, 'g');
  return html.replace(re, (_m, open: string | undefined, n: string, close: string | undefined) => {
    const part = parts[Number(n)];
    // A block placeholder alone in a paragraph replaces the whole paragraph.
    if (open && close && /^<(div|aside|figure|section|ul|ol|pre)\b/.test(part)) return part;
    return (open ?? '') + part + (close ?? '');
  });
}

/**
 * Cuts `$$…$$` and `$…$` out of `text` (outside code spans and fences), renders each with KaTeX
 * and returns the text with placeholders. `line0` is the text's first line in the file, for errors.
 */
export function extractMath(text: string, file: string, line0: number): { text: string; math: string[] } {
  const math: string[] = [];
  let out = '';
  let i = 0;
  let inFence = false;
  const lineAt = (pos: number): number => line0 + text.slice(0, pos).split('\n').length - 1;
  while (i < text.length) {
    const atLineStart = i === 0 || text[i - 1] === '\n';
    if (atLineStart && /^(```|~~~)/.test(text.slice(i, i + 3))) {
      inFence = !inFence;
    }
    if (inFence) {
      const nl = text.indexOf('\n', i);
      const end = nl === -1 ? text.length : nl + 1;
      out += text.slice(i, end);
      i = end;
      continue;
    }
    const ch = text[i];
    if (ch === '`') {
      const run = /^`+/.exec(text.slice(i))![0];
      const close = text.indexOf(run, i + run.length);
      const end = close === -1 ? i + run.length : close + run.length;
      out += text.slice(i, end);
      i = end;
      continue;
    }
    if (ch === '\\' && text[i + 1] === '$') {
      out += '$';
      i += 2;
      continue;
    }
    if (ch === '$') {
      const display = text[i + 1] === '$';
      const delim = display ? '$$' : '$';
      const start = i + delim.length;
      const close = findClosing(text, start, delim);
      if (close === -1) throw new SourceError(file, lineAt(i), `unclosed ${delim} math`);
      const tex = text.slice(start, close);
      if (!display && tex.includes('\n\n')) throw new SourceError(file, lineAt(i), 'inline $ math spans a blank line (unclosed $?)');
      try {
        math.push(katex.renderToString(tex, { displayMode: display, throwOnError: true, strict: 'ignore', output: 'htmlAndMathml' }));
      } catch (e) {
        throw new SourceError(file, lineAt(i), `KaTeX: ${(e as Error).message}`);
      }
      out += placeholder('math', math.length - 1);
      i = close + delim.length;
      continue;
    }
    out += ch;
    i++;
  }
  return { text: out, math };
}

/** Index of the closing delimiter (not escaped), or −1. */
function findClosing(text: string, from: number, delim: string): number {
  for (let j = from; j < text.length; j++) {
    if (text[j] === '\\') {
      j++;
      continue;
    }
    if (text.startsWith(delim, j)) return j;
  }
  return -1;
}

/** Renders Markdown (math already extracted) to HTML. */
export function renderMarkdown(text: string): string {
  return md.render(text);
}

/** Renders Markdown with math: the whole pipeline for one block of slide text. */
export function renderRich(text: string, file: string, line0: number): string {
  const { text: withoutMath, math } = extractMath(text, file, line0);
  return fillPlaceholders(renderMarkdown(withoutMath), 'math', math);
}

/** Escapes text for an HTML attribute or text node. */
export const escapeHtml = (s: string): string => md.utils.escapeHtml(s);

/** Plain text of a Markdown heading's source (for titles and labels): no markup, math as its TeX. */
const GREEK: Readonly<Record<string, string>> = {
  alpha: 'α',
  beta: 'β',
  gamma: 'γ',
  delta: 'δ',
  theta: 'θ',
  phi: 'φ',
  varphi: 'φ',
  psi: 'ψ',
  omega: 'ω',
  pi: 'π',
  Delta: 'Δ',
};
const SUB: Readonly<Record<string, string>> = { '0': '₀', '1': '₁', '2': '₂', '3': '₃', t: 'ₜ', i: 'ᵢ', '-': '₋' };
const SUP: Readonly<Record<string, string>> = { '-': '⁻', '1': '¹', '2': '²', T: 'ᵀ', '*': '*' };

/** Unicode for a short TeX fragment of a title ("q\,p\,q^{-1}" → "q p q⁻¹"), so the overview and the presenter read it. */
export function texToText(tex: string): string {
  const script = (map: Readonly<Record<string, string>>, mark: string) => (_m: string, body: string) =>
    [...body].every((c) => map[c]) ? [...body].map((c) => map[c]).join('') : `${mark}${body}`;
  return tex
    .replace(/\\([a-zA-Z]+)/g, (_m, name: string) => GREEK[name] ?? (/^(cos|sin|tan|log|exp)$/.test(name) ? ` ${name} ` : ''))
    .replace(/\\[,;:!]/g, ' ')
    .replace(/_\{([^}]*)\}|_(\S)/g, (m, a?: string, b?: string) => script(SUB, '_')(m, a ?? b ?? ''))
    .replace(/\^\{([^}]*)\}|\^(\S)/g, (m, a?: string, b?: string) => script(SUP, '^')(m, a ?? b ?? ''))
    .replace(/'/g, '′')
    .replace(/(^|[\s(=])-/g, '$1−')
    .replace(/[{}]/g, '')
    .replace(/\s+([)])/g, '$1')
    .replace(/\s+/g, ' ')
    .trim();
}

/** A heading's text as plain text: Markdown marks dropped, inline math as Unicode. */
export function plainTitle(source: string): string {
  return source
    .replace(/^#+\s*/, '')
    .replace(/\$+([^$]*)\$+/g, (_m, tex: string) => texToText(tex))
    .replace(/[*_`]/g, '')
    .replace(/\s+/g, ' ')
    .trim();
}
