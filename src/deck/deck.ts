// The deck: one state (slide index + step) over the `<section data-slide>` elements the build put
// in the page. It shows the current slide and announces changes; it knows nothing of what a slide
// contains, only how to ask for its content. Controllers (keyboard, touch, hash, overview,
// presenter, …) call its moves and listen to its changes.
import * as nav from './state';
import type { DeckShape, DeckState } from './state';
import { onIdle } from './idle';
import { onNetworkBack } from './network-back';
import { tr } from '../i18n/text';

/**
 * Slide content, which may arrive after the page (src/build/content.ts). The contract every
 * controller relies on:
 * - Every slide is a `section[data-slide]` in the document from the start, with its data
 *   attributes (data-slide, data-title, data-chapter, data-steps, class, aria-label). Deck state,
 *   the hash, titles, progress and the presenter's counter need nothing more.
 * - A slide's content (`.slide-body`, `aside.notes`) is either in the page already (the first
 *   chapter) or put in later, *prepended* to the section: whatever other controllers appended to
 *   the section (an ink layer `[data-ink]`) stays, and nothing is ever removed.
 * - `deck.ensureContent(index)` asks for slide `index`'s content and resolves once it is in the
 *   document (true), or could not be loaded (false: the slide says so, and the next call retries);
 *   `deck.hasContent(index)` tells at once; `deck.onContent(fn)` calls `fn(index)` each time a
 *   slide's content has been put in. Scenes, exercises, fit, overview, presenter, print and the
 *   reading layout go through these, never through the chunks themselves.
 */
export type ContentSource = (index: number) => Promise<string>;

const LOAD_FAILED = tr(
  '이 슬라이드를 불러오지 못했습니다. 네트워크 연결을 확인해 주세요 — 다시 연결되면 자동으로 불러옵니다.',
  'This slide could not be loaded. Check your network connection — it loads by itself once you are back online.',
);

/**
 * Why the deck moved: controllers use it to avoid echoing a move back to where it came from.
 * 'user': a key, button, swipe or click in this window; 'hash': the URL changed (a link, back,
 * forward, a hand edit); 'remote': another window; 'scroll': the reading layout's scroll position.
 */
export type MoveSource = 'init' | 'user' | 'hash' | 'remote' | 'scroll';

export interface DeckChange {
  readonly state: DeckState;
  readonly previous: DeckState | null;
  readonly source: MoveSource;
}

type Listener = (change: DeckChange) => void;

export class Deck {
  readonly sections: readonly HTMLElement[];
  /** Each slide's stable id (`{#id}` in slides/), in order. */
  readonly ids: readonly string[];
  readonly shape: DeckShape;
  private readonly byId: ReadonlyMap<string, number>;
  private current: DeckState | null = null;
  /** False in the reading layout, where every step is shown and next/prev move whole slides. */
  private stepReveal = true;
  private readonly listeners = new Set<Listener>();
  private readonly slideListeners = new Set<Listener>();
  private readonly beforeRenderListeners = new Set<Listener>();
  private readonly contentListeners = new Set<(index: number) => void>();
  private readonly loading = new Map<number, Promise<boolean>>();
  /** Set by destroy(): content still on its way is not put in. */
  private destroyed = false;
  /** Slides whose content this deck put in (destroy takes it out again). */
  private readonly inflated = new Set<number>();
  private readonly offNetworkBack: () => void;

  constructor(
    readonly root: HTMLElement,
    /** Where content the page does not carry comes from; null when every slide is in the page. */
    private readonly source: ContentSource | null = null,
  ) {
    this.sections = Array.from(root.querySelectorAll<HTMLElement>('section[data-slide]'));
    this.ids = this.sections.map((s) => s.dataset.id ?? '');
    this.byId = new Map(this.ids.map((id, i) => [id, i]));
    this.shape = { steps: this.sections.map((s) => Number(s.dataset.steps) || 0) };
    this.offNetworkBack = onNetworkBack(() => void this.ensureContent(this.state.index));
  }

  get count(): number {
    return this.sections.length;
  }

  get state(): DeckState {
    return this.current ?? { index: 0, step: 0 };
  }

  get section(): HTMLElement {
    return this.sections[this.state.index];
  }

  /** Subscribes to every change, a step revealed or another slide; returns the unsubscribe function. */
  onChange(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /**
   * Subscribes to slide changes only (the first slide shown included; steps are not): after the new
   * slide is rendered, or with `beforeRender` while the page still shows the old one — for work that
   * would otherwise force a style pass over the just-changed slides (writing the URL does). Returns
   * the unsubscribe function.
   */
  onSlide(listener: Listener, { beforeRender = false } = {}): () => void {
    const set = beforeRender ? this.beforeRenderListeners : this.slideListeners;
    set.add(listener);
    return () => set.delete(listener);
  }

  /** Step reveal on (next/prev walk a slide's steps) or off (the reading layout shows every step; next/prev move whole slides). */
  setStepReveal(on: boolean): void {
    this.stepReveal = on;
  }

  /** True when slide `index`'s content is in its section. */
  hasContent(index: number): boolean {
    return !!this.sections[index]?.querySelector(':scope > .slide-body');
  }

  /** Puts slide `index`'s content in (once); true once it is there, false if it could not be loaded. */
  ensureContent(index: number): Promise<boolean> {
    const section = this.sections[index];
    if (!section || this.hasContent(index)) return Promise.resolve(!!section);
    if (!this.source) return Promise.resolve(false);
    let p = this.loading.get(index);
    if (!p) {
      p = this.source(index).then(
        (html) => this.inflate(index, html),
        () => this.loadFailed(index),
      );
      this.loading.set(index, p);
      void p.then(() => this.loading.delete(index));
    }
    return p;
  }

  /** Every slide's content (the overview and print show them all). */
  async ensureAll(): Promise<boolean> {
    const ok = await Promise.all(this.sections.map((_, i) => this.ensureContent(i)));
    return ok.every(Boolean);
  }

  /** Calls `listener(index)` each time a slide's content has been put in; returns the unsubscribe function. */
  onContent(listener: (index: number) => void): () => void {
    this.contentListeners.add(listener);
    return () => this.contentListeners.delete(listener);
  }

  private inflate(index: number, html: string): boolean {
    if (this.destroyed) return false;
    if (this.hasContent(index)) return true;
    const section = this.sections[index];
    const t = document.createElement('template');
    t.innerHTML = html;
    section.querySelector(':scope > .slide-status')?.remove();
    section.prepend(t.content);
    this.inflated.add(index);
    if (this.current?.index === index) this.renderSteps(this.current);
    for (const l of this.contentListeners) l(index);
    return true;
  }

  /** Says so in the slide (and a later ensureContent, or the network coming back, tries again). */
  private loadFailed(index: number): boolean {
    if (this.destroyed) return false;
    const section = this.sections[index];
    if (!section.querySelector(':scope > .slide-status')) {
      const p = Object.assign(document.createElement('p'), { className: 'slide-status', textContent: LOAD_FAILED });
      p.setAttribute('role', 'status');
      section.prepend(p);
    }
    return false;
  }

  /** Moves to `state` (normalised into range) and notifies listeners if anything changed. */
  show(state: DeckState, source: MoveSource): void {
    const s = nav.goTo(this.shape, state.index, state.step);
    const previous = this.current;
    if (previous && previous.index === s.index && previous.step === s.step) return;
    this.current = s;
    const change: DeckChange = { state: s, previous, source };
    const newSlide = !previous || previous.index !== s.index;
    if (newSlide) for (const l of this.beforeRenderListeners) l(change);
    this.render(previous, s);
    if (newSlide) for (const l of this.slideListeners) l(change);
    for (const l of this.listeners) l(change);
    if (newSlide) void this.ensureContent(s.index).then(() => this.prefetch(s.index));
  }

  /**
   * Once the current slide is in, the slides on either side follow while the browser is idle, and
   * are laid out ahead (`is-near`), so that moving to one of them only paints.
   */
  private prefetch(index: number): void {
    onIdle(() => {
      for (const i of [index + 1, index - 1])
        void this.ensureContent(i).then((ok) => {
          if (ok && this.state.index === index) this.sections[i].classList.add('is-near');
        });
    });
  }

  next(source: MoveSource): void {
    this.show((this.stepReveal ? nav.next : nav.nextSlide)(this.shape, this.state), source);
  }

  prev(source: MoveSource): void {
    this.show((this.stepReveal ? nav.prev : nav.prevSlide)(this.shape, this.state), source);
  }

  /** Slide `index` (0-based), fully revealed when coming back from a later slide. */
  goTo(index: number, source: MoveSource, step: number | 'all' = 0): void {
    this.show(nav.goTo(this.shape, index, step), source);
  }

  first(source: MoveSource): void {
    this.goTo(0, source);
  }

  last(source: MoveSource): void {
    this.goTo(this.count - 1, source);
  }

  /** Index of the slide with id `id`, or −1 when this deck has none. */
  indexOf(id: string): number {
    return this.byId.get(id) ?? -1;
  }

  /** The slide another window or device means by `id` (its number `hint` there, kept in range when this deck has no such id). */
  indexFor(id: string, hint: number): number {
    return this.byId.get(id) ?? Math.min(hint, this.count - 1);
  }

  /** Title of slide `index`. */
  title(index: number): string {
    return this.sections[index]?.dataset.title ?? '';
  }

  /** Forgets every listener and un-marks the current slide and its steps. */
  destroy(): void {
    this.destroyed = true;
    this.listeners.clear();
    this.slideListeners.clear();
    this.beforeRenderListeners.clear();
    this.contentListeners.clear();
    this.offNetworkBack();
    for (const i of this.inflated)
      this.sections[i].querySelectorAll(':scope > .slide-body, :scope > aside.notes').forEach((el) => el.remove());
    this.inflated.clear();
    for (const s of this.sections) {
      s.querySelector(':scope > .slide-status')?.remove();
      s.removeAttribute('aria-current');
      s.classList.remove('is-current', 'is-near');
      s.querySelectorAll('.step').forEach((el) => el.classList.remove('is-shown', 'is-latest'));
    }
    this.current = null;
  }

  private render(previous: DeckState | null, s: DeckState): void {
    if (!previous || previous.index !== s.index) {
      const old = previous ? this.sections[previous.index] : null;
      if (old) {
        old.removeAttribute('aria-current');
        old.classList.remove('is-current');
      }
      const cur = this.sections[s.index];
      cur.setAttribute('aria-current', 'page');
      cur.classList.add('is-current');
      // Slides now far from the current one stop being laid out; the one just left stays near.
      this.sections.forEach((el, i) =>
        el.classList.toggle('is-near', Math.abs(i - s.index) === 1 && (el === old || el.classList.contains('is-near'))),
      );
    }
    this.renderSteps(s);
  }

  private renderSteps(s: DeckState): void {
    const steps = this.sections[s.index].querySelectorAll<HTMLElement>('.step');
    steps.forEach((el) => {
      const n = Number(el.dataset.step);
      el.classList.toggle('is-shown', n <= s.step);
      el.classList.toggle('is-latest', n === s.step);
    });
  }
}
