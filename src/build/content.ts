// Slide content split for a fast first paint. index.html carries every slide's `<section>` shell
// (its data attributes: number, title, chapter, steps, aria-label) but the content of the first
// chapter only; each later chapter's content is a chunk of its own, a lazily imported JS module
// whose default export is its slides' HTML (so the service worker precaches it like any script,
// and Vite loads the content stylesheet — KaTeX, code — with it). The deck puts a slide's content
// into its section on approach (src/deck/deck.ts, `ensureContent`).
import type { Slide } from './slides.ts';

/** The module the deck imports: which chunk holds which slides, and how to load it. */
export const CONTENT_INDEX = 'virtual:orientation-content';
/**
 * The English deck's index (issue 28): loaded only by a window in English. Every slide's content
 * is a chunk there (the first chapter's too: the page carries only the Korean), and the index
 * carries each slide's English shell text, which the deck puts on the sections before it starts.
 */
export const CONTENT_INDEX_EN = 'virtual:orientation-content-en';
const PART_PREFIX = `${CONTENT_INDEX}/`;

/** Slides [from, to) (0-based) whose content one chunk holds: one chapter file. */
export interface Part {
  readonly from: number;
  readonly to: number;
  /** The chapter's base name, e.g. '04-matrix-2d' (names the chunk). */
  readonly name: string;
}

/** How many leading slides go inline (the first chapter), and one part per later chapter. */
export function splitParts(slides: readonly Slide[]): { inline: number; parts: Part[] } {
  const [first, ...rest] = chapterParts(slides);
  return { inline: first?.to ?? 0, parts: rest };
}

/** One part per chapter, the first included (the English deck's: the page carries no English inline). */
export function chapterParts(slides: readonly Slide[]): Part[] {
  const parts: Part[] = [];
  for (let i = 0; i < slides.length; i++) {
    const name = slides[i].file.replace(/^.*\//, '').replace(/\.md$/, '');
    const last = parts[parts.length - 1];
    if (last && last.name === name) parts[parts.length - 1] = { ...last, to: i + 1 };
    else parts.push({ from: i, to: i + 1, name });
  }
  return parts;
}

/**
 * Source of the index module: `parts`, each with the function that imports its chunk; it imports
 * `stylesheet` itself when the inline slides need it at once.
 */
export function contentIndexSource(parts: readonly Part[], stylesheet: string | null): string {
  const rows = parts.map((p) => `  { from: ${p.from}, to: ${p.to}, load: () => import(${JSON.stringify(partId(p))}) },`);
  const css = stylesheet ? `import ${JSON.stringify(stylesheet)};\n` : '';
  return `${css}export const parts = [\n${rows.join('\n')}\n];\n`;
}

/** A slide's English shell text: what the section's data-title, data-chapter and aria-label say in Korean. */
export interface ShellText {
  readonly title: string;
  readonly chapter: string;
}

/** Source of the English index: every slide's shell text (`slides`) and `parts` covering every slide. */
export function englishIndexSource(parts: readonly Part[], shells: readonly ShellText[]): string {
  const rows = parts.map((p) => `  { from: ${p.from}, to: ${p.to}, load: () => import(${JSON.stringify(partId(p, 'en'))}) },`);
  return `export const slides = ${JSON.stringify(shells.map((s) => [s.title, s.chapter]))};\nexport const parts = [\n${rows.join('\n')}\n];\n`;
}

/** Source of one part's chunk: its slides' content HTML, in order, and the stylesheet content needs. */
export function partSource(contents: readonly string[], stylesheet: string): string {
  return `import ${JSON.stringify(stylesheet)};\nexport default ${JSON.stringify(contents)};\n`;
}

/** The module id of a part's chunk (its last segment names the chunk file: slides-04-matrix-2d-<hash>.js; in English slides-en-04-…). */
export function partId(p: Part, lang: 'ko' | 'en' = 'ko'): string {
  return `${PART_PREFIX}slides-${lang === 'en' ? 'en-' : ''}${p.name}`;
}

/** Whether `id` names an English part's chunk. */
export function isEnglishPartId(id: string): boolean {
  return id.startsWith(`${PART_PREFIX}slides-en-`);
}

/** Whether `id` names a part's chunk. */
export function isPartId(id: string): boolean {
  return id.startsWith(`${PART_PREFIX}slides-`);
}
