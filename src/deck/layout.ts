// Reading layout for phones (≤ 600 px wide): the slides become one scrolling page, text then
// scene. The slide crossing the middle of the screen is the current one (so its scene mounts),
// and deck moves (keys, swipes, links) scroll to their slide.
import type { Deck } from './deck';

export const READING_QUERY = '(max-width: 600px)';

export class LayoutController {
  private readonly media = matchMedia(READING_QUERY);
  private observer: IntersectionObserver | null = null;
  private readonly off: () => void;
  private readonly onMedia = () => this.apply();
  private scrolling = 0;

  constructor(private readonly deck: Deck) {
    this.media.addEventListener('change', this.onMedia);
    this.off = deck.onChange((c) => {
      if (!this.reading || c.source === 'scroll' || c.previous?.index === c.state.index) return;
      this.scrollTo(c.state.index);
    });
    this.apply();
    if (this.reading && deck.state.index > 0) this.scrollTo(deck.state.index);
  }

  get reading(): boolean {
    return this.media.matches;
  }

  private apply(): void {
    const on = this.reading;
    document.body.classList.toggle('mode-read', on);
    this.deck.useSteps = !on;
    this.observer?.disconnect();
    this.observer = null;
    if (!on) return;
    this.observer = new IntersectionObserver(
      (entries) => {
        if (this.scrolling) return;
        const hit = entries.find((e) => e.isIntersecting);
        if (hit) this.deck.goTo(this.deck.sections.indexOf(hit.target as HTMLElement), 'scroll', 'all');
      },
      // A thin band near the top: the slide being read is the one at the top of the screen.
      { rootMargin: '-12% 0px -87% 0px' },
    );
    this.deck.sections.forEach((s) => this.observer!.observe(s));
  }

  private scrollTo(index: number): void {
    const reduce = matchMedia('(prefers-reduced-motion: reduce)').matches;
    // Ignore the observer while a programmatic scroll passes other slides.
    window.clearTimeout(this.scrolling);
    this.scrolling = window.setTimeout(() => (this.scrolling = 0), reduce ? 50 : 700);
    this.deck.sections[index]?.scrollIntoView({ behavior: reduce ? 'auto' : 'smooth', block: 'start' });
  }

  destroy(): void {
    this.off();
    this.observer?.disconnect();
    this.media.removeEventListener('change', this.onMedia);
    window.clearTimeout(this.scrolling);
    document.body.classList.remove('mode-read');
    this.deck.useSteps = true;
  }
}
