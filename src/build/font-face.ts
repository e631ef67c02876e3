// CSS @font-face rules, read once for every plugin that needs them, and their unicode-range
// descriptors (`U+20,U+AC00-AC10`): reading one, and writing one for a set of code points.

/** The code points of `points` (sorted, distinct) as a CSS unicode-range: `U+20,U+41-43`. */
export function unicodeRange(points: readonly number[]): string {
  const parts: string[] = [];
  const hex = (p: number) => p.toString(16).toUpperCase();
  for (let i = 0; i < points.length;) {
    let j = i;
    while (j + 1 < points.length && points[j + 1] === points[j] + 1) j++;
    parts.push(i === j ? `U+${hex(points[i])}` : `U+${hex(points[i])}-${hex(points[j])}`);
    i = j + 1;
  }
  return parts.join(',');
}

/** The spans [first, last] of a CSS unicode-range (`U+AC00-AC10, U+B098, U+4??`: `?` is any hex digit). */
export function parseUnicodeRange(range: string): Array<[number, number]> {
  return range.split(',').map((r) => {
    const [lo, hi] = r.trim().replace(/^U\+/i, '').split('-');
    if (hi === undefined && lo.includes('?')) return [parseInt(lo.replace(/\?/g, '0'), 16), parseInt(lo.replace(/\?/g, 'F'), 16)];
    return [parseInt(lo, 16), parseInt(hi ?? lo, 16)];
  });
}

/** Whether one of `spans` holds `point`. */
export function spansHold(spans: ReadonlyArray<readonly [number, number]>, point: number): boolean {
  return spans.some(([lo, hi]) => point >= lo && point <= hi);
}

/** One @font-face rule of a stylesheet: its woff2 file (base name), family, weight and unicode-range spans (null: not given). */
export interface FontFaceRule {
  file: string | null;
  family: string | null;
  weight: string | null;
  spans: Array<[number, number]> | null;
}

/** The @font-face rules of `css`, in their order. */
export function fontFaceRules(css: string): FontFaceRule[] {
  return (css.match(/@font-face\s*\{[^}]*\}/g) ?? []).map((rule) => {
    const range = /unicode-range:\s*([^;}]+)/.exec(rule)?.[1];
    return {
      file: /url\(["']?([^"')]+\.woff2)["']?\)/.exec(rule)?.[1]?.split('/').pop() ?? null,
      family: /font-family:\s*["']?([^;"'}]+)/.exec(rule)?.[1]?.trim() ?? null,
      weight: /font-weight:\s*([^;}]+)/.exec(rule)?.[1]?.trim() ?? null,
      spans: range ? parseUnicodeRange(range) : null,
    };
  });
}
