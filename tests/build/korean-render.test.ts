// The Korean deck is unchanged by the English work (issue 28): every slide's rendering — body, notes,
// title, chapter, steps, its section content — hashes as in fixtures/korean-slides.json, which was
// taken from the build before the translation path existed. A slide whose Markdown changed since is
// not compared (its new HTML is the edit's, not a regression); after an intended change to the
// renderer, write the file again with `KOREAN_SNAPSHOT=write npx vitest run tests/build/korean-render.test.ts`.
import fs from 'node:fs';
import { createHash } from 'node:crypto';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { parseChapter, readSlideSources, renderContent, splitSlides, type Slide } from '../../src/build/slides';

const sha = (s: string): string => createHash('sha256').update(s).digest('hex').slice(0, 16);
const FIXTURE = fileURLToPath(new URL('./fixtures/korean-slides.json', import.meta.url));
const sources = readSlideSources(fileURLToPath(new URL('../../slides', import.meta.url)));

/** Each slide of the deck with the hash of its Markdown and of everything it renders to. */
function hashes(render: (src: (typeof sources)[number]) => Slide[]): Record<string, { source: string; html: string }> {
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

describe('the Korean rendering', () => {
  it('is byte-identical to the build before the English path, for every slide whose Markdown is unchanged', () => {
    const now = hashes(parseChapter);
    if (process.env.KOREAN_SNAPSHOT === 'write') fs.writeFileSync(FIXTURE, `${JSON.stringify(now, null, 1)}\n`);
    const before = JSON.parse(fs.readFileSync(FIXTURE, 'utf8')) as typeof now;
    const compared = Object.keys(now).filter((id) => before[id]?.source === now[id].source);
    expect(compared.length).toBeGreaterThan(0);
    for (const id of compared) expect({ id, html: now[id].html }).toEqual({ id, html: before[id].html });
  });
});
