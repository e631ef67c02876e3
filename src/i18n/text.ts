// The shell's strings in both languages, side by side where they are used (one source of truth
// per string): `tr('다음', 'Next')` picks this window's; a table of labels types its fields as
// `Text`, so a missing English is a TypeScript error at its file and line.
import { lang } from './lang';

/** A string in both languages. */
export interface Text {
  readonly ko: string;
  readonly en: string;
}

/** `ko` or `en`, as this window's language is. */
export function tr(ko: string, en: string): string {
  return lang() === 'en' ? en : ko;
}

/** A `Text` in this window's language. */
export function say(t: Text): string {
  return t[lang()];
}
