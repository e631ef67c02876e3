// Shared by the browser tests: launching Debian's Chromium, opening the deck, and collecting every
// console error or warning, page error, failed request and foreign request as a "problem".
import fs from 'node:fs';
import { describe, inject, it, test as base } from 'vitest';
import { chromium, type Browser, type BrowserContext, type BrowserContextOptions, type Page, type Request } from 'playwright-core';
import axeCore from 'axe-core';
import { CHROMIUM_FLAGS, HEADLESS_SHELL_PATH } from './chromium.mjs';

export const IN_CI = process.env.CI === 'true';

/**
 * The axe rules every browser test runs: WCAG 2.0, 2.1 and 2.2 at levels A and AA — target-size
 * (2.5.8) is only run when asked for by its tag — and axe's best practices, which the runs checked
 * before the tags were named.
 */
export const AXE_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa', 'best-practice'];

/** What an axe pass checks: where (default: the whole page), which rules (default: AXE_TAGS') and which findings count (serious and critical). */
export interface AxeScope {
  readonly include?: string | readonly string[];
  readonly exclude?: string | readonly string[];
  /** Only these rules. */
  readonly rules?: readonly string[];
  /** AXE_TAGS' rules but these. */
  readonly disable?: readonly string[];
  /** Every finding, the moderate and minor too. */
  readonly everyImpact?: boolean;
}

/**
 * axe's serious and critical findings on `page` within `scope`, one line each. axe-core is put in
 * each document once and run there directly: @axe-core/playwright's AxeBuilder injects it again on
 * every call, which made a pass several times slower (0.8 s against 0.13 s on a scene slide).
 */
export async function axeSerious(page: Page, scope: AxeScope = {}): Promise<string[]> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(axeCore.source);
  const list = (s: string | readonly string[] | undefined) => (s === undefined ? [] : typeof s === 'string' ? [s] : [...s]);
  const args = {
    include: list(scope.include),
    exclude: list(scope.exclude),
    rules: list(scope.rules),
    disable: list(scope.disable),
    tags: AXE_TAGS,
    every: !!scope.everyImpact,
  };
  return page.evaluate(async ({ include, exclude, rules, disable, tags, every }) => {
    const axe = (window as unknown as { axe: typeof import('axe-core') }).axe;
    const context = {
      ...(include.length ? { include: include.map((sel) => [sel]) } : {}),
      ...(exclude.length ? { exclude: exclude.map((sel) => [sel]) } : {}),
    };
    const { violations } = await axe.run(include.length || exclude.length ? (context as import('axe-core').ElementContext) : document, {
      runOnly: rules.length ? { type: 'rule', values: rules } : { type: 'tag', values: tags },
      rules: Object.fromEntries(disable.map((r) => [r, { enabled: false }])),
      resultTypes: ['violations'],
    });
    return violations
      .filter((v) => every || v.impact === 'serious' || v.impact === 'critical')
      .map(
        (v) =>
          `${v.id} (${v.impact}): ${v.nodes
            .slice(0, 4)
            .map((n) => n.target.join(' '))
            .join(' | ')}`,
      );
  }, args);
}

/** Chromium's own warnings under SwiftShader, and nothing else, are not the deck's problems. */
const BROWSER_NOISE = /^\[?.*GL Driver Message .*GPU stall due to ReadPixels/;

/** `describe` when Chromium is here; otherwise a skip that says why — and a failure in CI. */
export function describeBrowser(name: string, fn: () => void): void {
  if (fs.existsSync(HEADLESS_SHELL_PATH)) {
    describe(name, fn);
    return;
  }
  if (IN_CI) {
    describe(name, () => {
      it('needs Chromium', () => {
        throw new Error(
          `Chromium's headless shell not found at ${HEADLESS_SHELL_PATH}: install it (apt-get install -y chromium-headless-shell); CI=true makes this a failure`,
        );
      });
    });
    return;
  }
  console.warn(
    `[browser tests] SKIPPED "${name}": Chromium's headless shell not found at ${HEADLESS_SHELL_PATH} (apt-get install -y chromium-headless-shell)`,
  );
  describe.skip(name, fn);
}

/**
 * Launches Chromium's headless shell (or the browser at `executablePath`) with the project's flags
 * (and a fresh profile, as playwright does), and `env` added to its environment.
 */
export function launch(extraArgs: string[] = [], env: Record<string, string> = {}, executablePath = HEADLESS_SHELL_PATH): Promise<Browser> {
  return chromium.launch({ executablePath, args: [...CHROMIUM_FLAGS, ...extraArgs], env: { ...process.env, ...env } });
}

/** The deck's URL under its sub-path, e.g. http://127.0.0.1:PORT/course/orientation/. */
export function baseUrl(): string {
  return inject('baseUrl');
}

/** Collects the problems of `page` into `problems` (a request to another origin than `origin`, the deck's, is one). */
export function watch(page: Page, problems: string[], origin = new URL(baseUrl()).origin): void {
  page.on('console', (m) => {
    if ((m.type() === 'error' || m.type() === 'warning') && !BROWSER_NOISE.test(m.text()))
      problems.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  // A reload or navigation (to another page or to about:blank) cancels the old document's requests
  // (net::ERR_ABORTED): that is the browser leaving the page, not a fault. The old document runs on
  // until the new one commits, and the abort may be reported just before the commit, so an aborted
  // request is judged a moment later: it counts unless a navigation began or committed since it was made.
  let navigations = 0;
  const issuedAt = new WeakMap<Request, number>();
  page.on('framenavigated', (f) => {
    if (f === page.mainFrame()) navigations++;
  });
  page.on('requestfailed', (r) => {
    const report = () => problems.push(`failed request: ${r.url()} (${r.failure()?.errorText})`);
    if (r.failure()?.errorText !== 'net::ERR_ABORTED') return report();
    setTimeout(() => {
      if ((issuedAt.get(r) ?? navigations) >= navigations) report();
    }, 300);
  });
  page.on('request', (r) => {
    if (r.isNavigationRequest() && r.frame() === page.mainFrame()) navigations++;
    else issuedAt.set(r, navigations);
    const u = r.url();
    if (!u.startsWith('data:') && !u.startsWith('blob:') && !u.startsWith(origin)) problems.push(`foreign request: ${u}`);
  });
  page.on('dialog', (d) => {
    problems.push(`dialog opened: ${d.type()} ${d.message()}`);
    void d.dismiss();
  });
}

/**
 * The deck's URL with `query` (e.g. '?print') and `hash`. The offline service worker is tested on
 * its own (offline.test.ts, `offline`); elsewhere `?nosw` keeps it from adding a 2.4 MB background
 * precache to every fresh context.
 */
export function deckUrl(hash = '', query = '', offline = false): string {
  const q = new URLSearchParams(query.replace(/^\?/, ''));
  if (!offline) q.set('nosw', '');
  const search = q.toString().replace(/=(?=&|$)/g, '');
  return `${baseUrl()}${search ? `?${search}` : ''}${hash}`;
}

/** The 1-based number of the slide shown. */
export function currentSlide(page: Page): Promise<number> {
  return page.evaluate(() => Number(document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide') ?? 0));
}

/** The number of slides in the deck. */
export function slideCount(page: Page): Promise<number> {
  return page.evaluate(() => document.querySelectorAll('section[data-slide]').length);
}

/** Emulates the system's light or dark preference in `page` and waits until the deck's theme follows it. */
export async function setColorScheme(page: Page, scheme: 'light' | 'dark'): Promise<void> {
  await page.emulateMedia({ colorScheme: scheme });
  await page.waitForFunction((t) => document.documentElement.dataset.theme === t, scheme);
}

/** Waits until the deck (or the presenter view) runs in `page`. */
export async function deckReady(page: Page): Promise<void> {
  await page.waitForFunction(() => document.body.classList.contains('mode-ready') || document.body.classList.contains('mode-presenter'));
}

/**
 * Holds back the windows' session code (src/deck/session.ts, which the deck loads after start) in
 * `page`, so a test can act before the session is in; resolves to the function that lets it load.
 */
export async function holdSession(page: Page): Promise<() => void> {
  let release = () => {};
  const held = new Promise<void>((r) => (release = r));
  await page.route(SESSION_CHUNK, async (route) => {
    await held;
    await route.continue();
  });
  return release;
}

/** The session code's file in the build. */
export const SESSION_CHUNK = /\/session-[^/]*\.js$/;

/** Waits until slide `n` is current, its content is in and its scene (if any) has drawn its first frame. */
export async function slideReady(page: Page, n: number, timeout = 30_000): Promise<void> {
  await page.waitForFunction(
    (k) => {
      const cur = document.querySelector('section[aria-current="page"]');
      if (cur?.getAttribute('data-slide') !== String(k) || !cur.querySelector(':scope > .slide-body')) return false;
      const host = cur.querySelector('[data-scene]');
      return !host || host.getAttribute('data-ready') === 'true' || host.getAttribute('data-fallback') === 'true';
    },
    n,
    { timeout },
  );
}

/** Waits until the current slide's content is in and its scene (if any) has drawn its first frame. */
export async function waitSceneReady(page: Page, timeout = 30_000): Promise<void> {
  await slideReady(page, await currentSlide(page), timeout);
}

/**
 * Waits until the scenes have nothing left to draw: the fonts are in (a font arriving changes the
 * layout, and a scene redraws at its new size), and for three frames in a row no frame was
 * scheduled (damping, animations, a pre-warm) and no readout was waiting.
 */
export async function sceneSettled(page: Page, timeout = 10_000): Promise<void> {
  await page.evaluate(() => document.fonts.ready);
  await page.waitForFunction(
    () => {
      const w = globalThis as unknown as { __orientation?: { settled?(): boolean }; __settledFrames?: number };
      const now = (w.__orientation?.settled?.() ?? true) && document.fonts.status === 'loaded';
      w.__settledFrames = now ? (w.__settledFrames ?? 0) + 1 : 0;
      if (w.__settledFrames < 3) return false;
      w.__settledFrames = 0;
      return true;
    },
    undefined,
    { timeout, polling: 'raf' },
  );
}

/**
 * Waits until what the deck schedules after a change has run: the scene controller acts a frame
 * and a task later (a slide's scene mounts so, a remount too), then until the scenes have settled.
 */
export async function deckQuiet(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((r) =>
        setTimeout(() => requestAnimationFrame(() => setTimeout(() => requestAnimationFrame(() => setTimeout(r, 0)), 0)), 0),
      ),
  );
  await sceneSettled(page);
}

/** How many scenes the runtime has mounted (the current slide's, a pre-warmed one); 0 before it loads. */
export function mountedScenes(page: Page): Promise<number> {
  return page.evaluate(
    () => (globalThis as unknown as { __orientation?: { stats?(): { mounted: number } | null } }).__orientation?.stats?.()?.mounted ?? 0,
  );
}

/**
 * Asks the deck for every slide's content (the test build's hook), so a test can read any slide:
 * the page carries the first chapter's content only, the others arrive on approach.
 */
export async function allContent(page: Page): Promise<void> {
  await page.evaluate(() => (globalThis as unknown as { __orientation: { ensureAll(): Promise<boolean> } }).__orientation.ensureAll());
}

/** The slide number holding exercise `id` (after asking the deck for every slide's content). */
export async function exerciseSlide(page: Page, id: string): Promise<number> {
  await allContent(page);
  const n = await page.evaluate(
    (x) => Number(document.querySelector(`section[data-slide]:has([data-exercise="${x}"])`)?.getAttribute('data-slide') ?? 0),
    id,
  );
  if (!n) throw new Error(`no slide holds exercise ${id}`);
  return n;
}

/** Slide numbers holding a scene, with the scene id. */
export async function sceneSlides(page: Page): Promise<{ slide: number; id: string }[]> {
  await allContent(page);
  return page.evaluate(() =>
    Array.from(document.querySelectorAll('section[data-slide]'))
      .map((s) => ({ slide: Number(s.getAttribute('data-slide')), id: s.querySelector('[data-scene]')?.getAttribute('data-scene') ?? '' }))
      .filter((s) => s.id),
  );
}

/** The slide number whose section carries slide id `id` (slides/*.md `{#id}`). */
export async function slideNumber(page: Page, id: string): Promise<number> {
  const n = await page.evaluate((x) => Number(document.querySelector(`section[data-id="${x}"]`)?.getAttribute('data-slide') ?? 0), id);
  if (!n) throw new Error(`no slide has the id ${id}`);
  return n;
}

/** Moves `page`'s deck to slide `n` (with a scene `query`, e.g. '?t=0.5') by its address and waits for it to be ready. */
export async function goTo(page: Page, n: number, query = ''): Promise<void> {
  await page.evaluate((h) => (location.hash = h), `#/${n}${query}`);
  await slideReady(page, n);
}

/** The number of the first slide showing scene `id` (after asking the deck for every slide's content). */
export async function sceneSlide(page: Page, id: string): Promise<number> {
  const slide = (await sceneSlides(page)).find((s) => s.id === id)?.slide;
  if (!slide) throw new Error(`no slide shows scene ${id}`);
  return slide;
}

/** Goes to the first slide showing scene `id` (with `query`, e.g. '?t=0.5') and waits for its first frame; the slide's number. */
export async function gotoScene(page: Page, id: string, query = ''): Promise<number> {
  const slide = await sceneSlide(page, id);
  await goTo(page, slide, query);
  return slide;
}

/** A deck opened by the `decks` fixture: its page, context and the problems seen there. */
export interface DeckPage {
  readonly page: Page;
  readonly context: BrowserContext;
  /** Problems seen so far (console errors/warnings, page errors, failed or foreign requests, dialogs). */
  readonly problems: string[];
  /** Moves to slide `n` (with a scene query) by its address and waits until it is ready. */
  goTo(n: number, query?: string): Promise<void>;
  /** Opens `hash` in a fresh document (as a link does) and waits until its slide is ready. */
  visit(hash: string, query?: string): Promise<void>;
  /**
   * Follows a link to slide `n` with a scene query in the open deck, from slide 1 (no scene mounted
   * there or next), so the scene mounts with its state as from a link: cheaper than `visit`.
   */
  follow(n: number, query: string): Promise<void>;
  /** The 1-based number of the slide shown. */
  current(): Promise<number>;
}

export interface OpenOptions extends BrowserContextOptions {
  /** Extra URL query, e.g. '?print' or '?presenter'. */
  query?: string;
  /** A script run before any of the page's own (instrumentation). */
  init?: () => void;
  /** Let the service worker register (tested on its own: elsewhere `?nosw`). */
  offline?: boolean;
  /** The test expects problems and reads them itself: they do not fail it at the end. */
  problemsExpected?: boolean;
  /** Another browser than the worker's (one with other flags). */
  browser?: Browser;
}

/**
 * What a browser test opens decks with (the `decks` fixture). Every context it opened is closed
 * after the test, even when an assertion failed, and then the test fails if a page it watched
 * showed a console problem — unless that page was opened with `problemsExpected`.
 */
export class Decks {
  private readonly contexts: BrowserContext[] = [];
  private readonly browsers: Browser[] = [];
  private readonly checked: { where: string; problems: string[] }[] = [];

  constructor(private readonly browser: Browser) {}

  /** A new context and page on the deck at `hash` (e.g. '#/3'), once the deck runs. */
  async open(hash = '', options: OpenOptions = {}): Promise<DeckPage> {
    const { query = '', init, offline = false, problemsExpected = false, ...ctxOptions } = options;
    const context = await this.context(ctxOptions);
    const page = await context.newPage();
    if (init) await page.addInitScript(init);
    const problems = this.watch(page, `${query}${hash}`, problemsExpected);
    await page.goto(deckUrl(hash, query, offline), { waitUntil: 'load' });
    await deckReady(page);
    return {
      page,
      context,
      problems,
      goTo: (n, q = '') => goTo(page, n, q),
      visit: async (h, q = query) => {
        await page.goto('about:blank');
        await page.goto(deckUrl(h, q, offline), { waitUntil: 'load' });
        await deckReady(page);
        await waitSceneReady(page);
      },
      follow: async (n, q) => {
        await goTo(page, 1);
        await goTo(page, n, q);
      },
      current: () => currentSlide(page),
    };
  }

  /** A new context, closed after the test like the decks' (for pages that are not the deck, or not yet). */
  async context(options: BrowserContextOptions & { browser?: Browser } = {}): Promise<BrowserContext> {
    const { browser = this.browser, ...ctxOptions } = options;
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, ...ctxOptions });
    this.contexts.push(context);
    return context;
  }

  /** A new context and a watched page in it, not yet navigated (the converter page, a page whose requests are routed first). */
  async page(
    options: BrowserContextOptions & { problemsExpected?: boolean; origin?: string; browser?: Browser } = {},
  ): Promise<{ page: Page; context: BrowserContext; problems: string[] }> {
    const { problemsExpected = false, origin, ...ctxOptions } = options;
    const context = await this.context(ctxOptions);
    const page = await context.newPage();
    return { page, context, problems: this.watch(page, 'page', problemsExpected, origin) };
  }

  /** Collects `page`'s problems (another window of a deck: the presenter, a print page); they fail the test unless expected. */
  watch(page: Page, where = page.url(), expected = false, origin?: string): string[] {
    const problems: string[] = [];
    watch(page, problems, origin);
    if (!expected) this.checked.push({ where, problems });
    return problems;
  }

  /** The presenter window that `S` opens from the audience `page`, once its view is up (its problems are checked too). */
  async openPresenter(page: Page): Promise<{ presenter: Page; problems: string[] }> {
    const [presenter] = await Promise.all([page.context().waitForEvent('page'), page.keyboard.press('s')]);
    const problems = this.watch(presenter, 'presenter');
    await presenter.locator('.presenter').waitFor();
    return { presenter, problems };
  }

  /** A Chromium with other flags (e.g. no WebGL) or environment, closed after the test. */
  async launch(extraArgs: string[], env: Record<string, string> = {}): Promise<Browser> {
    const browser = await launch(extraArgs, env);
    this.browsers.push(browser);
    return browser;
  }

  /** Closes everything this test opened, then fails if a watched page showed a problem. */
  async close(): Promise<void> {
    await Promise.all(this.contexts.splice(0).map((c) => c.close().catch(() => undefined)));
    await Promise.all(this.browsers.splice(0).map((b) => b.close().catch(() => undefined)));
    const seen = this.checked.flatMap(({ where, problems }) => problems.map((p) => `${where}: ${p}`));
    if (seen.length) throw new Error(`console problems:\n${seen.join('\n')}`);
  }
}

/**
 * The browser tests' `test`: `browser` is one Chromium per worker, shared by the files it runs;
 * `decks` opens decks and closes them after each test.
 */
export const test = base
  // eslint-disable-next-line no-empty-pattern -- vitest reads a fixture's dependencies from this pattern: none
  .extend('browser', { scope: 'worker' }, async ({}, { onCleanup }) => {
    const browser = await launch();
    onCleanup(() => browser.close());
    return browser;
  })
  .extend('decks', async ({ browser }, { onCleanup }) => {
    const decks = new Decks(browser);
    onCleanup(() => decks.close());
    return decks;
  });

/** How many pages the PDF the browser prints of `page` has (its print media emulated meanwhile). */
export async function pdfPages(page: Page): Promise<number> {
  await page.emulateMedia({ media: 'print' });
  const pdf = await page.pdf({ preferCSSPageSize: true, printBackground: true });
  await page.emulateMedia({ media: 'screen' });
  return (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) ?? []).length;
}

/** An image's RGBA pixels, row by row. */
export interface Pixels {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
}

/**
 * The pixels of a screenshot's PNG, or of an image URL the page can load (a snapshot's data URL).
 * The image is decoded in the page itself, so no image library is needed.
 */
export async function imagePixels(page: Page, image: Buffer | string): Promise<Pixels> {
  const src = typeof image === 'string' ? image : `data:image/png;base64,${image.toString('base64')}`;
  const { width, height, rgba } = await page.evaluate(async (url) => {
    const img = new Image();
    img.src = url;
    await img.decode();
    const c = Object.assign(document.createElement('canvas'), { width: img.naturalWidth, height: img.naturalHeight });
    const g = c.getContext('2d')!;
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let bytes = '';
    for (let i = 0; i < d.length; i += 0x8000) bytes += String.fromCharCode(...d.subarray(i, i + 0x8000));
    return { width: c.width, height: c.height, rgba: btoa(bytes) };
  }, src);
  return { width, height, data: new Uint8Array(Buffer.from(rgba, 'base64')) };
}

/** How many pixels of `a` and `b` (the same size) differ by more than `tolerance` in any of red, green, blue. */
export function differingPixels(a: Pixels, b: Pixels, tolerance = 0): number {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`${a.width}×${a.height} against ${b.width}×${b.height}`);
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) if ([0, 1, 2].some((k) => Math.abs(a.data[i + k] - b.data[i + k]) > tolerance)) n++;
  return n;
}

/** Mean and standard deviation of the luminance of `p`'s pixels (spread 0 = one flat colour). */
export function luminance(p: Pixels): { mean: number; spread: number } {
  let sum = 0;
  let sq = 0;
  const n = p.data.length / 4;
  for (let i = 0; i < p.data.length; i += 4) {
    const y = 0.2126 * p.data[i] + 0.7152 * p.data[i + 1] + 0.0722 * p.data[i + 2];
    sum += y;
    sq += y * y;
  }
  const mean = sum / n;
  return { mean, spread: Math.sqrt(Math.max(0, sq / n - mean * mean)) };
}

/** Standard deviation of the luminance of a screenshot of `selector` (0 = one flat colour). */
export async function pixelSpread(page: Page, selector: string): Promise<number> {
  return luminance(await imagePixels(page, await page.locator(selector).first().screenshot())).spread;
}

/** A font Chromium drew a node's text with: its family, whether it is a web font, how many glyphs. */
export interface DrawnFont {
  familyName: string;
  isCustomFont: boolean;
  glyphCount: number;
}

/** The fonts Chromium really drew the text of each element matching `selector` with (not what CSS asked for). */
export async function fontsDrawn(page: Page, selector: string): Promise<DrawnFont[][]> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('DOM.enable');
  await cdp.send('CSS.enable');
  const { root } = await cdp.send('DOM.getDocument', { depth: -1 });
  const { nodeIds } = await cdp.send('DOM.querySelectorAll', { nodeId: root.nodeId, selector });
  const out: DrawnFont[][] = [];
  for (const nodeId of nodeIds) out.push((await cdp.send('CSS.getPlatformFontsForNode', { nodeId })).fonts);
  await cdp.detach();
  return out;
}

/** Installs counters of WebGL contexts and draw calls (run before any page script). */
export function instrumentWebGL(): void {
  const w = window as unknown as { __gl: { contexts: number; lost: number; draws: number } };
  w.__gl = { contexts: 0, lost: 0, draws: 0 };
  const orig = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
    const ctx = (orig as (...a: unknown[]) => unknown).call(this, type, ...rest);
    if (ctx && (type === 'webgl' || type === 'webgl2') && !(this as unknown as { __counted?: boolean }).__counted) {
      (this as unknown as { __counted?: boolean }).__counted = true;
      w.__gl.contexts++;
      this.addEventListener('webglcontextlost', () => w.__gl.lost++);
    }
    return ctx;
  } as typeof orig;
  for (const proto of [WebGLRenderingContext.prototype, WebGL2RenderingContext.prototype] as unknown as Record<
    string,
    (...a: unknown[]) => unknown
  >[]) {
    for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
      const f = proto[name];
      if (typeof f !== 'function') continue;
      proto[name] = function (this: unknown, ...args: unknown[]) {
        w.__gl.draws++;
        return f.apply(this, args);
      };
    }
  }
}
