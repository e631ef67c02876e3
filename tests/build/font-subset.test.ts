// The first screen's font (src/build/font-subset.ts): glyphs taken out of the Korean font's
// slices into one file, and the unicode-range strings that declare it. The fonts are the real
// ones from node_modules; fonteditor-core reads the result back.
import fs from 'node:fs';
import { Font, woff2 } from 'fonteditor-core';
import { beforeAll, describe, expect, it } from 'vitest';
import { mergeSubsets, type FontSlice } from '../../src/build/font-subset';
import { parseUnicodeRange, spansHold, unicodeRange } from '../../src/build/font-face';

const file = (pkg: string, name: string) => new Uint8Array(fs.readFileSync(`node_modules/@fontsource/${pkg}/files/${name}`));
const rangeOf = (css: string, name: string) => new RegExp(`${name}[^}]*unicode-range:\\s*([^;]+);`).exec(css)![1];
const css400 = fs.readFileSync('node_modules/@fontsource/noto-sans-kr/400.css', 'utf8');
const slice = (name: string): FontSlice => {
  const spans = parseUnicodeRange(rangeOf(css400, name));
  return { bytes: file('noto-sans-kr', `${name}.woff2`), covers: (p) => spansHold(spans, p) };
};
/** code point → { advance width, outline } of a woff2 font. */
const glyphs = (bytes: Uint8Array) => {
  const map = new Map<number, { width: number; outline: string }>();
  for (const g of Font.create(Buffer.from(bytes), { type: 'woff2' }).get().glyf)
    for (const u of g.unicode ?? []) map.set(u, { width: g.advanceWidth, outline: JSON.stringify(g.contours) });
  return map;
};
const cp = (s: string) => [...s].map((c) => c.codePointAt(0)!);

beforeAll(async () => {
  await woff2.init();
});

describe('unicode-range', () => {
  it('writes runs of code points as spans, single ones alone', () => {
    expect(unicodeRange([0x20, 0x41, 0x42, 0x43, 0xac00])).toBe('U+20,U+41-43,U+AC00');
    expect(unicodeRange([])).toBe('');
  });

  it('reads spans, single points and ? wildcards (fontsource writes its Latin range as U+??)', () => {
    expect(parseUnicodeRange('U+AC00-AC10, U+b098,U+4??')).toEqual([
      [0xac00, 0xac10],
      [0xb098, 0xb098],
      [0x400, 0x4ff],
    ]);
    const latin = parseUnicodeRange('U+??,U+131');
    expect(spansHold(latin, 0x41) && spansHold(latin, 0xff) && spansHold(latin, 0x131)).toBe(true);
    expect(spansHold(latin, 0x100)).toBe(false);
  });

  it('reads back what it writes', () => {
    const points = [0x20, 0x28, 0x29, 0xac00, 0xac01, 0xd7a3];
    const spans = parseUnicodeRange(unicodeRange(points));
    for (let p = 0x20; p < 0xd7b0; p += 1) expect(spansHold(spans, p)).toBe(points.includes(p));
  });
});

describe('first-screen font', () => {
  const text = '회전 행렬 방법 (2025)';
  const slices = [slice('noto-sans-kr-118-400-normal'), slice('noto-sans-kr-119-400-normal'), slice('noto-sans-kr-latin-400-normal')];

  it('holds exactly the covered code points of the text, with the slices’ own outlines and widths', async () => {
    const font = (await mergeSubsets(slices, cp(text)))!;
    const covered = [...new Set(cp(text))].filter((p) => slices.some((s) => s.covers(p))).sort((a, b) => a - b);
    expect(covered.length).toBeGreaterThan(8);
    expect(font.points).toEqual(covered);
    const merged = glyphs(font.woff2);
    expect([...merged.keys()].sort((a, b) => a - b)).toEqual(covered);
    for (const p of covered) {
      const source = [...slices].reverse().find((s) => s.covers(p))!; // the last rule covering it, as CSS picks
      expect(merged.get(p), String.fromCodePoint(p)).toEqual(glyphs(source.bytes).get(p));
    }
    expect(font.woff2.length).toBeLessThan(8_000); // a few KB, not the slices' 27 KB
  });

  it('takes an overlapping code point from the slice declared last, as a browser does', async () => {
    const mono = file('jetbrains-mono', 'jetbrains-mono-latin-400-normal.woff2');
    const all = () => true;
    const kr = slices[2].bytes;
    /** The glyphs of i and l merged from `first` and then `last`, both covering everything. */
    const merged = async (first: Uint8Array, last: Uint8Array) =>
      glyphs(
        (await mergeSubsets(
          [first, last].map((bytes) => ({ bytes, covers: all })),
          cp('il'),
        ))!.woff2,
      );
    const monoLast = await merged(kr, mono);
    const krLast = await merged(mono, kr);
    expect(monoLast.get(0x69)!.width).toBe(monoLast.get(0x6c)!.width); // monospaced: i and l as wide
    expect(krLast.get(0x69)).toEqual(glyphs(kr).get(0x69));
    expect(monoLast.get(0x69)!.width).toBe(glyphs(mono).get(0x69)!.width);
  });

  it('leaves the code points a kerned slice draws to it, and takes those it has no glyph for from the next', async () => {
    const latin = { ...slice('noto-sans-kr-latin-400-normal'), kerned: true };
    const korean = slice('noto-sans-kr-111-400-normal'); // holds ※ (U+203B), which the Latin slice's range names but lacks
    expect(latin.covers(0x203b) && korean.covers(0x203b) && korean.covers(0x2022)).toBe(true);
    const font = (await mergeSubsets([korean, slices[1], latin], cp('※ 가 a1')))!.points;
    expect(font).toEqual([0x203b, 0xac00]); // not the space, a or 1: the Latin slice draws them, kerned
    expect(glyphs((await mergeSubsets([korean, latin], cp('※')))!.woff2).get(0x203b)).toEqual(glyphs(korean.bytes).get(0x203b));
  });

  it('is null when no slice covers the text', async () => {
    expect(await mergeSubsets(slices, cp('\u{1F600}'))).toBeNull();
    expect(await mergeSubsets([], cp(text))).toBeNull();
  });
});
