// Fit controller: a slide whose text is taller than the 16:9 frame gets its type scaled down
// (to 70 % at most) instead of a scrollbar; whatever still overflows (a wide formula, a long
// listing) becomes a keyboard-focusable scroll region. The frame has one logical size, so each
// slide is measured once.
import type { Deck } from './deck';
import { onIdle } from './idle';

const MIN_FIT = 0.7;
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
    const over = () => text.scrollHeight > text.clientHeight + 1;
    let fit = Number(section.style.getPropertyValue('--fit')) || 1;
    while (over() && fit > MIN_FIT + 1e-9) {
      fit = Math.max(MIN_FIT, fit - 0.05);
      section.style.setProperty('--fit', fit.toFixed(2));
    }
    section.querySelectorAll<HTMLElement>(SCROLLABLE).forEach((el) => {
      const scrolls = el.scrollHeight > el.clientHeight + 1 || el.scrollWidth > el.clientWidth + 1;
      if (scrolls && !el.hasAttribute('tabindex')) {
        el.tabIndex = 0;
        el.setAttribute('role', 'region');
        el.setAttribute('aria-label', '스크롤 영역');
        this.regions.add(el);
      }
    });
    this.fitted.add(section);
  }

  /** Fits every slide (print layout shows them all at once). */
  fitAll(): void {
    this.deck.sections.forEach((s) => this.fit(s));
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.cancelIdle();
    for (const s of this.fitted) s.style.removeProperty('--fit');
    for (const el of this.regions) {
      el.removeAttribute('tabindex');
      el.removeAttribute('role');
      el.removeAttribute('aria-label');
    }
    this.fitted.clear();
    this.regions.clear();
  }
}
