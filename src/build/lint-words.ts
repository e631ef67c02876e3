// The slide lint's blocklist (src/build/lint.ts), kept as data in lint-words.tsv: spacing,
// particle and term mistakes fixed in the deck, so the next edit cannot bring them back. A
// proofreader adds a line there; this module only reads it.
import fs from 'node:fs';

export interface BlockedWord {
  /** The mistake, as a literal string or a pattern. */
  readonly wrong: string | RegExp;
  /** What to write instead (shown in the build error). */
  readonly right: string;
}

/** The rules of a blocklist file: `pattern<TAB>right[<TAB>i]` a line, `#` comments and blank lines skipped. */
export function parseBlocklist(text: string): BlockedWord[] {
  return text
    .split('\n')
    .map((line) => line.replace(/\r$/, ''))
    .filter((line) => line.trim() && !line.startsWith('#'))
    .map((line, n) => {
      const [pattern, right, flags = ''] = line.split('\t');
      if (!pattern || !right || !/^i?$/.test(flags))
        throw new Error(`lint-words.tsv, rule ${n + 1}: "${line}" is not pattern<TAB>right[<TAB>i]`);
      return { wrong: new RegExp(pattern, flags), right };
    });
}

/** Every blocked word, for the lint. */
export const BLOCKLIST: readonly BlockedWord[] = parseBlocklist(fs.readFileSync(new URL('./lint-words.tsv', import.meta.url), 'utf8'));
