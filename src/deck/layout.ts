// Reading layout for phones (≤ 600 px wide): the slides become one scrolling page, text then
// scene. The slide at the top of the screen is the current one (so its scene mounts), and deck
// moves (keys, swipes, links) scroll to their slide. Content is put in ahead of the reader.
//
// A slide the deck moved to is *pinned*: it is kept at the top while the page above it changes
// height (content, fonts and scenes arriving), until the reader scrolls (or anything else —
// find-in-page, a link — scrolls the page without the page changing height). So a deep link, or
// a phone turned across the 600 px width, stays on its slide. Content beyond the slides on screen
// is put in ahead of the reader from the first interaction on.
import type { Deck } from './deck';
import type { FirstInteraction } from './interaction';
import { setMode } from './shell';

export const READING_QUERY = '(max-width: 600px)';

/** Input that means the reader scrolls by hand (the pin lets go). */
const USER_INPUT = ['wheel', 'touchstart', 'pointerdown', 'keydown'] as const;

export class LayoutController {
  private readonly media = matchMedia(READING_QUERY);
  /** Which slide is at the top of the screen. */
  private band: IntersectionObserver | null = null;
  /** Which slides are a screen or two away (their content is put in). */
  private ahead: IntersectionObserver | null = null;
  private pinned: number | null = null;
  /** The page height when the pin was last held: a scroll without a height change is someone else's. */
  private height = 0;
  /** Until then, scroll events come from our own smooth scroll. */
  private ownScrollUntil = 0;
  private readonly heights = new ResizeObserver(() => this.holdPin());
  private readonly onScroll = () => {
    const s = this.pinned === null ? null : this.deck.sections[this.pinned];
    if (!s || performance.now() < this.ownScrollUntil || document.documentElement.scrollHeight !== this.height) return;
    if (Math.abs(s.getBoundingClientRect().top) > 2) this.pinned = null;
  };
  private readonly off: () => void;
  private readonly onMedia = () => this.apply();
  private readonly letGo = () => {
    this.pinned = null;
  };

  constructor(
    private readonly deck: Deck,
    private readonly interaction: FirstInteraction,
  ) {
    this.media.addEventListener('change', this.onMedia);
    this.off = deck.onSlide((c) => {
      if (!this.reading || c.source === 'scroll') return;
      // A move to the next or previous slide scrolls smoothly; a jump (a link, the class's lecture
      // far ahead) lands at once: a long smooth scroll would outlast the pin and read as the reader's own.
      const near = c.previous !== null && Math.abs(c.state.index - c.previous.index) <= 1;
      void this.pin(c.state.index, c.source === 'init' || c.source === 'hash' || !near ? 'auto' : 'smooth');
    });
    for (const type of USER_INPUT) window.addEventListener(type, this.letGo, { capture: true, passive: true });
    window.addEventListener('scroll', this.onScroll, { passive: true });
    this.apply();
  }

  get reading(): boolean {
    return this.media.matches;
  }

  private apply(): void {
    const on = this.reading;
    setMode('read', on);
    this.deck.setStepReveal(!on);
    this.band?.disconnect();
    this.ahead?.disconnect();
    this.heights.disconnect();
    this.band = this.ahead = null;
    this.pinned = null;
    if (!on) return;
    this.band = new IntersectionObserver(
      (entries) => {
        if (this.pinned !== null) return;
        const hit = entries.find((e) => e.isIntersecting);
        if (hit) this.deck.goTo(this.deck.sections.indexOf(hit.target as HTMLElement), 'scroll', 'all');
      },
      // A thin band near the top: the slide being read is the one at the top of the screen.
      { rootMargin: '-12% 0px -87% 0px' },
    );
    this.ahead = new IntersectionObserver(
      (entries) => {
        for (const e of entries) if (e.isIntersecting) void this.deck.ensureContent(this.deck.sections.indexOf(e.target as HTMLElement));
      },
      { rootMargin: '150% 0px' },
    );
    for (const s of this.deck.sections) this.band.observe(s);
    const ahead = this.ahead;
    void this.interaction.happened.then(() => {
      if (this.ahead === ahead) for (const s of this.deck.sections) ahead.observe(s);
    });
    this.heights.observe(this.deck.root);
    void this.pin(this.deck.state.index, 'auto');
  }

  /**
   * Scrolls slide `index` to the top and keeps it there. A jump (a deep link, a typed hash) lands at
   * once, on the slide's title (its content follows, the pin holding it in place); a smooth move
   * waits for the content of the slide and its neighbours, so that it scrolls once.
   */
  private async pin(index: number, behavior: ScrollBehavior): Promise<void> {
    this.pinned = index;
    const smooth = behavior === 'smooth' && !matchMedia('(prefers-reduced-motion: reduce)').matches;
    if (!smooth) this.scrollTo(index, false);
    await Promise.all([index - 1, index, index + 1].map((i) => this.deck.ensureContent(i)));
    if (this.pinned !== index || !this.reading) return;
    this.scrollTo(index, smooth);
  }

  private scrollTo(index: number, smooth: boolean): void {
    this.ownScrollUntil = smooth ? performance.now() + 1000 : 0;
    this.height = document.documentElement.scrollHeight;
    this.deck.sections[index]?.scrollIntoView({ behavior: smooth ? 'smooth' : 'auto', block: 'start' });
  }

  /** The page changed height: the pinned slide goes back to the top (by more than half a pixel off, it shows). */
  private holdPin(): void {
    const s = this.pinned === null ? null : this.deck.sections[this.pinned];
    this.height = document.documentElement.scrollHeight;
    if (s && performance.now() >= this.ownScrollUntil && Math.abs(s.getBoundingClientRect().top) > 0.5)
      s.scrollIntoView({ block: 'start' });
  }

  destroy(): void {
    this.off();
    this.band?.disconnect();
    this.ahead?.disconnect();
    this.heights.disconnect();
    this.media.removeEventListener('change', this.onMedia);
    for (const type of USER_INPUT) window.removeEventListener(type, this.letGo, { capture: true });
    window.removeEventListener('scroll', this.onScroll);
    setMode('read', false);
    this.deck.setStepReveal(true);
  }
}
