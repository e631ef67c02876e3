// Fit controller: a slide whose text is taller (or wider) than its frame gets tighter lines, then
// its type scaled down (to 70 % at most) instead of a scrollbar; whatever still overflows (a wide formula, a long
// listing) becomes a keyboard-focusable scroll region. A text slide that leaves most of its frame
// empty gets larger type instead (to 130 %), for the back of the hall, and its content the middle
// of the room under the title (is-sparse); a scene slide with little text gives its scene more of
// the width in the 4:3 frame. Titles keep their size, so the title block stands in the same place
// on every slide. Each slide is measured once per frame
// (16:9 or 4:3, src/deck/scale.ts).
import type { Deck } from './deck';
import { onIdle } from './idle';
import { tr } from '../i18n/text';

const MIN_FIT = 0.7;
/** A text slide whose content fills less than GROW_BELOW of its frame gets larger type, up to MAX_GROW, filling at most GROW_TO. */
const GROW_BELOW = 0.5;
const GROW_TO = 0.7;
const MAX_GROW = 1.3;
const SCROLLABLE = '.slide-text, .katex-display, pre.code';

export class FitController {
  private readonly fitted = new Set<HTMLElement>();
  /** Scroll regions this controller made focusable (destroy makes them plain again). */
  private readonly regions = new Set<HTMLElement>();
  private readonly offs: (() => void)[];
  private cancelIdle = () => {};

  constructor(
    private readonly deck: Deck,
    private readonly enabled: () => boolean,
  ) {
    this.offs = [
      deck.onChange(() => this.fit(deck.section)),
      deck.onSlide(() => this.fitNeighboursSoon()),
      deck.onContent((i) => i === deck.state.index && this.fit(deck.section)),
    ];
    void document.fonts.ready.then(() => this.fit(deck.section));
    // A font that arrives later (the deck's own cut for a chapter loaded since) can make the text
    // taller: the current slide is measured again (a fit only ever shrinks).
    document.fonts.addEventListener('loadingdone', this.onFonts);
    this.offs.push(() => document.fonts.removeEventListener('loadingdone', this.onFonts));
  }

  private readonly onFonts = () => {
    this.fitted.delete(this.deck.section);
    this.fit(this.deck.section);
  };

  /** While the browser is idle, fits the slides beside the current one (laid out ahead by the deck), so a move never waits for it. */
  private fitNeighboursSoon(): void {
    const later = { fallbackMs: 100 };
    this.cancelIdle();
    this.cancelIdle = onIdle(() => {
      this.cancelIdle = onIdle(() => {
        const i = this.deck.state.index;
        for (const s of [this.deck.sections[i - 1], this.deck.sections[i + 1]]) if (s) this.fit(s);
      }, later);
    }, later);
  }

  /** Fits `section` if it is laid out as a slide (not off stage, not in the phone reading layout). */
  fit(section: HTMLElement): void {
    if (!this.enabled() || this.fitted.has(section)) return;
    const text = section.querySelector<HTMLElement>('.slide-text');
    if (!text || !text.checkVisibility()) return;
    // Taller than its box, or a formula or listing wider than its own.
    const over = () => text.scrollHeight > text.clientHeight + 1 || this.tooWide(text);
    let fit = Number(section.style.getPropertyValue('--fit')) || 1;
    // Tighter lines and lists first: the type keeps its size if that is enough.
    if (over()) section.classList.add('is-tight');
    while (over() && fit > MIN_FIT + 1e-9) {
      fit = Math.max(MIN_FIT, fit - 0.05);
      section.style.setProperty('--fit', fit.toFixed(2));
    }
    if (fit === 1 && this.sparse(section, text)) {
      this.grow(section, text);
      section.classList.add('is-sparse');
    } else if (fit === 1 && this.shortBesideScene(section, text)) {
      // Little text beside a scene: the scene takes more of the width (the stylesheet says where),
      // unless the narrower text no longer fits.
      section.classList.add('is-sparse');
      if (over()) section.classList.remove('is-sparse');
    }
    section.querySelectorAll<HTMLElement>(SCROLLABLE).forEach((el) => {
      const scrolls = el.scrollHeight > el.clientHeight + 1 || el.scrollWidth > el.clientWidth + 1;
      if (scrolls && !el.hasAttribute('tabindex')) {
        el.tabIndex = 0;
        el.setAttribute('role', 'region');
        el.setAttribute('aria-label', tr('스크롤 영역', 'Scrollable area'));
        this.regions.add(el);
      }
    });
    this.fitted.add(section);
  }

  /**
   * Whether `section` is a text slide (no scene, no exercise, no chapter opening) whose text fills
   * under GROW_BELOW of its box. (An exercise's card comes in after the fit: its slide is never sparse.)
   */
  private sparse(section: HTMLElement, text: HTMLElement): boolean {
    if (section.querySelector('[data-scene], [data-exercise]') || section.classList.contains('slide-chapter')) return false;
    return this.filled(text) < GROW_BELOW;
  }

  /** Whether `section` is a scene slide whose text fills under GROW_BELOW of its column. */
  private shortBesideScene(section: HTMLElement, text: HTMLElement): boolean {
    return !!section.querySelector('[data-scene]') && this.filled(text) < GROW_BELOW;
  }

  /** How much of the room below its top `text`'s content fills (every step counted: hidden ones keep their place). */
  private filled(text: HTMLElement): number {
    const body = text.parentElement ?? text;
    const b = body.getBoundingClientRect();
    const scale = body.offsetHeight ? b.height / body.offsetHeight : 1;
    const top = text.getBoundingClientRect().top;
    const room = b.bottom - parseFloat(getComputedStyle(body).paddingBottom) * scale - top;
    let bottom = top;
    for (const child of Array.from(text.children)) {
      const r = child.getBoundingClientRect();
      if (r.height > 0) bottom = Math.max(bottom, r.bottom);
    }
    return room > 0 ? (bottom - top) / room : 1;
  }

  /** Whether anything in `text` is wider than its box (a formula or a listing grown too wide). */
  private tooWide(text: HTMLElement): boolean {
    return [text, ...Array.from(text.querySelectorAll<HTMLElement>(SCROLLABLE))].some((el) => el.scrollWidth > el.clientWidth + 1);
  }

  /** Larger type for a sparse slide: the largest step up to MAX_GROW that still fills at most GROW_TO. */
  private grow(section: HTMLElement, text: HTMLElement): void {
    let fit = 1;
    while (fit < MAX_GROW - 1e-9) {
      const next = Math.min(MAX_GROW, fit + 0.05);
      section.style.setProperty('--fit', next.toFixed(2));
      if (this.filled(text) > GROW_TO || this.tooWide(text)) {
        section.style.setProperty('--fit', fit.toFixed(2));
        return;
      }
      fit = next;
    }
  }

  /** `section` as it was before it was fitted. */
  private unfit(section: HTMLElement): void {
    section.style.removeProperty('--fit');
    if (!section.style.length) section.removeAttribute('style');
    section.classList.remove('is-sparse', 'is-tight');
  }

  /** Measures again from full size (the frame changed: every slide is laid out anew). */
  refit(): void {
    for (const s of this.fitted) this.unfit(s);
    this.fitted.clear();
    this.fit(this.deck.section);
    this.fitNeighboursSoon();
  }

  /** Fits every slide (print layout shows them all at once). */
  fitAll(): void {
    this.deck.sections.forEach((s) => this.fit(s));
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.cancelIdle();
    for (const s of this.fitted) this.unfit(s);
    for (const el of this.regions) {
      el.removeAttribute('tabindex');
      el.removeAttribute('role');
      el.removeAttribute('aria-label');
    }
    this.fitted.clear();
    this.regions.clear();
  }
}
