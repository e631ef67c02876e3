// Types for subset-font 2.9 (its @types package describes an older version, without keepFeatures).
declare module 'subset-font' {
  export interface SubsetFontOptions {
    /** The output format; the input's by default. */
    targetFormat?: 'sfnt' | 'truetype' | 'woff' | 'woff2';
    /** The OpenType layout features to keep (four-character tags); every feature when left out. */
    keepFeatures?: string[];
    /** Skip the glyph closure over substitutions (GSUB). */
    noLayoutClosure?: boolean;
  }
  /** `font` (TTF, OTF, WOFF or WOFF2) cut down to the glyphs of `text`, by harfbuzz's hb-subset. */
  export default function subsetFont(font: Uint8Array, text: string, options?: SubsetFontOptions): Promise<Buffer>;
}
