// The slides' build step: `slides/*.md` → static `<section>` HTML (format: slides/README.md).
// Pure functions (parseChapter, renderDeck) plus the Vite plugin that puts the result into
// index.html and the content chunks, so the client ships no Markdown parser.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Plugin } from 'vite';
import { SourceError } from './errors.ts';
import { BOX_NAMES, escapeHtml, plainTitle, renderRich, type Lang, type SlideEnv, type TextUnit } from './markdown.ts';
import { hasHangul, koPlain } from './i18n-text.ts';
import type { DeckSource } from './deck.ts';
import { SCENES, validateSceneParams, type SceneId } from '../scenes/catalog.ts';
import { isExerciseId } from '../exercises/catalog.ts';
import {
  chapterParts,
  CONTENT_INDEX,
  CONTENT_INDEX_EN,
  contentIndexSource,
  englishIndexSource,
  isEnglishPartId,
  isPartId,
  partId,
  partSource,
  splitParts,
} from './content.ts';

export interface SlideSource {
  readonly file: string;
  readonly text: string;
}

export interface Slide {
  readonly file: string;
  /** The slide's stable id (`## 제목 {#id}`): what code, stored ink and links name it by, whatever its number. */
  readonly id: string;
  /** 1-based line of the slide's first line in its file. */
  readonly line: number;
  readonly chapter: string;
  readonly title: string;
  /** 1 for a chapter's opening slide (`#`), 2 otherwise. */
  readonly level: 1 | 2;
  readonly html: string;
  readonly notesHtml: string;
  readonly scene: { readonly id: SceneId; readonly params: Record<string, unknown> } | null;
  readonly exercises: readonly string[];
  readonly steps: number;
}

interface Line {
  readonly text: string;
  readonly n: number;
}

const isFence = (s: string): boolean => /^\s*(```|~~~)/.test(s);

/** Splits a file into slides at lines holding only `---` (outside code fences). */
export function splitSlides(text: string): Line[][] {
  const slides: Line[][] = [[]];
  let inFence = false;
  text
    .replace(/\r\n?/g, '\n')
    .split('\n')
    .forEach((t, i) => {
      if (isFence(t)) inFence = !inFence;
      if (!inFence && /^---\s*$/.test(t)) slides.push([]);
      else slides[slides.length - 1].push({ text: t, n: i + 1 });
    });
  return slides.filter((s) => s.some((l) => l.text.trim() !== '' && !/^<!--\s*chapter:.*-->\s*$/.test(l.text)));
}

/** What a slide's directives made: its scene, its exercise cards. */
interface SlideBuild {
  readonly file: string;
  scene: Slide['scene'];
  exercises: string[];
}

/** A one-line directive's HTML (scene: none, it is laid out beside the text; exercise: its card's host). */
function directive(name: string, rest: string, n: number, b: SlideBuild): string {
  if (name === 'scene') return sceneDirective(rest, n, b);
  if (name === 'exercise') return exerciseDirective(rest, n, b);
  throw new SourceError(b.file, n, `unknown directive "::: ${name}" (known: scene, exercise, ${BOX_NAMES.join(', ')})`);
}

/**
 * Every `:::` box of a slide is closed, by a line of as many colons or more; a box inside a box
 * opens with fewer than the outer (`::::` outside, `:::` in it), as markdown-it-container nests.
 */
function checkBoxes(lines: readonly Line[], file: string): void {
  const open: { colons: number; line: Line }[] = [];
  let inFence = false;
  for (const line of lines) {
    if (isFence(line.text)) inFence = !inFence;
    if (inFence) continue;
    const m = /^\s*(:{3,})\s*(\S*)/.exec(line.text);
    if (!m) continue;
    const [, colons, name] = m;
    if (BOX_NAMES.includes(name)) {
      const outer = open[open.length - 1];
      if (outer && colons.length >= outer.colons)
        throw new SourceError(
          file,
          line.n,
          `a box inside "${outer.line.text.trim()}" opens with fewer colons than it (e.g. :::: outside, ::: in it)`,
        );
      open.push({ colons: colons.length, line });
    } else if (!name) {
      const box = open.pop();
      if (!box) throw new SourceError(file, line.n, '":::" closes no box');
      if (colons.length < box.colons)
        throw new SourceError(file, line.n, `"${box.line.text.trim()}" closes with ${box.colons} colons or more`);
    }
  }
  const unclosed = open.pop();
  if (unclosed) throw new SourceError(file, unclosed.line.n, `"${unclosed.line.text.trim()}" is never closed by a ":::" line`);
}

function sceneDirective(rest: string, n: number, b: SlideBuild): string {
  const m = /^([a-z0-9-]+)\s*(.*)$/.exec(rest);
  if (!m) throw new SourceError(b.file, n, '"::: scene" needs an id, e.g. ::: scene slerp-movers {"t": 0.5}');
  const [, id, json] = m;
  let params: unknown = {};
  if (json.trim()) {
    try {
      params = JSON.parse(json);
    } catch (e) {
      throw new SourceError(b.file, n, `scene "${id}": params are not valid JSON (${(e as Error).message})`);
    }
  }
  const errors = validateSceneParams(id, params);
  if (errors.length) throw new SourceError(b.file, n, `scene "${id}": ${errors.join('; ')}`);
  if (b.scene) throw new SourceError(b.file, n, `a slide holds at most one scene (already has "${b.scene.id}")`);
  b.scene = { id: id as SceneId, params: params as Record<string, unknown> };
  return ''; // the scene is laid out beside the text, not inline
}

function exerciseDirective(rest: string, n: number, b: SlideBuild): string {
  const id = rest.trim();
  if (!isExerciseId(id)) throw new SourceError(b.file, n, `unknown exercise "${id}"`);
  b.exercises.push(id);
  return `<div class="exercise" data-exercise="${id}"></div>`;
}

/**
 * A translatable text of a chapter (slides/README.md, "English"): its file and line, its slide's id
 * (`msgctxt`; "chapter" for the chapter name) and its Korean as written.
 */
export interface TranslationUnit extends TextUnit {
  readonly file: string;
  readonly ctxt: string;
}

/** Offered every translatable text of the chapters parsed: its replacement (the English), or undefined for the Korean. */
export type Translate = (unit: TranslationUnit) => string | undefined;

/** The parse in English: each unit offered to `translate`. */
interface Translation {
  readonly lang: Lang;
  readonly translate: Translate;
}

/** Parses one chapter file into its slides (with `translation`, in its language). */
export function parseChapter(src: SlideSource, translation?: Translation): Slide[] {
  const trimmed = src.text.trimStart();
  const chapterMatch = /^<!--\s*chapter:\s*(.+?)\s*-->/.exec(trimmed);
  if (!chapterMatch) throw new SourceError(src.file, 1, 'the first line must be <!-- chapter: 이름 -->');
  const line = 1 + (src.text.slice(0, src.text.length - trimmed.length).match(/\n/g) ?? []).length;
  const korean = chapterMatch[1];
  const unit = { file: src.file, ctxt: 'chapter', kind: 'chapter', msgid: korean, line } as const;
  const chapter = translation && hasHangul(korean) ? koPlain(translation.translate(unit) ?? korean) : korean;
  return splitSlides(src.text).map((lines) => parseSlide(lines, src.file, chapter, translation));
}

function parseSlide(all: Line[], file: string, chapter: string, translation?: Translation): Slide {
  const lines = all.filter((l) => !/^<!--\s*chapter:.*-->\s*$/.test(l.text));
  const first = lines.find((l) => l.text.trim() !== '') ?? lines[0];
  let inFence = false;
  for (const l of lines) {
    if (isFence(l.text)) inFence = !inFence;
    if (!inFence && (/<script\b/i.test(l.text) || /<[^>]+\son[a-z]+\s*=/i.test(l.text))) {
      throw new SourceError(file, l.n, 'scripts and inline event handlers are not allowed in slides');
    }
  }
  // Speaker notes: from a line starting with "Note:" (outside code) to the end of the slide.
  inFence = false;
  let noteAt = -1;
  for (let i = 0; i < lines.length && noteAt < 0; i++) {
    if (isFence(lines[i].text)) inFence = !inFence;
    if (!inFence && /^Note:/.test(lines[i].text)) noteAt = i;
  }
  if (noteAt < 0) throw new SourceError(file, first.n, 'slide has no speaker notes (add a "Note:" block)');
  const body = lines.slice(0, noteAt);
  const noteLines = [{ text: lines[noteAt].text.replace(/^Note:\s*/, ''), n: lines[noteAt].n }, ...lines.slice(noteAt + 1)];
  const notesJoined = noteLines.map((l) => l.text).join('\n');
  const notesText = notesJoined.trim();
  if (!notesText) throw new SourceError(file, lines[noteAt].n, 'the "Note:" block is empty');
  const notesLine0 = lines[noteAt].n + (/^\s*/.exec(notesJoined)![0].match(/\n/g) ?? []).length;

  const at = body.findIndex((l) => /^#{1,2}\s+\S/.test(l.text));
  if (at < 0) throw new SourceError(file, first.n, 'slide has no "#" or "##" title');
  const { title: titleText, id } = headingId(body[at], file);
  const heading = { text: titleText, n: body[at].n };
  checkBoxes(body, file);
  const b: SlideBuild = { file, scene: null, exercises: [] };
  const line0 = body[0]?.n ?? first.n;
  // In a translation each text is offered with its slide's id; the title's English is the slide's title.
  let title = heading.text;
  const text = (notes: boolean) =>
    translation &&
    ((u: TextUnit): string | undefined => {
      const en = translation.translate({ ...u, kind: notes && u.kind === 'text' ? 'note' : u.kind, file, ctxt: id });
      if (u.kind === 'title' && en !== undefined) title = koPlain(en);
      return en;
    });
  const lang = translation?.lang;
  const env: SlideEnv = {
    file,
    line0,
    steps: 0,
    directive: (name, args, n) => directive(name, args, n, b),
    lang,
    text: text(false),
    titleAt: at,
  };
  const markdown = body.map((l, i) => (i === at ? heading : l).text).join('\n');
  const html = renderRich(markdown, file, line0, env);
  const notesHtml = renderRich(
    notesText,
    file,
    notesLine0,
    translation ? { file, line0: notesLine0, steps: 0, lang, text: text(true) } : undefined,
  );
  return {
    file,
    id,
    line: first.n,
    chapter,
    title: plainTitle(title),
    level: heading.text.startsWith('##') ? 2 : 1,
    html,
    notesHtml,
    scene: b.scene,
    exercises: b.exercises,
    steps: env.steps,
  };
}

/** A slide id: lower-case words joined by hyphens, e.g. `quat-two-vectors`. */
export const SLIDE_ID = /^[a-z0-9]+(?:-[a-z0-9]+)*$/;

/** The heading line without its `{#id}`, and the id (every slide has one). */
function headingId(line: Line, file: string): { title: string; id: string } {
  const m = /^(.*?)\s*\{#([^}]*)\}\s*$/.exec(line.text);
  if (!m) throw new SourceError(file, line.n, 'the title needs a slide id at its end, e.g. "## 제목 {#quat-two-vectors}"');
  if (!SLIDE_ID.test(m[2])) throw new SourceError(file, line.n, `slide id "${m[2]}": use lower-case words joined by "-"`);
  return { title: m[1], id: m[2] };
}

/** Parses every chapter, in the order given (with `translation`, in its language); a slide id used twice fails with both places. */
export function parseDeck(sources: readonly SlideSource[], translation?: Translation): Slide[] {
  const slides = sources.flatMap((src) => parseChapter(src, translation));
  const seen = new Map<string, Slide>();
  for (const s of slides) {
    const first = seen.get(s.id);
    if (first) throw new SourceError(s.file, s.line, `slide id "${s.id}" is used twice (first at ${first.file}:${first.line})`);
    seen.set(s.id, s);
  }
  return slides;
}

/** The content of a slide's section: its body (text, scene panel) and its speaker notes. */
export function renderContent(s: Slide): string {
  return contentOf(s, '라이브 장면', 'ko');
}

/** The content of a slide of the English deck (the scene's title is the catalog's English one). */
export function renderEnglishContent(s: Slide): string {
  return contentOf(s, 'Live scene', 'en');
}

function contentOf(s: Slide, live: string, lang: 'ko' | 'en'): string {
  const scene = s.scene
    ? `<div class="slide-scene"><div class="scene-host" data-scene="${s.scene.id}" data-params="${escapeHtml(JSON.stringify(s.scene.params))}" role="group" aria-label="${escapeHtml(`${live}: ${SCENES[s.scene.id].title[lang]}`)}"></div></div>`
    : '';
  return `<div class="slide-body"><div class="slide-text">${s.html}</div>${scene}</div><aside class="notes" hidden>${s.notesHtml}</aside>`;
}

/**
 * The `<section>` of slide number `n` (1-based) of `total`, holding `content` (the slide's own by
 * default; '' for a shell whose content the deck loads later, src/build/content.ts).
 */
export function renderSection(s: Slide, n: number, total: number, content = renderContent(s)): string {
  const cls = ['slide', s.level === 1 ? 'slide-chapter' : '', s.scene ? 'has-scene' : '', s.exercises.length ? 'has-exercise' : '']
    .filter(Boolean)
    .join(' ');
  return (
    `<section class="${cls}" id="slide-${n}" data-slide="${n}" data-id="${s.id}" data-chapter="${escapeHtml(s.chapter)}" data-title="${escapeHtml(s.title)}"` +
    ` data-steps="${s.steps}" aria-roledescription="슬라이드" aria-label="${escapeHtml(`${n} / ${total}: ${s.title}`)}">` +
    `${content}</section>`
  );
}

/** The whole deck's HTML: the first `inline` slides with their content, the others as empty shells. */
export function renderDeck(slides: readonly Slide[], inline = slides.length): string {
  return slides.map((s, i) => renderSection(s, i + 1, slides.length, i < inline ? renderContent(s) : '')).join('\n');
}

/** Reads `dir/*.md` (not README.md) in file-name order. */
export function readSlideSources(dir: string): SlideSource[] {
  return fs
    .readdirSync(dir)
    .filter((f) => f.endsWith('.md') && f !== 'README.md')
    .sort()
    .map((f) => ({ file: path.posix.join('slides', f), text: fs.readFileSync(path.join(dir, f), 'utf8') }));
}

/**
 * The deploy test's hook (tests/browser/deploy.test.ts): with `ORIENTATION_EXTRA_SLIDE=<n>` in the
 * environment the build inserts EXTRA_SLIDE as slide n (the rest move down one), so that its two
 * builds differ as a real deploy does. DeckSource reads it; unset, the deck is the slides as they are.
 */
export const EXTRA_SLIDE_ENV = 'ORIENTATION_EXTRA_SLIDE';

/** The slide the hook inserts. */
export const EXTRA_SLIDE = [
  '## 배포 시험용 슬라이드 {#deploy-test-inserted}',
  '',
  '이 슬라이드는 배포 시험의 두 번째 빌드에만 들어 있습니다.',
  '',
  'Note:',
  '배포 시험이 넣은 슬라이드입니다. 실제 강의에는 없습니다.',
].join('\n');

/**
 * `sources` with one slide's Markdown (`markdown`, without `---`) inserted as the deck's slide
 * number `at` (1-based; from 2, after the first slide, to one past the last): it goes into the file
 * of slide `at − 1`, right after it.
 */
export function insertSlide(sources: readonly SlideSource[], markdown: string, at: number): SlideSource[] {
  let before = at - 1; // slides the new one follows
  if (!Number.isInteger(at) || before < 1) throw new Error(`insertSlide: slide number ${at} (from 2)`);
  const out = sources.map((src) => {
    if (before <= 0) return src;
    const text = src.text.replace(/\r\n?/g, '\n');
    const slides = splitSlides(text);
    if (before > slides.length) {
      before -= slides.length;
      return src;
    }
    const prev = slides[before - 1];
    before = 0;
    const lines = text.split('\n');
    lines.splice(prev[prev.length - 1].n, 0, '---', '', ...markdown.split('\n'), '');
    return { file: src.file, text: lines.join('\n') };
  });
  if (before > 0) throw new Error(`insertSlide: slide number ${at}, past one after the last`);
  return out;
}

/** The deck's sources with the hook's slide in, as `value` (the ORIENTATION_EXTRA_SLIDE setting) asks: unset or '', as they are. */
export function withExtraSlide(sources: readonly SlideSource[], value: string | undefined): SlideSource[] {
  if (!value) return [...sources];
  const at = Number(value);
  const total = sources.reduce((n, s) => n + splitSlides(s.text).length, 0);
  if (!/^\d+$/.test(value) || at < 2 || at > total + 1)
    throw new Error(`${EXTRA_SLIDE_ENV}=${value}: a slide number from 2 to ${total + 1}`);
  return insertSlide(sources, EXTRA_SLIDE, at);
}

/**
 * Vite plugin: replaces `<!--slides-->` in index.html with the deck (every slide's section, the
 * first chapter's content inline) and serves the later chapters' content as lazily imported
 * chunks (src/build/content.ts). `english: 'check'` fails the build, as a slide mistake does, on
 * each text that lacks its English (slides/README.md, "English"); 'off' (the default) until the
 * translation is complete. The English deck itself is DeckSource's `englishSlides()`.
 */
export function slidesPlugin(deck: DeckSource, { english = 'off' }: { english?: 'check' | 'off' } = {}): Plugin {
  const slides = (): Slide[] => (english === 'check' ? deck.checkEnglish() : deck.slides());
  const dir = path.join(deck.root, 'slides');
  const stylesheet = fileURLToPath(new URL('../styles/content.ts', import.meta.url));
  /** The English index (every slide a chunk's, the first chapter's too) or one of its chunks. */
  const englishModule = (id: string): string | null => {
    slides(); // the Korean checked first (and the English with 'check')
    const en = deck.englishSlides();
    const all = chapterParts(en);
    if (id === CONTENT_INDEX_EN) return englishIndexSource(all, en);
    const part = all.find((p) => partId(p, 'en') === id);
    return part ? partSource(en.slice(part.from, part.to).map(renderEnglishContent), stylesheet) : null;
  };
  return {
    name: 'orientation-slides',
    resolveId(id) {
      return id === CONTENT_INDEX || id === CONTENT_INDEX_EN || isPartId(id) ? `\0${id}` : null;
    },
    load(id) {
      if (!id.startsWith('\0')) return null;
      if (id === `\0${CONTENT_INDEX_EN}` || isEnglishPartId(id.slice(1))) return englishModule(id.slice(1));
      const { inline, parts } = splitParts(slides());
      if (id === `\0${CONTENT_INDEX}`) {
        // Inline slides that show formulas or code need the content stylesheet before the first paint.
        const inlineNeedsCss = slides()
          .slice(0, inline)
          .some((s) => /class="(katex|code)\b/.test(s.html));
        return contentIndexSource(parts, inlineNeedsCss ? stylesheet : null);
      }
      const part = parts.find((p) => `\0${partId(p)}` === id);
      if (!part) return null;
      return partSource(slides().slice(part.from, part.to).map(renderContent), stylesheet);
    },
    transformIndexHtml: {
      order: 'pre',
      handler(html, ctx) {
        if (path.basename(ctx.filename) !== 'index.html') return html; // converter.html is a page of its own
        if (!html.includes('<!--slides-->')) throw new Error('index.html has no <!--slides--> marker');
        return html.replace('<!--slides-->', () => renderDeck(slides(), splitParts(slides()).inline));
      },
    },
    configureServer(server) {
      server.watcher.add(dir);
      server.watcher.on('change', (f) => {
        if (!f.startsWith(dir) || !/\.(md|po)$/.test(f)) return;
        deck.invalidate();
        server.moduleGraph.invalidateAll();
        server.ws.send({ type: 'full-reload' });
      });
    },
  };
}
