// Korean font subsets: @fontsource/noto-sans-kr declares 124 @font-face rules per weight (one
// per unicode-range slice, 48 KB of gzipped CSS for two weights), yet the deck's text touches
// about 40 of them. This plugin keeps only the rules whose range holds a character of the deck
// (its slides and its source strings), so the stylesheet the first paint waits for stays small;
// a second plugin writes the deck's own Korean fonts from the slices' glyphs (first screen, rest).
import type { Plugin } from 'vite';
import { fontFilesFor } from './offline.ts';
import type { DeckSource } from './deck.ts';
import { mergeSubsets, type FontSlice } from './font-subset.ts';
import { fontFaceRules, spansHold, unicodeRange } from './font-face.ts';

const KOREAN_FONT_CSS = /@fontsource\/noto-sans-kr\/\d+\.css$/;

/** The @font-face rules of `css` whose woff2 file is one of `keep` (base names); other CSS stays. */
export function keepFontFaces(css: string, keep: ReadonlySet<string>): string {
  return css.replace(/\/\*[^*]*\*\/\s*@font-face\s*\{[^}]*\}|@font-face\s*\{[^}]*\}/g, (rule) => {
    const file = /url\(["']?([^"')]+\.woff2)["']?\)/.exec(rule)?.[1]?.split('/').pop();
    return file && keep.has(file) ? rule : '';
  });
}

/** Slides a phone's reading layout lays out at load (412×823: slides 1–4; a desktop shows slide 1 and lays out the next three). */
const FIRST_SCREEN_SLIDES = 4;

/**
 * The text the first screen lays out in `html` (the built page), split into headings (bold) and
 * the rest: its slides (not their speaker notes), their chapter's name (the footer shows it) and
 * the page's own text outside the slides (the skip link).
 */
export function firstScreenText(html: string): { bold: string; regular: string } {
  const sections = [...html.matchAll(/<section\b([^>]*)data-slide="(\d+)"([^>]*)>([\s\S]*?)<\/section>/g)];
  const shown = sections.filter((m) => Number(m[2]) <= FIRST_SCREEN_SLIDES);
  const chapters = shown.map((m) => /data-chapter="([^"]*)"/.exec(m[1] + m[3])?.[1] ?? '');
  const visible = shown
    .map((m) => m[4])
    .join(' ')
    .replace(/<aside class="notes"[\s\S]*?<\/aside>/g, '');
  const body = /<body\b[^>]*>([\s\S]*)<\/body>/.exec(html)?.[1] ?? '';
  const shell = body.replace(/<script\b[\s\S]*?<\/script>|<section\b[\s\S]*?<\/section>/g, ' ');
  const text = slideText(visible);
  return { bold: text.bold, regular: `${text.regular} ${slideText(shell).regular} ${chapters.join(' ')}` };
}

/** The text of a slide's HTML (notes left out), split into what is drawn bold (headings, strong) and the rest. */
export function slideText(html: string): { bold: string; regular: string } {
  const visible = html.replace(/<aside class="notes"[\s\S]*?<\/aside>/g, '');
  const text = (h: string) => h.replace(/<[^>]+>/g, ' ').replace(/&[a-z]+;|&#\d+;/g, ' ');
  const headings = visible.match(/<h[1-3]\b[\s\S]*?<\/h[1-3]>|<strong>[\s\S]*?<\/strong>/g) ?? [];
  return { bold: text(headings.join(' ')), regular: text(visible.replace(/<h[1-3]\b[\s\S]*?<\/h[1-3]>/g, ' ')) };
}

/** The Korean @font-face rules of `css` of one weight, in their order: woff2 file (base name) and unicode-range. */
export function koreanFaces(css: string, weight: number): Array<{ file: string; spans: Array<[number, number]> }> {
  return fontFaceRules(css).flatMap(({ file, family, weight: w, spans }) =>
    file && spans && family === 'Noto Sans KR' && w === String(weight) ? [{ file, spans }] : [],
  );
}

/** The @font-face rule of one of the deck's own fonts: the slices' family and weight, its own file and code points. */
export function deckFace(weight: number, href: string, points: readonly number[]): string {
  return `@font-face{font-family:"Noto Sans KR";font-style:normal;font-display:swap;font-weight:${weight};src:url(${href}) format("woff2");unicode-range:${unicodeRange(points)}}`;
}

/**
 * An inline script for the page's head: a link to a slide past the first screen preloads those of
 * the deck's fonts that this slide's own text is drawn with (`fonts`: href → which slides, a
 * '0'/'1' per slide), so its text is laid out once, in its font, not again when the font arrives
 * after it — and no preload goes unused (Chromium warns of those).
 */
export function deepLinkPreload(fonts: Readonly<Record<string, string>>): string {
  return `<script>
      // A deep link: the deck's Korean fonts its slide needs come with the page (src/build/fonts.ts).
      (function (n, fonts) {
        if (n > ${FIRST_SCREEN_SLIDES})
          for (var href in fonts)
            if (fonts[href][n - 1] === '1') {
              var l = document.createElement('link');
              l.rel = 'preload';
              l.as = 'font';
              l.type = 'font/woff2';
              l.crossOrigin = '';
              l.href = href;
              document.head.appendChild(l);
            }
      })(Number((/^#\\/(\\d+)/.exec(location.hash) || [])[1]), ${JSON.stringify(fonts)});
    </script>`;
}

/**
 * Vite plugin: trims the Korean font's stylesheets to the subsets the deck's text uses (while
 * modules are transformed).
 */
export function fontSubsetsPlugin(deck: DeckSource): Plugin {
  let text: string | null = null;
  return {
    name: 'orientation-font-subsets',
    enforce: 'pre',
    transform(code, id) {
      if (!KOREAN_FONT_CSS.test(id.split('?')[0])) return null;
      text ??= deck.text();
      return { code: keepFontFaces(code, fontFilesFor(code, text)), map: null };
    },
  };
}

/**
 * Vite plugin: writes the deck's own Korean fonts, two woff2 files per weight made of the slices'
 * glyphs (src/build/font-subset.ts): the first screen's (slides 1–4, 8 + 4 KB, preloaded) and the
 * rest of the deck's (every other character its text has, 36 + 40 KB, loaded when a slide needs it),
 * declared in every page after the slices, which stay for any other character. A deep link or a
 * new chapter then waits for one file, not for a dozen slices. Runs after the page is written and
 * before the service worker lists the files to precache.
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
      const css = Object.values(bundle)
        .filter((o) => o.type === 'asset' && o.fileName.endsWith('.css'))
        .map((o) => String((o as { source: string | Uint8Array }).source))
        .join('\n');
      const assetOf = (file: string) => {
        const asset = Object.values(bundle).find((o) => o.type === 'asset' && o.fileName.endsWith(`/${file}`));
        if (!asset || asset.type !== 'asset' || typeof asset.source === 'string')
          throw new Error(`deck fonts: ${file} is not in the build`);
        return { fileName: asset.fileName, bytes: asset.source };
      };
      const points = (text: string) => [...new Set(text)].map((c) => c.codePointAt(0)!);
      const first = firstScreenText(html);
      const deckPoints = points(deck.text());
      const preloads = new Set<string>();
      const deepLinkFonts: Record<string, string> = {};
      const slides = deck.slides().map((s) => slideText(s.html));
      const faces: string[] = [];
      const write = (name: string, weight: number, font: { woff2: Uint8Array; points: number[] }) => {
        const href = `./${this.getFileName(this.emitFile({ type: 'asset', name: `${name}-${weight}.woff2`, source: font.woff2 }))}`;
        faces.push(deckFace(weight, href, font.points));
        return href;
      };
      for (const [weight, firstText] of [
        [400, first.regular],
        [700, first.bold],
      ] as const) {
        const files = koreanFaces(css, weight).map((f) => ({ ...f, ...assetOf(f.file) }));
        const slices: FontSlice[] = files.map((f) => ({
          bytes: f.bytes,
          covers: (p: number) => spansHold(f.spans, p),
          kerned: !/^noto-sans-kr-\d+-/.test(f.file), // latin, latin-ext, cyrillic, vietnamese
        }));
        const firstFont = await mergeSubsets(slices, points(firstText));
        if (firstFont) {
          preloads.add(write('korean-first-screen', weight, firstFont));
          // Its Latin (digits, spaces) stays with the Latin slice: preloaded too, or it would shift when it came.
          for (const k of firstFont.kerned) preloads.add(`./${files[slices.indexOf(k)].fileName}`);
        }
        const taken = new Set(firstFont?.points);
        const rest = await mergeSubsets(
          slices,
          deckPoints.filter((p) => !taken.has(p)),
        );
        if (rest) {
          const has = new Set(rest.points);
          const uses = (t: { bold: string; regular: string }) =>
            [...(weight === 700 ? t.bold : t.regular)].some((c) => has.has(c.codePointAt(0)!));
          deepLinkFonts[write('korean-deck', weight, rest)] = slides.map((t) => (uses(t) ? '1' : '0')).join('');
        }
      }
      const links = [...preloads].map((href) => `<link rel="preload" as="font" type="font/woff2" crossorigin href="${href}">`);
      // Every page (the converter too) draws its Korean from these fonts; the deck preloads its first screen's.
      const style = `  <style>\n      ${faces.join('\n      ')}\n    </style>\n  </head>`;
      page.source = html.replace('</title>', `</title>\n    ${[...links, deepLinkPreload(deepLinkFonts)].join('\n    ')}`);
      for (const other of Object.values(bundle))
        if (other.type === 'asset' && other.fileName.endsWith('.html')) other.source = String(other.source).replace('</head>', style);
    },
  };
}
