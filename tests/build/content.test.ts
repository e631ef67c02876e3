// The content split (src/build/content.ts): what goes inline and what goes into which chunk.
import { describe, expect, it } from 'vitest';
import vm from 'node:vm';
import { fileURLToPath } from 'node:url';
import { contentIndexSource, isPartId, partId, partSource, splitParts } from '../../src/build/content';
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
