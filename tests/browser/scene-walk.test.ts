// One walk through every scene of the deck, in one page as a lecture moves (each scene slide and the
// slide before it, where the scene is pre-warmed), for the checks that look at each scene at rest:
// - labels never collide (issue 23): at 1280×720 and focused (Z), no two visible labels overlap, none
//   covers a drag handle (data-obstacles in test builds) or the focus button, all lie inside the view;
// - one typesetting: no readout or label writes math in plain text (√, U+0305, ^, _ outside KaTeX);
// - described (issue 27): a description of the scene's state in the page, the viewport described by
//   it, a polite live region, no NaN, and nothing announced when the slide's scene mounts;
// - contrast on the canvas, from its pixels (issue 27), in the light and the dark theme: each label's
//   text at 4.5:1 against what is drawn around it, each palette colour at 3:1 against the background;
// - axe's colour rule with the scene focused in the dark theme, on the first slide of each scene:
//   nothing serious (all its rules run focused in the light theme in slides.test.ts, on the same
//   slide opened as a link, where a pass costs a quarter of what it does in this walk's deck);
// - render on demand: on every third scene slide, no draw call in a second without input;
// - GPU memory is freed on leave: a second walk leaves geometries and textures at the first walk's
//   values, with at most 2 live WebGL contexts.
// One walk serves them all because each scene's mount costs seconds under SwiftShader; a theme
// change only recolours, so each slide is seen in both themes, the theme already set first.
import { expect } from 'vitest';
import {
  axeSerious,
  deckQuiet,
  deckReady,
  deckUrl,
  describeBrowser,
  goTo,
  instrumentWebGL,
  mountedScenes,
  sceneSettled,
  sceneSlides,
  setColorScheme,
  watch,
  test as base,
} from './harness';
import {
  canvasContrast,
  focus,
  LINE_MIN,
  noContrastYet,
  PLAIN_MATH,
  problemsOn,
  sceneDescription,
  shownText,
  TEXT_MIN,
  type CanvasContrast,
} from './scene-checks';
import type { Page } from 'playwright-core';

type Scheme = 'light' | 'dark';
const other = (s: Scheme): Scheme => (s === 'light' ? 'dark' : 'light');

type Stats = { geometries: number; textures: number; programs: number; calls: number; mounted: number };
const stats = (page: Page) =>
  page.evaluate(() => (globalThis as unknown as { __orientation?: { stats(): Stats } }).__orientation?.stats() ?? null);
const gl = (page: Page) => page.evaluate(() => (window as unknown as { __gl: { contexts: number; lost: number; draws: number } }).__gl);

interface SceneWalk {
  /** The scene slides walked. */
  readonly scenes: number;
  /** Label collisions, "#/N id[ focused]: …". */
  readonly labels: string[];
  /** Plain-text math in readouts and labels, and readouts without text. */
  readonly plainMath: string[];
  /** Scenes without a description, a described viewport or a polite live region, with NaN in it, or announcing at mount. */
  readonly descriptions: string[];
  /** Scene ids seen with a description. */
  readonly described: number;
  /** How many readout and label texts were looked at. */
  readonly texts: number;
  /** Contrast on the canvas of every scene slide, per theme. */
  readonly contrast: Record<Scheme, CanvasContrast>;
  /** axe's serious and critical colour findings with each scene focused (its first slide), dark theme. */
  readonly axe: string[];
  /** How many scenes axe looked at. */
  readonly axed: number;
  /** Scenes that drew while idle. */
  readonly idle: string[];
  /** How many scenes the idle check sampled. */
  readonly idleSampled: number;
  /** The runtime's memory after the first walk and after the second, and the WebGL contexts then. */
  readonly first: Stats | null;
  readonly second: Stats | null;
  readonly contexts: { contexts: number; lost: number };
  /** Console and request problems in the whole walk. */
  readonly problems: string[];
}

/** The slides a lecture passes to reach every scene: each scene slide and the one before it. */
const stopsFor = (scenes: readonly number[]) => [...new Set(scenes.flatMap((n) => [n - 1, n]))].filter((n) => n > 1).sort((a, b) => a - b);

/** Ends a walk on slide 1 (no scene on it or after it) with every scene unmounted. */
async function leaveScenes(page: Page): Promise<void> {
  await goTo(page, 1);
  await expect.poll(() => mountedScenes(page)).toBe(0);
}

const test = base.extend('walk', { scope: 'file' }, async ({ browser }, { onCleanup }): Promise<SceneWalk> => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, colorScheme: 'light' });
  onCleanup(() => context.close());
  const page = await context.newPage();
  const problems: string[] = [];
  watch(page, problems);
  await page.addInitScript(instrumentWebGL);
  await page.goto(deckUrl('#/1'), { waitUntil: 'load' });
  await deckReady(page);
  const slides = await sceneSlides(page);
  const idOf = new Map(slides.map((s) => [s.slide, s.id]));
  const labels: string[] = [];
  const plainMath: string[] = [];
  const idle: string[] = [];
  const descriptions: string[] = [];
  const described = new Set<string>();
  const contrast: Record<Scheme, CanvasContrast> = { light: noContrastYet(), dark: noContrastYet() };
  const axe: string[] = [];
  const axed = new Set<string>();
  let scheme: Scheme = 'light';
  let texts = 0;
  let k = 0;
  for (const n of stopsFor([...idOf.keys()])) {
    await goTo(page, n);
    const id = idOf.get(n);
    if (!id) continue;
    const where = `#/${n} ${id}`;
    await sceneSettled(page); // the readout's throttled first render, the labels laid out
    labels.push(...(await problemsOn(page, where)));
    const { readout, labels: labelTexts } = await page.evaluate(shownText);
    if (!readout.length) plainMath.push(`${where}: a readout without text`);
    texts += readout.length + labelTexts.length;
    for (const t of readout) if (PLAIN_MATH.test(t)) plainMath.push(`${where} readout: "${t}"`);
    for (const t of labelTexts) if (PLAIN_MATH.test(t)) plainMath.push(`${where} label: "${t}"`);
    const d = await page.evaluate(sceneDescription);
    if (d.description.length < 20) descriptions.push(`${where}: description "${d.description}"`);
    else described.add(id);
    if (/NaN|undefined|Infinity/.test(d.description)) descriptions.push(`${where}: "${d.description}"`);
    if (!d.describedBy || !d.polite) descriptions.push(`${where}: viewport described ${d.describedBy}, live region polite ${d.polite}`);
    if (d.live) descriptions.push(`${where}: announced at mount: "${d.live}"`);
    const order: Scheme[] = [scheme, other(scheme)];
    for (const s of order) {
      if (s !== scheme) await setColorScheme(page, (scheme = s));
      await canvasContrast(page, where, contrast[s]);
    }
    await focus(page, true);
    labels.push(...(await problemsOn(page, `${where} focused`)));
    if (!axed.has(id)) {
      axed.add(id);
      if (scheme !== 'dark') await setColorScheme(page, (scheme = 'dark'));
      await deckQuiet(page);
      const scope = { include: `section[aria-current="page"] .slide-scene`, rules: ['color-contrast'] };
      for (const f of await axeSerious(page, scope)) axe.push(`${where} focused (dark): ${f}`);
    }
    await focus(page, false); // settled again at its slide size
    if (k++ % 3 === 0) {
      const before = (await gl(page)).draws;
      // Nothing asks for a frame in a second without input (what is checked is time, not a condition).
      await page.waitForTimeout(1000);
      const after = (await gl(page)).draws;
      if (after !== before) idle.push(`${where}: ${after - before} draw calls in 1 s without input`);
    }
  }
  await leaveScenes(page);
  const first = await stats(page);
  // The second walk mounts and unmounts every scene again: anything a scene leaks shows as growth.
  for (const n of stopsFor([...idOf.keys()])) await goTo(page, n);
  await leaveScenes(page);
  const second = await stats(page);
  const { contexts, lost } = await gl(page);
  return {
    scenes: idOf.size,
    labels,
    plainMath,
    descriptions,
    described: described.size,
    texts,
    contrast,
    axe,
    axed: axed.size,
    idle,
    idleSampled: Math.ceil(idOf.size / 3),
    first,
    second,
    contexts: { contexts, lost },
    problems,
  };
});

describeBrowser('a walk through every scene', () => {
  test('labels never collide: at 1280×720 and focused, apart, clear of handles and the focus button, inside the view', ({ walk }) => {
    expect(walk.scenes).toBeGreaterThan(40);
    expect(walk.labels).toEqual([]);
  });

  test('no readout or label writes math in plain text (√, U+0305, ^, _ outside KaTeX)', ({ walk }) => {
    expect(walk.texts).toBeGreaterThan(300);
    expect(walk.plainMath).toEqual([]);
  });

  test('every scene is described: its state in words in the page, the viewport described by it, no NaN; mounting announces nothing', ({
    walk,
  }) => {
    expect(walk.described).toBeGreaterThanOrEqual(16);
    expect(walk.descriptions).toEqual([]);
  });

  test(`labels read at ${TEXT_MIN}:1 and the palette’s lines at ${LINE_MIN}:1 on every scene slide’s canvas, light and dark`, ({
    walk,
  }) => {
    const row = (s: Scheme) =>
      `  ${s.padEnd(6)} labels ${walk.contrast[s].label.ratio.toFixed(2)} (${walk.contrast[s].label.at})   lines ${walk.contrast[s].line.ratio.toFixed(2)} (${walk.contrast[s].line.at})`;
    console.log([`worst contrast on the canvas (limits: labels ${TEXT_MIN}, lines ${LINE_MIN})`, row('light'), row('dark')].join('\n'));
    expect(walk.contrast.light.label.ratio).toBeLessThan(Infinity); // labels were measured
    expect(walk.contrast.light.findings, 'light').toEqual([]);
    expect(walk.contrast.dark.findings, 'dark').toEqual([]);
  });

  test('axe finds no colour contrast problem in any scene focused in the dark theme', ({ walk }) => {
    expect(walk.axed).toBeGreaterThan(12);
    expect(walk.axe).toEqual([]);
  });

  test('draws nothing while idle on a scene slide', ({ walk }) => {
    expect(walk.idleSampled).toBeGreaterThan(10);
    expect(walk.idle).toEqual([]);
  });

  test('frees GPU memory on leave: 2 walks, ≤ 2 live contexts, memory back to its first-walk value', ({ walk }) => {
    expect(walk.first).not.toBeNull();
    expect(walk.first!.mounted).toBe(0);
    expect(walk.contexts.contexts - walk.contexts.lost).toBeLessThanOrEqual(2);
    expect(walk.second!.geometries).toBe(walk.first!.geometries);
    expect(walk.second!.textures).toBe(walk.first!.textures);
    expect(walk.second!.mounted).toBe(0);
  });

  test('the walk logged no console or request problem', ({ walk }) => {
    expect(walk.problems).toEqual([]);
  });
});
