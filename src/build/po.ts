// The English catalogs: slides/en/NN-name.po, one gettext PO file per chapter (slides/README.md,
// "English"), read and written with gettext-parser. Reading keeps each entry's line, so the
// translation check can name it; writing merges a chapter's current translation units into the
// catalog they replace, as gettext's msgmerge does: an unchanged Korean keeps its English, a
// changed one keeps its old English marked fuzzy with the old Korean beside it (`#| msgid`).
import { po, type GetTextComment, type GetTextSection, type GetTextTranslation } from 'gettext-parser';
import { SourceError } from './errors.ts';
import type { TranslationUnit } from './slides.ts';

/** One entry of a catalog. */
export interface CatalogEntry {
  readonly ctxt: string;
  readonly msgid: string;
  readonly msgstr: string;
  readonly fuzzy: boolean;
  /** A `#~` entry: its Korean is gone, its English kept in case it comes back. */
  readonly obsolete: boolean;
  /** The lines of its `msgid` and its `msgstr` in the file. */
  readonly line: number;
  readonly strLine: number;
  readonly comments: GetTextComment;
}

export interface Catalog {
  /** Root-relative, e.g. slides/en/04-matrix-2d.po. */
  readonly file: string;
  readonly headers: Readonly<Record<string, string>>;
  readonly entries: readonly CatalogEntry[];
}

/** The catalog of a chapter file: slides/04-matrix-2d.md → slides/en/04-matrix-2d.po. */
export const catalogFile = (chapterFile: string): string => chapterFile.replace(/([^/]+)\.md$/, 'en/$1.po');

/** gettext's key of an entry: its context and its msgid. */
export const entryKey = (ctxt: string, msgid: string): string => `${ctxt}\u0004${msgid}`;

const entriesOf = (section: GetTextSection | undefined): GetTextTranslation[] =>
  Object.values(section ?? {}).flatMap((byId) => Object.values(byId).filter((t) => t.msgid !== ''));

/** Reads a catalog; a syntax error fails with its file and line. */
export function readCatalog(file: string, text: string): Catalog {
  const parse = (src: string, line0: number) => {
    try {
      return po.parse(src);
    } catch (e) {
      const at = (e as { lineNumber?: number }).lineNumber ?? 1;
      throw new SourceError(file, line0 + at - 1, `not a PO file: ${(e as Error).message}`);
    }
  };
  const headers = parse(text, 1).headers ?? {};
  // Entries are separated by blank lines: each block is parsed alone, to know its line.
  const lines = text.replace(/\r\n?/g, '\n').split('\n');
  const entries: CatalogEntry[] = [];
  for (let i = 0; i < lines.length;) {
    if (!lines[i].trim()) {
      i++;
      continue;
    }
    const start = i;
    while (i < lines.length && lines[i].trim()) i++;
    const block = lines.slice(start, i);
    const lineOf = (key: string) =>
      start +
      1 +
      Math.max(
        0,
        block.findIndex((l) => new RegExp(`^(#~\\s*)?${key}\\b`).test(l)),
      );
    const table = parse(block.join('\n'), start + 1);
    const found = [
      ...entriesOf(table.translations).map((t) => [t, false] as const),
      ...entriesOf(table.obsolete).map((t) => [t, true] as const),
    ];
    for (const [t, obsolete] of found) {
      const comments = t.comments ?? {};
      const fuzzy = (comments.flag ?? '').split(/[\s,]+/).includes('fuzzy');
      entries.push({
        ctxt: t.msgctxt ?? '',
        msgid: t.msgid,
        msgstr: t.msgstr[0] ?? '',
        fuzzy,
        obsolete,
        line: lineOf('msgid'),
        strLine: lineOf('msgstr'),
        comments,
      });
    }
  }
  return { file, headers, entries };
}

/** A string as a PO string literal's content. */
const poString = (s: string): string =>
  s.replace(/\\/g, '\\\\').replace(/"/g, '\\"').replace(/\t/g, '\\t').replace(/\r/g, '\\r').replace(/\n/g, '\\n');

/** How alike two texts are, 0 to 1 (Dice's coefficient of their character pairs). */
export function similarity(a: string, b: string): number {
  const pairs = (s: string) => {
    const m = new Map<string, number>();
    for (let i = 0; i < s.length - 1; i++) m.set(s.slice(i, i + 2), (m.get(s.slice(i, i + 2)) ?? 0) + 1);
    return m;
  };
  const pa = pairs(a);
  const pb = pairs(b);
  let common = 0;
  for (const [p, n] of pa) common += Math.min(n, pb.get(p) ?? 0);
  const total = Math.max(0, a.length - 1) + Math.max(0, b.length - 1);
  return total ? (2 * common) / total : a === b ? 1 : 0;
}

/** An old English is kept, fuzzy, for a changed Korean at least this alike (a word or a formula edited). */
export const FUZZY_SIMILARITY = 0.5;

/** One entry to write: the units it stands for and its English, if any. */
interface Draft {
  readonly ctxt: string;
  readonly msgid: string;
  readonly units: TranslationUnit[];
  msgstr: string;
  fuzzy: boolean;
  /** The Korean the English was written for, when it is not msgid (fuzzy). */
  previous?: string;
  translator?: string;
}

/** The old entry whose English a changed Korean takes over: in its slide, the most alike unused one; else the same Korean on another slide. */
function fuzzyMatch(d: Draft, candidates: readonly CatalogEntry[], used: Set<CatalogEntry>): CatalogEntry | undefined {
  let best: CatalogEntry | undefined;
  let score = FUZZY_SIMILARITY;
  for (const e of candidates) {
    if (used.has(e) || !e.msgstr || e.ctxt !== d.ctxt) continue;
    const s = similarity(e.msgid, d.msgid);
    if (s >= score) [best, score] = [e, s];
  }
  return best ?? candidates.find((e) => !used.has(e) && e.msgstr && e.msgid === d.msgid);
}

/** Header lines every catalog has (others a translator's tool added are kept). */
const HEADERS: Readonly<Record<string, string>> = {
  'Project-Id-Version': 'orientation slides',
  Language: 'en',
  'MIME-Version': '1.0',
  'Content-Type': 'text/plain; charset=UTF-8',
  'Content-Transfer-Encoding': '8bit',
};

/**
 * The catalog of `chapterFile` for its current `units` (slide order), merged with `old`: an
 * unchanged Korean keeps its English (and its flags and translator comments); a new one has an
 * empty msgstr; a changed one keeps the English of the most alike old text of its slide, marked
 * `#, fuzzy` with the old Korean as `#| msgid`; an old English no unit takes is kept as `#~`.
 */
export function writeCatalog(chapterFile: string, units: readonly TranslationUnit[], old: Catalog | null): string {
  const drafts = new Map<string, Draft>();
  for (const u of units) {
    const key = entryKey(u.ctxt, u.msgid);
    const d = drafts.get(key) ?? { ctxt: u.ctxt, msgid: u.msgid, units: [], msgstr: '', fuzzy: false };
    d.units.push(u);
    drafts.set(key, d);
  }
  const oldEntries = old?.entries ?? [];
  const byKey = new Map(oldEntries.map((e) => [entryKey(e.ctxt, e.msgid), e]));
  // An old entry whose Korean is still there is that unit's, never another's fuzzy match.
  const used = new Set(oldEntries.filter((e) => drafts.has(entryKey(e.ctxt, e.msgid))));
  for (const [key, d] of drafts) {
    const same = byKey.get(key);
    if (same) {
      Object.assign(d, { msgstr: same.msgstr, fuzzy: same.fuzzy, previous: same.fuzzy ? same.comments.previous : undefined });
      d.translator = same.comments.translator;
      continue;
    }
    const e = fuzzyMatch(d, oldEntries, used);
    if (!e) continue;
    used.add(e);
    // `#|` keeps the Korean the English was written for (the oldest, if it was fuzzy already);
    // a Korean edited back to that text has its English as it was.
    const previous = (e.fuzzy && e.comments.previous) || `msgid "${poString(e.msgid)}"`;
    const fuzzy = previous !== `msgid "${poString(d.msgid)}"`;
    Object.assign(d, { msgstr: e.msgstr, fuzzy, previous: fuzzy ? previous : undefined, translator: e.comments.translator });
  }
  const entry = (d: Draft): GetTextTranslation => ({
    msgctxt: d.ctxt,
    msgid: d.msgid,
    msgstr: [d.msgstr],
    comments: {
      translator: d.translator,
      extracted: [...new Set(d.units.map((u) => u.kind))].join(', '),
      reference: d.units.map((u) => `${u.file}:${u.line}`).join('\n'),
      flag: d.fuzzy ? 'fuzzy' : undefined,
      previous: d.fuzzy ? d.previous : undefined,
    },
  });
  const obsolete = oldEntries.filter((e) => !used.has(e) && e.msgstr);
  const order = new Map<GetTextTranslation, number>();
  const section = (list: GetTextTranslation[]): GetTextSection => {
    const out: GetTextSection = {};
    for (const t of list) {
      order.set(t, order.size);
      (out[t.msgctxt ?? ''] ??= {})[t.msgid] = t;
    }
    return out;
  };
  const header: GetTextTranslation = {
    msgid: '',
    msgstr: [''],
    comments: {
      translator: `English of ${chapterFile}: write each msgstr (slides/README.md, "English").\n"npm run i18n:extract" rewrites this file from the Korean; your msgstr are kept.`,
    },
  };
  const table = {
    charset: 'utf-8',
    headers: { ...old?.headers, ...HEADERS },
    translations: { '': { '': header }, ...section([...drafts.values()].map(entry)) },
    obsolete: section(
      obsolete.map((e) => ({ msgctxt: e.ctxt, msgid: e.msgid, msgstr: [e.msgstr], comments: { translator: e.comments.translator } })),
    ),
  };
  return po.compile(table, { foldLength: 0, sort: (a, b) => (order.get(a) ?? 0) - (order.get(b) ?? 0) }).toString('utf8');
}
