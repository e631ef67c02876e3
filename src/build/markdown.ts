// Markdown → HTML for one slide, at build time: markdown-it for the prose, its container plugin
// for the `:::` boxes (steps, erratum, added, figure), a block rule for the one-line `:::`
// directives (scene, exercise: what they make is the caller's, through the env), a core rule that
// numbers step-reveal items, KaTeX for `$…$` and `$$…$$`, highlight.js for fenced code. Math is cut
// out before markdown-it sees it (slide-math.ts, so `_` and `\\` inside formulas survive) and pasted
// back as HTML afterwards. With a text hook in the env, a core rule offers each translatable text
// to it between block and inline parsing (the English deck: slides/README.md, "English"), so the
// translation is rendered by this same path, formulas, code and directives as in the Korean.
import MarkdownIt, { type StateBlock, type StateCore, type Token } from 'markdown-it';
import container from 'markdown-it-container';
import hljs from 'highlight.js/lib/core';
import cpp from 'highlight.js/lib/languages/cpp';
import { SourceError } from './errors.ts';
import { extractMath, fillPlaceholders, placeholder, renderMath, scanMath } from './slide-math.ts';
import { hasHangul, koPlain, koSpans, replaceHtmlTexts } from './i18n-text.ts';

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

/** The language a slide is rendered in: Korean (the source) or English (its translation). */
export type Lang = 'ko' | 'en';

/** What a translatable text is: the chapter name, a slide title, body text, speaker notes, a figure caption, or text in an SVG. */
export type UnitKind = 'chapter' | 'title' | 'text' | 'note' | 'caption' | 'svg' | 'comment';

/** One translatable text: its Korean as written (inline `$…$` math as its source) and its line in the file. */
export interface TextUnit {
  readonly kind: UnitKind;
  readonly msgid: string;
  readonly line: number;
}

/** Offered every translatable text of a slide; returns its replacement (the English), or undefined to keep the Korean. */
export type TextHook = (unit: TextUnit) => string | undefined;

/** What rendering one slide's text is told, and counts. */
export interface SlideEnv {
  readonly file: string;
  /** The line of the text's first line in its file (for errors). */
  readonly line0: number;
  /**
   * A one-line directive `::: name args` at `line`: the HTML it stands for ('' for none). Throws a
   * SourceError for a name it does not know. Without it (speaker notes) such a line is text.
   */
  directive?(name: string, args: string, line: number): string;
  /** Step-reveal items numbered so far on the slide. */
  steps: number;
  /** The language of the deck's own words in the HTML (the boxes' tags); Korean when left out. */
  readonly lang?: Lang;
  /** Offered each translatable text (blocks with Hangul outside math, figure captions, SVG text and labels). */
  readonly text?: TextHook;
  /** The line (0-based, in the text) of the slide's title, which the caller offers to the hook itself. */
  readonly titleAt?: number;
}

/** The env while rendering with a hook: the formulas cut out of the text, their sources and their HTML. */
interface HookEnv extends Partial<SlideEnv> {
  math?: { readonly tex: string[]; readonly html: string[] };
}

/** A box's class and attributes when it comes in with step `step` (null: always shown). */
const stepped = (cls: string, step: string | null) => (step ? `class="${cls} step" data-step="${step}"` : `class="${cls}"`);

/**
 * The `:::` boxes: their opening HTML (with the step it comes in with) and closing HTML (a figure's
 * caption is the rest of its opening line; `id`, the caption's id when the figure's drawing is named by it).
 */
const BOXES: Record<
  string,
  { open: (step: string | null, lang: Lang) => string; close: (info: string, id: string | null, lang: Lang) => string }
> = {
  steps: { open: () => '<div class="steps">', close: () => '</div>\n' },
  // Their text is in a body of its own: on the projector the box shows its tag only (src/deck/boxes.ts).
  erratum: {
    open: (step, lang) => {
      const tag = BOX_TAGS.erratum[lang];
      return `<aside ${stepped('erratum', step)} role="note" aria-label="${tag}"><p class="erratum-tag">${tag}</p><div class="box-body">`;
    },
    close: () => '</div></aside>\n',
  },
  added: {
    open: (step, lang) => {
      const tag = BOX_TAGS.added[lang];
      return `<aside ${stepped('added', step)} role="note" aria-label="${tag}"><p class="added-tag">${tag}</p><div class="box-body">`;
    },
    close: () => '</div></aside>\n',
  },
  figure: {
    open: () => '<figure class="figure">',
    close: (caption, id, lang) => {
      // A caption is plain text; in English it may keep a marked Korean term.
      const html = lang === 'en' ? koSpans(md.utils.escapeHtml(caption)) : md.utils.escapeHtml(caption);
      return `${caption ? `<figcaption${id ? ` id="${id}"` : ''}>${html}</figcaption>` : ''}</figure>\n`;
    },
  },
};

/** The tags of the 정정 and 추가 boxes, by language. */
export const BOX_TAGS: Readonly<Record<'erratum' | 'added', Readonly<Record<Lang, string>>>> = {
  erratum: { ko: '정정', en: 'Correction' },
  added: { ko: '추가', en: 'Added' },
};

/** The names of the `:::` boxes. */
export const BOX_NAMES = Object.keys(BOXES);

for (const [name, box] of Object.entries(BOXES))
  md.use(container, name, {
    render(tokens: Token[], idx: number, _options: unknown, env: Partial<SlideEnv> | undefined): string {
      const lang = env?.lang ?? 'ko';
      if (tokens[idx].nesting === 1) return box.open(tokens[idx].attrGet('data-step')?.toString() ?? null, lang);
      // The caption is on the opening line: find this box's opening token.
      let depth = 0;
      for (let i = idx; i >= 0; i--) {
        if (tokens[i].type === `container_${name}_close`) depth++;
        else if (tokens[i].type === `container_${name}_open` && --depth === 0)
          return box.close(figureCaption(tokens[i]), tokens[i].attrGet('data-caption-id')?.toString() ?? null, lang);
      }
      return box.close('', null, lang);
    },
  });

/** The rest of a box's opening line after its name (a figure's caption). */
const figureCaption = (open: Token): string =>
  open.info
    .trim()
    .replace(/^[a-z]+/, '')
    .trim();

/** An `<svg …>` opening tag, and whether an opening tag already has a name (aria-label, aria-labelledby) or the drawing a `<title>`. */
const SVG_TAG = /<svg\b[^>]*>/g;
const NAMED = /\saria-label(?:ledby)?="[^"]*\S[^"]*"/;
const TITLE = /^\s*<title\b[^>]*>[^<]*\S[^<]*<\/title>/;

/**
 * A figure's drawings are images with a name, for screen readers: every `<svg>` in a `::: figure`
 * gets role="img"; one without a name of its own (aria-label, aria-labelledby, a `<title>` first) is
 * named by the figure's caption (aria-labelledby the figcaption, which gets an id from the file and
 * line); with no caption either, the build fails at that line. Icons elsewhere are not figures.
 */
md.core.ruler.after('inline', 'figure-names', (state: StateCore) => {
  const env = state.env as Partial<SlideEnv>;
  const line0 = env.line0 ?? 1;
  let open: Token | null = null;
  for (const t of state.tokens) {
    if (t.type === 'container_figure_open') open = t;
    else if (t.type === 'container_figure_close') open = null;
    else if (!open) continue;
    else if (t.type === 'html_block') {
      const fig = open;
      t.content = t.content.replace(SVG_TAG, (tag, at: number, html: string) =>
        nameDrawing(tag, html.slice(at + tag.length), line0 + (t.map?.[0] ?? 0) + lineCount(html.slice(0, at)), fig, env),
      );
    } else if (t.type === 'inline' && t.children) {
      // A drawing on one line with its closing tag is a paragraph's inline HTML: a tag per child.
      const kids = t.children;
      kids.forEach((c, i) => {
        if (c.type !== 'html_inline' || !/^<svg\b/.test(c.content)) return;
        const before = kids.slice(0, i).map((k) => (k.type === 'softbreak' ? '\n' : k.content));
        const rest = kids.slice(i + 1).map((k) => k.content);
        c.content = nameDrawing(c.content, rest.join(''), line0 + (t.map?.[0] ?? 0) + lineCount(before.join('')), open!, env);
      });
    }
  }
});

/** Line breaks in `text`. */
const lineCount = (text: string): number => text.split('\n').length - 1;

/** An `<svg …>` tag of a figure with role="img" and, where it has no name of its own, the figure's caption as its name (or a SourceError at `line`). */
function nameDrawing(tag: string, after: string, line: number, open: Token, env: Partial<SlideEnv>): string {
  const img = /\srole=/.test(tag) ? tag.replace(/\srole="[^"]*"/, ' role="img"') : tag.replace(/^<svg\b/, '<svg role="img"');
  if (NAMED.test(tag) || TITLE.test(after)) return img;
  const file = env.file ?? 'slide';
  if (!figureCaption(open))
    throw new SourceError(file, line, 'a figure’s <svg> needs a name: a caption on its "::: figure" line, a <title> or aria-label');
  const stem = file
    .replace(/^.*\//, '')
    .replace(/\.md$/, '')
    .replace(/[^\w-]/g, '-');
  const id = `figure-${stem}-${(env.line0 ?? 1) + (open.map?.[0] ?? 0)}`;
  open.attrSet('data-caption-id', id);
  return img.replace(/^<svg\b/, `<svg aria-labelledby="${id}"`);
}

/** A tuple of numbers, `(0, 90, 0)` or `(−0.5, 0.5)`: kept on one line (a line break inside it reads as two values). */
export const TUPLE = /\((?:[−-]?\d+(?:\.\d+)?°?,\s*)+[−-]?\d+(?:\.\d+)?°?\)/g;

md.renderer.rules.text = (tokens, idx) => md.utils.escapeHtml(tokens[idx].content).replace(TUPLE, '<span class="nobr">$&</span>');

/** One-line directives (`::: scene id {…}`, `::: exercise id`): the env says what each makes. */
md.block.ruler.before(
  'fence',
  'directive',
  (state: StateBlock, startLine: number, _endLine: number, silent: boolean): boolean => {
    const env = state.env as Partial<SlideEnv>;
    const text = state.src.slice(state.bMarks[startLine] + state.tShift[startLine], state.eMarks[startLine]);
    const m = /^:::\s*([a-z][\w-]*)\s*(.*)$/.exec(text);
    if (!m || !env.directive || BOX_NAMES.includes(m[1])) return false;
    if (silent) return true;
    const html = env.directive(m[1], m[2], (env.line0 ?? 1) + startLine);
    if (html) Object.assign(state.push('html_block', '', 0), { content: `${html}\n`, map: [startLine, startLine + 1] });
    state.line = startLine + 1;
    return true;
  },
  { alt: ['paragraph', 'reference', 'blockquote', 'list'] },
);

/**
 * Step reveal: each item of a list directly inside `::: steps` is a step, numbered through the
 * slide. A 정정/추가 box after steps comes in with the last of them, so its mark never sits below
 * the gap that the steps still hidden leave.
 */
md.core.ruler.after('block', 'steps', (state: StateCore) => {
  const env = state.env as Partial<SlideEnv>;
  const lists: number[] = []; // per open steps box: how deep in lists we are
  for (const t of state.tokens) {
    if ((t.type === 'container_erratum_open' || t.type === 'container_added_open') && !lists.length && env.steps)
      t.attrSet('data-step', String(env.steps));
    else if (t.type === 'container_steps_open') lists.push(0);
    else if (t.type === 'container_steps_close') lists.pop();
    else if (!lists.length) continue;
    else if (t.type === 'bullet_list_open' || t.type === 'ordered_list_open') lists[lists.length - 1]++;
    else if (t.type === 'bullet_list_close' || t.type === 'ordered_list_close') lists[lists.length - 1]--;
    else if (t.type === 'list_item_open' && lists[lists.length - 1] === 1) {
      env.steps = (env.steps ?? 0) + 1;
      t.attrSet('class', 'step');
      t.attrSet('data-step', String(env.steps));
    }
  }
});

/** Inline text with placeholders back to its source: formulas as written, a dollar sign outside code as `\$`. */
function restoreMath(content: string, tex: readonly string[]): string {
  let out = '';
  for (let i = 0; i < content.length;) {
    if (content[i] === '`') {
      const run = /^`+/.exec(content.slice(i))![0];
      const close = content.indexOf(run, i + run.length);
      const end = close === -1 ? i + run.length : close + run.length;
      out += content.slice(i, end);
      i = end;
    } else out += content[i++] === '$' ? '\\$' : content[i - 1];
  }
  return fillPlaceholders(out, 'math', tex);
}

/**
 * A translation as the inline text markdown-it parses: its formulas as placeholders (the Korean's
 * own when the same, rendered anew otherwise) and its prose through `prose` (the marked Korean terms).
 */
function translatedContent(
  text: string,
  m: NonNullable<HookEnv['math']>,
  file: string,
  line: number,
  prose: (s: string) => string,
): string {
  let out = '';
  for (const p of scanMath(text, file, line)) {
    if (typeof p === 'string') {
      out += prose(p);
      continue;
    }
    let n = m.tex.indexOf(p.source);
    if (n < 0) {
      m.tex.push(p.source);
      n = m.html.push(renderMath(p, text, file, line)) - 1;
    }
    out += placeholder('math', n, p.display);
  }
  return out;
}

/** Lines before `offset` in `text`. */
const linesBefore = (text: string, offset: number): number => (text.slice(0, offset).match(/\n/g) ?? []).length;

/** A listing's `//` comment: the slashes with the spaces after them, and its text to the end of the line. */
const CODE_COMMENT = /(\/\/[ \t]*)([^\n]*)/g;

/** An attribute value or a label: the marked terms bare, quotes as entities. */
const labelText = (s: string): string => koPlain(s).replace(/"/g, '&quot;');

/**
 * Translation: between block and inline parsing, each text with Hangul outside its formulas (the
 * inline text of a paragraph, list item, table cell, heading; a figure's caption; an SVG's text and
 * labels; a listing's `//` comment) is offered to the env's hook and replaced by what it returns.
 * A formula, code or a directive alone holds no Hangul here and is never offered: it is shared.
 */
md.core.ruler.after('block', 'translate', (state: StateCore) => {
  const env = state.env as HookEnv;
  const { text: hook, math: m } = env;
  if (!hook || !m) return;
  const file = env.file ?? '';
  const line0 = env.line0 ?? 1;
  const offer = (kind: UnitKind, content: string, line: number, prose: (s: string) => string): string => {
    if (!hasHangul(content)) return content;
    const en = hook({ kind, msgid: restoreMath(content, m.tex), line });
    return en === undefined ? content : translatedContent(en, m, file, line, prose);
  };
  let line = line0;
  for (const t of state.tokens) {
    if (t.map) line = line0 + t.map[0];
    if (t.type === 'inline') t.content = offer(t.map?.[0] === env.titleAt ? 'title' : 'text', t.content, line, koSpans);
    else if (t.type === 'container_figure_open') {
      const caption = t.info.trim().slice('figure'.length).trim();
      if (caption) t.info = `figure ${offer('caption', caption, line, (s) => s)}`;
    } else if (t.type === 'fence') {
      // A listing is shared, but not the Korean in its `//` comments: each is a text of its own.
      const code = t.content;
      const first = line + 1;
      t.content = code.replace(CODE_COMMENT, (whole: string, mark: string, body: string, offset: number) =>
        hasHangul(body) ? `${mark}${offer('comment', body, first + linesBefore(code, offset), koPlain)}` : whole,
      );
    } else if (t.type === 'html_block') {
      const html = t.content;
      const at = line;
      t.content = replaceHtmlTexts(html, (text, offset, kind) =>
        offer('svg', text, at + linesBefore(html, offset), kind === 'text' ? (s) => koSpans(s, 'tspan') : labelText),
      );
    }
  }
});

/** Renders Markdown (math already extracted) to HTML; `env` takes the slide's directives and counts its steps. */
export function renderMarkdown(text: string, env: Partial<SlideEnv> = {}): string {
  return md.render(text, env);
}

/** Renders Markdown with math: the whole pipeline for one block of slide text (with `env`, its directives too). */
export function renderRich(text: string, file: string, line0: number, env: Partial<SlideEnv> = { file, line0 }): string {
  const { text: withoutMath, math, tex } = extractMath(text, file, line0);
  // The translation's formulas are the Korean's (the same HTML) or join them.
  if (env.text) (env as HookEnv).math = { tex, html: math };
  return fillPlaceholders(renderMarkdown(withoutMath, env), 'math', math);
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
