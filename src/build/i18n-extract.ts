// `npm run i18n:extract`: (re)writes slides/en/NN-name.po from the Korean slides, keeping every
// English whose Korean is unchanged (format and workflow: slides/README.md, "English"). Run by
// i18n-extract-cli.mjs through Vite's module runner, as Node 20 runs no TypeScript itself.
import fs from 'node:fs';
import path from 'node:path';
import { translationUnits } from './i18n.ts';
import { catalogFile, readCatalog, writeCatalog } from './po.ts';
import { readSlideSources } from './slides.ts';

/** What one catalog holds after extraction. */
export interface CatalogSummary {
  readonly file: string;
  readonly entries: number;
  readonly translated: number;
  readonly fuzzy: number;
  readonly untranslated: number;
  readonly obsolete: number;
  readonly changed: boolean;
}

/** Writes the catalog of every chapter under `root`/slides; returns what each holds. */
export function extractCatalogs(root: string): CatalogSummary[] {
  return readSlideSources(path.join(root, 'slides')).map((src) => {
    const file = catalogFile(src.file);
    const abs = path.join(root, file);
    const before = fs.existsSync(abs) ? fs.readFileSync(abs, 'utf8') : null;
    const text = writeCatalog(src.file, translationUnits(src), before === null ? null : readCatalog(file, before));
    if (text !== before) {
      fs.mkdirSync(path.dirname(abs), { recursive: true });
      fs.writeFileSync(abs, text);
    }
    const entries = readCatalog(file, text).entries;
    const active = entries.filter((e) => !e.obsolete);
    return {
      file,
      entries: active.length,
      translated: active.filter((e) => e.msgstr && !e.fuzzy).length,
      fuzzy: active.filter((e) => e.fuzzy).length,
      untranslated: active.filter((e) => !e.msgstr).length,
      obsolete: entries.length - active.length,
      changed: text !== before,
    };
  });
}

/** The command: extracts, then prints one line per catalog and the catalogs left with no chapter. */
export function main(root = process.cwd()): void {
  const summaries = extractCatalogs(root);
  for (const s of summaries)
    console.log(
      `${s.changed ? 'wrote' : 'same '} ${s.file}: ${s.entries} texts, ${s.translated} translated, ${s.fuzzy} fuzzy, ${s.untranslated} to translate${s.obsolete ? `, ${s.obsolete} obsolete` : ''}`,
    );
  const dir = path.join(root, 'slides', 'en');
  const known = new Set(summaries.map((s) => path.basename(s.file)));
  for (const f of fs.existsSync(dir) ? fs.readdirSync(dir) : [])
    if (f.endsWith('.po') && !known.has(f))
      console.log(`slides/en/${f}: its chapter is gone — delete it, or move its English to the new chapter's file`);
}
