// The Korean font subsets (src/build/fonts.ts): which @font-face rules the page keeps, and which
// text the first screen's own font is made of (slides 1–4 on a phone).
import { describe, expect, it } from 'vitest';
import vm from 'node:vm';
import { deckFace, deepLinkPreload, firstScreenText, keepFontFaces, koreanFaces, slideText } from '../../src/build/fonts';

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

  it("takes the first screen's text: slides 1–4 without their notes, their chapter, the page's own text", () => {
    const html =
      '<body><a class="skip-link">본문</a><main><section class="slide" data-slide="1" data-chapter="소개"><div class="slide-body"><h2>가</h2><p>&amp;</p></div><aside class="notes" hidden><p>다</p></aside></section>' +
      '<section data-slide="4"><p>나</p></section><section data-slide="5"><h2>라</h2><p>마</p></section></main><script>var 바 = 1;</script></body>';
    const { bold, regular } = firstScreenText(html);
    expect(bold).toContain('가');
    expect(regular).not.toContain('가'); // a heading is bold only
    expect(regular).toContain('나');
    expect(regular).toContain('소개'); // the footer shows the chapter
    expect(regular).toContain('본문'); // the skip link
    expect(bold + regular).not.toContain('다'); // speaker notes are not shown
    expect(bold + regular).not.toMatch(/[라마]/); // slide 5 is below the first screen
    expect(bold + regular).not.toContain('바'); // scripts are not text
  });

  it('lists the Korean faces of one weight in their order, and declares the first-screen face after them', () => {
    expect(koreanFaces(css, 700)).toEqual([
      { file: 'kr-1-700.woff2', spans: [[0xac00, 0xac10]] },
      { file: 'kr-2-700.woff2', spans: [[0xb098, 0xb098]] },
    ]);
    expect(deckFace(400, './assets/f.woff2', [0xac00, 0xac01, 0xb098])).toBe(
      '@font-face{font-family:"Noto Sans KR";font-style:normal;font-display:swap;font-weight:400;src:url(./assets/f.woff2) format("woff2");unicode-range:U+AC00-AC01,U+B098}',
    );
  });

  it('splits a slide into bold (headings, strong) and regular text, leaving its notes out', () => {
    expect(slideText('<h2>제목</h2><p>본문 <strong>굵게</strong></p><aside class="notes" hidden>메모</aside>')).toEqual({
      bold: ' 제목   굵게 ',
      regular: '  본문  굵게  ',
    });
  });

  it("a deep link preloads the deck's fonts its own slide is drawn with, and a link into the first screen none", () => {
    const preloaded = (hash: string) => {
      const appended: { rel: string; href: string; as: string; crossOrigin: string | null }[] = [];
      const document = {
        createElement: () => ({ crossOrigin: null }),
        head: { appendChild: (l: (typeof appended)[0]) => appended.push(l) },
      };
      const script = /<script>([\s\S]*)<\/script>/.exec(deepLinkPreload({ './a.woff2': '0000110', './b.woff2': '0000010' }))![1];
      vm.runInNewContext(script, { document, location: { hash } });
      return appended.map((l) => [l.rel, l.as, l.crossOrigin, l.href].join(' '));
    };
    expect(preloaded('#/5')).toEqual(['preload font  ./a.woff2']);
    expect(preloaded('#/6?x=1')).toEqual(['preload font  ./a.woff2', 'preload font  ./b.woff2']);
    expect(preloaded('#/7')).toEqual([]); // its slide needs neither
    expect(preloaded('#/2')).toEqual([]); // the first screen's own font is preloaded already
    expect(preloaded('')).toEqual([]);
    expect(preloaded('#/9999')).toEqual([]);
  });
});
