// The Korean font subsets (src/build/fonts.ts): which @font-face rules the page keeps, and which
// subsets it preloads for the first screen (slides 1–3 on a phone).
import { describe, expect, it } from 'vitest';
import { firstScreenFonts, firstScreenText, keepFontFaces } from '../../src/build/fonts';

describe('font subsets', () => {
  const face = (file: string, weight: number, range: string) =>
    `@font-face{font-family:Noto Sans KR;font-weight:${weight};src:url(./${file})format("woff2");unicode-range:${range}}`;
  const css = [
    face('kr-1-400.woff2', 400, 'U+AC00-AC10'), // 가…
    face('kr-2-400.woff2', 400, 'U+B098'), // 나
    face('kr-1-700.woff2', 700, 'U+AC00-AC10'),
    face('kr-2-700.woff2', 700, 'U+B098'),
    '.x{color:red}',
  ].join('');

  it('keeps only the @font-face rules whose file is kept, and the other CSS', () => {
    const kept = keepFontFaces(css, new Set(['kr-2-400.woff2']));
    expect(kept).toContain('kr-2-400.woff2');
    expect(kept).not.toContain('kr-1-400.woff2');
    expect(kept).not.toContain('kr-2-700.woff2');
    expect(kept).toContain('.x{color:red}');
  });

  it("preloads the regular subsets of the first screen's body text and the bold subsets of its titles", () => {
    const html =
      '<section class="slide" data-slide="1"><div class="slide-body"><h2>가</h2><p>&amp;</p></div><aside class="notes" hidden><p>다</p></aside></section>' +
      '<section data-slide="3"><p>나</p></section><section data-slide="4"><h2>나</h2></section>';
    expect(firstScreenText(html).bold).toContain('가');
    expect(firstScreenText(html).bold).not.toContain('나'); // slide 4 is below the first screen
    expect(firstScreenText(html).regular).not.toContain('다'); // speaker notes are not shown
    expect(firstScreenFonts(css, html)).toEqual(['./assets/kr-1-700.woff2', './assets/kr-2-400.woff2']);
  });
});
