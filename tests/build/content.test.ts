// The content split (src/build/content.ts): what goes inline and what goes into which chunk.
import { describe, expect, it } from 'vitest';
import vm from 'node:vm';
import { fileURLToPath } from 'node:url';
import {
  chapterParts,
  contentIndexSource,
  englishIndexSource,
  isEnglishPartId,
  isPartId,
  partId,
  partSource,
  splitParts,
} from '../../src/build/content';
import { DeckSource } from '../../src/build/deck';
import { parseDeck, readSlideSources, renderContent, renderDeck, type Slide } from '../../src/build/slides';

const slide = (file: string, title: string): Slide => ({
  file,
  id: title.toLowerCase().replace(/[^a-z0-9]+/g, '-'),
  line: 1,
  chapter: file,
  title,
  level: 2,
  html: `<h2>${title}</h2>`,
  notesHtml: '<p>n</p>',
  scene: null,
  exercises: [],
  steps: 0,
});

describe('content split', () => {
  const slides = [
    slide('slides/01-a.md', 'a1'),
    slide('slides/01-a.md', 'a2'),
    slide('slides/02-b.md', 'b1'),
    slide('slides/03-c.md', 'c1'),
  ];

  it('puts the first chapter inline and each later chapter in a part of its own', () => {
    expect(splitParts(slides)).toEqual({
      inline: 2,
      parts: [
        { from: 2, to: 3, name: '02-b' },
        { from: 3, to: 4, name: '03-c' },
      ],
    });
    expect(splitParts([])).toEqual({ inline: 0, parts: [] });
  });

  it('renders every section, with content only for the inline slides', () => {
    const html = renderDeck(slides, 2);
    expect((html.match(/<section /g) ?? []).length).toBe(4);
    expect((html.match(/class="slide-body"/g) ?? []).length).toBe(2);
    expect(html).toContain('data-title="b1"');
    expect(html).toContain('aria-label="3 / 4: b1"');
    expect(html).not.toContain('<h2>b1</h2>');
  });

  it('generates an index whose loaders import each part, and parts that export their slides in order', () => {
    const { parts } = splitParts(slides);
    const index = contentIndexSource(parts, null);
    expect(index).not.toContain('import "');
    for (const p of parts) {
      expect(isPartId(partId(p))).toBe(true);
      expect(index).toContain(JSON.stringify(partId(p)));
    }
    expect(contentIndexSource(parts, '/x/content.ts')).toMatch(/^import "\/x\/content\.ts";/);
    const src = partSource(['<p>1</p>', '<p>"2"</p>'], '/x/content.ts');
    const exported = vm.runInNewContext(src.replace(/^import .*;\n/, '').replace('export default', 'value ='), { value: null });
    expect(exported).toEqual(['<p>1</p>', '<p>"2"</p>']);
    expect(isPartId('virtual:orientation-content')).toBe(false);
  });

  it('keeps every slide of the lecture: inline plus parts cover the deck once, in order', () => {
    const deck = parseDeck(readSlideSources(fileURLToPath(new URL('../../slides', import.meta.url))));
    const { inline, parts } = splitParts(deck);
    expect(inline).toBeGreaterThan(0);
    let next = inline;
    for (const p of parts) {
      expect(p.from).toBe(next);
      expect(p.to).toBeGreaterThan(p.from);
      next = p.to;
    }
    expect(next).toBe(deck.length);
    expect(deck.slice(0, inline).map(renderContent).join('')).toContain('class="slide-body"');
  });
});

describe('the English deck’s content', () => {
  it('is one chunk per chapter, the first too, and an index with every slide’s English title and chapter', () => {
    const deck = new DeckSource(fileURLToPath(new URL('../..', import.meta.url)));
    const korean = deck.slides();
    const english = deck.englishSlides();
    const parts = chapterParts(english);
    expect(parts[0]).toEqual({ from: 0, to: splitParts(korean).inline, name: '01-intro' });
    expect(parts.slice(1)).toEqual(splitParts(korean).parts);
    const src = englishIndexSource(parts, english);
    const index = vm.runInNewContext(`${src.replace(/export const /g, 'var ')}; ({ slides, parts })`) as {
      slides: [string, string][];
      parts: { from: number; to: number; load: () => unknown }[];
    };
    expect(index.slides.length).toBe(korean.length);
    expect(index.slides[0]).toEqual(['About the Immersive Media Program', 'Course information and introduction']);
    expect(index.slides[korean.findIndex((s) => s.id === 'quat-multiply')][0]).toBe('Quaternion multiplication (concatenation)');
    expect(index.slides.filter(([title, chapter]) => /[\uac00-\ud7a3]/.test(title + chapter))).toEqual([]);
    expect(index.parts.map((p) => [p.from, p.to])).toEqual(parts.map((p) => [p.from, p.to]));
    expect(src).toContain(JSON.stringify(partId(parts[0], 'en')));
    expect(isEnglishPartId(partId(parts[0], 'en'))).toBe(true);
    expect(isEnglishPartId(partId(parts[0]))).toBe(false);
    expect(isPartId(partId(parts[0], 'en'))).toBe(true);
  });
});
