// The deck as the build sees it: the slides read, linted and parsed once, and the text of every
// page, shared by all the build's plugins (slides, scene links, fonts) instead of each reading
// and parsing on its own. The dev server calls `invalidate()` when a slide file changes.
import fs from 'node:fs';
import path from 'node:path';
import { formatFindings, lintDeck, lintSlideTags, type LintSource } from './lint.ts';
import { parseDeck, readSlideSources, type Slide, type SlideSource } from './slides.ts';

/** Every file under `dir` whose name matches `pattern`, as root-relative paths with their text. */
function filesUnder(root: string, dir: string, pattern: RegExp): LintSource[] {
  const out: LintSource[] = [];
  const walk = (d: string) => {
    for (const e of fs.readdirSync(d, { withFileTypes: true }).sort((a, b) => a.name.localeCompare(b.name))) {
      const p = path.join(d, e.name);
      if (e.isDirectory()) walk(p);
      else if (pattern.test(e.name)) out.push({ file: path.relative(root, p).split(path.sep).join('/'), text: fs.readFileSync(p, 'utf8') });
    }
  };
  walk(path.join(root, dir));
  return out;
}

export class DeckSource {
  private parsed: { sources: SlideSource[]; slides: Slide[] } | null = null;
  private code: LintSource[] | null = null;

  /** `root`: the project folder, holding slides/, src/ and index.html. */
  constructor(readonly root: string) {}

  /** The slides, parsed once their sources and the code's `@slide` tags pass the lint (a finding throws, failing the build). */
  slides(): Slide[] {
    return this.load().slides;
  }

  /** The source files the deck's scripts are built from (src/**∕*.ts). */
  codeFiles(): LintSource[] {
    return (this.code ??= filesUnder(this.root, 'src', /\.ts$/));
  }

  /**
   * Every character the deck can show, to choose fonts by: the slides' Markdown, the strings in
   * its sources (scenes, cards and controls write text too) and the page itself.
   */
  text(): string {
    const page = fs.readFileSync(path.join(this.root, 'index.html'), 'utf8');
    return [...this.load().sources.map((s) => s.text), ...this.codeFiles().map((f) => f.text), page].join('\n');
  }

  /** Forgets what was read (a slide or source file changed). */
  invalidate(): void {
    this.parsed = null;
    this.code = null;
  }

  private load(): { sources: SlideSource[]; slides: Slide[] } {
    if (this.parsed) return this.parsed;
    const sources = readSlideSources(path.join(this.root, 'slides'));
    const prose = lintDeck(sources);
    if (prose.length) throw new Error(`slide lint: ${prose.length} finding(s)\n${formatFindings(prose)}`);
    const slides = parseDeck(sources);
    const tags = lintSlideTags(this.codeFiles(), new Set(slides.map((s) => s.id)));
    if (tags.length) throw new Error(`slide lint: ${tags.length} finding(s)\n${formatFindings(tags)}`);
    this.parsed = { sources, slides };
    return this.parsed;
  }
}
