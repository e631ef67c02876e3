// The slide lint, run by the build step (src/build/slides.ts) before the slides are rendered, so a
// finding fails the build with `file:line: message`. It keeps what the proofreading pass fixed:
// unique slide titles, one term (사원수), → instead of "->" outside code, and the blocklist of
// spacing and particle mistakes in lint-words.ts. Code (fenced and inline), math and HTML
// comments are not prose and are not checked.
import { BLOCKLIST, type BlockedWord } from './lint-words.ts';

export interface LintSource {
  readonly file: string;
  readonly text: string;
}

export interface LintFinding {
  readonly file: string;
  readonly line: number;
  readonly message: string;
}

const isFence = (s: string): boolean => /^\s*(```|~~~)/.test(s);

/** Blanks out what is not prose on one line: inline code, inline math, HTML comments and tags. */
export function proseOf(line: string): string {
  return line
    .replace(/<!--.*?-->/g, ' ')
    .replace(/`[^`]*`/g, ' ')
    .replace(/\$\$.*?\$\$/g, ' ')
    .replace(/\$[^$]*\$/g, ' ')
    .replace(/<[^>]*>/g, ' ');
}

/** The prose lines of a slide file (1-based line numbers): outside code fences and display math. */
export function proseLines(text: string): { n: number; text: string }[] {
  const out: { n: number; text: string }[] = [];
  let inFence = false;
  let inMath = false;
  text
    .replace(/\r\n?/g, '\n')
    .split('\n')
    .forEach((raw, i) => {
      if (isFence(raw)) {
        inFence = !inFence;
        return;
      }
      if (inFence) return;
      // A display formula on lines of its own: `$$` opens or closes it.
      const dollars = (raw.match(/\$\$/g) ?? []).length;
      if (inMath || (dollars % 2 === 1 && raw.trim().startsWith('$$'))) {
        if (dollars % 2 === 1) inMath = !inMath;
        return;
      }
      out.push({ n: i + 1, text: proseOf(raw) });
    });
  return out;
}

function matches(w: BlockedWord, s: string): boolean {
  return typeof w.wrong === 'string' ? s.includes(w.wrong) : w.wrong.test(s);
}

const shown = (w: BlockedWord): string => (typeof w.wrong === 'string' ? w.wrong : w.wrong.source);

/** Findings on the prose of one file: "->" and the blocklist. */
export function lintProse(src: LintSource, words: readonly BlockedWord[] = BLOCKLIST): LintFinding[] {
  const findings: LintFinding[] = [];
  for (const { n, text } of proseLines(src.text)) {
    if (text.includes('->')) findings.push({ file: src.file, line: n, message: 'write → instead of "->" outside code' });
    for (const w of words) {
      if (matches(w, text)) findings.push({ file: src.file, line: n, message: `"${shown(w)}": write "${w.right}"` });
    }
  }
  return findings;
}

/** The slide titles of one file (`#` or `##` lines outside code), with their lines. */
export function titlesOf(src: LintSource): { n: number; title: string }[] {
  const out: { n: number; title: string }[] = [];
  let inFence = false;
  src.text.split(/\r?\n/).forEach((line, i) => {
    if (isFence(line)) inFence = !inFence;
    const m = inFence ? null : /^#{1,2}\s+(\S.*?)\s*(?:\{#[^}]*\})?\s*$/.exec(line);
    if (m) out.push({ n: i + 1, title: m[1] });
  });
  return out;
}

/** Findings across the deck: a title used twice (the overview and "next slide" must tell slides apart). */
export function lintTitles(sources: readonly LintSource[]): LintFinding[] {
  const first = new Map<string, string>();
  const findings: LintFinding[] = [];
  for (const src of sources) {
    for (const { n, title } of titlesOf(src)) {
      const key = title.replace(/\s+/g, ' ').toLowerCase();
      const seen = first.get(key);
      if (seen) findings.push({ file: src.file, line: n, message: `duplicate slide title "${title}" (first at ${seen})` });
      else first.set(key, `${src.file}:${n}`);
    }
  }
  return findings;
}

/** The slide ids that `@slide` tags name in code (a comment, a test's name; several ids comma-separated), each with its 1-based line. */
export function slideTags(text: string): { n: number; id: string }[] {
  const out: { n: number; id: string }[] = [];
  text.split(/\r?\n/).forEach((line, i) => {
    for (const m of line.matchAll(/@slide\s+([\w-]+(?:\s*,\s*[\w-]+)*)/g))
      for (const id of m[1].split(/\s*,\s*/)) out.push({ n: i + 1, id });
  });
  return out;
}

/** Findings in code: a `@slide` tag naming no slide of the deck (`ids`). */
export function lintSlideTags(files: readonly LintSource[], ids: ReadonlySet<string>): LintFinding[] {
  return files.flatMap((f) =>
    slideTags(f.text)
      .filter((t) => !ids.has(t.id))
      .map((t) => ({ file: f.file, line: t.n, message: `@slide ${t.id}: no slide has this id` })),
  );
}

/** Every finding of the lint over the deck, in file order. */
export function lintDeck(sources: readonly LintSource[], words: readonly BlockedWord[] = BLOCKLIST): LintFinding[] {
  return [...lintTitles(sources), ...sources.flatMap((s) => lintProse(s, words))].sort(
    (a, b) => a.file.localeCompare(b.file) || a.line - b.line,
  );
}

/** `file:line: message`, one per line. */
export const formatFindings = (findings: readonly LintFinding[]): string =>
  findings.map((f) => `${f.file}:${f.line}: ${f.message}`).join('\n');
