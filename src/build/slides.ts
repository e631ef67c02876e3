// The slides' build step: `slides/*.md` → static `<section>` HTML (format: slides/README.md).
// Pure functions (parseChapter, renderDeck) plus the Vite plugin that puts the result into
// index.html and the content chunks, so the client ships no Markdown parser.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Plugin } from 'vite';
import { SourceError } from './errors.ts';
import { escapeHtml, fillPlaceholders, placeholder, plainTitle, renderRich } from './markdown.ts';
import type { DeckSource } from './deck.ts';
import { SCENES, validateSceneParams, type SceneId } from '../scenes/catalog.ts';
import { isExerciseId } from '../exercises/catalog.ts';
import { CONTENT_INDEX, contentIndexSource, isPartId, partId, partSource, splitParts } from './content.ts';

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

const CONTAINERS = ['steps', 'erratum', 'added', 'figure'] as const;
type Container = (typeof CONTAINERS)[number];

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

/** Mutable per-slide state while its directives are processed. */
interface SlideBuild {
  readonly file: string;
  blocks: string[];
  scene: Slide['scene'];
  exercises: string[];
  steps: number;
}

/** Turns a slide's lines (directives included) into Markdown with block placeholders. */
function processLines(lines: readonly Line[], b: SlideBuild): string {
  const out: string[] = [];
  let inFence = false;
  for (let i = 0; i < lines.length; i++) {
    const { text, n } = lines[i];
    if (isFence(text)) inFence = !inFence;
    const m = inFence ? null : /^:::\s*(\S+)\s*(.*)$/.exec(text.trim());
    if (!m) {
      out.push(text);
      continue;
    }
    const [, name, rest] = m;
    if (name === 'scene') out.push(sceneDirective(rest, n, b));
    else if (name === 'exercise') out.push(exerciseDirective(rest, n, b));
    else if ((CONTAINERS as readonly string[]).includes(name)) {
      const end = findContainerEnd(lines, i, b.file);
      const inner = processLines(lines.slice(i + 1, end), b);
      const html = renderContainer(name as Container, rest, renderRich(inner, b.file, n + 1), b);
      b.blocks.push(html);
      out.push('', placeholder('block', b.blocks.length - 1), '');
      i = end;
    } else {
      throw new SourceError(b.file, n, `unknown directive "::: ${name}" (known: scene, exercise, ${CONTAINERS.join(', ')})`);
    }
  }
  return out.join('\n');
}

/** Index of the `:::` line that closes the container opened at `start`. */
function findContainerEnd(lines: readonly Line[], start: number, file: string): number {
  let depth = 1;
  let inFence = false;
  for (let j = start + 1; j < lines.length; j++) {
    const t = lines[j].text.trim();
    if (isFence(t)) inFence = !inFence;
    if (inFence) continue;
    if (t === ':::') depth--;
    else if (/^:::\s*(steps|erratum|added|figure)\b/.test(t)) depth++;
    if (depth === 0) return j;
  }
  throw new SourceError(file, lines[start].n, `"${lines[start].text.trim()}" is never closed by a ":::" line`);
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
  b.blocks.push(`<div class="exercise" data-exercise="${id}"></div>`);
  return `\n${placeholder('block', b.blocks.length - 1)}\n`;
}

function renderContainer(name: Container, rest: string, inner: string, b: SlideBuild): string {
  switch (name) {
    case 'steps': {
      const { html, count } = markSteps(inner, b.steps);
      b.steps += count;
      return `<div class="steps">${html}</div>`;
    }
    case 'erratum':
      return `<aside class="erratum" role="note" aria-label="정정"><p class="erratum-tag">정정</p>${inner}</aside>`;
    case 'added':
      return `<aside class="added" role="note" aria-label="추가"><p class="added-tag">추가</p>${inner}</aside>`;
    case 'figure':
      return `<figure class="figure">${inner}${rest ? `<figcaption>${escapeHtml(rest)}</figcaption>` : ''}</figure>`;
  }
}

/** Marks the top-level `<li>`s of the lists in `html` as steps numbered from `first` + 1. */
export function markSteps(html: string, first: number): { html: string; count: number } {
  let depth = 0;
  let count = 0;
  const out = html.replace(/<(\/?)(ul|ol|li)\b([^>]*)>/g, (tag, close: string, name: string, attrs: string) => {
    if (name !== 'li') {
      depth += close ? -1 : 1;
      return tag;
    }
    if (close || depth !== 1) return tag;
    count++;
    return `<li class="step" data-step="${first + count}"${attrs}>`;
  });
  return { html: out, count };
}

/** Parses one chapter file into its slides. */
export function parseChapter(src: SlideSource): Slide[] {
  const chapterMatch = /^<!--\s*chapter:\s*(.+?)\s*-->/.exec(src.text.trimStart());
  if (!chapterMatch) throw new SourceError(src.file, 1, 'the first line must be <!-- chapter: 이름 -->');
  const chapter = chapterMatch[1];
  return splitSlides(src.text).map((lines) => parseSlide(lines, src.file, chapter));
}

function parseSlide(all: Line[], file: string, chapter: string): Slide {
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
  const notesText = noteLines
    .map((l) => l.text)
    .join('\n')
    .trim();
  if (!notesText) throw new SourceError(file, lines[noteAt].n, 'the "Note:" block is empty');

  const at = body.findIndex((l) => /^#{1,2}\s+\S/.test(l.text));
  if (at < 0) throw new SourceError(file, first.n, 'slide has no "#" or "##" title');
  const { title, id } = headingId(body[at], file);
  const heading = { text: title, n: body[at].n };
  const b: SlideBuild = { file, blocks: [], scene: null, exercises: [], steps: 0 };
  const markdown = processLines(
    body.map((l, i) => (i === at ? heading : l)),
    b,
  );
  // Blocks may hold blocks (an erratum inside steps): fill until none is left.
  let html = renderRich(markdown, file, body[0]?.n ?? first.n);
  for (let depth = 0; depth < 8 && html.includes('<!--block:'); depth++) html = fillPlaceholders(html, 'block', b.blocks);
  return {
    file,
    id,
    line: first.n,
    chapter,
    title: plainTitle(heading.text),
    level: heading.text.startsWith('##') ? 2 : 1,
    html,
    notesHtml: renderRich(notesText, file, lines[noteAt].n),
    scene: b.scene,
    exercises: b.exercises,
    steps: b.steps,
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

/** Parses every chapter, in the order given; a slide id used twice fails with both places. */
export function parseDeck(sources: readonly SlideSource[]): Slide[] {
  const slides = sources.flatMap(parseChapter);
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
  const scene = s.scene
    ? `<div class="slide-scene"><div class="scene-host" data-scene="${s.scene.id}" data-params="${escapeHtml(JSON.stringify(s.scene.params))}" role="group" aria-label="${escapeHtml(`라이브 장면: ${SCENES[s.scene.id].title}`)}"></div></div>`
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
 * Vite plugin: replaces `<!--slides-->` in index.html with the deck (every slide's section, the
 * first chapter's content inline) and serves the later chapters' content as lazily imported
 * chunks (src/build/content.ts).
 */
export function slidesPlugin(deck: DeckSource): Plugin {
  const slides = (): Slide[] => deck.slides();
  const dir = path.join(deck.root, 'slides');
  const stylesheet = fileURLToPath(new URL('../styles/content.ts', import.meta.url));
  return {
    name: 'orientation-slides',
    resolveId(id) {
      return id === CONTENT_INDEX || isPartId(id) ? `\0${id}` : null;
    },
    load(id) {
      if (!id.startsWith('\0')) return null;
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
        if (!f.startsWith(dir) || !f.endsWith('.md')) return;
        deck.invalidate();
        server.moduleGraph.invalidateAll();
        server.ws.send({ type: 'full-reload' });
      });
    },
  };
}
