// Korean font subsets: @fontsource/noto-sans-kr declares 124 @font-face rules per weight (one
// per unicode-range slice, 48 KB of gzipped CSS for two weights), yet the deck's text touches
// about 40 of them. This plugin keeps only the rules whose range holds a character of the deck
// (its slides and its source strings), so the stylesheet the first paint waits for stays small,
// and lists the subsets the first screen needs, for index.html to preload.
import fs from 'node:fs';
import path from 'node:path';
import type { Plugin } from 'vite';
import { fontFilesFor } from './offline.ts';

const KOREAN_FONT_CSS = /@fontsource\/noto-sans-kr\/\d+\.css$/;

/** The @font-face rules of `css` whose woff2 file is one of `keep` (base names); other CSS stays. */
export function keepFontFaces(css: string, keep: ReadonlySet<string>): string {
  return css.replace(/\/\*[^*]*\*\/\s*@font-face\s*\{[^}]*\}|@font-face\s*\{[^}]*\}/g, (rule) => {
    const file = /url\(["']?([^"')]+\.woff2)["']?\)/.exec(rule)?.[1]?.split('/').pop();
    return file && keep.has(file) ? rule : '';
  });
}

/** Every character the deck can show: the slides' Markdown and the strings in its sources. */
export function deckText(root: string): string {
  const files: string[] = [];
  const walk = (dir: string) => {
    for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
      const p = path.join(dir, e.name);
      if (e.isDirectory()) walk(p);
      else if (/\.(md|ts|html)$/.test(e.name)) files.push(p);
    }
  };
  walk(path.join(root, 'slides'));
  walk(path.join(root, 'src'));
  files.push(path.join(root, 'index.html'));
  return files.map((f) => fs.readFileSync(f, 'utf8')).join('\n');
}

/** Slides the phone's reading layout shows on its first screen (a desktop shows slide 1 of them). */
const FIRST_SCREEN_SLIDES = 3;

/** The visible text of the first screen's slides in `html` (the built page), split into headings (bold) and the rest. */
export function firstScreenText(html: string): { bold: string; regular: string } {
  const sections = [...html.matchAll(/<section\b[^>]*data-slide="(\d+)"[^>]*>([\s\S]*?)<\/section>/g)];
  const shown = sections.filter((m) => Number(m[1]) <= FIRST_SCREEN_SLIDES).map((m) => m[2]);
  const visible = shown.join(' ').replace(/<aside class="notes"[\s\S]*?<\/aside>/g, '');
  const text = (h: string) => h.replace(/<[^>]+>/g, ' ').replace(/&[a-z]+;|&#\d+;/g, ' ');
  const headings = visible.match(/<h[1-3]\b[\s\S]*?<\/h[1-3]>|<strong>[\s\S]*?<\/strong>/g) ?? [];
  return { bold: text(headings.join(' ')), regular: text(visible.replace(/<h[1-3]\b[\s\S]*?<\/h[1-3]>/g, ' ')) };
}

/**
 * The woff2 files (as built, relative to the page) of the Korean subsets that the first screen's
 * text needs, for `<link rel=preload>`: text in a subset that is not preloaded paints late (its
 * glyphs wait for the font), and on a phone that text is the largest paint of the first screen.
 */
export function firstScreenFonts(css: string, html: string, assetDir = 'assets'): string[] {
  const rules = css.match(/@font-face\s*\{[^}]*\}/g) ?? [];
  const korean = rules.filter((r) => /Noto Sans KR/.test(r));
  const ofWeight = (w: string) => korean.filter((r) => new RegExp(`font-weight:\\s*${w}\\b`).test(r)).join('\n');
  const { bold, regular } = firstScreenText(html);
  const files = [...fontFilesFor(ofWeight('400'), regular), ...fontFilesFor(ofWeight('700'), bold)];
  return files.sort().map((f) => `./${assetDir}/${f}`);
}

/**
 * Vite plugin: trims the Korean font's stylesheets to the subsets the deck's text uses, and makes
 * index.html preload the subsets the first screen shows, so its text is laid out once, in its own font.
 */
export function fontSubsetsPlugin(root: string): Plugin {
  let text: string | null = null;
  return {
    name: 'orientation-font-subsets',
    enforce: 'pre',
    transform(code, id) {
      if (!KOREAN_FONT_CSS.test(id.split('?')[0])) return null;
      text ??= deckText(root);
      return { code: keepFontFaces(code, fontFilesFor(code, text)), map: null };
    },
    transformIndexHtml: {
      order: 'post',
      handler(html, ctx) {
        if (!ctx.bundle) return html; // dev server: no built files to name
        const css = Object.values(ctx.bundle)
          .filter((o) => o.type === 'asset' && o.fileName.endsWith('.css'))
          .map((o) => String((o as { source: string | Uint8Array }).source))
          .join('\n');
        const links = firstScreenFonts(css, html).map(
          (href) => `<link rel="preload" as="font" type="font/woff2" crossorigin href="${href}">`,
        );
        return html.replace('</title>', `</title>\n    ${links.join('\n    ')}`);
      },
    },
  };
}
