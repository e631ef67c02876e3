// Ink store: every slide's ink for one deck version, kept in localStorage (one key per slide, so a
// stroke rewrites one slide only). All edits go through it: a local edit is stamped (rev + 1, this
// window) and reported as 'local' for the board to broadcast; a slide from another window replaces
// ours only if it is newer (last writer wins), so a repeated message changes nothing.
import { EMPTY_INK, newer, parseSlideInk, type SlideInk } from './model';
import { INK_PREFIX, inkKey, inkStorage } from './version';

export type InkSource = 'local' | 'remote';
type Listener = (slide: number, ink: SlideInk, source: InkSource) => void;

export class InkStore {
  private readonly slides = new Map<number, SlideInk>();
  private readonly listeners = new Set<Listener>();
  private readonly saveErrors = new Set<() => void>();

  constructor(
    /** The deck version (model.deckVersion): ink of another version is not shown. */
    readonly deck: string,
    /** This window's id, the tie-breaker of equal revisions. */
    readonly by: string,
  ) {
    const s = inkStorage();
    const prefix = `${INK_PREFIX}${deck}:`;
    for (let i = 0; s && i < s.length; i++) {
      const key = s.key(i);
      if (!key?.startsWith(prefix)) continue;
      const slide = Number(key.slice(prefix.length));
      let ink: SlideInk | null = null;
      try {
        ink = parseSlideInk(JSON.parse(s.getItem(key) ?? ''));
      } catch {
        /* a damaged entry is dropped below */
      }
      if (ink && Number.isInteger(slide) && slide > 0) this.slides.set(slide, ink);
      else s.removeItem(key);
    }
  }

  get(slide: number): SlideInk {
    return this.slides.get(slide) ?? EMPTY_INK;
  }

  /** Slide numbers that have strokes. */
  inkedSlides(): number[] {
    return [...this.slides].filter(([, ink]) => ink.strokes.length).map(([n]) => n);
  }

  /** Applies a local edit to `slide`; false when it changed nothing. */
  edit(slide: number, fn: (ink: SlideInk) => SlideInk): boolean {
    const cur = this.get(slide);
    const next = fn(cur);
    if (next === cur) return false;
    this.put(slide, { ...next, rev: cur.rev + 1, by: this.by }, 'local');
    return true;
  }

  /** Takes another window's ink of `slide` if it is newer; false when ours stands. */
  merge(slide: number, remote: SlideInk): boolean {
    if (!newer(remote, this.get(slide))) return false;
    this.put(slide, remote, 'remote');
    return true;
  }

  /** Calls `fn(slide, ink, source)` after each change of a slide's ink; returns the unsubscribe. */
  onChange(fn: Listener): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** Calls `fn` when the browser refuses to store a slide's ink (quota); returns the unsubscribe. */
  onSaveError(fn: () => void): () => void {
    this.saveErrors.add(fn);
    return () => this.saveErrors.delete(fn);
  }

  private put(slide: number, ink: SlideInk, source: InkSource): void {
    this.slides.set(slide, ink);
    this.save(slide, ink);
    for (const l of this.listeners) l(slide, ink, source);
  }

  private save(slide: number, ink: SlideInk): void {
    const s = inkStorage();
    const key = inkKey(this.deck, slide);
    try {
      if (!ink.strokes.length && !ink.history.length) s?.removeItem(key);
      else s?.setItem(key, JSON.stringify(ink));
    } catch {
      for (const fn of this.saveErrors) fn();
    }
  }

  destroy(): void {
    this.listeners.clear();
    this.saveErrors.clear();
  }
}
