// Scene controller: mounts the live scene of the slide being entered (and pre-warms the next
// slide's), gives it the canvas, and unmounts whatever is left behind so its GPU memory is freed.
// The scene runtime (and three.js with it) loads only when the first scene slide is reached; a
// failed load shows a retry message (./retry) and is tried again on the next visit or when online.
import type { Deck } from './deck';
import { clearLoadError, showLoadError } from './retry';
import type { HashController } from './hash';
import type { MountedScene, OnThemeChange, SceneRuntime } from '../scenes/runtime';
import { isSceneId, type SceneId, type SceneParams } from '../scenes/catalog';
import { exposeForTests } from './test-hook';

type RuntimeModule = typeof import('../scenes/runtime');
type UrlStateModule = typeof import('../scenes/url-state');

/** Where pictures of the live scene go (the presenter window), and whether anyone wants them. */
export interface SceneFeed {
  wanted(): boolean;
  publish(index: number, src: string): void;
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
  private readonly off: () => void;
  private saveTimer = 0;
  private frame = 0;
  private timer = 0;
  private feedTimer = 0;
  private destroyed = false;
  private readonly onOnline = () => this.schedule();

  constructor(
    private readonly deck: Deck,
    private readonly hash: HashController | null,
    /** Leave a snapshot behind when a scene is left (reading layout, where it stays in view). */
    private readonly keepSnapshots: () => boolean,
    /** The theme subscription the runtime redraws its scenes on. */
    private readonly onThemeChange: OnThemeChange,
    private readonly feed: SceneFeed | null = null,
  ) {
    this.off = deck.onChange((c) => {
      if (c.previous?.index === c.state.index) return;
      window.clearTimeout(this.saveTimer);
      this.schedule();
    });
    window.addEventListener('online', this.onOnline);
    this.schedule();
  }

  /** Mounting waits until the new slide has been painted, so a slide change is never held up by a scene. */
  private schedule(): void {
    cancelAnimationFrame(this.frame);
    this.frame = requestAnimationFrame(() => {
      window.clearTimeout(this.timer);
      this.timer = window.setTimeout(() => void this.sync(), 0);
    });
  }

  /** The runtime and URL-state modules, loaded once (a failure is not kept); null once the controller is destroyed. */
  private load(): Promise<Loaded | null> {
    this.loading ??= Promise.all([import('../scenes/runtime'), import('../scenes/url-state')]).then(
      ([rt, url]: [RuntimeModule, UrlStateModule]) => {
        if (this.destroyed) return null;
        this.runtime = new rt.SceneRuntime(this.onThemeChange);
        this.runtime.onDrawn = () => this.feedSoon();
        exposeForTests({ stats: () => this.runtime?.stats() ?? null });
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
    if (!this.feed?.wanted()) return;
    window.clearTimeout(this.feedTimer);
    const index = this.deck.state.index;
    this.feedTimer = window.setTimeout(async () => {
      if (!this.feed?.wanted()) return; // the presenter closed meanwhile
      const el = this.hosts(index)[0];
      const m = el && this.deck.state.index === index ? await this.slots.get(el)?.ready : null;
      const src = m && this.runtime?.snapshot(m, 'image/jpeg');
      if (src) this.feed?.publish(index, src);
    }, FEED_DELAY_MS);
  }

  private hosts(index: number): HTMLElement[] {
    const s = this.deck.sections[index];
    return s ? Array.from(s.querySelectorAll<HTMLElement>('[data-scene]')) : [];
  }

  /** Unmounts what is left behind, mounts and activates the current slide's scene, then pre-warms the next one. */
  private async sync(): Promise<void> {
    const index = this.deck.state.index;
    const current = this.hosts(index);
    const next = this.hosts(index + 1);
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
    if (!next.length) return;
    // Pre-warm: once the current scene has drawn, build the next slide's scene and compile its shaders.
    await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
    if (this.deck.state.index !== index) return;
    for (const el of next) {
      const m = await this.slot(el, index + 1, false, runtime, url).ready;
      if (m && this.deck.state.index === index) runtime.warm(m);
    }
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
    showLoadError(el, '장면을', () => this.schedule());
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

  /** Replaces every scene in the deck by a snapshot of its first frame (for print). */
  async snapshotAll(): Promise<void> {
    const loaded = await this.load();
    if (!loaded) return;
    const { runtime, url } = loaded;
    for (const section of this.deck.sections) {
      for (const el of Array.from(section.querySelectorAll<HTMLElement>('[data-scene]'))) {
        if (el.querySelector('img.print-snapshot')) continue;
        const id = el.dataset.scene ?? '';
        if (!isSceneId(id)) continue;
        const slot = this.slots.get(el);
        const live = slot ? await slot.ready : null;
        const m = live ?? (await runtime.mount(el, id, this.baseParams(el, id, url), () => {}));
        if (!m) continue;
        const src = runtime.snapshot(m);
        if (!live) runtime.unmount(m);
        if (src) {
          el.querySelector('img.print-snapshot')?.remove();
          el.append(
            Object.assign(document.createElement('img'), { src, alt: el.getAttribute('aria-label') ?? '', className: 'print-snapshot' }),
          );
        }
      }
    }
  }

  destroy(): void {
    this.off();
    window.removeEventListener('online', this.onOnline);
    cancelAnimationFrame(this.frame);
    window.clearTimeout(this.timer);
    window.clearTimeout(this.feedTimer);
    window.clearTimeout(this.saveTimer);
    this.destroyed = true;
    this.runtime?.destroy();
    this.runtime = null;
    this.slots.clear();
    this.deck.root.querySelectorAll('img.scene-snapshot, img.print-snapshot').forEach((img) => img.remove());
  }
}
