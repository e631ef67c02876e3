// The deck's own text fonts (src/build/fonts.ts): cut from the full Noto Sans KR by hb-subset, they
// hold exactly the characters asked for that the font draws, and shape text exactly as the full
// font does (advances and kerning); which text the first screen's font is made of; the faces and
// the deep-link preload script.
import { describe, expect, it } from 'vitest';
import vm from 'node:vm';
import { Blob, Buffer as HbBuffer, Face, Font, shape } from 'harfbuzzjs';
import { woff2 } from 'fonteditor-core';
import {
  deckFace,
  fontPreload,
  latinText,
  FAMILY,
  firstScreenText,
  fontPoints,
  fullFont,
  slideText,
  subset,
  unicodeRange,
} from '../../src/build/fonts';

/** The glyph advances and offsets (font units) of `text` as harfbuzz shapes it with `font` (an sfnt), in `language`. */
function shaped(font: Uint8Array, text: string, language?: string): number[][] {
  const buffer = new HbBuffer();
  buffer.addText(text);
  buffer.guessSegmentProperties();
  if (language) buffer.setLanguage(language);
  shape(new Font(new Face(new Blob(font), 0)), buffer);
  return buffer.getGlyphPositions().map((p) => [p.xAdvance, p.yAdvance, p.xOffset, p.yOffset]);
}

/** A woff2 file back to the sfnt it compresses. */
async function sfnt(font: Uint8Array): Promise<Uint8Array> {
  await woff2.init();
  return new Uint8Array(woff2.decode(Buffer.from(font)));
}

describe('the deck’s fonts', () => {
  const full = fullFont(400);
  const text = 'AVATAR To 3차원 오리엔테이션(Orientation) 표현 방법 q = (0.707, 0, 0, 0.707)';

  it('a subset holds exactly the asked characters the font draws', async () => {
    const font = (await subset(full, `${text}😀`))!;
    const asked = [...new Set([...text].map((c) => c.codePointAt(0)!))].sort((a, b) => a - b);
    expect(font.points).toEqual(asked); // 😀 is not in Noto Sans KR: left out, not faked
    expect([...fontPoints(await sfnt(font.woff2))].sort((a, b) => a - b)).toEqual(asked);
    expect(font.woff2.length).toBeLessThan(20_000);
    expect(await subset(full, '😀')).toBeNull();
    expect(await subset(full, '')).toBeNull();
  });

  it('shapes text exactly as the full font: every advance and offset, kerning kept (AV, To), the Korean forms too', async () => {
    const font = await sfnt((await subset(full, text))!.woff2);
    expect(shaped(font, text)).toEqual(shaped(full, text));
    // Korean text, shaped with the font's Korean forms of spaces and brackets ('locl'), too.
    expect(shaped(font, text, 'ko')).toEqual(shaped(full, text, 'ko'));
    // The kerning is really there: A before V is narrower than A alone.
    expect(shaped(full, 'AV')[0][0]).toBeLessThan(shaped(full, 'A')[0][0]);
    expect(shaped(font, 'AV')[0][0]).toBe(shaped(full, 'AV')[0][0]);
  });

  it('writes a unicode-range of its code points, runs joined', () => {
    expect(unicodeRange([0x20, 0x41, 0x42, 0x43, 0xac00])).toBe('U+20,U+41-43,U+AC00');
    expect(unicodeRange([])).toBe('');
    expect(deckFace(400, './assets/f.woff2', [0xac00, 0xac01, 0xb098])).toBe(
      '@font-face{font-family:"Noto Sans KR";font-style:normal;font-display:swap;font-weight:400;src:url(./assets/f.woff2) format("woff2");unicode-range:U+AC00-AC01,U+B098}',
    );
  });

  it("takes the first screen's text: slides 1–4 without their notes, their chapter, the page's own text, the footer's counter", () => {
    const html =
      '<body><a class="skip-link">본문</a><main><section class="slide" data-slide="1" data-chapter="소개"><div class="slide-body"><h2>가</h2><p>&amp;</p></div><aside class="notes" hidden><p>다</p></aside></section>' +
      '<section data-slide="4"><p>나</p></section><section data-slide="5"><h2>라</h2><p>마</p></section></main><script>var 바 = 1;</script></body>';
    const { bold, regular } = firstScreenText(html);
    expect(bold).toContain('가');
    expect(regular).not.toContain('가'); // a heading is bold only
    expect(regular).toContain('나');
    expect(regular).toContain('소개'); // the footer shows the chapter
    expect(regular).toContain('본문'); // the skip link
    expect(regular).toContain('0123456789 /'); // the footer's counter, written by the script
    expect(bold + regular).not.toContain('다'); // speaker notes are not shown
    expect(bold + regular).not.toMatch(/[라마]/); // slide 5 is below the first screen
    expect(bold + regular).not.toContain('바'); // scripts are not text
  });

  it('splits a slide into bold (headings, strong) and regular text, leaving its notes out', () => {
    expect(slideText('<h2>제목</h2><p>본문 <strong>굵게</strong></p><aside class="notes" hidden>메모</aside>')).toEqual({
      bold: ' 제목   굵게 ',
      regular: '  본문  굵게  ',
    });
  });

  it("preloads a Korean window's first-screen fonts and its deep link's, an English window's Latin fonts only", () => {
    const preloaded = (hash: string, lang = 'ko') => {
      const appended: { rel: string; href: string; as: string; crossOrigin: string | null }[] = [];
      const script = /<script>([\s\S]*)<\/script>/.exec(
        fontPreload(['./f-400.woff2', './f-700.woff2'], ['./l-400.woff2', './l-700.woff2'], {
          './a.woff2': '0000110',
          './b.woff2': '0000010',
        }),
      )![1];
      vm.runInNewContext(script, { document: fakeDocument(appended, lang), location: { hash } });
      return appended.map((l) => [l.rel, l.as, l.crossOrigin, l.href].join(' ').replace('preload font  ./', ''));
    };
    const first = ['f-400.woff2', 'f-700.woff2'];
    expect(preloaded('#/5')).toEqual([...first, 'a.woff2']);
    expect(preloaded('#/6?x=1')).toEqual([...first, 'a.woff2', 'b.woff2']);
    expect(preloaded('#/7')).toEqual(first); // its slide needs neither
    expect(preloaded('#/2')).toEqual(first); // the first screen's own fonts only
    expect(preloaded('')).toEqual(first);
    expect(preloaded('#/9999')).toEqual(first);
    expect(preloaded('#/6', 'en')).toEqual(['l-400.woff2', 'l-700.woff2']); // the English deck's text uses none of the Korean cuts
    expect(preloaded('', 'en')).toEqual(['l-400.woff2', 'l-700.woff2']);
  });

  it('cuts the Latin font from the same font: ASCII, accents, Greek, arrows and math signs; no Hangul', async () => {
    const latin = (await subset(full, latinText()))!;
    const points = new Set(latin.points);
    for (const c of 'Az09 .,;:!?()[]{}éüß×÷±−–—’“”…°′″θφψωπ→⇒↔≈≠≤≥∞√∑·•✓') expect(points.has(c.codePointAt(0)!), c).toBe(true);
    expect([...points].some((p) => p >= 0xac00 && p <= 0xd7a3)).toBe(false);
    console.log(`[fonts] Latin cut: ${points.size} characters, ${latin.woff2.byteLength} bytes (400)`);
    expect(latin.woff2.byteLength).toBeLessThan(40_000);
    expect(deckFace(700, './l.woff2', [0x41], FAMILY.en)).toContain('font-family:"Noto Sans KR Latin";');
  });
});

/** The little of `document` the head's font scripts use; links they append go to `appended`. */
function fakeDocument(appended: unknown[], lang: string) {
  return {
    documentElement: { dataset: { lang } },
    createElement: () => ({ crossOrigin: null }),
    head: { appendChild: (l: unknown) => appended.push(l) },
  };
}
