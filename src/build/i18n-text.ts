// Text rules of the English translation (slides/README.md, "English"), shared by the renderer
// (markdown.ts) and the translation check (i18n.ts): what counts as Korean, the marker that keeps
// a Korean term in the English on purpose, and the translatable text of an inline SVG.

/** Hangul syllables, jamo and compatibility jamo. */
const HANGUL = /[\u1100-\u11ff\u3130-\u318f\uac00-\ud7a3]/;

export const hasHangul = (s: string): boolean => HANGUL.test(s);

/**
 * A Korean term kept on purpose in the English: `{ko:짐벌 락}`. It renders as `<span lang="ko">`
 * (a `<tspan lang="ko">` in SVG text; the bare term in an attribute, which holds no markup).
 */
const KO_MARK = /\{ko:([^{}]*)\}/g;

/** `text` with each marked Korean term as HTML, `<tag lang="ko">term</tag>`. */
export const koSpans = (text: string, tag = 'span'): string => text.replace(KO_MARK, `<${tag} lang="ko">$1</${tag}>`);

/** `text` with each marked Korean term as the term alone. */
export const koPlain = (text: string): string => text.replace(KO_MARK, '$1');

/** `text` without its marked Korean terms (what must hold no Hangul). */
export const withoutKo = (text: string): string => text.replace(KO_MARK, ' ');

/** Elements of an inline SVG whose text is shown or read out. */
const TEXT_ELEMENTS = new Set(['text', 'tspan', 'title', 'desc']);
/** A comment, a tag (its name and attributes), or a run of text. */
const HTML_PIECE = /<!--[\s\S]*?-->|<(\/?)([a-zA-Z][\w:-]*)((?:\s+[^\s=>/]+(?:\s*=\s*(?:"[^"]*"|'[^']*'|[^\s>]+))?)*)\s*(\/?)>|[^<]+|</g;
const ARIA_LABEL = /(\saria-label\s*=\s*")([^"]*)(")/g;

/** Where a translatable text of an HTML block sits: shown text (in `text`/`tspan`) or a label (`title`, `desc`, `aria-label`). */
export type HtmlTextKind = 'text' | 'label';

/**
 * `html` (an HTML block as written: an inline SVG) with each text that holds Hangul — the text of
 * `<text>`, `<tspan>`, `<title>`, `<desc>` and every `aria-label` — replaced by `replace(text,
 * offset, kind)` (undefined keeps it). The text is as written (entities included), trimmed;
 * `offset` is where it starts in `html`. Geometry and the rest of the markup are left as they are.
 */
export function replaceHtmlTexts(html: string, replace: (text: string, offset: number, kind: HtmlTextKind) => string | undefined): string {
  const open: string[] = [];
  return html.replace(
    HTML_PIECE,
    (piece: string, close: string, name: string | undefined, attrs: string, selfClose: string, at: number) => {
      if (name) {
        const tag = name.toLowerCase();
        if (close) {
          if (open[open.length - 1] === tag) open.pop();
          return piece;
        }
        if (TEXT_ELEMENTS.has(tag) && !selfClose) open.push(tag);
        const start = at + 1 + name.length;
        const labelled = attrs.replace(ARIA_LABEL, (m: string, pre: string, value: string, post: string, i: number) =>
          hasHangul(value) ? `${pre}${replace(value, start + i + pre.length, 'label') ?? value}${post}` : m,
        );
        return piece.slice(0, 1 + name.length) + labelled + piece.slice(1 + name.length + attrs.length);
      }
      if (!open.length || piece.startsWith('<') || !hasHangul(piece)) return piece;
      const lead = /^\s*/.exec(piece)![0].length;
      const text = piece.trim();
      const inner = open[open.length - 1];
      const kind = inner === 'title' || inner === 'desc' ? 'label' : 'text';
      const out = replace(text, at + lead, kind);
      return out === undefined ? piece : piece.slice(0, lead) + out + piece.slice(lead + text.length);
    },
  );
}
