// Math in slide text: the `$…$` and `$$…$$` formulas found outside code (the scan the renderer and
// the translation check share), rendered with KaTeX at build time and held out of markdown-it's
// way as placeholders, so `_` and `\\` inside formulas survive it.
import katex from 'katex';
import { SourceError } from './errors.ts';

/**
 * A placeholder that markdown-it passes through untouched. Inline: plain text between two private-use
 * characters, so a line that starts with math is still a paragraph or list item whose **bold** and
 * `code` are parsed (an HTML comment there would make the whole line a raw HTML block). Display:
 * an HTML comment, a block of its own, as the math it stands for.
 */
export const placeholder = (kind: string, n: number, block = false): string => (block ? `<!--${kind}:${n}-->` : `\uE000${kind}:${n}\uE001`);

/** Replaces every placeholder of `kind` in `html` by its entry in `parts`. */
export function fillPlaceholders(html: string, kind: string, parts: readonly string[]): string {
  return html.replace(
    new RegExp(`<!--${kind}:(\\d+)-->|\uE000${kind}:(\\d+)\uE001`, 'g'),
    (_m, a: string, b: string) => parts[Number(a ?? b)],
  );
}

/** A formula of a text: its source as written (`$…$` or `$$…$$`), its TeX, and where it starts. */
export interface MathSpan {
  readonly source: string;
  readonly tex: string;
  readonly display: boolean;
  readonly at: number;
}

const lineAt = (text: string, pos: number, line0: number): number => line0 + text.slice(0, pos).split('\n').length - 1;

/**
 * `text` cut into prose and formulas: the `$$…$$` and `$…$` outside code spans and fences (in the
 * prose a `\$` is a dollar sign, `$`). `line0` is the text's first line in the file, for errors.
 */
export function scanMath(text: string, file: string, line0: number): (string | MathSpan)[] {
  const pieces: (string | MathSpan)[] = [];
  let out = '';
  let i = 0;
  let inFence = false;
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
      if (close === -1) throw new SourceError(file, lineAt(text, i, line0), `unclosed ${delim} math`);
      const tex = text.slice(start, close);
      if (!display && tex.includes('\n\n'))
        throw new SourceError(file, lineAt(text, i, line0), 'inline $ math spans a blank line (unclosed $?)');
      pieces.push(out, { source: text.slice(i, close + delim.length), tex, display, at: i });
      out = '';
      i = close + delim.length;
      continue;
    }
    out += ch;
    i++;
  }
  pieces.push(out);
  return pieces;
}

/** A formula's HTML (KaTeX); a bad formula fails with its line. */
export function renderMath(m: MathSpan, text: string, file: string, line0: number): string {
  try {
    return katex.renderToString(m.tex, { displayMode: m.display, throwOnError: true, strict: 'ignore', output: 'htmlAndMathml' });
  } catch (e) {
    throw new SourceError(file, lineAt(text, m.at, line0), `KaTeX: ${(e as Error).message}`);
  }
}

/**
 * Cuts `$$…$$` and `$…$` out of `text` (outside code spans and fences), renders each with KaTeX
 * and returns the text with placeholders, the formulas' HTML and their sources. `line0` is the
 * text's first line in the file, for errors.
 */
export function extractMath(text: string, file: string, line0: number): { text: string; math: string[]; tex: string[] } {
  const math: string[] = [];
  const tex: string[] = [];
  let out = '';
  for (const p of scanMath(text, file, line0)) {
    if (typeof p === 'string') {
      out += p;
      continue;
    }
    math.push(renderMath(p, text, file, line0));
    tex.push(p.source);
    out += placeholder('math', math.length - 1, p.display);
  }
  return { text: out, math, tex };
}

/** The inline formulas of a text, as written (`$…$`; `$$…$$` inside a sentence too). */
export const formulasOf = (text: string, file: string, line0: number): string[] =>
  scanMath(text, file, line0).flatMap((p) => (typeof p === 'string' ? [] : [p.source]));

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
