// One small font file for the first screen's text. The Korean font comes as ~120 woff2 slices per
// weight (one per unicode-range); the first screen's few hundred characters touch 15 of them, and
// a phone on a slow network waits for all of them (~140 KB) before its largest text paints. These
// functions take exactly the glyphs of those characters out of their slices and write them as one
// woff2 file (~12 KB), which the page declares last, under the same family, weight and a
// unicode-range of just those characters, so the browser takes them from it and loads no slice
// for them. The glyphs and their advance widths are the slices' own, and Latin text (kerned by
// layout tables that this merge cannot carry) stays with its slice: the page looks the same,
// pixel for pixel, as if the slices drew it.
import { Font, woff2 } from 'fonteditor-core';

/**
 * A slice of the font: its woff2 bytes and the code points its @font-face rule's unicode-range
 * holds. `kerned`: its glyphs are spaced by layout tables (GPOS kerning: the Latin slices), which a
 * merged font does not carry, so the code points it draws stay with it and out of the merge.
 */
export interface FontSlice {
  bytes: Uint8Array;
  covers: (codePoint: number) => boolean;
  kerned?: boolean;
}

/**
 * One woff2 font holding the glyph of every code point in `points` that some slice draws, taken
 * from the slice a browser would pick: the last one covering it (CSS orders overlapping ranges
 * so) that has a glyph for it. Code points a `kerned` slice draws are left out. Returns the font
 * and the code points it holds (none: `null`), and the kerned slices that draw the rest.
 */
export async function mergeSubsets(
  slices: readonly FontSlice[],
  points: Iterable<number>,
): Promise<{ woff2: Uint8Array; points: number[]; kerned: FontSlice[] } | null> {
  await woff2.init();
  const wanted = [...new Set(points)].sort((a, b) => a - b);
  const taken = new Set<number>();
  const left = new Set<number>(); // drawn by a kerned slice
  const kerned: FontSlice[] = [];
  let merged: ReturnType<typeof Font.create> | null = null;
  for (const slice of [...slices].reverse()) {
    const mine = wanted.filter((p) => !taken.has(p) && !left.has(p) && slice.covers(p));
    if (mine.length === 0) continue;
    const font = Font.create(Buffer.from(slice.bytes), { type: 'woff2', subset: mine, hinting: false });
    const data = font.get();
    if (slice.kerned) {
      const drawn = data.glyf.flatMap((g) => (g.unicode ?? []).filter((u) => mine.includes(u)));
      for (const u of drawn) left.add(u);
      if (drawn.length) kerned.push(slice);
      continue;
    }
    // Keep glyph 0 (.notdef) of the first font only, and each code point once.
    data.glyf = data.glyf.filter((g, i) => (merged === null && i === 0) || g.unicode?.some((u) => mine.includes(u)));
    for (const g of data.glyf) {
      g.unicode = (g.unicode ?? []).filter((u) => mine.includes(u) && !taken.has(u));
      for (const u of g.unicode) taken.add(u);
    }
    if (merged === null) merged = font;
    else merged.merge(font, { scale: 1 });
  }
  if (merged === null || taken.size === 0) return null;
  const out = merged.write({ type: 'woff2', hinting: false, toBuffer: true });
  return { woff2: new Uint8Array(out), points: [...taken].sort((a, b) => a - b), kerned };
}
