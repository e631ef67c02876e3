// Browser benchmark (`npm run bench:browser`): measured in one run, headless Chromium at 1280×720
// on SwiftShader. Prints a table and writes it to bench-results/browser.md. Not a test: budgets
// are printed beside the figures (✓ / ✗), nothing fails.
//
//  1. per scene: frames per second while its first slider is dragged (one move per frame) and while
//     the view is dragged, beside an empty three.js canvas of the same size in the same run (the
//     ceiling on this renderer);
//  2. slide change: key press → next slide painted (and the browser's own Event Timing figure for
//     the same move), and key press → next scene's first frame after
//     1 s on the slide before (its scene pre-warmed meanwhile) and after 150 ms (flipping through);
//  3. load: gzip bytes of the JS and CSS that slide 1 needs, dist size, largest chunks;
//  4. idle: draw calls per second on scene slides without input;
//  5. ink: a scene's frames per second while it plays, alone and with a long stylus stroke drawn
//     over it at the same time (issue 9: scenes keep ≥ 45 fps while ink is drawn).
//  6. a first visit (bench-load.mjs): Lighthouse mobile for #/1 and #/35, elements processed at
//     load, CSS before the first paint — issue 14's table, with the slide-change p95s of 2.
// The deck is served with gzip under /course/orientation/. BENCH_DIST measures another build
// (e.g. an older one, for a before/after) and BENCH_OUT writes its table elsewhere;
// BENCH_LIGHTHOUSE_RUNS sets the Lighthouse runs (3); BENCH_ONLY=id,id measures only section 1
// for those scenes.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import http from 'node:http';
import { serve } from './server.mjs';
import { loadFigures, loadTable } from './bench-load.mjs';
import { CHROMIUM_FLAGS, CHROMIUM_PATH } from './chromium.mjs';

const require = createRequire(import.meta.url);
const { chromium } = require('playwright-core');
const ROOT = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');
const DIST = process.env.BENCH_DIST ? path.resolve(process.env.BENCH_DIST) : path.join(ROOT, 'dist');
const LIGHTHOUSE_RUNS = Number(process.env.BENCH_LIGHTHOUSE_RUNS ?? 3);
const SECONDS = Number(process.env.BENCH_SECONDS ?? 3);
/** BENCH_ONLY=sphere-paths,axis-angle: only these scenes' drag figures (section 1), for quick comparisons. */
const ONLY = process.env.BENCH_ONLY ? process.env.BENCH_ONLY.split(',') : null;
/** Issue 10's scenes, whose budget under their own input is 50 fps. */
const WORKBENCH = ['rotation-converter', 'sphere-paths'];

const pct = (xs, p) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor((p / 100) * s.length))] : NaN;
};
const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
const gz = (file) => zlib.gzipSync(fs.readFileSync(file), { level: 9 }).length;

/** Counts animation frames, and those in which WebGL drew something. */
function frameCounter() {
  const w = window;
  w.__bench = { frames: 0, drawnFrames: 0, draws: 0, keyAt: 0, paintedAt: 0, sceneAt: 0, presented: 0 };
  let drew = false;
  for (const proto of [WebGLRenderingContext.prototype, WebGL2RenderingContext.prototype]) {
    for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'clear']) {
      const f = proto[name];
      if (typeof f !== 'function') continue;
      proto[name] = function (...args) {
        if (name !== 'clear') w.__bench.draws++;
        drew = true;
        return f.apply(this, args);
      };
    }
  }
  const tick = () => {
    w.__bench.frames++;
    if (drew) w.__bench.drawnFrames++;
    drew = false;
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  // Slide-change timing: key press → aria-current moves (then the next paint) → scene's first frame.
  addEventListener(
    'keydown',
    () => {
      w.__bench.keyAt = performance.now();
      w.__bench.paintedAt = 0;
      w.__bench.sceneAt = 0;
      w.__bench.presented = 0;
    },
    true,
  );
  // The browser's own figure (Event Timing, what INP is made of): from the key event's timestamp to
  // the frame that showed its effect on screen, raster included, in 8 ms steps.
  new PerformanceObserver((list) => {
    for (const e of list.getEntries())
      if (e.name === 'keydown' && e.processingStart <= w.__bench.keyAt && w.__bench.keyAt <= e.processingEnd)
        w.__bench.presented = e.duration;
  }).observe({ type: 'event', durationThreshold: 16 }); // entries under 16 ms (the least allowed) are not reported
  new MutationObserver((records) => {
    for (const r of records) {
      const el = r.target;
      if (r.attributeName === 'aria-current' && el.getAttribute('aria-current') === 'page' && w.__bench.keyAt && !w.__bench.paintedAt) {
        requestAnimationFrame(() => setTimeout(() => (w.__bench.paintedAt = performance.now()), 0));
      }
      if (r.attributeName === 'data-ready' && el.closest('section[aria-current="page"]') && w.__bench.keyAt && !w.__bench.sceneAt) {
        requestAnimationFrame(() => setTimeout(() => (w.__bench.sceneAt = performance.now()), 0));
      }
    }
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['aria-current', 'data-ready'] });
}

async function emptyCanvasFps(browser, width, height) {
  // A page with nothing but three.js rendering an empty scene every frame, at the scene's size.
  const threeDir = path.join(ROOT, 'node_modules/three/build');
  const server = http.createServer((req, res) => {
    const file = req.url === '/' ? null : path.join(threeDir, path.basename(req.url));
    if (!file) {
      res.writeHead(200, { 'content-type': 'text/html' })
        .end(`<!doctype html><body style="margin:0"><canvas id="c" style="width:${width}px;height:${height}px"></canvas>
<script type="module">import * as THREE from '/three.module.js';
const r = new THREE.WebGLRenderer({ canvas: document.getElementById('c') }); r.setSize(${width}, ${height}, false);
const s = new THREE.Scene(); s.background = new THREE.Color(0xffffff); const cam = new THREE.PerspectiveCamera();
let frames = 0; const loop = () => { r.render(s, cam); frames++; requestAnimationFrame(loop); }; loop(); window.__frames = () => frames;</script>`);
      return;
    }
    fs.readFile(file, (err, data) =>
      err ? res.writeHead(404).end() : res.writeHead(200, { 'content-type': 'text/javascript' }).end(data),
    );
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.goto(`http://127.0.0.1:${server.address().port}/`);
  await page.waitForFunction(() => typeof window.__frames === 'function');
  await page.waitForTimeout(500);
  const f0 = await page.evaluate(() => window.__frames());
  const t0 = Date.now();
  await page.waitForTimeout(SECONDS * 1000);
  const fps = ((await page.evaluate(() => window.__frames())) - f0) / ((Date.now() - t0) / 1000);
  await page.close();
  server.close();
  return fps;
}

/**
 * Frames per second of the slerp-movers scene while its 3 s play animation runs, alone and while
 * a stylus draws one long stroke across the scene (DevTools pen events, as fast as they go).
 */
async function inkFps(context, page, bench, sceneSlides, waitReady) {
  const target = sceneSlides.find((s) => s.id === 'slerp-movers');
  if (!target) return null;
  await page.evaluate((k) => {
    location.hash = `#/${k}`;
  }, target.slide);
  await page.waitForFunction((k) => document.querySelector('section[aria-current="page"]')?.dataset.slide === String(k), target.slide);
  await waitReady();
  await page.waitForTimeout(800);
  const play = page.locator('section[aria-current="page"] .lil-gui button', { hasText: '재생' }).first();
  const vbox = await page.locator('section[aria-current="page"] .scene-viewport').boundingBox();
  const cdp = await context.newCDPSession(page);
  const pen = (type, x, y) =>
    cdp.send('Input.dispatchMouseEvent', {
      type,
      x,
      y,
      button: 'left',
      buttons: type === 'mouseReleased' ? 0 : 1,
      pointerType: 'pen',
      force: 0.6,
    });
  const span = Math.min(SECONDS, 2.5);
  const measure = async (drawing) => {
    await play.click();
    await page.waitForTimeout(150);
    const b0 = await bench();
    const t0 = Date.now();
    let points = 0;
    if (drawing) {
      await pen('mousePressed', vbox.x + 20, vbox.y + vbox.height / 2);
      // A stylus reports ~120 positions a second whatever the page does: send at that pace
      // without waiting for each to be handled (the page coalesces them per frame, as it does a pen's).
      const sent = [];
      while (Date.now() - t0 < span * 1000) {
        points++;
        const k = points / 60;
        sent.push(
          pen('mouseMoved', vbox.x + vbox.width * (0.5 + 0.45 * Math.sin(k)), vbox.y + vbox.height * (0.5 + 0.4 * Math.sin(2.3 * k))),
        );
        await new Promise((r) => setTimeout(r, 8));
      }
      await Promise.all(sent);
      await pen('mouseReleased', vbox.x + 20, vbox.y + 20);
    } else await page.waitForTimeout(span * 1000);
    const b1 = await bench();
    const secs = (Date.now() - t0) / 1000;
    await page.waitForTimeout(3500 - span * 1000); // let the play finish
    return { fps: (b1.drawnFrames - b0.drawnFrames) / secs, raf: (b1.frames - b0.frames) / secs, points, secs };
  };
  const alone = await measure(false);
  const drawing = await measure(true);
  const strokes = await page.evaluate(() => document.querySelectorAll('section[aria-current="page"] [data-ink] path').length);
  await cdp.detach();
  return { slide: target.slide, alone, drawing, strokes };
}

async function main() {
  if (!fs.existsSync(path.join(DIST, 'index.html'))) throw new Error('dist/ is missing: run npm run build');
  const { url, close } = await serve(DIST, '/course/orientation/', 0, { gzip: true });
  const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_FLAGS });
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  await context.addInitScript(frameCounter);
  const page = await context.newPage();
  const js = [];
  page.on('response', (r) => {
    const u = new URL(r.url());
    if (/\.(js|css)$/.test(u.pathname)) js.push(u.pathname.slice('/course/orientation/'.length));
  });
  // ?nosw: the offline service worker's one-time background precache is left out of these timings.
  await page.goto(`${url}?nosw#/1`, { waitUntil: 'networkidle' });
  const slide1Files = [...new Set(js)];
  const slide1Bytes = slide1Files.reduce((s, f) => s + gz(path.join(DIST, f)), 0);

  const bench = () => page.evaluate(() => ({ ...window.__bench }));
  // Every slide's content (most arrive on approach), so the scenes can be listed: the test build's hook.
  await page.evaluate(() => globalThis.__orientation?.ensureAll?.());
  const sceneSlides = await page.evaluate(() =>
    Array.from(document.querySelectorAll('section[data-slide]'))
      .map((s) => ({ slide: Number(s.dataset.slide), id: s.querySelector('[data-scene]')?.dataset.scene }))
      .filter((s) => s.id),
  );
  const count = await page.evaluate(() => document.querySelectorAll('section[data-slide]').length);
  const waitReady = () =>
    page.waitForFunction(
      () => {
        const h = document.querySelector('section[aria-current="page"] [data-scene]');
        return !h || h.dataset.ready === 'true' || h.dataset.fallback === 'true';
      },
      undefined,
      { timeout: 30_000 },
    );

  // 2. Slide change latency over the whole deck (steps skipped: we time slide changes). `dwell`:
  // how long the slide before is shown first — 150 ms when flipping through, 1 s when it is read
  // (the next slide's scene is pre-warmed meanwhile; a presenter stays longer than that).
  const change = async (n, dwell) => {
    await page.evaluate((k) => {
      location.hash = `#/${k}`;
    }, n); // jump without a key press
    await page.waitForFunction((k) => document.querySelector('section[aria-current="page"]')?.dataset.slide === String(k), n);
    await waitReady();
    await page.waitForTimeout(dwell);
    const target = n + 1;
    const steps = await page.evaluate(() => Number(document.querySelector('section[aria-current="page"]').dataset.steps));
    for (let i = 0; i < steps; i++) await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(
      (k) => document.querySelector('section[aria-current="page"]')?.dataset.slide === String(k) && window.__bench.paintedAt > 0,
      target,
    );
    const hasScene = await page.evaluate(() => !!document.querySelector('section[aria-current="page"] [data-scene]'));
    if (hasScene) {
      await page.waitForFunction(
        () => window.__bench.sceneAt > 0 || document.querySelector('section[aria-current="page"] [data-fallback]'),
        undefined,
        { timeout: 30_000 },
      );
    }
    // Event Timing reports a moment after the frame; none within 500 ms means under 16 ms.
    await page.waitForFunction(() => window.__bench.presented > 0, undefined, { timeout: 500 }).catch(() => undefined);
    const b = await bench();
    return { paint: b.paintedAt - b.keyAt, presented: b.presented || 16, scene: hasScene && b.sceneAt ? b.sceneAt - b.keyAt : null };
  };
  const paint = [];
  const presented = [];
  const sceneFlip = [];
  const sceneRead = [];
  await page.keyboard.press('Home');
  for (let n = 1; n < (ONLY ? 1 : count); n++) {
    const r = await change(n, 150);
    paint.push(r.paint);
    presented.push(r.presented);
    if (r.scene !== null) sceneFlip.push(r.scene);
  }
  for (const { slide } of ONLY ? [] : sceneSlides) {
    if (slide < 2) continue;
    const r = await change(slide - 1, 1000);
    if (r.scene !== null) sceneRead.push(r.scene);
  }

  // 1 + 4. Per scene: idle draw calls, then fps while dragging across the viewport.
  const rows = [];
  const seen = new Set();
  let viewportSize = { width: 620, height: 400 };
  for (const { slide, id } of sceneSlides) {
    if (seen.has(id) || (ONLY && !ONLY.includes(id))) continue;
    seen.add(id);
    await page.evaluate((k) => {
      location.hash = `#/${k}`;
    }, slide);
    await page.waitForFunction((k) => document.querySelector('section[aria-current="page"]')?.dataset.slide === String(k), slide);
    await waitReady();
    await page.waitForTimeout(1000);
    const i0 = await bench();
    await page.waitForTimeout(2000);
    const i1 = await bench();
    const idle = (i1.draws - i0.draws) / 2;
    if (!(await page.locator('section[aria-current="page"] .scene-viewport').count())) {
      rows.push({ id, slide, note: 'no scene drawn (fallback)' });
      continue;
    }
    const vbox = await page.locator('section[aria-current="page"] .scene-viewport').boundingBox();
    viewportSize = { width: Math.round(vbox.width), height: Math.round(vbox.height) };
    // Two inputs, each for SECONDS: the first lil-gui slider dragged back and forth (every scene has
    // one), and a drag across the view (orbits a 3D scene, moves a 2D scene's handle if one is hit).
    // A frame counts only if WebGL drew in it: render on demand draws only when something changed.
    const drag = async (box) => {
      const cx = box.x + box.width / 2;
      const cy = box.y + box.height / 2;
      await page.mouse.move(cx, cy);
      await page.mouse.down();
      const d0 = await bench();
      const t0 = Date.now();
      let k = 0;
      while (Date.now() - t0 < SECONDS * 1000) {
        k++;
        await page.mouse.move(cx + Math.cos(k / 10) * box.width * 0.45, cy + Math.sin(k / 7) * box.height * 0.3);
      }
      const d1 = await bench();
      await page.mouse.up();
      const secs = (Date.now() - t0) / 1000;
      return { fps: (d1.drawnFrames - d0.drawnFrames) / secs, raf: (d1.frames - d0.frames) / secs };
    };
    // A hand on a slider moves it every frame: one mousemove per animation frame (DevTools input
    // cannot keep that pace), sweeping the whole slider once a second, so nearly every frame
    // changes its value (a slider of few steps, like quaternion-compose's, cannot).
    const dragSlider = async (track) => {
      await page.mouse.move(track.x + 2, track.y + track.height / 2);
      await page.mouse.down();
      const r = await page.evaluate(
        ({ box, seconds }) =>
          new Promise((done) => {
            const b0 = { ...window.__bench };
            const t0 = performance.now();
            const step = (now) => {
              const p = ((now - t0) / 1000) % 2;
              const u = p < 1 ? p : 2 - p;
              const clientX = box.x + 2 + u * (box.width - 4);
              window.dispatchEvent(new MouseEvent('mousemove', { clientX, clientY: box.y + box.height / 2, bubbles: true }));
              if (now - t0 < seconds * 1000) requestAnimationFrame(step);
              else {
                const secs = (now - t0) / 1000;
                const b = window.__bench;
                done({ fps: (b.drawnFrames - b0.drawnFrames) / secs, raf: (b.frames - b0.frames) / secs });
              }
            };
            requestAnimationFrame(step);
          }),
        { box: track, seconds: SECONDS },
      );
      await page.mouse.up();
      return r;
    };
    const slider = page.locator('section[aria-current="page"] .lil-gui .lil-slider').first();
    const bySlider = (await slider.count()) ? await dragSlider(await slider.boundingBox()) : { fps: NaN, raf: NaN };
    await page.waitForTimeout(500);
    const byView = await drag(vbox);
    rows.push({
      id,
      slide,
      slider: bySlider.fps,
      view: byView.fps,
      raf: Math.min(...[bySlider.raf, byView.raf].filter(Number.isFinite)),
      idle,
    });
  }
  const ink = ONLY ? null : await inkFps(context, page, bench, sceneSlides, waitReady);
  const ceiling = await emptyCanvasFps(browser, viewportSize.width, viewportSize.height);

  // 3. Sizes.
  const files = [];
  const walk = (dir) =>
    fs
      .readdirSync(dir, { withFileTypes: true })
      .forEach((e) => (e.isDirectory() ? walk(path.join(dir, e.name)) : files.push(path.join(dir, e.name))));
  walk(DIST);
  const total = files.reduce((s, f) => s + fs.statSync(f).size, 0);
  const chunks = files
    .filter((f) => /\.(js|css)$/.test(f))
    .map((f) => ({ f: path.relative(DIST, f), raw: fs.statSync(f).size, gz: gz(f) }))
    .sort((a, b) => b.gz - a.gz);
  const htmlGz = gz(path.join(DIST, 'index.html'));
  await close();
  const load = ONLY ? null : await loadFigures(browser, DIST, LIGHTHOUSE_RUNS);
  await browser.close();

  const ok = (cond) => (cond ? '✓' : '✗');
  const lines = [];
  lines.push(
    `# Browser benchmark — ${new Date().toISOString()}`,
    '',
    `Headless Chromium (SwiftShader), 1280×720, ${SECONDS} s per measurement, one run; build: ${path.relative(ROOT, DIST) || DIST}; load average ${os
      .loadavg()
      .map((x) => x.toFixed(1))
      .join(' ')} (2 cores, shared).`,
    '',
  );
  lines.push(
    '## Scenes: frames per second while dragging (budget ≥ 30; ≥ 50 for the workbench scenes) and idle draw calls (budget 0)',
    '',
    'Slider drag: one mousemove per frame, the whole slider swept once a second. View drag: DevTools mouse moves across the view (orbits a 3D scene).',
    '',
  );
  lines.push(
    `| scene | slide | fps, slider drag | fps, view drag | rAF/s | idle draws/s | budget |`,
    '| --- | ---: | ---: | ---: | ---: | ---: | :---: |',
  );
  lines.push(
    `| empty three.js canvas ${viewportSize.width}×${viewportSize.height} (ceiling) | — | ${ceiling.toFixed(1)} | — | — | — | — |`,
  );
  for (const r of rows) {
    // The budget holds for the input that changes the figure continuously (the faster of the two);
    // issue 10's scenes must keep 50 under their own input (the converter has no slider).
    const best = Math.max(r.slider || 0, r.view || 0);
    const min = r.id === 'sphere-paths' ? r.slider : r.id === 'rotation-converter' ? r.view : best;
    const budget = WORKBENCH.includes(r.id) ? 50 : 30;
    const fps = (x) => (Number.isNaN(x) ? '— (no slider)' : x.toFixed(1));
    lines.push(
      r.note
        ? `| ${r.id} | ${r.slide} | ${r.note} | — | — | — | ✗ |`
        : `| ${r.id} | ${r.slide} | ${fps(r.slider)} | ${fps(r.view)} | ${r.raf.toFixed(1)} | ${r.idle.toFixed(1)} | ${ok(min >= budget && r.idle === 0)} |`,
    );
  }
  if (ONLY) return write(lines);
  lines.push('', '## Ink: a scene playing while a long stylus stroke is drawn over it (budget ≥ 45 fps)', '');
  if (!ink) lines.push('slerp-movers is on no slide: not measured.');
  else {
    lines.push(
      `| slerp-movers, slide ${ink.slide}, play animation | scene fps | rAF/s | pen points sent | budget |`,
      '| --- | ---: | ---: | ---: | :---: |',
      `| alone | ${ink.alone.fps.toFixed(1)} | ${ink.alone.raf.toFixed(1)} | — | — |`,
      `| while drawing (${ink.strokes} stroke kept; ${((100 * ink.drawing.fps) / ink.alone.fps).toFixed(0)} % of alone) | ${ink.drawing.fps.toFixed(1)} | ${ink.drawing.raf.toFixed(1)} | ${ink.drawing.points} in ${ink.drawing.secs.toFixed(1)} s | ${ok(ink.drawing.fps >= 45)} |`,
    );
  }
  lines.push('', '## Slide change', '', '| measure | p50 | p95 | n | budget |', '| --- | ---: | ---: | ---: | :---: |');
  const row = (name, xs, budget) =>
    `| ${name} | ${pct(xs, 50).toFixed(1)} ms | ${pct(xs, 95).toFixed(1)} ms | ${xs.length} | ${budget ? `${ok(pct(xs, 95) <= budget)} (p95 ≤ ${budget} ms)` : '—'} |`;
  lines.push(row('key → next slide painted (150 ms on each slide)', paint, 50));
  lines.push(row('same, as the browser reports it (Event Timing: key event → frame on screen; 8 ms steps)', presented, 0));
  lines.push(row("key → next scene's first frame, after 1 s on the slide before", sceneRead, 250));
  lines.push(row('same, flipping through (150 ms on the slide before)', sceneFlip, 0));
  lines.push('', '## Load', '', '| measure | size | budget |', '| --- | ---: | :---: |');
  lines.push(
    `| JS + CSS for slide 1 (gzip): ${slide1Files.join(', ')} | ${kb(slide1Bytes)} | ${ok(slide1Bytes <= 120 * 1024)} (≤ 120 KB) |`,
  );
  lines.push(`| index.html (gzip; every slide's section, the first chapter's content) | ${kb(htmlGz)} | — |`);
  lines.push(`| dist/ total (${files.length} files, fonts included) | ${kb(total)} | — |`);
  lines.push('', '| largest chunks | raw | gzip |', '| --- | ---: | ---: |');
  for (const c of chunks.slice(0, 6)) lines.push(`| ${c.f} | ${kb(c.raw)} | ${kb(c.gz)} |`);
  lines.push('', ...loadTable(load, { paint: pct(paint, 95), scene: pct(sceneRead, 95) }));
  write(lines);
}

function write(lines) {
  const text = lines.join('\n') + '\n';
  console.log(text);
  const out = path.resolve(ROOT, process.env.BENCH_OUT ?? 'bench-results/browser.md');
  fs.mkdirSync(path.dirname(out), { recursive: true });
  fs.writeFileSync(out, text);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
