// A student's first visit, as issue 14's table measures it: the built deck served with gzip under
// /course/orientation/ (as GitHub Pages serves it). Lighthouse mobile (default simulated
// throttling, median of runs) for #/1 and the scene slide #/35; the elements style and layout
// process at load; the CSS the first paint waits for. Used by bench.mjs.
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { serve } from './server.mjs';
import { lighthouseMedian } from './lighthouse.mjs';

/** The pages of the table: the first slide, a deep link to a scene slide, and the first slide in English (issue 28). */
export const LOAD_PAGES = ['#/1', '#/35', '?lang=en#/1'];

/** Lighthouse's mobile screen (Moto G Power), for the element counts. */
const PHONE = { viewport: { width: 412, height: 823 }, deviceScaleFactor: 1.75, isMobile: true, hasTouch: true };
const DESKTOP = { viewport: { width: 1280, height: 720 } };

const gzBytes = (buf) => zlib.gzipSync(buf, { level: 9 }).length;

/**
 * Elements style and layout must process: every element of the document except those inside a
 * slide that content-visibility skips (off stage, or far from a phone's screen). Content not yet
 * in the page is not in the document at all.
 */
function processedElements() {
  let skipped = 0;
  for (const s of document.querySelectorAll('section[data-slide]')) {
    const cv = getComputedStyle(s).contentVisibility;
    const child = s.firstElementChild;
    if (child && (cv === 'hidden' || (cv === 'auto' && !child.checkVisibility({ contentVisibilityAuto: true }))))
      skipped += s.querySelectorAll('*').length;
  }
  return { total: document.querySelectorAll('*').length, processed: document.querySelectorAll('*').length - skipped };
}

/** Element counts 3 s after load, without any interaction. */
async function elementsAtLoad(browser, url, options) {
  const context = await browser.newContext(options);
  const page = await context.newPage();
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForTimeout(3000);
  const counts = await page.evaluate(processedElements);
  await context.close();
  return counts;
}

/** gzip bytes of the stylesheets index.html makes the first paint wait for (linked in <head>, or inline). */
export function renderBlockingCss(dist) {
  const html = fs.readFileSync(path.join(dist, 'index.html'), 'utf8');
  const head = html.slice(0, html.indexOf('</head>'));
  const files = [...head.matchAll(/<link[^>]+rel="stylesheet"[^>]*href="\.?\/?([^"]+)"/g)].map((m) => m[1]);
  const inline = [...head.matchAll(/<style[^>]*>([\s\S]*?)<\/style>/g)].map((m) => m[1]).join('');
  const bytes = files.reduce((s, f) => s + gzBytes(fs.readFileSync(path.join(dist, f))), 0) + (inline ? gzBytes(inline) : 0);
  return { bytes, files };
}

/** Every figure of the table's load rows, for the build in `dist`. */
export async function loadFigures(browser, dist, runs) {
  const { url, close } = await serve(dist, '/course/orientation/', 0, { gzip: true });
  try {
    const lighthouse = {};
    for (const hash of LOAD_PAGES) lighthouse[hash] = await lighthouseMedian(`${url}${hash}`, runs);
    const elements = {};
    for (const hash of LOAD_PAGES) elements[`phone ${hash}`] = await elementsAtLoad(browser, `${url}${hash}`, PHONE);
    elements['desktop #/1'] = await elementsAtLoad(browser, `${url}#/1`, DESKTOP);
    return { lighthouse, elements, css: renderBlockingCss(dist) };
  } finally {
    await close();
  }
}

const ms = (x) => (Number.isFinite(x) ? `${(x / 1000).toFixed(2)} s` : '—');

/** Issue 14's table with this run's figures; `change` holds the slide-change p95s measured by bench.mjs. */
export function loadTable(f, change) {
  const ok = (c) => (c ? '✓' : '✗');
  const [a, b, en] = LOAD_PAGES.map((h) => f.lighthouse[h]);
  const maxProcessed = Math.max(...Object.values(f.elements).map((e) => e.processed));
  const rows = [
    ['Lighthouse mobile performance, `#/1`', `${a.score} (runs ${a.scores.join(', ')})`, '≥ 95', a.score >= 95],
    ['same, deep link to a scene slide (`#/35`)', `${b.score} (runs ${b.scores.join(', ')})`, '≥ 90', b.score >= 90],
    ['same, in English (`?lang=en#/1`)', `${en.score} (runs ${en.scores.join(', ')})`, '≥ 95', en.score >= 95],
    ['FCP / LCP `#/1`', `${ms(a.fcp)} / ${ms(a.lcp)}`, '≤ 1.8 s / ≤ 2.5 s', a.fcp <= 1800 && a.lcp <= 2500],
    ['FCP / LCP `#/35`', `${ms(b.fcp)} / ${ms(b.lcp)}`, '≤ 1.8 s / ≤ 2.5 s', b.fcp <= 1800 && b.lcp <= 2500],
    ['FCP / LCP `?lang=en#/1`', `${ms(en.fcp)} / ${ms(en.lcp)}`, '≤ 1.8 s / ≤ 2.5 s', en.fcp <= 1800 && en.lcp <= 2500],
    [
      'TBT `#/1` / `#/35` / English',
      `${Math.round(a.tbt)} ms / ${Math.round(b.tbt)} ms / ${Math.round(en.tbt)} ms`,
      '≤ 200 ms',
      a.tbt <= 200 && b.tbt <= 200 && en.tbt <= 200,
    ],
    [
      'CLS `#/1` / `#/35` / English',
      `${a.cls.toFixed(3)} / ${b.cls.toFixed(3)} / ${en.cls.toFixed(3)}`,
      '≤ 0.05',
      a.cls <= 0.05 && b.cls <= 0.05 && en.cls <= 0.05,
    ],
    [
      'elements style and layout process at load (of all in the document)',
      Object.entries(f.elements)
        .map(([k, e]) => `${k}: ${e.processed} (${e.total})`)
        .join('; '),
      '≤ 2,500',
      maxProcessed <= 2500,
    ],
    [
      `CSS before first paint (gzip): ${f.css.files.join(', ')}`,
      `${(f.css.bytes / 1024).toFixed(1)} KB`,
      '≤ 25 KB',
      f.css.bytes <= 25 * 1024,
    ],
    ['key → next slide painted, p95 (desktop, 1280×720)', `${change.paint.toFixed(1)} ms`, '≤ 50 ms', change.paint <= 50],
    [
      "key → next scene's first frame, p95 (after 1 s on the slide before)",
      `${change.scene.toFixed(1)} ms`,
      '≤ 250 ms',
      change.scene <= 250,
    ],
  ];
  return [
    '## A first visit (issue 14): built deck, gzip, `/course/orientation/`',
    '',
    `Lighthouse ${f.lighthouse[LOAD_PAGES[0]].version ?? ''} mobile, simulated throttling, median of ${a.scores.length} runs; element counts 3 s after load without input (Lighthouse's 412×823 phone, and desktop).`,
    '',
    '| measure | this run | goal | met |',
    '| --- | ---: | ---: | :---: |',
    ...rows.map(([m, v, g, c]) => `| ${m} | ${v} | ${g} | ${ok(c)} |`),
  ];
}
