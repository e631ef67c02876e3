// The build's content index (src/build/content.ts): which chunk holds which slides' content.
declare module 'virtual:orientation-content' {
  /** Slides [from, to) (0-based) and the import of the chunk whose default export is their content HTML. */
  export const parts: readonly { from: number; to: number; load(): Promise<{ default: readonly string[] }> }[];
}

// The English deck's index (src/build/content.ts, CONTENT_INDEX_EN): loaded by a window in English only.
declare module 'virtual:orientation-content-en' {
  /** Each slide's English [title, chapter], in order. */
  export const slides: readonly (readonly [string, string])[];
  /** Slides [from, to) (0-based) of every slide, the first chapter's too. */
  export const parts: readonly { from: number; to: number; load(): Promise<{ default: readonly string[] }> }[];
}
