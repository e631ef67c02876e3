// The build's content index (src/build/content.ts): which chunk holds which slides' content.
declare module 'virtual:orientation-content' {
  /** Slides [from, to) (0-based) and the import of the chunk whose default export is their content HTML. */
  export const parts: readonly { from: number; to: number; load(): Promise<{ default: readonly string[] }> }[];
}
