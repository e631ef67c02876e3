// The deck as the build sees it: the slides read, linted and parsed once, and the text of every
// page, shared by all the build's plugins (slides, scene links, fonts) instead of each reading
// and parsing on its own. The dev server calls `invalidate()` when a slide file changes.
import fs from 'node:fs';
import { createHash } from 'node:crypto';
import path from 'node:path';
import ts from 'typescript';
import { formatFindings, lintDeck, lintSlideTags, type LintSource } from './lint.ts';
import { EXTRA_SLIDE_ENV, parseDeck, readSlideSources, withExtraSlide, type Slide, type SlideSource } from './slides.ts';
import { checkTranslations, renderSlides, translationUnits } from './i18n.ts';
import { readCatalog, type Catalog } from './po.ts';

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

/** The contents of every string and template literal in TypeScript `code` (its comments and names left out), one a line. */
export function stringLiterals(code: string): string {
  const scanner = ts.createScanner(ts.ScriptTarget.Latest, true, ts.LanguageVariant.Standard, code);
  const out: string[] = [];
  for (let t = scanner.scan(); t !== ts.SyntaxKind.EndOfFileToken; t = scanner.scan()) {
    // A `}` may close a template's substitution: read on as its continuation when it does.
    if (t === ts.SyntaxKind.CloseBraceToken) t = scanner.reScanTemplateToken(false);
    if (
      t === ts.SyntaxKind.StringLiteral ||
      t === ts.SyntaxKind.NoSubstitutionTemplateLiteral ||
      t === ts.SyntaxKind.TemplateHead ||
      t === ts.SyntaxKind.TemplateMiddle ||
      t === ts.SyntaxKind.TemplateTail
    )
      out.push(scanner.getTokenValue());
  }
  return out.join('\n');
}

export class DeckSource {
  private parsed: { sources: SlideSource[]; slides: Slide[] } | null = null;
  private code: LintSource[] | null = null;
  private english: { catalogs: Catalog[]; checked?: boolean; slides?: Slide[] } | null = null;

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
   * Every character the deck can show, to cut its fonts by: the slides' Markdown (text, notes, the
   * TeX of formulas, which may hold \text{한글}), the string literals of its sources (scenes, cards
   * and controls write text too; not their comments or names), the strings of its stylesheets
   * (`content: '…'`) and the pages themselves.
   */
  text(): string {
    const pages = ['index.html', 'converter.html'].map((f) => fs.readFileSync(path.join(this.root, f), 'utf8'));
    const css = filesUnder(this.root, 'src', /\.css$/).map((f) => (f.text.match(/'[^'\n]*'|"[^"\n]*"/g) ?? []).join('\n'));
    return [...this.load().sources.map((s) => s.text), ...this.codeFiles().map((f) => stringLiterals(f.text)), ...css, ...pages].join('\n');
  }

  /**
   * The deck's version: a short hash of everything a build is made from (slides, sources, styles,
   * pages), so any change that could be deployed gives a new one and a rebuild of the same tree the same one.
   */
  version(): string {
    const h = createHash('sha256');
    for (const s of this.load().sources) h.update(s.text);
    for (const f of [...this.codeFiles(), ...filesUnder(this.root, 'src', /\.css$/)]) h.update(f.text);
    for (const page of ['index.html', 'converter.html']) h.update(fs.readFileSync(path.join(this.root, page)));
    return h.digest('hex').slice(0, 12);
  }

  /** The English catalogs, slides/en/*.po (a syntax error throws with its file and line). */
  catalogs(): Catalog[] {
    const dir = path.join(this.root, 'slides', 'en');
    const files = fs.existsSync(dir)
      ? fs
          .readdirSync(dir)
          .filter((f) => f.endsWith('.po'))
          .sort()
      : [];
    this.english ??= { catalogs: files.map((f) => readCatalog(`slides/en/${f}`, fs.readFileSync(path.join(dir, f), 'utf8'))) };
    return this.english.catalogs;
  }

  /**
   * The slides, once every text of the instructor's files has its English (the deploy test's
   * inserted slide is not theirs); a text without it, or an English that is wrong, throws with its file and line.
   */
  checkEnglish(): Slide[] {
    const slides = this.slides();
    if (this.english?.checked) return slides;
    const units = readSlideSources(path.join(this.root, 'slides')).flatMap(translationUnits);
    const found = checkTranslations(units, this.catalogs());
    if (found.length) throw new Error(`English: ${found.length} finding(s)\n${formatFindings(found)}`);
    this.english!.checked = true;
    return slides;
  }

  /** The slides in English, in the order of `slides()`: each text's English, or its Korean where the catalog has none yet. */
  englishSlides(): Slide[] {
    const catalogs = this.catalogs();
    return (this.english!.slides ??= renderSlides(this.load().sources, 'en', catalogs));
  }

  /** Forgets what was read (a slide, catalog or source file changed). */
  invalidate(): void {
    this.parsed = null;
    this.code = null;
    this.english = null;
  }

  private load(): { sources: SlideSource[]; slides: Slide[] } {
    if (this.parsed) return this.parsed;
    // The deploy test's second build inserts a slide (slides.ts, EXTRA_SLIDE_ENV).
    const sources = withExtraSlide(readSlideSources(path.join(this.root, 'slides')), process.env[EXTRA_SLIDE_ENV]);
    const prose = lintDeck(sources);
    if (prose.length) throw new Error(`slide lint: ${prose.length} finding(s)\n${formatFindings(prose)}`);
    const slides = parseDeck(sources);
    const tags = lintSlideTags(this.codeFiles(), new Set(slides.map((s) => s.id)));
    if (tags.length) throw new Error(`slide lint: ${tags.length} finding(s)\n${formatFindings(tags)}`);
    this.parsed = { sources, slides };
    return this.parsed;
  }
}
