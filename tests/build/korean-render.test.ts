// The Korean deck is unchanged by the English work (issue 28): every slide's rendering — body, notes,
// title, chapter, steps, its section content — hashes as in fixtures/korean-slides.json, which was
// taken from the build before the translation path existed. A slide whose Markdown changed since is
// not compared (its new HTML is the edit's, not a regression); after an intended change to the
// renderer, write the file again with `KOREAN_SNAPSHOT=write npx vitest run tests/build/korean-render.test.ts`.
import fs from 'node:fs';
import { createHash } from 'node:crypto';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { parseChapter, readSlideSources, renderContent, splitSlides, type Slide, type SlideSource } from '../../src/build/slides';
import { renderSlides } from '../../src/build/i18n';

const sha = (s: string): string => createHash('sha256').update(s).digest('hex').slice(0, 16);
const FIXTURE = fileURLToPath(new URL('./fixtures/korean-slides.json', import.meta.url));
const sources = readSlideSources(fileURLToPath(new URL('../../slides', import.meta.url)));

/** Each slide of the deck with the hash of its Markdown and of everything it renders to. */
function hashes(render: (src: SlideSource) => Slide[]): Record<string, { source: string; html: string }> {
  const out: Record<string, { source: string; html: string }> = {};
  for (const src of sources) {
    const parts = splitSlides(src.text);
    render(src).forEach((s, i) => {
      const { file: _f, line: _l, ...rendered } = s;
      out[s.id] = {
        source: sha(`${s.chapter}\n${parts[i].map((l) => l.text).join('\n')}`),
        html: sha(JSON.stringify({ ...rendered, content: renderContent(s) })),
      };
    });
  }
  return out;
}

/** The Korean deck as the build renders it, and as the English path renders it when it is given no English (what extraction does). */
const PATHS: [string, (src: SlideSource) => Slide[]][] = [
  ['the build', (src) => parseChapter(src)],
  ["renderSlides('ko')", (src) => renderSlides([src], 'ko')],
  ['the translation path with no English', (src) => parseChapter(src, { lang: 'ko', translate: () => undefined })],
];

describe('the Korean rendering', () => {
  it.each(PATHS)(
    'is byte-identical to the build before the English path, for every slide whose Markdown is unchanged: %s',
    (_name, render) => {
      const now = hashes(render);
      if (process.env.KOREAN_SNAPSHOT === 'write' && render === PATHS[0][1]) fs.writeFileSync(FIXTURE, `${JSON.stringify(now, null, 2)}\n`);
      const before = JSON.parse(fs.readFileSync(FIXTURE, 'utf8')) as typeof now;
      const compared = Object.keys(now).filter((id) => before[id]?.source === now[id].source);
      expect(compared.length).toBeGreaterThan(0);
      for (const id of compared) expect({ id, html: now[id].html }).toEqual({ id, html: before[id].html });
    },
  );
});
