// Types for the part of gettext-parser 10 the build uses (it ships none; @types/gettext-parser describes older versions).
declare module 'gettext-parser' {
  /** An entry's comments, each kind's lines joined with "\n". */
  export interface GetTextComment {
    /** `# …` */
    translator?: string;
    /** `#: …` */
    reference?: string;
    /** `#. …` */
    extracted?: string;
    /** `#, …` */
    flag?: string;
    /** `#| …`, as written (`msgid "…"`). */
    previous?: string;
  }
  export interface GetTextTranslation {
    msgctxt?: string;
    msgid: string;
    msgid_plural?: string;
    msgstr: string[];
    comments?: GetTextComment;
  }
  /** Entries by msgctxt ('' for none), then by msgid; the header is the entry '' of ''. */
  export type GetTextSection = Record<string, Record<string, GetTextTranslation>>;
  export interface GetTextTranslations {
    charset?: string;
    headers?: Record<string, string>;
    translations: GetTextSection;
    /** `#~` entries. */
    obsolete?: GetTextSection;
  }
  export interface PoCompileOptions {
    /** Fold lines at this width; 0: only at "\n". */
    foldLength?: number;
    sort?: boolean | ((a: GetTextTranslation, b: GetTextTranslation) => number);
    eol?: string;
  }
  export const po: {
    parse(input: string | Buffer, options?: { defaultCharset?: string; validation?: boolean }): GetTextTranslations;
    compile(table: GetTextTranslations, options?: PoCompileOptions): Buffer;
  };
}
