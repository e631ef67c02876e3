// Scene controller: mounts the live scene of the slide being entered (and pre-warms the next
// slide's), gives it the canvas, and unmounts whatever is left behind so its GPU memory is freed.
// The scene runtime (and three.js with it) loads only when the first scene slide is reached; a
// failed load shows a retry message (./retry) and is tried again on the next visit or when online.
import type { Deck } from './deck';
import { clearLoadError, showLoadError } from './retry';
import { onNetworkBack } from './network-back';
import type { HashController } from './hash';
import type { MountedScene, OnThemeChange, SceneRuntime } from '../scenes/runtime';
import { isSceneId, type SceneId, type SceneParams } from '../scenes/catalog';
import { exposeForTests } from './test-hook';
import type { FirstInteraction } from './interaction';
import { whenIdle } from './idle';
import { tr } from '../i18n/text';

type RuntimeModule = typeof import('../scenes/runtime');
type UrlStateModule = typeof import('../scenes/url-state');

/** Where pictures of the live scene go (the presenter window), and whether anyone wants them. */
export interface SceneFeed {
  wanted(): boolean;
  /** A picture of slide `index`'s scene with its labels drawn in, and the copy of its whole panel (HTML). */
  publish(index: number, src: string, panel: string | null): void;
}

export interface SceneOptions {
  /** Where pictures of the live scene go (the presenter window). */
  feed?: SceneFeed;
  /**
   * An interaction to wait for before any scene starts, or null to start at once. On a phone's
   * reading layout the first scene (three.js, its shaders) waits for the reader's first touch, so
   * the page is usable first; the panel offers a start button meanwhile.
   */
  waitFor?: () => FirstInteraction | null;
}

const FEED_DELAY_MS = 600;

interface Loaded {
  runtime: SceneRuntime;
  url: UrlStateModule;
}

interface Slot {
  ready: Promise<MountedScene | null>;
  base: SceneParams;
}

export class SceneController {
  private runtime: SceneRuntime | null = null;
  private loading: Promise<Loaded | null> | null = null;
  private readonly slots = new Map<HTMLElement, Slot>();
  private readonly offs: (() => void)[] = [];
  private saveTimer = 0;
  private frame = 0;
  private timer = 0;
  private feedTimer = 0;
  /** Syncs in progress (a mount, a pre-warm): the test hook's `settled` waits for none. */
  private syncing = 0;
  private destroyed = false;

  constructor(
    private readonly deck: Deck,
    private readonly hash: HashController | null,
    /** Leave a snapshot behind when a scene is left (reading layout, where it stays in view). */
    private readonly keepSnapshots: () => boolean,
    /** The theme subscription the runtime redraws its scenes on. */
    private readonly onThemeChange: OnThemeChange,
    private readonly options: SceneOptions = {},
  ) {
    this.offs.push(
      deck.onSlide(() => {
        window.clearTimeout(this.saveTimer);
        this.schedule();
      }),
    );
    // The current slide's query edited by hand (or back/forward): its scene takes that state.
    if (hash)
      this.offs.push(
        hash.onQueryEdit(() => {
          window.clearTimeout(this.saveTimer); // the edit wins over a save still waiting
          this.schedule();
        }),
      );
    this.offs.push(onNetworkBack(() => this.schedule()));
    this.schedule();
  }

  /** Mounting waits until the new slide has been painted, so a slide change is never held up by a scene. */
  private schedule(): void {
    cancelAnimationFrame(this.frame);
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      window.clearTimeout(this.timer);
      this.timer = window.setTimeout(() => {
        this.timer = 0;
        void this.sync();
      }, 0);
    });
  }

  /** The runtime and URL-state modules, loaded once (a failure is not kept); null once the controller is destroyed. */
  private load(): Promise<Loaded | null> {
    // Readouts show formulas: the content stylesheet (KaTeX) comes with the runtime.
    this.loading ??= Promise.all([import('../scenes/runtime'), import('../scenes/url-state'), import('../styles/content')]).then(
      ([rt, url]: [RuntimeModule, UrlStateModule, unknown]) => {
        if (this.destroyed) return null;
        this.runtime = new rt.SceneRuntime(this.onThemeChange);
        this.offs.push(this.runtime.onDrawn(() => this.feedSoon()));
        exposeForTests({
          stats: () => this.runtime?.stats() ?? null,
          settled: () => this.syncing === 0 && !this.frame && !this.timer && (this.runtime?.settled() ?? true),
        });
        return { runtime: this.runtime, url };
      },
      (e: unknown) => {
        this.loading = null; // not remembered: the next visit tries again
        throw e;
      },
    );
    return this.loading;
  }

  /** Sends the feed a picture of the current slide's scene once it has been still for a moment. */
  feedSoon(): void {
    if (!this.options.feed?.wanted()) return;
    window.clearTimeout(this.feedTimer);
    const index = this.deck.state.index;
    this.feedTimer = window.setTimeout(async () => {
      if (!this.options.feed?.wanted()) return; // the presenter closed meanwhile
      const el = this.hosts(index)[0];
      const m = el && this.deck.state.index === index ? await this.slots.get(el)?.ready : null;
      const src = m && this.runtime?.snapshot(m, 'image/jpeg', true);
      if (!m || !src) return;
      const copy = await this.runtime?.panelCopy(m, hostClasses(el), 'image/jpeg');
      if (this.deck.state.index === index) this.options.feed?.publish(index, src, copy?.outerHTML ?? null);
    }, FEED_DELAY_MS);
  }

  private hosts(index: number): HTMLElement[] {
    const s = this.deck.sections[index];
    return s ? Array.from(s.querySelectorAll<HTMLElement>('[data-scene]')) : [];
  }

  /** Runs `syncSlide`, counted in `syncing` while it is under way. */
  private async sync(): Promise<void> {
    this.syncing++;
    try {
      await this.syncSlide();
    } finally {
      this.syncing--;
    }
  }

  /** Unmounts what is left behind, mounts and activates the current slide's scene, then pre-warms the next one. */
  private async syncSlide(): Promise<void> {
    const index = this.deck.state.index;
    if (!(await this.deck.ensureContent(index)) || this.deck.state.index !== index) return;
    const current = this.hosts(index);
    const gate = this.options.waitFor?.();
    if (gate && !gate.interacted) {
      if (current.length) this.offerStart(current, gate);
      return;
    }
    let next = this.hosts(index + 1);
    const wanted = new Set([...current, ...next]);
    if (wanted.size === 0 && this.slots.size === 0) return;
    let loaded: Loaded | null;
    try {
      loaded = await this.load();
    } catch {
      for (const el of current) this.failed(el);
      return;
    }
    if (!loaded || this.deck.state.index !== index) return; // destroyed, or moved on while loading
    const { runtime, url } = loaded;
    for (const [el, slot] of this.slots) {
      if (wanted.has(el)) continue;
      this.slots.delete(el);
      void slot.ready.then((m) => {
        if (!m) return;
        // In the reading layout the panel stays in view: leave a picture of its last frame.
        const picture = this.keepSnapshots() && m.drawn ? runtime.snapshot(m) : null;
        runtime.unmount(m);
        if (picture) el.append(Object.assign(document.createElement('img'), { src: picture, alt: '', className: 'scene-snapshot' }));
      });
    }
    for (const el of current) {
      const m = await this.slot(el, index, true, runtime, url).ready;
      if (m && this.deck.state.index === index) runtime.activate(m);
    }
    // Pre-warm: once the current scene has drawn, build the next slide's scene and compile its
    // shaders, each when the browser is idle, so a key pressed meanwhile is not kept waiting.
    await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
    if (!(await this.deck.ensureContent(index + 1)) || this.deck.state.index !== index) return;
    next = this.hosts(index + 1);
    for (const el of next) {
      await whenIdle(IDLE);
      if (this.destroyed || this.deck.state.index !== index) return;
      const m = await this.slot(el, index + 1, false, runtime, url).ready;
      await whenIdle(IDLE);
      if (m && !this.destroyed && this.deck.state.index === index) runtime.warm(m);
    }
  }

  /** Start buttons in the scene panels of the current slide; the first interaction (or a press) starts them. */
  private offerStart(hosts: readonly HTMLElement[], gate: FirstInteraction): void {
    for (const el of hosts) {
      if (el.childElementCount) continue;
      const btn = Object.assign(document.createElement('button'), {
        type: 'button',
        className: 'btn scene-start',
        textContent: tr('▶ 장면 시작', '▶ Start the scene'),
      });
      btn.addEventListener('click', () => gate.fire());
      el.append(btn);
    }
    void gate.happened.then(() => this.schedule());
  }

  /** The slot of `el`, mounting its scene if needed. */
  private slot(el: HTMLElement, index: number, current: boolean, runtime: SceneRuntime, url: UrlStateModule): Slot {
    const query = current ? (this.hash?.takeQuery(index) ?? null) : null;
    const existing = this.slots.get(el);
    if (existing && !query) return existing;
    const id = el.dataset.scene ?? '';
    const slot: Slot = { base: {}, ready: Promise.resolve(null) };
    this.slots.set(el, slot);
    if (!isSceneId(id)) return slot;
    slot.base = this.baseParams(el, id, url);
    // A link carrying scene state for a scene already pre-warmed: remount it with that state.
    const before = existing ? existing.ready.then((m) => m && runtime.unmount(m)) : Promise.resolve();
    clearLoadError(el);
    slot.ready = before
      .then(() => runtime.mount(el, id, url.paramsFromQuery(id, slot.base, query), (state) => this.saveState(el, id, state, url)))
      .catch(() => {
        if (this.slots.get(el) === slot) this.slots.delete(el); // mounted afresh on the next try
        this.failed(el);
        return null;
      });
    return slot;
  }

  /** The scene of `el` could not be loaded: say so, with a retry. */
  private failed(el: HTMLElement): void {
    showLoadError(el, tr('장면을', 'The scene'), () => this.schedule());
  }

  private baseParams(el: HTMLElement, id: SceneId, url: UrlStateModule): SceneParams {
    let given: unknown = {};
    try {
      given = JSON.parse(el.dataset.params ?? '{}');
    } catch {
      /* the build validated it; a hand-edited page falls back to defaults */
    }
    return url.paramsFromQuery(id, given, null);
  }

  private saveState(el: HTMLElement, id: SceneId, state: SceneParams, url: UrlStateModule): void {
    const slot = this.slots.get(el);
    const index = this.deck.state.index;
    if (!slot || !this.hash || !this.hosts(index).includes(el)) return;
    window.clearTimeout(this.saveTimer);
    // Debounced; dropped if the deck has moved on meanwhile (the state belongs to this slide's URL only).
    this.saveTimer = window.setTimeout(() => {
      if (this.deck.state.index === index) this.hash?.setQuery(url.queryFromParams(id, state, slot.base));
    }, 250);
  }

  /**
   * Puts a static copy of every scene panel of the deck into it, for print: the current slide's
   * scene as it is now, every other one mounted with its slide's parameters, drawn at its panel's
   * layout (as on screen), copied and unmounted again, one at a time (GPU memory stays bounded).
   */
  async snapshotAll(): Promise<void> {
    await this.deck.ensureAll();
    const loaded = await this.load();
    if (!loaded) return;
    for (const section of this.deck.sections)
      for (const el of Array.from(section.querySelectorAll<HTMLElement>('[data-scene]'))) await this.printSnapshot(el, loaded);
  }

  /** Replaces the print copy of `el`'s scene: taken anew for a scene on screen, kept for any other (its parameters do not change). */
  private async printSnapshot(el: HTMLElement, { runtime, url }: Loaded): Promise<void> {
    const id = el.dataset.scene ?? '';
    const slot = this.slots.get(el);
    const live = slot ? await slot.ready : null;
    if (!isSceneId(id) || (!live && el.querySelector(':scope > .print-copy'))) return;
    el.querySelector(':scope > .print-copy')?.remove(); // the panel laid out again, for the new copy
    const m = live ?? (await runtime.mount(el, id, this.baseParams(el, id, url), () => {}));
    if (!m) return;
    const copy = await runtime.panelCopy(m, hostClasses(el));
    if (!live) runtime.unmount(m);
    if (copy) el.append(copy);
  }

  destroy(): void {
    for (const off of this.offs.splice(0)) off();
    cancelAnimationFrame(this.frame);
    window.clearTimeout(this.timer);
    window.clearTimeout(this.feedTimer);
    window.clearTimeout(this.saveTimer);
    this.destroyed = true;
    this.runtime?.destroy();
    this.runtime = null;
    this.slots.clear();
    this.deck.root.querySelectorAll('img.scene-snapshot, .print-copy, .scene-start').forEach((el) => el.remove());
  }
}

/** The pre-warm waits for idle time (input waiting goes first), but not longer than this. */
const IDLE = { timeout: 500 };

/** The classes a scene added to its host (the host's own, scene-host, aside): they lay out its panel's copy elsewhere. */
function hostClasses(el: HTMLElement): string[] {
  return Array.from(el.classList).filter((c) => c !== 'scene-host');
}
