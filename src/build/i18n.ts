// The English deck (issue 28; format: slides/README.md, "English"). The Korean slides stay the
// source; each chapter's English is a gettext catalog beside it, slides/en/NN-name.po. Pure
// functions: the translation units of a chapter (found by the slides' own render path, so every
// text is cut exactly where markdown-it sees a block), the check that names each text lacking its
// English, and the deck rendered in either language.
import { SourceError } from './errors.ts';
import type { Lang } from './markdown.ts';
import { formulasOf, scanMath } from './slide-math.ts';
import { hasHangul, withoutKo } from './i18n-text.ts';
import { catalogFile, entryKey, type Catalog, type CatalogEntry } from './po.ts';
import { parseChapter, parseDeck, type Slide, type SlideSource, type TranslationUnit } from './slides.ts';
import type { LintFinding } from './lint.ts';

/** Every translatable text of a chapter, in slide order: its chapter name, titles, body text, notes, captions, SVG text. */
export function translationUnits(src: SlideSource): TranslationUnit[] {
  const units: TranslationUnit[] = [];
  parseChapter(src, {
    lang: 'ko',
    translate: (u) => {
      units.push(u);
      return undefined;
    },
  });
  return units;
}

/** A text shortened for a message. */
const quote = (s: string, max = 40): string => {
  const one = s.replace(/\s+/g, ' ');
  return `"${one.length > max ? `${one.slice(0, max)}…` : one}"`;
};

/** The entries of the catalogs by unit key, the obsolete left out. */
function activeEntries(catalogs: readonly Catalog[]): Map<string, { entry: CatalogEntry; catalog: Catalog }> {
  const out = new Map<string, { entry: CatalogEntry; catalog: Catalog }>();
  for (const catalog of catalogs)
    for (const entry of catalog.entries)
      if (!entry.obsolete) out.set(`${catalog.file}\u0000${entryKey(entry.ctxt, entry.msgid)}`, { entry, catalog });
  return out;
}

/** What is wrong with one English (an entry with a msgstr): formulas not the Korean's, Hangul outside a `{ko:…}` mark. */
function englishFindings(catalog: Catalog, e: CatalogEntry): LintFinding[] {
  const at = (message: string): LintFinding => ({ file: catalog.file, line: e.strLine, message });
  let ko: string[];
  let en: string[];
  let prose: string;
  try {
    ko = formulasOf(e.msgid, catalog.file, e.line);
    const pieces = scanMath(e.msgstr, catalog.file, e.strLine);
    en = pieces.flatMap((p) => (typeof p === 'string' ? [] : [p.source]));
    prose = pieces.filter((p) => typeof p === 'string').join(' ');
  } catch (err) {
    if (err instanceof SourceError) return [at(err.detail)];
    throw err;
  }
  const out: LintFinding[] = [];
  const missing = without(ko, en);
  const extra = without(en, ko);
  if (missing.length || extra.length) {
    const said = [missing.length ? `missing ${missing.join(' ')}` : '', extra.length ? `not in the Korean ${extra.join(' ')}` : ''];
    out.push(at(`the English of ${quote(e.msgid)} must have the Korean's formulas: ${said.filter(Boolean).join('; ')}`));
  }
  if (hasHangul(withoutKo(prose)))
    out.push(at(`Hangul in the English of ${quote(e.msgid)}: translate it, or mark a Korean term kept on purpose as {ko:…}`));
  return out;
}

/** The items of `a` not matched one for one in `b`. */
function without(a: readonly string[], b: readonly string[]): string[] {
  const left = [...b];
  return a.filter((x) => {
    const i = left.indexOf(x);
    if (i < 0) return true;
    left.splice(i, 1);
    return false;
  });
}

/**
 * Every place the English is missing or wrong, with its file and line: a unit with no entry, an
 * empty or fuzzy msgstr (at the Korean's line); an entry whose Korean is gone, an English whose
 * formulas differ from the Korean's or that holds Hangul outside a `{ko:…}` mark (at the PO's line).
 * `units` are the deck's, `catalogs` slides/en/*.po.
 */
export function checkTranslations(units: readonly TranslationUnit[], catalogs: readonly Catalog[]): LintFinding[] {
  const entries = activeEntries(catalogs);
  const files = new Set(catalogs.map((c) => c.file));
  const used = new Set<CatalogEntry>();
  const out: LintFinding[] = [];
  const noCatalog = new Set<string>();
  for (const u of units) {
    const po = catalogFile(u.file);
    if (!files.has(po)) {
      if (!noCatalog.has(po)) out.push({ file: u.file, line: 1, message: `no English catalog ${po} — run npm run i18n:extract` });
      noCatalog.add(po);
      continue;
    }
    const found = entries.get(`${po}\u0000${entryKey(u.ctxt, u.msgid)}`);
    if (found) used.add(found.entry);
    const e = found?.entry;
    if (!e || !e.msgstr)
      out.push({ file: u.file, line: u.line, message: `no English for ${quote(u.msgid)} — add it to ${po}${e ? `:${e.line}` : ''}` });
    else if (e.fuzzy)
      out.push({
        file: u.file,
        line: u.line,
        message: `the English of ${quote(u.msgid)} is fuzzy (written for an older Korean) — check it and remove "#, fuzzy" in ${po}:${e.line}`,
      });
  }
  for (const { entry, catalog } of entries.values()) {
    if (!used.has(entry))
      out.push({
        file: catalog.file,
        line: entry.line,
        message: `no Korean text ${quote(entry.msgid)} any more — run npm run i18n:extract`,
      });
    else if (entry.msgstr && !entry.fuzzy) out.push(...englishFindings(catalog, entry));
  }
  return out;
}

/** The English of a unit from the catalogs: its msgstr, unless empty or fuzzy (then the Korean stays). */
export function translator(catalogs: readonly Catalog[]): (u: TranslationUnit) => string | undefined {
  const entries = activeEntries(catalogs);
  return (u) => {
    const e = entries.get(`${catalogFile(u.file)}\u0000${entryKey(u.ctxt, u.msgid)}`)?.entry;
    return e && e.msgstr && !e.fuzzy ? e.msgstr : undefined;
  };
}

/**
 * The deck in `lang`: for 'en', the same render path with each unit's text replaced by its English
 * before markdown-it renders it inline (formulas, code, directives and scenes as in the Korean);
 * a text without English stays Korean (the check names it). For 'ko', the Korean deck as it is.
 */
export function renderSlides(sources: readonly SlideSource[], lang: Lang, catalogs: readonly Catalog[] = []): Slide[] {
  return lang === 'ko' ? parseDeck(sources) : parseDeck(sources, { lang, translate: translator(catalogs) });
}
