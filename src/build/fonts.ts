// The deck's own text fonts, cut at build time from the full Noto Sans KR (one TTF per weight,
// from @expo-google-fonts/noto-sans-kr, a build dependency) by harfbuzz's subsetter (subset-font):
// per weight, one small file with exactly the characters of the first screen (slides 1–4, their
// chapter, the page's own text and the footer's counter: preloaded) and one with every other
// character of the deck's text (fetched when a slide needs it). hb-subset keeps every glyph, its
// advance and the layout tables horizontal text uses (kerning, so Latin needs no separate font),
// and each face is declared with a unicode-range of exactly the code points its file holds. The
// English deck draws from a third cut per weight, the font's Latin (LATIN_RANGES), under its own
// family name, so an English window downloads no Hangul and lays out in the same face as Korean.
import fs from 'node:fs';
import { createRequire } from 'node:module';
import type { Plugin } from 'vite';
import subsetFont from 'subset-font';
import { Blob, Face } from 'harfbuzzjs';
import type { DeckSource } from './deck.ts';

/** The full fonts the subsets are cut from, by weight. */
const FULL_FONTS = {
  400: '@expo-google-fonts/noto-sans-kr/400Regular/NotoSansKR_400Regular.ttf',
  700: '@expo-google-fonts/noto-sans-kr/700Bold/NotoSansKR_700Bold.ttf',
} as const;

export type Weight = keyof typeof FULL_FONTS;

/** The full font of `weight` (TTF bytes). */
export function fullFont(weight: Weight): Buffer {
  return fs.readFileSync(createRequire(import.meta.url).resolve(FULL_FONTS[weight]));
}

/** Slides a phone's reading layout lays out at load (412×823: slides 1–4; a desktop shows slide 1 and lays out the next three). */
const FIRST_SCREEN_SLIDES = 4;

/** Text the deck's script writes on the first screen: the footer's counter ("12 / 112"). */
const FIRST_SCREEN_CHROME = '0123456789 /';

/**
 * The text the first screen lays out in `html` (the built page), split into headings (bold) and
 * the rest: its slides (not their speaker notes), their chapter's name (the footer shows it), the
 * page's own text outside the slides (the skip link) and the footer's counter.
 */
export function firstScreenText(html: string): { bold: string; regular: string } {
  const sections = [...html.matchAll(/<section\b([^>]*)data-slide="(\d+)"([^>]*)>([\s\S]*?)<\/section>/g)];
  const shown = sections.filter((m) => Number(m[2]) <= FIRST_SCREEN_SLIDES);
  const chapters = shown.map((m) => /data-chapter="([^"]*)"/.exec(m[1] + m[3])?.[1] ?? '');
  const visible = shown.map((m) => m[4]).join(' ');
  const body = /<body\b[^>]*>([\s\S]*)<\/body>/.exec(html)?.[1] ?? '';
  const shell = body.replace(/<script\b[\s\S]*?<\/script>|<section\b[\s\S]*?<\/section>/g, ' ');
  const text = slideText(visible); // notes left out
  return { bold: text.bold, regular: `${text.regular} ${slideText(shell).regular} ${chapters.join(' ')} ${FIRST_SCREEN_CHROME}` };
}

/** The text of a slide's HTML (notes left out), split into what is drawn bold (headings, strong) and the rest. */
export function slideText(html: string): { bold: string; regular: string } {
  const visible = html.replace(/<aside class="notes"[\s\S]*?<\/aside>/g, '');
  const text = (h: string) => h.replace(/<[^>]+>/g, ' ').replace(/&[a-z]+;|&#\d+;/g, ' ');
  const headings = visible.match(/<h[1-3]\b[\s\S]*?<\/h[1-3]>|<strong>[\s\S]*?<\/strong>/g) ?? [];
  return { bold: text(headings.join(' ')), regular: text(visible.replace(/<h[1-3]\b[\s\S]*?<\/h[1-3]>/g, ' ')) };
}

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

/**
 * The layout features a subset keeps: those browsers apply to horizontal text (kerning, ligatures,
 * the Korean forms of punctuation and spaces, marks); hb-subset's own default also keeps the
 * vertical forms and their closure, which horizontal slides never draw.
 */
const FEATURES = ['kern', 'liga', 'clig', 'calt', 'ccmp', 'locl', 'mark', 'mkmk', 'rlig', 'rvrn'];

/** The code points a font's character map holds. */
export function fontPoints(font: Uint8Array): Set<number> {
  return new Set(new Face(new Blob(font), 0).collectUnicodes());
}

/**
 * `font` cut down to the characters of `text` that it draws, as woff2, with those code points
 * (sorted: hb-subset keeps exactly the requested ones the font maps); null when it draws none.
 */
export async function subset(font: Buffer, text: string, has = fontPoints(font)): Promise<{ woff2: Uint8Array; points: number[] } | null> {
  const points = [...new Set([...text].map((c) => c.codePointAt(0)!))].filter((p) => has.has(p)).sort((a, b) => a - b);
  if (!points.length) return null;
  const woff2 = await subsetFont(font, String.fromCodePoint(...points), { targetFormat: 'woff2', keepFeatures: FEATURES });
  return { woff2: new Uint8Array(woff2), points };
}

/** The family of the Korean deck's fonts, and of the English deck's Latin cut of the same font. */
export const FAMILY = { ko: 'Noto Sans KR', en: 'Noto Sans KR Latin' } as const;

/** The @font-face rule of one of the deck's fonts. */
export function deckFace(weight: Weight, href: string, points: readonly number[], family: string = FAMILY.ko): string {
  return `@font-face{font-family:"${family}";font-style:normal;font-display:swap;font-weight:${weight};src:url(${href}) format("woff2");unicode-range:${unicodeRange(points)}}`;
}

/**
 * The characters the English deck's Latin font holds (those of them Noto Sans KR draws): Latin,
 * Greek, punctuation, super- and subscripts, arrows, math operators and shapes — a fixed set, as
 * the English also comes from the shell's and the scenes' code, not only from the slides.
 */
export const LATIN_RANGES: readonly (readonly [number, number])[] = [
  [0x20, 0x7e], // ASCII
  [0xa0, 0xff], // Latin-1: accents, ° ± × ÷ ·
  [0x131, 0x131],
  [0x152, 0x153],
  [0x2c6, 0x2dd], // spacing accents: ˆ ˚ ˜
  [0x300, 0x30f], // combining accents (a hat)
  [0x391, 0x3c9], // Greek letters
  [0x3d1, 0x3d5], // ϑ ϕ
  [0x1d2c, 0x1d6a], // modifier letters: ᵀ ᵗ ᵢ
  [0x2010, 0x2044], // dashes, quotes, primes, ※
  [0x2070, 0x209f], // super- and subscripts
  [0x2190, 0x21ff], // arrows
  [0x2200, 0x22ff], // math operators
  [0x2318, 0x2318], // ⌘
  [0x2460, 0x2473], // ① ②
  [0x25a0, 0x25ff], // shapes: ■ ▶ ◀
  [0x26a0, 0x26a0], // ⚠
  [0x2713, 0x2717], // ✓ ✗
  [0x27c2, 0x27c2], // ⟂
];

/** The text of every character in LATIN_RANGES. */
export function latinText(): string {
  let text = '';
  for (const [from, to] of LATIN_RANGES) for (let p = from; p <= to; p++) text += String.fromCodePoint(p);
  return text;
}

/**
 * An inline script for the page's head (after index.html's guard has set `data-lang`): preloads
 * the fonts this window's first slide is drawn with, so its text is laid out once, in its font, not
 * again when the font arrives — and no preload goes unused (Chromium warns of those). In Korean,
 * the first screen's fonts (`first`) and, for a link past the first screen, the deck's fonts its
 * slide's own text uses (`deep`: href → a '0'/'1' per slide); in English only the Latin fonts
 * (`english`), as the English text draws no Korean font.
 */
export function fontPreload(first: readonly string[], english: readonly string[], deep: Readonly<Record<string, string>>): string {
  return `<script>
      // The fonts this window's first slide is drawn with come with the page (src/build/fonts.ts).
      (function (first, english, deep) {
        var n = Number((/^#\\/(\\d+)/.exec(location.hash) || [])[1]);
        var inEnglish = document.documentElement.dataset.lang === 'en';
        var hrefs = (inEnglish ? english : first).slice();
        if (!inEnglish && n > ${FIRST_SCREEN_SLIDES})
          for (var href in deep) if (deep[href][n - 1] === '1') hrefs.push(href);
        hrefs.forEach(function (href) {
          var l = document.createElement('link');
          l.rel = 'preload';
          l.as = 'font';
          l.type = 'font/woff2';
          l.crossOrigin = '';
          l.href = href;
          document.head.appendChild(l);
        });
      })(${JSON.stringify(first)}, ${JSON.stringify(english)}, ${JSON.stringify(deep)});
    </script>`;
}

/**
 * Vite plugin: writes the deck's fonts (two woff2 files per weight) and declares them in every
 * page; the deck preloads its first screen's, and a deep link the ones its slide is drawn with.
 * Runs after the page is written and before the service worker lists the files to precache.
 */
export function deckFontsPlugin(deck: DeckSource): Plugin {
  return {
    name: 'orientation-deck-fonts',
    apply: 'build',
    enforce: 'post',
    async generateBundle(_options, bundle) {
      const page = bundle['index.html'];
      if (!page || page.type !== 'asset') return;
      const html = String(page.source);
      const first = firstScreenText(html);
      const deckText = deck.text();
      const slides = deck.slides().map((s) => slideText(s.html));
      const preloads: string[] = [];
      const deepLinkFonts: Record<string, string> = {};
      const faces: string[] = [];
      const english: string[] = [];
      const write = (name: string, weight: Weight, font: { woff2: Uint8Array; points: number[] }, family: string = FAMILY.ko) => {
        const href = `./${this.getFileName(this.emitFile({ type: 'asset', name: `${name}-${weight}.woff2`, source: font.woff2 }))}`;
        faces.push(deckFace(weight, href, font.points, family));
        return href;
      };
      for (const [weight, firstText] of [
        [400, first.regular],
        [700, first.bold],
      ] as const) {
        const full = fullFont(weight);
        const has = fontPoints(full);
        const latin = await subset(full, latinText(), has);
        if (latin) english.push(write('text-latin', weight, latin, FAMILY.en));
        const firstFont = await subset(full, firstText, has);
        if (firstFont) preloads.push(write('text-first-screen', weight, firstFont));
        const taken = new Set(firstFont?.points);
        const rest = await subset(full, [...new Set(deckText)].filter((c) => !taken.has(c.codePointAt(0)!)).join(''), has);
        if (!rest) continue;
        const inRest = new Set(rest.points);
        const uses = (t: { bold: string; regular: string }) =>
          [...(weight === 700 ? t.bold : t.regular)].some((c) => inRest.has(c.codePointAt(0)!));
        deepLinkFonts[write('text-deck', weight, rest)] = slides.map((t) => (uses(t) ? '1' : '0')).join('');
      }
      // Every page (the converter too) draws its text from these fonts; the deck preloads its first screen's.
      const style = `  <style>\n      ${faces.join('\n      ')}\n    </style>\n  </head>`;
      page.source = html.replace('</title>', `</title>\n    ${fontPreload(preloads, english, deepLinkFonts)}`);
      for (const other of Object.values(bundle))
        if (other.type === 'asset' && other.fileName.endsWith('.html')) other.source = String(other.source).replace('</head>', style);
    },
  };
}
